"""The temperature-calibrated MLP classifier (perception/mlp.py) and its choice in config."""
from __future__ import annotations

import numpy as np
import pytest

from perception.errors import ModelError
from perception.attributes import PROBABILITY_FLOOR, AttributeModels, evaluate, fit_kind, softmax_proba
from perception.mlp import TemperedMLP, fit_temperature, softmax
from perception.records import ATTRIBUTE_KINDS
from robot.config import load_config
from robot.errors import ConfigError


def _blobs(n=400, k=4, seed=0):
    rng = np.random.default_rng(seed)
    y = rng.integers(0, k, n)
    X = rng.normal(0, 1, (n, 5)) + 3 * np.eye(k, 5)[y]
    return X, np.array([f"c{i}" for i in y])


def test_fit_temperature_recovers_the_temperature_labels_were_drawn_with():
    rng = np.random.default_rng(0)
    z = rng.normal(0, 4, (20000, 5))
    p = softmax(z / 2.0)
    y = (p.cumsum(1) > rng.random((len(z), 1))).argmax(1)
    assert fit_temperature(z, y) == pytest.approx(2.0, rel=0.05)


def test_probabilities_are_the_nets_own_at_temperature_one():
    X, y = _blobs()
    m = TemperedMLP(hidden=16, alpha=1.0, seed=0).fit(X, y)
    assert 0.2 < m.temperature < 5
    t = m.temperature
    m.temperature = 1.0
    assert np.allclose(m.predict_proba(X[:20]), m.net.predict_proba(m.scaler.transform(X[:20])))
    m.temperature = t
    assert np.allclose(m.predict_proba(X).sum(1), 1)
    pred = m.net.predict(m.scaler.transform(X))          # a temperature never changes the argmax
    assert np.array_equal(m.classes_[m.predict_proba(X).argmax(1)], pred)


def test_mlp_kind_learns_separable_classes_with_floored_probabilities():
    X, y = _blobs()
    models = AttributeModels({k: fit_kind(X, y, 1.0, "mlp", 16, 1.0, 0) for k in ATTRIBUTE_KINDS}, key="t", quick=True)
    Xt, yt = _blobs(seed=1)
    rep = evaluate(models, Xt, {k: yt for k in ATTRIBUTE_KINDS})
    assert rep["material"].accuracy > 0.9 and rep["material"].ece < 0.06
    p = models.predict_proba(Xt)["material"]
    assert p.min() >= PROBABILITY_FLOOR * 0.99 and np.allclose(p.sum(1), 1)
    assert np.array_equal(softmax_proba(models.models["material"], Xt), models.models["material"].predict_proba(Xt))


def test_two_class_mlp_gives_two_columns():
    X, y = _blobs(k=2)
    m = TemperedMLP(hidden=8, seed=0).fit(X, y)
    p = m.predict_proba(X)
    assert p.shape == (len(X), 2) and np.allclose(p.sum(1), 1)


def test_columns_limit_what_a_kind_reads():
    X, y = _blobs()
    wide = np.hstack([X, np.random.default_rng(1).normal(size=(len(X), 3))])
    models = AttributeModels({k: fit_kind(wide[:, :5] if k != "material" else wide, y, 1.0) for k in ATTRIBUTE_KINDS},
                             key="t", quick=True, columns={k: 5 for k in ATTRIBUTE_KINDS if k != "material"})
    p = models.predict_proba(wide[:3])
    assert set(p) == set(ATTRIBUTE_KINDS)


def test_classifier_choice_is_validated(tmp_path):
    f = tmp_path / "c.yaml"
    f.write_text("perception:\n  attributes:\n    classifier:\n      material: forest\n")
    with pytest.raises(ConfigError, match=r"perception\.attributes\.classifier\.material.*logistic, mlp"):
        load_config(f)
    f.write_text("perception:\n  attributes:\n    classifier:\n      material: logistic\n")
    assert load_config(f).perception.attributes.classifier.material == "logistic"
    with pytest.raises(ModelError, match="unknown attribute classifier"):
        fit_kind(*_blobs(), 1.0, "forest")
