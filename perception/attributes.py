"""Attribute classifiers (paper §4.3): one classifier per kind, by default the paper's L2 logistic regression.

``AttributeModels`` holds a model for each of name, color, shape and material, trained on
rendered catalogue objects (perception/training.py): a standardise → multinomial logistic
regression pipeline (scikit-learn's lbfgs on the same L2 objective LIBLINEAR solves), or,
where ``perception.attributes.classifier.<kind>`` says ``mlp``, a small MLP with
temperature-scaled probabilities (perception/mlp.py; the default for material, where it
measured better). Probabilities are floored at ``PROBABILITY_FLOOR`` and renormalised so that
Eq. 3's products never hit zero.

``report`` is measured on held-out views (new camera height, unseen instances and (name, colour)
combinations) by models fitted on the training views only; the deployed models are then refit
on training + held-out views together.

Models are cached under ``perception.attributes.cache_dir``, keyed by a hash of the config
sections that shape the data, the catalogue/renderer sources and the perception code, so any
change retrains; ``load_or_train`` trains on first use when the cache has no matching model.
"""
from __future__ import annotations

import dataclasses
import hashlib
import json
import os
import pickle
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from sklearn.linear_model import LogisticRegression
from sklearn.metrics import confusion_matrix, log_loss
from sklearn.pipeline import Pipeline, make_pipeline
from sklearn.preprocessing import StandardScaler

from perception.errors import ModelError
from perception.mlp import TemperedMLP
from perception.records import ATTRIBUTE_KINDS
from perception.surface import SURFACE_FEATURES
from robot.config import REPO_ROOT, Config

PROBABILITY_FLOOR = 1e-3
MAX_ITER = 400                 # lbfgs iterations (converges to tol 1e-4 on standardised features)
SURFACE_KINDS = ("material",)  # kinds whose models read the texel-noise features
TEST_FRACTION = 0.25           # held-out frames per training frame
MODEL_VERSION = 2             # 2: per-kind classifier choice (logistic | mlp), texel-noise features
CODE_FILES = ("perception/cloud.py", "perception/fastnp.py", "perception/texture.py", "perception/surface.py",
              "perception/objects.py", "perception/features.py", "perception/mlp.py",
              "perception/training.py", "perception/attributes.py", "perception/segmentation/common.py",
              "perception/segmentation/fast.py", "perception/segmentation/edges.py",
              "perception/segmentation/contents.py", "robot/catalogue.py", "robot/materials.py",
              "robot/textures.py", "robot/geometry.py", "robot/meshes.py", "robot/rgbd.py", "robot/sim/kinect.py",
              "robot/sim/world.py", "robot/sim/objects.py", "robot/sim/render.py",
              "robot/sim/background.py")


@dataclass
class KindReport:
    """Held-out quality of one kind's classifier."""

    accuracy: float
    log_loss: float
    ece: float                                     # expected calibration error, 10 bins
    n_test: int
    confusions: list[tuple[str, str, int]]        # (true, predicted, count), largest first
    reliability: list[tuple[float, float, int]] = field(default_factory=list)   # per confidence bin: mean p, accuracy, count


@dataclass
class AttributeModels:
    """The four trained classifiers plus their held-out report."""

    models: dict[str, Pipeline | TemperedMLP]
    key: str
    quick: bool
    report: dict[str, KindReport] = field(default_factory=dict)
    stats: dict[str, float] = field(default_factory=dict)
    columns: dict[str, int] = field(default_factory=dict)   # kind -> leading feature columns it reads (absent: all)

    def classes(self, kind: str) -> list[str]:
        return list(self.models[kind].classes_)

    def predict_proba(self, X: np.ndarray) -> dict[str, np.ndarray]:
        """kind -> (N, labels) floored, renormalised probabilities."""
        X = np.atleast_2d(np.asarray(X, np.float64))
        out = {}
        for kind, m in self.models.items():
            cols = self.columns.get(kind)
            p = np.maximum(softmax_proba(m, X if cols is None else X[:, :cols]), PROBABILITY_FLOOR)
            out[kind] = p / p.sum(1, keepdims=True)
        return out

    def label_dicts(self, X: np.ndarray) -> list[dict[str, dict[str, float]]]:
        """Per row: {kind: {label: p}} with every label of the kind (sorted by p)."""
        probs = self.predict_proba(X)
        classes = {kind: self.classes(kind) for kind in ATTRIBUTE_KINDS}
        rows = []
        for i in range(len(X)):
            row = {}
            for kind in ATTRIBUTE_KINDS:
                pairs = sorted(zip(classes[kind], probs[kind][i].tolist()), key=lambda t: -t[1])
                row[kind] = dict(pairs)
            rows.append(row)
        return rows

    # -- persistence -----------------------------------------------------------------------
    @staticmethod
    def cache_key(config: Config, quick: bool) -> str:
        """Hash of what determines the models: config sections, catalogue and code sources."""
        h = hashlib.sha256()
        parts = {"version": MODEL_VERSION, "quick": quick, "seed": config.seed,
                 "camera": {k: v for k, v in dataclasses.asdict(config.camera).items()
                            if k != "render"},          # fast and full draw the same pixels (a test holds it)
                 "segmentation": dataclasses.asdict(config.perception.segmentation),
                 "attributes": {k: v for k, v in dataclasses.asdict(config.perception.attributes).items()
                                if k not in ("cache_dir", "default_models")}}
        h.update(json.dumps(parts, sort_keys=True).encode())
        for rel in CODE_FILES:
            f = REPO_ROOT / rel
            h.update(rel.encode())
            h.update(f.read_bytes() if f.exists() else b"-")
        return h.hexdigest()[:16]

    @staticmethod
    def cache_path(config: Config, quick: bool) -> Path:
        tag = "quick" if quick else "full"
        return config.resolve(config.perception.attributes.cache_dir) / \
            f"attributes-{tag}-{AttributeModels.cache_key(config, quick)}.pkl"

    def save(self, path: Path) -> None:
        """Write the models atomically (robot.files: a killed trainer leaves no half file)."""
        from robot.files import atomic_write  # noqa: PLC0415

        atomic_write(path, pickle.dumps(self))

    @classmethod
    def load(cls, path: Path) -> "AttributeModels":
        try:
            with open(path, "rb") as f:
                obj = pickle.load(f)
        except (OSError, pickle.UnpicklingError, EOFError, AttributeError) as e:
            raise ModelError(f"{path}: cannot read the attribute models ({e}); "
                             "delete it and run `robot-assistant train`") from None
        if not isinstance(obj, cls):
            raise ModelError(f"{path}: not an attribute-model file; delete it and run `robot-assistant train`")
        return obj

    @classmethod
    def load_or_train(cls, config: Config, quick: bool = False, progress: bool = True) -> "AttributeModels":
        """The cached models matching this config and code, training them first if missing."""
        path = cls.cache_path(config, quick)
        if path.exists():
            return cls.load(path)
        models = train(config, quick=quick, progress=progress)
        models.save(path)
        return models


def softmax_proba(model, X: np.ndarray) -> np.ndarray:
    """``model.predict_proba(X)`` for a standardise → multinomial logistic regression pipeline,
    by the same arithmetic without scikit-learn's per-call validation (about 2 ms a call);
    a TemperedMLP computes its own in NumPy; any other model goes through scikit-learn."""
    if isinstance(model, TemperedMLP):
        return model.predict_proba(X)
    steps = [s for _, s in model.steps] if isinstance(model, Pipeline) else []
    if (len(steps) != 2 or type(steps[0]) is not StandardScaler or type(steps[1]) is not LogisticRegression
            or len(steps[1].classes_) <= 2 or X.shape[1] != steps[1].coef_.shape[1]):
        return model.predict_proba(X)
    scaler, lr = steps
    z = X.copy()
    if scaler.with_mean:
        z -= scaler.mean_
    if scaler.with_std:
        z /= scaler.scale_
    scores = z @ lr.coef_.T + lr.intercept_          # decision_function
    scores -= scores.max(axis=1).reshape(-1, 1)      # sklearn.utils.extmath.softmax
    np.exp(scores, out=scores)
    scores /= scores.sum(axis=1).reshape(-1, 1)
    return scores


def fit_kind(X: np.ndarray, y: np.ndarray, c: float, model: str = "logistic", hidden: int = 128,
             alpha: float = 1.0, seed: int = 0):
    """``logistic``: standardise → multinomial L2 logistic regression (inverse strength ``c``);
    ``mlp``: perception.mlp.TemperedMLP with ``hidden`` units and penalty ``alpha``."""
    if model == "mlp":
        return TemperedMLP(hidden, alpha, seed).fit(X, y)
    if model != "logistic":
        raise ModelError(f"unknown attribute classifier {model!r}; use logistic or mlp")
    pipe = make_pipeline(StandardScaler(), LogisticRegression(C=c, max_iter=MAX_ITER, tol=1e-4))
    pipe.fit(X, y)
    return pipe


def feature_columns(n_features: int) -> dict[str, int]:
    """Leading feature columns each kind reads: the texel-noise group (perception/surface.py,
    the last columns) only feeds ``SURFACE_KINDS``; on the held-out views it cost shape's
    logistic regression 1.5 points and did nothing for name and colour."""
    return {k: n_features - SURFACE_FEATURES for k in ATTRIBUTE_KINDS if k not in SURFACE_KINDS}


def fit_all(data, config: Config, workers: int | None = None) -> tuple[dict, dict[str, int]]:
    """One model per kind as ``perception.attributes`` chooses, and the columns each reads; the
    four fits run in parallel processes (same result as serial)."""
    from joblib import Parallel, delayed

    cfg = config.perception.attributes
    cols = feature_columns(data.X.shape[1])
    n = max(1, min(workers or os.cpu_count() or 1, len(ATTRIBUTE_KINDS)))
    fitted = Parallel(n_jobs=n)(
        delayed(fit_kind)(data.X[:, :cols.get(k, data.X.shape[1])], data.labels[k], cfg.regularization_c,
                          getattr(cfg.classifier, k), cfg.mlp_hidden, cfg.mlp_alpha, config.seed)
        for k in ATTRIBUTE_KINDS)
    return dict(zip(ATTRIBUTE_KINDS, fitted)), cols


def reliability_bins(p_max: np.ndarray, correct: np.ndarray, bins: int = 10) -> list[tuple[float, float, int]]:
    """The reliability diagram: for each non-empty confidence bin of width 1/``bins``, the mean
    top probability, the fraction of those predictions that were right, and their count."""
    edges = np.linspace(0, 1, bins + 1)
    k = np.clip(np.digitize(p_max, edges) - 1, 0, bins - 1)
    return [(float(p_max[k == b].mean()), float(correct[k == b].mean()), int((k == b).sum()))
            for b in range(bins) if (k == b).any()]


def expected_calibration_error(p_max: np.ndarray, correct: np.ndarray, bins: int = 10) -> float:
    """Count-weighted mean |accuracy - confidence| over the reliability bins."""
    n = max(len(p_max), 1)
    return float(sum(c / n * abs(acc - conf) for conf, acc, c in reliability_bins(p_max, correct, bins)))


def evaluate(models: AttributeModels, X: np.ndarray, labels: dict[str, np.ndarray]) -> dict[str, KindReport]:
    """Accuracy, log-loss, calibration error and the largest confusions per kind."""
    probs = models.predict_proba(X)
    out = {}
    for kind in ATTRIBUTE_KINDS:
        classes = np.array(models.classes(kind))
        y = labels[kind]
        p = probs[kind]
        pred = classes[np.argmax(p, 1)]
        known = np.isin(y, classes)
        ll = log_loss(y[known], p[known], labels=classes) if known.any() else float("nan")
        cm = confusion_matrix(y, pred, labels=classes)
        conf = [(str(classes[i]), str(classes[j]), int(cm[i, j])) for i in range(len(classes))
                for j in range(len(classes)) if i != j and cm[i, j] > 0]
        conf.sort(key=lambda t: -t[2])
        out[kind] = KindReport(accuracy=float((pred == y).mean()), log_loss=float(ll),
                               ece=expected_calibration_error(p.max(1), pred == y), n_test=int(len(y)),
                               confusions=conf[:8], reliability=reliability_bins(p.max(1), pred == y))
    return out


def train(config: Config, quick: bool = False, progress: bool = True, workers: int | None = None,
          engine=None) -> AttributeModels:
    """Render, segment and featurise the training and held-out sets, fit and evaluate; the views
    are rendered on ``engine`` (robot.jobs.EngineOptions; default ``workers`` local processes)."""
    from perception.training import LabelledSet, ProgressBar, generate_splits

    cfg = config.perception.attributes
    n_train = cfg.quick_views if quick else cfg.train_views
    n_test = max(4, int(round(n_train * TEST_FRACTION)))
    t0 = time.perf_counter()
    tr, te = generate_splits(config, [(n_train, "train"), (n_test, "test")], workers=workers,
                             progress=ProgressBar("train + held-out views", progress), engine=engine)
    t_render = time.perf_counter() - t0
    if len(tr.X) == 0:
        raise ModelError("no training objects were segmented; check the camera and segmentation config")
    models, cols = fit_all(tr, config, workers)
    am = AttributeModels(models=models, key=AttributeModels.cache_key(config, quick), quick=quick, columns=cols)
    am.report = evaluate(am, te.X, te.labels) if len(te.X) else {}
    if len(te.X):                  # deploy models refit on every rendered view (report stays held-out)
        am.models, am.columns = fit_all(LabelledSet.concat([tr, te]), config, workers)
    am.stats = {"train_objects": float(len(tr.X)), "test_objects": float(len(te.X)),
                "train_frames": float(n_train), "test_frames": float(n_test),
                "missed_objects": float(tr.missed + te.missed), "render_s": t_render,
                "total_s": time.perf_counter() - t0}
    return am
