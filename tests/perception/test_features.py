"""Attribute features on hand-built inputs with known answers."""
from __future__ import annotations

import numpy as np
import pytest

from perception.cloud import rgb_to_hsv, rgb_to_lab, rgb_to_lab_exact
from perception.features import colour_features, object_features, texture_features
from perception.objects import build_objects
from perception.segmentation import segment
from test_segmentation import BLUE, RED, Box, render_boxes


def test_lab_table_matches_the_formula_and_known_values():
    rng = np.random.default_rng(0)
    x = rng.integers(0, 256, (5000, 3)).astype(np.uint8)
    assert np.abs(rgb_to_lab(x) - rgb_to_lab_exact(x)).max() < 3.0
    white, black = rgb_to_lab_exact(np.array([[255, 255, 255], [0, 0, 0]]))
    assert white == pytest.approx([100, 0, 0], abs=0.1) and black == pytest.approx([0, 0, 0], abs=0.1)
    red = rgb_to_lab_exact(np.array([255, 0, 0]))
    assert red == pytest.approx([53.2, 80.1, 67.2], abs=0.3)           # textbook sRGB red
    assert rgb_to_hsv(np.array([[0, 0, 255]]))[0] == pytest.approx([2 / 3, 1, 1])


def test_uniform_patch_has_no_texture_and_a_noisy_one_has():
    mask = np.ones((30, 30), bool)
    flat = np.full((30, 30, 3), 128, np.uint8)
    noisy = np.clip(flat + np.random.default_rng(1).normal(0, 25, (30, 30, 1)), 0, 255).astype(np.uint8)
    f_flat, f_noisy = texture_features(flat, mask), texture_features(noisy, mask)
    assert f_flat[0] == pytest.approx(0, abs=1e-4) and f_flat[4] == pytest.approx(0, abs=1e-4)                          # gradient, residual
    assert f_noisy[0] > 10 and f_noisy[4] > 5
    holed = mask.copy()
    holed[10:20, 10:20] = False
    assert texture_features(flat, holed)[-2] == pytest.approx(100 / holed.sum())


def test_hue_histogram_puts_red_and_blue_in_different_bins():
    heights = np.linspace(0, 0.05, 100)
    red = colour_features(np.tile(np.array(RED, np.uint8), (100, 1)), heights, 0.05)
    blue = colour_features(np.tile(np.array(BLUE, np.uint8), (100, 1)), heights, 0.05)
    joint = slice(15, 15 + 36)                                          # hue x chroma block
    assert red[joint].sum() == pytest.approx(1) and blue[joint].sum() == pytest.approx(1)
    assert np.argmax(red[joint]) != np.argmax(blue[joint])
    assert red[joint].max() == pytest.approx(1)                         # one uniform colour: one bin


def test_shape_features_tell_a_flat_plate_from_a_tall_box(config):
    boxes = [Box(-0.12, 0.70, (0.06, 0.06, 0.015), RED), Box(0.12, 0.70, (0.05, 0.05, 0.12), RED)]
    frame = render_boxes(config, boxes)
    res = segment(frame, config.perception.segmentation, np.random.default_rng(0), mode="fast")
    objs, views, _ = build_objects(frame, res, 0.003)
    feats = {round(o.height, 2): object_features(v, frame.depth.shape, 0.003) for o, v in zip(objs, views)}
    assert sorted(feats) == [0.02, 0.12] or sorted(feats) == [0.01, 0.12]
    plate, tall = feats[min(feats)], feats[max(feats)]
    assert all(np.isfinite(plate)) and len(plate) == len(tall)
    assert not np.allclose(plate, tall)
