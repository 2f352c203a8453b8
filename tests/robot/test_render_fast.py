"""The fast Kinect render (robot/sim/background.py): the same frame as one TinyRenderer pass
without the shadow map, and the frame of the full pass except for the shadow map's streaks."""
from __future__ import annotations

import dataclasses

import numpy as np
import pybullet as p
import pytest

from robot.config import ConfigError, load_config
from robot.sim.background import floor_background, floor_spec, render_pass
from robot.sim.kinect import Kinect
from robot.sim.objects import spawn_object


def _scene(world) -> dict[str, int]:
    """A few catalogue objects, glass among them, and a block sunk 2 cm into the floor (the floor
    must hide its bottom in the composite as it does in one pass)."""
    c = world.client
    ids = {"mug": spawn_object(world, "mug", "red", position=(-0.15, 0.65, 0.0)),
           "jar": spawn_object(world, "jar", "transparent", "glass", position=(0.12, 0.78, 0.0)),
           "bowl": spawn_object(world, "bowl", "blue", position=(0.02, 0.55, 0.0))}
    col = p.createCollisionShape(p.GEOM_BOX, halfExtents=[0.03] * 3, physicsClientId=c)
    vis = p.createVisualShape(p.GEOM_BOX, halfExtents=[0.03] * 3, rgbaColor=[0.2, 0.7, 0.2, 1], physicsClientId=c)
    ids["sunk"] = p.createMultiBody(0, col, vis, basePosition=[0.2, 0.6, 0.01], physicsClientId=c)
    world.objects = ids
    return ids


def _camera(config, render: str):
    return dataclasses.replace(config.camera, render=render)


def test_fast_frame_equals_one_pass_without_the_shadow_map(world, config):
    ids = _scene(world)
    kin = Kinect(world, _camera(config, "fast"))
    kin.capture(noise=False)                                         # the floor is memoised from here on
    fast, one = kin._render(), render_pass(world.client, kin._pass, shadow_map=False)
    assert np.array_equal(fast.rgb, one.rgb)
    assert np.array_equal(fast.depth_buffer, one.depth_buffer) and np.array_equal(fast.seg, one.seg)
    assert set(np.unique(fast.seg)) == {world.floor, *ids.values()}
    frame = kin.capture(rng=np.random.default_rng(3))
    assert frame.rgb.flags.c_contiguous and frame.rgb.shape == (480, 640, 3)


def test_the_floor_is_rendered_once_per_view_and_restored(world, config):
    _scene(world)
    kin = Kinect(world, _camera(config, "fast"))
    kin.capture(noise=False)
    before = floor_background.cache_info().hits
    again = kin.capture(noise=False)
    assert floor_background.cache_info().hits == before + 1
    spec = floor_spec(world.client, world.floor)
    assert spec is not None and spec.rgba[3] == 1.0                  # visible again after the capture
    assert not floor_background(kin._pass, spec).rgb.flags.writeable
    assert (again.segmentation == world.floor).mean() > 0.8


def test_fast_and_full_frames_differ_only_by_the_shadow_map_streaks(world, config):
    """The shadow map darkens every surface to 0.8 of its direct light (the fast render's folded
    factor) except where its texel holds something farther: a few % of the object pixels."""
    ids = _scene(world)
    fast = Kinect(world, _camera(config, "fast")).capture(rng=np.random.default_rng(5))
    full = Kinect(world, _camera(config, "full")).capture(rng=np.random.default_rng(5))
    assert np.array_equal(fast.depth, full.depth) and np.array_equal(fast.segmentation, full.segmentation)
    floor = full.segmentation == world.floor
    assert np.array_equal(fast.rgb[floor], full.rgb[floor])
    objects = np.isin(full.segmentation, list(ids.values()))
    differ = np.abs(fast.rgb.astype(int) - full.rgb).max(axis=-1) > 0
    assert differ[objects].mean() < 0.06 and not differ[~objects].any()


def test_without_shadows_fast_equals_full(world, config):
    _scene(world)
    cams = [dataclasses.replace(config.camera, render=r, shadows=False) for r in ("fast", "full")]
    a, b = (Kinect(world, c).capture(rng=np.random.default_rng(1)) for c in cams)
    assert np.array_equal(a.rgb, b.rgb) and np.array_equal(a.depth, b.depth)


def test_render_key_is_validated(tmp_path):
    f = tmp_path / "c.yaml"
    f.write_text("camera:\n  render: egl\n")
    with pytest.raises(ConfigError, match="render"):
        load_config(f)
