"""Attribute classifiers: fitting and calibration on known data, caching, quick rendered models."""
from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from perception.attributes import PROBABILITY_FLOOR, AttributeModels, evaluate, fit_kind
from perception.records import ATTRIBUTE_KINDS
from perception.training import held_out_combos, sample_camera, sample_specs
from robot.catalogue import NAMES
from perception.errors import ModelError


def _blobs(n=300, k=4, seed=0):
    rng = np.random.default_rng(seed)
    y = rng.integers(0, k, n)
    X = rng.normal(0, 1, (n, 5)) + 6 * np.eye(k, 5)[y]
    return X, np.array([f"c{i}" for i in y])


def test_separable_classes_are_learned_with_floored_calibrated_probabilities():
    X, y = _blobs()
    models = AttributeModels({k: fit_kind(X, y, 1.0) for k in ATTRIBUTE_KINDS}, key="t", quick=True)
    Xt, yt = _blobs(seed=1)
    rep = evaluate(models, Xt, {k: yt for k in ATTRIBUTE_KINDS})
    assert rep["name"].accuracy > 0.97 and rep["name"].ece < 0.05 and rep["name"].log_loss < 0.2
    p = models.predict_proba(Xt)["color"]
    assert p.min() >= PROBABILITY_FLOOR * 0.99 and np.allclose(p.sum(1), 1)
    row = models.label_dicts(Xt[:1])[0]
    assert set(row) == set(ATTRIBUTE_KINDS) and len(row["shape"]) == 4
    assert list(row["shape"].values()) == sorted(row["shape"].values(), reverse=True)


def test_cache_key_follows_what_shapes_the_models(config):
    k = AttributeModels.cache_key(config, quick=True)
    assert k == AttributeModels.cache_key(config, quick=True)
    assert k != AttributeModels.cache_key(config, quick=False)
    attrs = config.perception.attributes
    other = dataclasses.replace(config, perception=dataclasses.replace(
        config.perception, attributes=dataclasses.replace(attrs, regularization_c=attrs.regularization_c * 2)))
    assert AttributeModels.cache_key(other, True) != k
    moved = dataclasses.replace(config, perception=dataclasses.replace(
        config.perception, attributes=dataclasses.replace(attrs, cache_dir="/tmp/elsewhere", default_models="quick")))
    assert AttributeModels.cache_key(moved, True) == k


def test_corrupt_model_file_is_a_clear_error(tmp_path):
    bad = tmp_path / "m.pkl"
    bad.write_bytes(b"not a pickle")
    with pytest.raises(ModelError, match="m.pkl"):
        AttributeModels.load(bad)


def test_training_split_keeps_held_out_combinations_and_viewpoints_apart(config):
    held = held_out_combos()
    assert 0 < len(held)
    rng = np.random.default_rng(0)
    for _ in range(40):
        assert not any((s.name, s.color) in held for s in sample_specs(rng, "train"))
    test_specs = [s for _ in range(40) for s in sample_specs(rng, "test")]
    assert sum((s.name, s.color) in held for s in test_specs) > len(test_specs) / 5
    assert sample_camera(config, rng, "test").mount_xyz[2] == pytest.approx(1.30)
    heights = [sample_camera(config, rng, "train").mount_xyz[2] for _ in range(50)]
    assert all(abs(h - 1.30) >= 0.08 for h in heights)


def test_quick_models_beat_chance_clearly_on_held_out_rendered_views(config):
    models = AttributeModels.load_or_train(config, quick=True, progress=False)
    assert models.report, "quick training must evaluate on its held-out views"
    for kind in ATTRIBUTE_KINDS:
        r = models.report[kind]
        chance = 1.0 / len(models.classes(kind))
        assert r.n_test >= 30
        assert r.accuracy >= max(3 * chance, 0.4), (kind, r.accuracy)


def test_some_training_blocks_rest_on_blocks_or_inside_containers():
    rng = np.random.default_rng(4)
    specs = [s for _ in range(60) for s in sample_specs(rng, "train")]
    raised = [s for s in specs if s.z > 0]
    assert raised and all(s.name == "block" for s in raised)
    bases = {(round(s.x, 6), round(s.y, 6)): s for s in specs if s.z == 0}
    for s in raised:
        base = bases[(round(s.x, 6), round(s.y, 6))]
        assert s.color != base.color
        if base.name == "block":
            assert s.z == base.size[2]
        else:
            assert NAMES[base.name].container and max(s.size[:2]) <= 0.45 * min(base.size[:2]) + 1e-9


def test_softmax_probabilities_equal_scikit_learn():
    from perception.attributes import softmax_proba

    X, y = _blobs(k=5)
    model = fit_kind(X, y, 1.0)
    Xt, _ = _blobs(seed=2, k=5)
    assert np.array_equal(softmax_proba(model, Xt), model.predict_proba(Xt))
    two = fit_kind(X[y < "c2"], y[y < "c2"], 1.0)            # binary: scikit-learn's own path
    assert np.array_equal(softmax_proba(two, Xt), two.predict_proba(Xt))


@pytest.mark.slow
def test_one_pool_for_both_splits_gives_the_same_views_as_separate_runs(config):
    from perception.training import generate, generate_splits

    tr, te = generate_splits(config, [(2, "train"), (1, "test")], workers=2)
    tr1, te1 = generate(config, 2, "train", workers=1), generate(config, 1, "test", workers=1)
    assert np.array_equal(tr.X, tr1.X) and np.array_equal(te.X, te1.X) and len(tr.X) > 0
    assert all(np.array_equal(tr.labels[k], tr1.labels[k]) for k in ATTRIBUTE_KINDS)
    assert (tr.frames, te.frames) == (2, 1)
