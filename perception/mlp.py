"""A small MLP attribute classifier whose probabilities are calibrated by temperature scaling.

Standardise → one hidden ReLU layer → softmax (scikit-learn's MLPClassifier, adam, L2 penalty
``alpha``), then the logits are divided by one temperature fitted to minimise the log-loss on
a seeded fifth of the training rows held back from a first fit (Guo et al. 2017): an MLP's
raw probabilities are over- or under-confident, the temperature rescales them without
changing any argmax. ``predict_proba`` is plain NumPy (two small matrix products), so a
frame's objects cost a few microseconds, not scikit-learn's per-call validation.
"""
from __future__ import annotations

import numpy as np
from scipy.optimize import minimize_scalar
from sklearn.neural_network import MLPClassifier
from sklearn.preprocessing import StandardScaler

CALIBRATION_FRACTION = 0.2       # training rows held back to fit the temperature
MAX_ITER = 800                   # adam epochs (stops earlier when the loss stops improving)
LOG_T_BOUNDS = (-3.0, 3.0)       # temperatures from e^-3 to e^3


def softmax(z: np.ndarray) -> np.ndarray:
    """Row-wise softmax of logits."""
    z = z - z.max(axis=1, keepdims=True)
    e = np.exp(z)
    return e / e.sum(axis=1, keepdims=True)


def fit_temperature(logits: np.ndarray, y_index: np.ndarray) -> float:
    """The temperature T > 0 minimising the mean negative log-likelihood of softmax(logits / T)
    at the true classes ``y_index``."""
    rows = np.arange(len(y_index))

    def nll(log_t: float) -> float:
        p = softmax(logits / np.exp(log_t))[rows, y_index]
        return float(-np.log(np.maximum(p, 1e-300)).mean())

    res = minimize_scalar(nll, bounds=LOG_T_BOUNDS, method="bounded")
    return float(np.exp(res.x))


class TemperedMLP:
    """Standardise → ReLU MLP → softmax(logits / temperature); ``classes_`` as scikit-learn's."""

    def __init__(self, hidden: int = 128, alpha: float = 1.0, seed: int = 0) -> None:
        self.hidden, self.alpha, self.seed = hidden, alpha, seed
        self.temperature = 1.0

    def _fit_net(self, X: np.ndarray, y: np.ndarray) -> tuple[StandardScaler, MLPClassifier]:
        scaler = StandardScaler().fit(X)
        net = MLPClassifier((self.hidden,), alpha=self.alpha, max_iter=MAX_ITER, random_state=self.seed)
        net.fit(scaler.transform(X), y)
        return scaler, net

    def fit(self, X: np.ndarray, y: np.ndarray) -> "TemperedMLP":
        """Fit the temperature on a held-back fifth (seeded), then the net on every row."""
        import warnings

        from sklearn.exceptions import ConvergenceWarning

        X = np.asarray(X, np.float64)
        y = np.asarray(y)
        rng = np.random.default_rng(self.seed)
        calib = rng.random(len(y)) < CALIBRATION_FRACTION
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", ConvergenceWarning)
            if calib.sum() >= 10 and len(np.unique(y[~calib])) >= 2:
                self.scaler, self.net = self._fit_net(X[~calib], y[~calib])
                known = np.isin(y[calib], self.net.classes_)
                z = self.logits(X[calib][known])
                self.temperature = fit_temperature(z, np.searchsorted(self.net.classes_, y[calib][known]))
            self.scaler, self.net = self._fit_net(X, y)
        return self

    @property
    def classes_(self) -> np.ndarray:
        return self.net.classes_

    def logits(self, X: np.ndarray) -> np.ndarray:
        """Pre-softmax scores (N, classes); a two-class net's one logit becomes (-z/2, z/2)."""
        h = (np.asarray(X, np.float64) - self.scaler.mean_) / self.scaler.scale_
        last = len(self.net.coefs_) - 1
        for i, (w, b) in enumerate(zip(self.net.coefs_, self.net.intercepts_)):
            h = h @ w + b
            if i < last:
                np.maximum(h, 0.0, out=h)
        if h.shape[1] == 1:
            h = np.hstack([-h / 2, h / 2])
        return h

    def predict_proba(self, X: np.ndarray) -> np.ndarray:
        return softmax(self.logits(np.atleast_2d(X)) / self.temperature)
