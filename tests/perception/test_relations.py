"""Algorithms 1 and 2 on hand-placed objects, checked against numbers computed by hand."""
from __future__ import annotations

import math

import numpy as np
import pytest

from perception.records import PerceivedObject
from perception.relations import (BINARY_MODES, BINARY_RELATIONS, GROUP_MODES, GROUP_RELATIONS,
                                  ObjectMetrics, compute_relations, relations_from_metrics)
from perception.settings import RelationsConfig


def obj(x, y, height=0.05, width=0.05, volume=1.25e-4, segment=0):
    return PerceivedObject(segment=segment, centroid=np.array([x, y, height / 2]), height=height,
                           width=width, volume=volume, points=np.zeros((0, 3)),
                           colors=np.zeros((0, 3), np.uint8))


CFG = RelationsConfig(mode="paper")
# A at the centre, B right and behind, C left and in front.
A, B, C = obj(0.0, 0.70), obj(0.10, 0.75, height=0.08, width=0.04, volume=2e-4), obj(-0.05, 0.60, height=0.03)


def test_algorithm1_paper_by_hand():
    r = compute_relations([A, B, C], CFG)
    ab = math.sqrt(math.exp(-10 * 0.10) * math.exp(-10 * 0.05))   # exp(-0.75)
    ac = math.sqrt(math.exp(-10 * 0.05) * math.exp(-10 * 0.10))
    assert r.binary["left"][0, 1] == pytest.approx(ab)          # A left of B
    assert r.binary["right"][1, 0] == pytest.approx(ab)         # B right of A
    assert r.binary["left"][1, 0] == 0.0
    assert r.binary["in_front_of"][0, 1] == pytest.approx(ab)   # A nearer the robot than B
    assert r.binary["behind"][1, 0] == pytest.approx(ab)
    assert r.binary["behind"][0, 1] == 0.0
    assert r.binary["left"][2, 0] == pytest.approx(ac)          # C left of A
    assert r.binary["in_front_of"][2, 0] == pytest.approx(ac)
    for name in BINARY_RELATIONS:
        assert np.all(np.diag(r.binary[name]) == 0.0)


def test_algorithm1_same_row_keeps_v_equal_one():
    r = compute_relations([obj(0.0, 0.7), obj(0.2, 0.7)], CFG)
    assert r.binary["left"][0, 1] == pytest.approx(math.sqrt(math.exp(-2.0)))
    assert r.binary["in_front_of"][0, 1] == 0.0 and r.binary["behind"][0, 1] == 0.0


def test_algorithm2_paper_by_hand():
    d = obj(0.01, 0.90, volume=1.3e-4)    # within delta_x of A, far behind
    r = compute_relations([A, B, C, d], CFG)
    # x: A 0, B .10, C -.05, D .01 ; delta_x = 0.02
    assert r.group["leftmost"].tolist() == pytest.approx([1 / 3, 0, 1, 1 / 3])   # A beats B only (D within delta)
    assert r.group["rightmost"].tolist() == pytest.approx([1 / 3, 1, 0, 1 / 3])
    # y: A .70, B .75, C .60, D .90
    assert r.group["foremost"].tolist() == pytest.approx([2 / 3, 1 / 3, 1, 0])
    assert r.group["backmost"].tolist() == pytest.approx([1 / 3, 2 / 3, 0, 1])
    # height: A .05 B .08 C .03 D .05 ; delta 0.01
    assert r.group["highest"].tolist() == pytest.approx([1 / 3, 1, 0, 1 / 3])
    assert r.group["lowest"].tolist() == pytest.approx([1 / 3, 0, 1, 1 / 3])
    # width: A .05 B .04 C .05 D .05
    assert r.group["widest"].tolist() == pytest.approx([1 / 3, 0, 1 / 3, 1 / 3])
    assert r.group["narrowest"].tolist() == pytest.approx([0, 1, 0, 0])
    # volume: A 1.25e-4 B 2e-4 C 1.25e-4 D 1.3e-4 ; delta 2e-5
    assert r.group["largest"].tolist() == pytest.approx([0, 1, 0, 0])
    assert r.group["smallest"].tolist() == pytest.approx([1 / 3, 0, 1 / 3, 1 / 3])


def test_single_object_is_every_superlative():
    for mode in BINARY_MODES:
        r = compute_relations([A], CFG, mode=mode)
        for g in GROUP_RELATIONS:
            assert r.group[g].tolist() == [1.0]
        assert r.binary["left"].shape == (1, 1) and r.binary["left"][0, 0] == 0.0


def test_every_mode_is_registered_for_binary_and_group():
    assert set(BINARY_MODES) == set(GROUP_MODES) == {"paper", "improved"}
    rng = np.random.default_rng(0)
    m = ObjectMetrics(x=rng.uniform(-.3, .3, 6), y=rng.uniform(.5, .92, 6), height=rng.uniform(.02, .1, 6),
                      width=rng.uniform(.03, .12, 6), volume=rng.uniform(3e-5, 1e-3, 6))
    for mode in BINARY_MODES:
        r = relations_from_metrics(m, CFG, mode)
        assert set(r.binary) == set(BINARY_RELATIONS) and set(r.group) == set(GROUP_RELATIONS)
        for v in list(r.binary.values()) + list(r.group.values()):
            assert np.all((v >= 0) & (v <= 1))


def test_improved_superlative_clear_winner_and_m2():
    cfg = RelationsConfig(mode="improved")
    objs = [obj(-0.20, 0.7), obj(-0.10, 0.7), obj(0.0, 0.7), obj(0.15, 0.7)]
    r = compute_relations(objs, cfg)
    lm = r.group["leftmost"]
    assert lm[0] > 0.99 and lm[1:].max() < 0.01
    two = compute_relations([obj(0.0, 0.7), obj(0.06, 0.7)], cfg)
    assert two.group["leftmost"][0] > 0.95 and two.group["leftmost"][1] < 0.05
    assert two.group["rightmost"][1] > 0.95
    tie = compute_relations([obj(0.0, 0.7), obj(0.001, 0.8)], cfg)
    assert 0.3 < tie.group["leftmost"][0] < 0.7      # a near tie shares the belief


def test_improved_superlative_among_weighted_competitors():
    cfg = RelationsConfig(mode="improved")
    objs = [obj(-0.20, 0.7), obj(-0.10, 0.7), obj(0.0, 0.7)]
    r = compute_relations(objs, cfg)
    among = r.group_among("leftmost", np.array([0.0, 1.0, 1.0]))   # object 0 is not a rival
    assert among[1] > 0.99 and among[2] < 0.01
    paper = compute_relations(objs, CFG).group_among("leftmost", np.array([0.0, 1.0, 1.0]))
    assert paper.tolist() == pytest.approx([1.0, 1.0, 0.0])


def test_improved_binary_prefers_cone_and_nearest():
    cfg = RelationsConfig(mode="improved")
    land = obj(0.0, 0.7)
    near_right, far_right, diagonal = obj(0.08, 0.71), obj(0.25, 0.70), obj(0.06, 0.85)
    r = compute_relations([land, near_right, far_right, diagonal], cfg)
    right = r.binary["right"][:, 0]
    assert right[1] > right[2] > right[3]
    assert right[3] < 0.05                     # 68 degrees off the x axis: not "to the right"
    assert right[2] / right[1] < 0.4           # the nearer one wins clearly (below ambiguity_ratio)
    assert r.binary["behind"][3, 0] > 0.1      # but it is behind
    assert r.binary["left"][1, 0] == pytest.approx(0.0, abs=1e-6)


def test_bounding_volume_and_improved_largest_use_it():
    from perception.relations import bounding_volume

    gx, gy = np.meshgrid(np.linspace(-0.05, 0.05, 41), np.linspace(-0.025, 0.025, 21))
    pts = np.stack([gx.ravel() + 0.1, gy.ravel() + 0.7, np.full(gx.size, 0.04)], 1)
    box = obj(0.1, 0.7, height=0.04, volume=1e-5)
    box.points = pts
    assert bounding_volume(box) == pytest.approx(0.1 * 0.05 * 0.04, rel=0.05)   # 2-98 % of a dense grid
    assert bounding_volume(obj(0.0, 0.7, volume=3e-5)) == 3e-5            # no points: the voxel volume
    solid = obj(-0.1, 0.7, height=0.05, volume=1.25e-4)                     # a solid 5 cm cube, no points
    improved = compute_relations([box, solid], RelationsConfig(mode="improved"))
    paper = compute_relations([box, solid], CFG)
    assert improved.group["largest"][0] > 0.9                              # 192 cm^3 bounding box wins
    assert paper.group["largest"].tolist() == [0.0, 1.0]                   # the paper compares voxel volume
