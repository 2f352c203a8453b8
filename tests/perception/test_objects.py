"""Object metrics on synthetic boxes with known centroid, height, width and volume."""
from __future__ import annotations

import numpy as np
import pytest

from perception.objects import build_objects, min_area_rectangle
from perception.segmentation import SEGMENTERS, segment
from test_segmentation import RED, SCENE, Box, render_boxes, scored


def test_min_area_rectangle_of_a_rotated_rectangle():
    rng = np.random.default_rng(1)
    xy = rng.uniform([-0.04, -0.01], [0.04, 0.01], size=(500, 2))
    xy = np.vstack([xy, [[-0.04, -0.01], [0.04, 0.01], [-0.04, 0.01], [0.04, -0.01]]])
    a = 0.6
    rot = np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]])
    long_, short, ang = min_area_rectangle(xy @ rot.T)
    assert long_ == pytest.approx(0.08, abs=1e-6) and short == pytest.approx(0.02, abs=1e-6)
    assert np.cos(2 * (ang - a)) == pytest.approx(1.0, abs=1e-6)


@pytest.mark.parametrize("mode", [pytest.param(m, marks=pytest.mark.slow) if m == "paper" else m
                                  for m in sorted(SEGMENTERS)])   # paper (Open3D): slow
def test_box_metrics_within_5mm(config, mode):
    frame = render_boxes(config, SCENE, seed=3)
    res = segment(frame, config.perception.segmentation, np.random.default_rng(0), mode=mode)
    objs, _, _ = build_objects(frame, res, config.perception.segmentation.voxel_size)
    truth = scored(frame, res)
    for obj, k in zip(objs, truth):
        box = SCENE[k]
        sx, sy, sz = box.size
        assert obj.centroid == pytest.approx([box.x, box.y, sz / 2], abs=0.005), k
        assert obj.height == pytest.approx(sz, abs=0.005), k
        assert obj.width == pytest.approx(max(sx, sy), abs=0.005), k
        assert obj.volume == pytest.approx(sx * sy * sz, rel=0.15), k
        assert obj.top == pytest.approx([box.x, box.y, sz], abs=0.008), k
        assert np.all(obj.points[:, 2] > 0.0) and np.all(obj.points[:, 2] < sz + 0.02)


def test_stack_top_is_upper_block_and_ids_map_through_the_mask(config):
    boxes = [Box(0.05, 0.70, (0.05, 0.05, 0.05), RED), Box(0.05, 0.70, (0.05, 0.05, 0.05), RED, z0=0.05)]
    frame = render_boxes(config, boxes)
    frame.body_ids = {0: "o1", 1: "o2"}
    res = segment(frame, config.perception.segmentation, np.random.default_rng(0), mode="fast")
    objs, _, _ = build_objects(frame, res, config.perception.segmentation.voxel_size)
    assert len(objs) == 1                                   # identical blocks stay one object
    assert objs[0].height == pytest.approx(0.10, abs=0.005)
    assert objs[0].top == pytest.approx([0.05, 0.70, 0.10], abs=0.008)
    assert objs[0].id in ("o1", "o2")


def test_hull_of_a_square_with_collinear_and_inner_points():
    from perception.objects import hull_2d

    xy = np.array([[0, 0], [1, 0], [2, 0], [2, 1], [2, 2], [1, 2], [0, 2], [0, 1], [1, 1]], float)
    vert = hull_2d(xy)
    assert sorted(map(tuple, xy[vert])) == [(0, 0), (0, 2), (2, 0), (2, 2)]
    ring = xy[vert]
    area2 = np.sum(ring[:, 0] * np.roll(ring[:, 1], -1) - np.roll(ring[:, 0], -1) * ring[:, 1])
    assert area2 > 0                                        # counter-clockwise


def test_row_extremes_keep_every_hull_vertex_of_the_cells():
    from perception.objects import _row_extremes, hull_2d

    rng = np.random.default_rng(0)
    for _ in range(50):
        grid = rng.random((rng.integers(2, 25), rng.integers(2, 25))) < 0.6
        if not grid.any():
            continue
        cells = np.stack(np.nonzero(grid), 1)                  # row-major, as columns() gives them
        full = cells + 0.5
        want = {tuple(p) for p in full[hull_2d(full)]}
        ext = _row_extremes(cells)
        assert {tuple(p) for p in ext[hull_2d(ext)]} == want


def test_min_area_rectangle_angle_is_an_axis_direction():
    sq = np.array([[0, 0], [3, 0], [3, 1], [0, 1]], float)
    long_, short, ang = min_area_rectangle(sq)
    assert (long_, short) == pytest.approx((3, 1)) and -np.pi / 2 <= ang < np.pi / 2 and abs(np.sin(ang)) < 1e-12
