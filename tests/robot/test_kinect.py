"""Kinect model: pinhole projection, metric depth, noise model, range and coverage."""
from __future__ import annotations

import dataclasses

import numpy as np
import pybullet as p
import pytest

from robot.kinect import Intrinsics, Kinect, apply_kinect_noise, look_at_pose, projection_matrix
from robot.scene import WORKSPACE_X, WORKSPACE_Y


def _cube(world, xyz, half=0.025):
    c = world.client
    col = p.createCollisionShape(p.GEOM_BOX, halfExtents=[half] * 3, physicsClientId=c)
    vis = p.createVisualShape(p.GEOM_BOX, halfExtents=[half] * 3, rgbaColor=[0.8, 0.1, 0.1, 1], physicsClientId=c)
    return p.createMultiBody(0, col, vis, basePosition=list(xyz), physicsClientId=c)


def _plane_depth(kinect: Kinect, height: float) -> np.ndarray:
    """Analytic optical depth of every pixel's ray hitting the horizontal plane z = height."""
    k = kinect.intrinsics
    u, v = np.meshgrid(np.arange(k.width, dtype=float), np.arange(k.height, dtype=float))
    rays = np.stack([(u - k.cx) / k.fx, (v - k.cy) / k.fy, np.ones_like(u)], axis=-1)   # z = 1
    r = kinect.camera_to_base
    dz = rays @ r[2, :3]               # world z component of each ray
    return (height - r[2, 3]) / dz


def test_projection_matrix_is_the_pinhole_model(config):
    k = Intrinsics(640, 480, 525.0, 525.0, 319.5, 239.5)
    m = np.array(projection_matrix(k, 0.2, 8.0)).reshape(4, 4).T
    pt = np.array([0.1, -0.05, -1.5, 1.0])          # GL camera frame (y up, looking down -z)
    clip = m @ pt
    ndc = clip[:3] / clip[3]
    u = (ndc[0] + 1) * k.width / 2 - 0.5
    v = (1 - ndc[1]) * k.height / 2 - 0.5
    assert u == pytest.approx(k.fx * 0.1 / 1.5 + k.cx, abs=1e-6)
    assert v == pytest.approx(k.fy * 0.05 / 1.5 + k.cy, abs=1e-6)


def test_look_at_pose_is_a_rotation_looking_at_the_target():
    t = look_at_pose(np.array([0, 0.05, 1.3]), np.array([0, 0.71, 0.0]))
    assert np.allclose(t[:3, :3] @ t[:3, :3].T, np.eye(3), atol=1e-9) and np.linalg.det(t[:3, :3]) > 0
    axis = np.array([0, 0.66, -1.3]) / np.linalg.norm([0, 0.66, -1.3])
    assert np.allclose(t[:3, 2], axis) and t[0, 0] > 0.99      # image x = world +x (robot's right)


def test_cube_lands_on_its_projected_pixel_with_metric_depth(world):
    uid = _cube(world, (0.2, 0.6, 0.025))
    kin = Kinect(world)
    frame = kin.capture(noise=False)
    u, v, z = kin.project(np.array([[0.2, 0.6, 0.05]]))[0]
    assert frame.segmentation[int(round(v)), int(round(u))] == uid
    assert frame.depth[int(round(v)), int(round(u))] == pytest.approx(z, abs=0.002)
    pts = frame.points_world()
    top = (frame.segmentation == uid) & (pts[..., 2] > 0.04)
    assert np.allclose(np.nanmean(pts[top], axis=0), [0.2, 0.6, 0.05], atol=0.003)
    floor = frame.segmentation == world.floor
    assert abs(np.nanmedian(pts[floor][:, 2])) < 0.002


def test_block_top_face_depth_within_the_noise_model(world, config):
    uid = _cube(world, (-0.1, 0.75, 0.025))
    kin = Kinect(world)
    clean = kin.capture(noise=False)
    noisy = kin.capture(rng=np.random.default_rng(7))
    pts = clean.points_world()
    top = (clean.segmentation == uid) & (pts[..., 2] > 0.049)
    top &= ~np.isnan(pts[..., 2])
    assert top.sum() > 100
    expected = _plane_depth(kin, 0.05)[top]
    err = noisy.depth[top] - expected
    z = float(expected.mean())
    sigma = config.camera.depth_sigma_coeff * z * z
    step = z * z / (config.camera.fx * config.camera.baseline) * config.camera.disparity_step
    assert abs(err.mean()) < 0.0025                              # unbiased (renderer offset ~1 mm)
    assert 0.5 * sigma < err.std() < np.sqrt(sigma ** 2 + step ** 2 / 12) * 1.5
    assert np.abs(err).max() < 5 * sigma + step


def test_noise_is_seeded_and_quantised(config):
    depth = np.full((60, 80), 1.5, np.float32)
    a = apply_kinect_noise(depth, config.camera, np.random.default_rng(1))
    b = apply_kinect_noise(depth, config.camera, np.random.default_rng(1))
    c = apply_kinect_noise(depth, config.camera, np.random.default_rng(2))
    assert np.array_equal(a, b) and not np.array_equal(a, c)
    disparity = config.camera.fx * config.camera.baseline / a
    steps = disparity / config.camera.disparity_step
    assert np.allclose(steps, np.round(steps), atol=1e-3)          # on the 1/8 px grid
    assert a.std() == pytest.approx(np.hypot(1.425e-3 * 2.25, 1.5 ** 2 / (525 * 0.075) / 8 / np.sqrt(12)), rel=0.25)


def test_depth_outside_the_valid_range_reads_zero(world, config):
    _cube(world, (0.0, 0.7, 0.025))
    near = dataclasses.replace(config.camera, near=1.45)
    frame = Kinect(world, near).capture()
    clean = Kinect(world).capture(noise=False)
    assert np.all(frame.depth[clean.depth < 1.40] == 0)
    assert (frame.depth > 0).mean() > 0.3 and frame.depth[frame.depth > 0].min() >= 1.45


def test_workspace_is_in_view_and_in_range(world, config):
    kin = Kinect(world)
    k = kin.intrinsics
    margin = 0.10                   # object extents beyond the centre rectangle
    corners = np.array([[x, y, z] for x in (WORKSPACE_X[0] - margin, WORKSPACE_X[1] + margin)
                        for y in (WORKSPACE_Y[0] - margin, WORKSPACE_Y[1] + margin) for z in (0.0, 0.25)])
    uvz = kin.project(corners)
    assert np.all((uvz[:, 0] >= 0) & (uvz[:, 0] < k.width) & (uvz[:, 1] >= 0) & (uvz[:, 1] < k.height))
    assert np.all((uvz[:, 2] > config.camera.near + 0.2) & (uvz[:, 2] < config.camera.far))


def test_frame_records_the_scene_ids(world):
    uid = _cube(world, (0.0, 0.7, 0.025))
    world.objects = {"o1": uid}
    frame = Kinect(world).capture()
    assert frame.body_ids == {uid: "o1"}
    assert frame.mask_of("o1").sum() > 100
    assert frame.rgb.shape == (480, 640, 3) and frame.rgb.dtype == np.uint8
    assert frame.depth.dtype == np.float32 and frame.segmentation.dtype == np.int32


def test_png_writers(tmp_path, world):
    from PIL import Image

    from robot.images import depth_colormap, save_depth_colormap, save_depth_mm, save_rgb

    _cube(world, (0.0, 0.7, 0.025))
    frame = Kinect(world).capture()
    rgb = np.asarray(Image.open(save_rgb(frame, tmp_path / "a" / "rgb.png")))
    assert np.array_equal(rgb, frame.rgb)
    col = np.asarray(Image.open(save_depth_colormap(frame, tmp_path / "depth.png")))
    assert col.shape == (480, 640, 3) and np.all(col[frame.depth == 0] == 0)
    mm = np.asarray(Image.open(save_depth_mm(frame, tmp_path / "depth_mm.png")))
    assert np.allclose(mm / 1000.0, frame.depth, atol=0.0006)
    ramp = depth_colormap(np.array([[0.0, 1.0, 2.0]]), 1.0, 2.0)
    assert np.all(ramp[0, 0] == 0) and ramp[0, 1, 2] > ramp[0, 1, 0] and ramp[0, 2, 0] > ramp[0, 2, 2]   # near blue, far red


def test_glass_loses_part_of_its_depth_other_materials_do_not(world, config):
    from robot.sim.objects import spawn_object

    jar = spawn_object(world, "jar", "transparent", "glass", position=(-0.1, 0.7, 0.0))
    cup = spawn_object(world, "cup", "blue", "plastic", position=(0.1, 0.7, 0.0))
    frame = Kinect(world).capture(rng=np.random.default_rng(0))
    lost = {u: float((frame.depth[frame.segmentation == u] == 0).mean()) for u in (jar, cup)}
    assert lost[cup] == 0.0
    assert abs(lost[jar] - config.camera.glass_dropout) < 0.06
