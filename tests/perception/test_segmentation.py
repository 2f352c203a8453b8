"""Segmentation on synthetic organised RGB-D frames: a floor plus ray-cast boxes, known answers."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pytest

from perception.cloud import RGBDFrame
from perception.segmentation import SEGMENTERS, segment
from robot.kinect import Intrinsics, apply_kinect_noise, look_at_pose


@dataclass
class Box:
    """An upright box on the floor (or on ``z0``): centre x, y; size sx, sy, sz; yaw; colour."""

    x: float
    y: float
    size: tuple[float, float, float]
    rgb: tuple[int, int, int]
    yaw: float = 0.0
    z0: float = 0.0


def render_boxes(config, boxes: list[Box], noise: bool = True, seed: int = 0,
                 floor_rgb=(158, 153, 143)) -> RGBDFrame:
    """Ray-cast boxes on the floor z=0 with the configured Kinect pose and intrinsics.

    ``segmentation`` holds the box index (-1 floor) so tests can score like the simulator.
    """
    cam = config.camera
    k = Intrinsics(cam.width, cam.height, cam.fx, cam.fy, cam.cx, cam.cy)
    pose = look_at_pose(np.array(cam.mount_xyz), np.array(cam.look_at))
    u, v = np.meshgrid(np.arange(k.width), np.arange(k.height))
    d_cam = np.stack([(u - k.cx) / k.fx, (v - k.cy) / k.fy, np.ones_like(u, float)], -1).reshape(-1, 3)
    d = d_cam @ pose[:3, :3].T
    o = pose[:3, 3]
    t_best = np.where(d[:, 2] < 0, -o[2] / np.minimum(d[:, 2], -1e-9), np.inf)
    label = np.full(len(d), -1)
    face = np.zeros(len(d), int)
    for i, b in enumerate(boxes):
        c, s = np.cos(b.yaw), np.sin(b.yaw)
        rot = np.array([[c, s, 0], [-s, c, 0], [0, 0, 1]])        # world -> box
        centre = np.array([b.x, b.y, b.z0 + b.size[2] / 2])
        ob = rot @ (o - centre)
        db = d @ rot.T
        half = np.array(b.size) / 2
        with np.errstate(divide="ignore", invalid="ignore"):
            t1 = (-half - ob) / db
            t2 = (half - ob) / db
        tmin = np.minimum(t1, t2)
        tnear = tmin.max(1)
        tfar = np.maximum(t1, t2).min(1)
        hit = (tnear <= tfar) & (tnear > 0) & (tnear < t_best)
        t_best = np.where(hit, tnear, t_best)
        label = np.where(hit, i, label)
        face = np.where(hit, np.argmax(tmin, 1), face)
    depth = t_best.reshape(k.height, k.width).astype(np.float32)
    depth[~np.isfinite(depth)] = 0
    rgb = np.empty((len(d), 3), np.float64)
    rgb[:] = floor_rgb
    shade = np.array([0.75, 0.85, 1.0])                            # x, y, top faces
    for i, b in enumerate(boxes):
        m = label == i
        rgb[m] = np.array(b.rgb) * shade[face[m]][:, None]
    rgb = np.clip(rgb, 0, 255).astype(np.uint8).reshape(k.height, k.width, 3)
    if noise:
        depth = apply_kinect_noise(depth, cam, np.random.default_rng(seed))
    depth[(depth < cam.near) | (depth > cam.far)] = 0
    return RGBDFrame(rgb=rgb, depth=depth, intrinsics=k, camera_to_base=pose,
                     segmentation=label.reshape(k.height, k.width), body_ids={})


def scored(frame, result) -> list[int]:
    """The box index covering most of each segment's pixels."""
    seg = frame.segmentation.reshape(-1)
    return [int(np.bincount(seg[s.pixels] + 1).argmax()) - 1 for s in result.segments]


RED, BLUE, GREEN, YELLOW = (200, 28, 32), (28, 58, 205), (70, 190, 60), (238, 212, 36)
SCENE = [Box(-0.15, 0.62, (0.05, 0.05, 0.05), RED, 0.3), Box(0.0, 0.75, (0.08, 0.04, 0.10), BLUE),
         Box(0.18, 0.60, (0.06, 0.06, 0.03), GREEN, 0.7), Box(0.10, 0.85, (0.12, 0.10, 0.06), YELLOW)]


@pytest.mark.parametrize("mode", [pytest.param(m, marks=pytest.mark.slow) if m == "paper" else m
                                  for m in sorted(SEGMENTERS)])   # paper (Open3D): slow
def test_plane_plus_boxes_one_segment_per_box(config, mode):
    frame = render_boxes(config, SCENE)
    res = segment(frame, config.perception.segmentation, np.random.default_rng(0), mode=mode)
    assert sorted(scored(frame, res)) == [0, 1, 2, 3]
    world_up = frame.camera_to_base[:3, :3] @ res.up
    assert world_up[2] > np.cos(np.radians(1.0))                    # gravity from the cloud
    # the camera is 1.30 m above the floor: the plane offset along the normal
    assert res.plane[3] == pytest.approx(config.camera.mount_xyz[2], abs=0.005)


@pytest.mark.parametrize("mode", [pytest.param(m, marks=pytest.mark.slow) if m == "paper" else m
                                  for m in sorted(SEGMENTERS)])   # paper (Open3D): slow
def test_stacked_different_colours_come_apart(config, mode):
    boxes = [Box(0.0, 0.70, (0.06, 0.06, 0.05), RED), Box(0.0, 0.70, (0.05, 0.05, 0.05), BLUE, 0.2, z0=0.05),
             Box(0.2, 0.70, (0.05, 0.05, 0.05), GREEN)]
    frame = render_boxes(config, boxes)
    res = segment(frame, config.perception.segmentation, np.random.default_rng(0), mode=mode)
    assert sorted(scored(frame, res)) == [0, 1, 2]


def test_side_by_side_same_colour_touching_stay_one_but_shading_never_splits(config):
    boxes = [Box(0.0, 0.70, (0.05, 0.05, 0.05), RED), Box(-0.2, 0.70, (0.08, 0.05, 0.12), (242, 242, 236))]
    frame = render_boxes(config, boxes)
    res = segment(frame, config.perception.segmentation, np.random.default_rng(0), mode="fast")
    assert sorted(scored(frame, res)) == [0, 1]


def test_split_apart_separates_far_pieces_and_keeps_near_ones_whole():
    from perception.segmentation.common import split_apart
    rng = np.random.default_rng(0)
    a = rng.uniform(0.0, 0.05, (300, 3))
    b = rng.uniform(0.0, 0.05, (200, 3)) + [0.12, 0.0, 0.0]      # 7 cm gap: two objects
    pts = np.vstack([a, b])
    pix = np.arange(len(pts))
    pieces = sorted(split_apart(pix, pts, 0.05), key=len)
    assert [len(p) for p in pieces] == [200, 300]
    assert set(pieces[0]) == set(range(300, 500))
    near = np.vstack([a, a[:50] + [0.07, 0.0, 0.0]])             # 2 cm gap: one object
    assert len(split_apart(np.arange(len(near)), near, 0.05)) == 1


@pytest.mark.parametrize("gap", [0.005, 0.01, 0.03])
def test_edges_mode_keeps_same_coloured_blocks_a_few_mm_apart_separate(config, gap):
    """Five red blocks in a row: one segment each in edges mode; the paper's 5 cm tolerance
    (fast mode) makes them one."""
    boxes = [Box(-0.12 + k * (0.05 + gap), 0.66, (0.05, 0.05, 0.05), RED) for k in range(5)]
    frame = render_boxes(config, boxes)
    cfg = config.perception.segmentation
    edges = segment(frame, cfg, np.random.default_rng(0), mode="edges")
    assert sorted(scored(frame, edges)) == [0, 1, 2, 3, 4]
    fast = segment(frame, cfg, np.random.default_rng(0), mode="fast")
    assert len(fast.segments) < 5


def test_edges_mode_splits_touching_different_colours_and_keeps_shaded_faces_whole(config):
    boxes = [Box(0.0, 0.70, (0.05, 0.05, 0.05), RED), Box(0.0505, 0.70, (0.05, 0.05, 0.05), YELLOW),
             Box(-0.2, 0.70, (0.08, 0.05, 0.12), (242, 242, 236))]
    frame = render_boxes(config, boxes)
    res = segment(frame, config.perception.segmentation, np.random.default_rng(0), mode="edges")
    assert sorted(scored(frame, res)) == [0, 1, 2]


def test_the_support_is_the_table_not_the_floor_around_it(config):
    """A 0.5 x 0.4 m table 0.4 m high with blocks on it: the highest large surface is the
    support (the floor fills more of the frame); the paper's dominant plane is the floor."""
    from dataclasses import replace

    table = Box(0.0, 0.71, (0.5, 0.4, 0.4), (189, 163, 128))
    boxes = [table, Box(-0.1, 0.66, (0.05, 0.05, 0.05), RED, z0=0.4), Box(0.1, 0.75, (0.06, 0.06, 0.08), BLUE, z0=0.4)]
    frame = render_boxes(config, boxes)
    cfg = config.perception.segmentation
    res = segment(frame, replace(cfg, support="highest"), np.random.default_rng(0), mode="edges")
    assert res.plane[3] == pytest.approx(config.camera.mount_xyz[2] - 0.4, abs=0.006)
    assert sorted(scored(frame, res)) == [1, 2]
    floor = segment(frame, replace(cfg, support="dominant"), np.random.default_rng(0), mode="fast")
    assert floor.plane[3] == pytest.approx(config.camera.mount_xyz[2], abs=0.006)
