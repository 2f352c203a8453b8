"""The fast Kinect render (robot/sim/background.py): the one-pass frame pixel for pixel, the
floor rendered once per view, the physics untouched."""
from __future__ import annotations

import dataclasses

import numpy as np
import pybullet as p
import pytest

from robot.config import ConfigError, load_config
from robot.sim.background import floor_background, floor_spec, render_over_floor
from robot.sim.kinect import Kinect
from robot.sim.objects import spawn_object
from robot.sim.world import PARKED


def _scene(world) -> dict[str, int]:
    """A 10 cm table with a mug and a glass jar on it, a bowl on the floor beside it and a block
    sunk 2 cm into the floor (the floor must hide its bottom in the composite as in one pass)."""
    from robot.sim.scene import _table

    c = world.client
    ids = {"table": _table(world, 0.1),
           "mug": spawn_object(world, "mug", "red", position=(-0.15, 0.65, 0.1)),
           "jar": spawn_object(world, "jar", "transparent", "glass", position=(0.12, 0.78, 0.1)),
           "bowl": spawn_object(world, "bowl", "blue", position=(-0.6, 0.5, 0.0))}
    col = p.createCollisionShape(p.GEOM_BOX, halfExtents=[0.03] * 3, physicsClientId=c)
    vis = p.createVisualShape(p.GEOM_BOX, halfExtents=[0.03] * 3, rgbaColor=[0.2, 0.7, 0.2, 1], physicsClientId=c)
    ids["sunk"] = p.createMultiBody(0, col, vis, basePosition=[0.55, 0.6, 0.01], physicsClientId=c)
    world.objects = ids
    return ids


def _frames(world, camera, seed: int = 3):
    """(fast, full) frames of ``world`` through ``camera``, the fast one with the floor memoised."""
    fast = Kinect(world, dataclasses.replace(camera, render="fast"))
    fast.capture(noise=False)
    full = Kinect(world, dataclasses.replace(camera, render="full"))
    return fast.capture(rng=np.random.default_rng(seed)), full.capture(rng=np.random.default_rng(seed))


def _assert_same(a, b) -> None:
    assert np.array_equal(a.rgb, b.rgb)
    assert np.array_equal(a.depth, b.depth)
    assert np.array_equal(a.segmentation, b.segmentation)


def test_fast_frame_equals_the_one_pass_frame(world, config):
    ids = _scene(world)
    fast, full = _frames(world, config.camera)
    _assert_same(fast, full)
    assert set(np.unique(fast.segmentation)) == {world.floor, *ids.values()}
    assert fast.rgb.flags.c_contiguous and fast.rgb.shape == (480, 640, 3)
    assert (fast.depth[fast.segmentation == ids["jar"]] == 0).any()       # glass dropout as before


def test_fast_equals_full_for_a_training_view_and_without_shadows(world, config):
    from perception.training import sample_camera

    _scene(world)
    view = sample_camera(config, np.random.default_rng(11), "train")
    _assert_same(*_frames(world, view))
    _assert_same(*_frames(world, dataclasses.replace(config.camera, shadows=False)))


@pytest.mark.slow
def test_fast_equals_full_in_the_dialog_world(config):
    from robot.scene import load_scene
    from robot.sim.body import sim_body

    body = sim_body(config, load_scene(config.resolve("scenes/ten_objects.yaml")))
    try:
        _assert_same(*_frames(body.workcell, config.camera))
    finally:
        body.close()


def test_the_floor_is_rendered_once_per_view_and_put_back(world, config):
    _scene(world)
    kin = Kinect(world, config.camera)
    kin.capture(noise=False)
    before = floor_background.cache_info().hits
    kin.capture(noise=False)
    assert floor_background.cache_info().hits == before + 1
    spec = floor_spec(world.client, world.floor_visual)
    assert spec.position == pytest.approx((0, 0, -0.01)) and spec.rgba[3] == 1.0
    assert p.getBasePositionAndOrientation(world.shadow_floor, physicsClientId=world.client)[0] == PARKED
    assert not floor_background(kin._pass, spec).rgb.flags.writeable


def test_fast_captures_leave_the_physics_alone(config):
    """Objects dropped on the floor end where they end without captures in between."""
    from robot.sim.world import World

    ends = []
    for capture in (False, True):
        with World(config, seed=4) as world:
            uids = [spawn_object(world, "mug", "red", position=(-0.1, 0.7, 0.05)),
                    spawn_object(world, "box", "blue", position=(0.1, 0.65, 0.08))]
            kin = Kinect(world, config.camera)
            for _ in range(12):
                world.step(20)
                if capture:
                    kin.capture(noise=False)
            ends.append([p.getBasePositionAndOrientation(u, physicsClientId=world.client) for u in uids])
    assert ends[0] == ends[1]


def test_a_camera_looking_up_renders_in_one_pass(world, config):
    _scene(world)
    up = Kinect(world, dataclasses.replace(config.camera, mount_xyz=[0.0, 0.0, 0.3], look_at=[0.0, 0.7, 1.0]))
    assert render_over_floor(world.client, world.floor_visual, world.shadow_floor, up._pass) is None
    assert up.capture(noise=False).rgb.shape == (480, 640, 3)


def test_the_shadow_map_casts_no_visible_shadow_at_the_kinects_light(world, config):
    """What docs/PERCEPTION.md says of ``camera.shadows``: at the configured light TinyRenderer's
    shadow map dims the floor (and every lit surface) to 0.8 of its direct light and draws no
    shadow of the objects on it: one floor colour, darker than without the shadow map."""
    _scene(world)
    on = Kinect(world, dataclasses.replace(config.camera, render="full")).capture(noise=False)
    off = Kinect(world, dataclasses.replace(config.camera, render="full", shadows=False)).capture(noise=False)
    floor = on.segmentation == world.floor
    colours = np.unique(on.rgb[floor], axis=0)
    assert len(colours) == 1 and np.all(colours[0] < np.unique(off.rgb[floor], axis=0)[0])


def test_render_key_is_validated(tmp_path):
    f = tmp_path / "c.yaml"
    f.write_text("camera:\n  render: egl\n")
    with pytest.raises(ConfigError, match="render"):
        load_config(f)
