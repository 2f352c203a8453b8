"""The Perceiver on rendered scenes: every object once, world metrics, labels, timings."""
from __future__ import annotations

import numpy as np
import pytest

from perception.attributes import AttributeModels
from perception.pipeline import Perceiver, benchmark_frames
from perception.records import ATTRIBUTE_KINDS
from robot.config import REPO_ROOT


@pytest.fixture(scope="module")
def rendered(config):
    from robot.kinect import Kinect
    from robot.scene import load_scene
    from robot.sim.scene import build_scene
    from robot.world import World

    spec = load_scene(REPO_ROOT / "scenes" / "ten_objects.yaml")
    with World(config) as world:
        build_scene(world, spec)
        frame = Kinect(world, config.camera).capture(np.random.default_rng(5))
        truth = {sid: np.array(world_pos(world, uid)) for sid, uid in world.objects.items()}
    return frame, truth


def world_pos(world, uid):
    import pybullet as p

    return p.getBasePositionAndOrientation(uid, physicsClientId=world.client)[0]


@pytest.fixture(scope="module")
def quick_models(config):
    return AttributeModels.load_or_train(config, quick=True, progress=False)


@pytest.mark.slow
@pytest.mark.parametrize("mode", ["fast", "paper"])
def test_rendered_scene_every_object_exactly_once(config, rendered, quick_models, mode):
    frame, truth = rendered
    percept = Perceiver(config, quick_models, mode=mode).perceive(frame)
    ids = [o.id for o in percept.objects]
    assert sorted(ids) == sorted(truth), ids
    for o in percept.objects:
        assert np.linalg.norm(o.centroid[:2] - truth[o.id][:2]) < 0.02, o.id
        assert set(o.labels) == set(ATTRIBUTE_KINDS)
        assert abs(sum(o.labels["name"].values()) - 1) < 1e-6
        assert o.top[2] == pytest.approx(o.height, abs=0.01) and o.pixel_mask.sum() == len(o.points)
    xs = [o.centroid[0] for o in percept.objects]
    assert xs == sorted(xs) and [o.segment for o in percept.objects] == list(range(len(xs)))
    assert set(percept.timing_ms) == {"capture", "segmentation", "attributes"}
    assert percept.plane[2] > 0.999 and abs(percept.plane[3]) < 0.005       # the floor, z = 0


@pytest.mark.slow
def test_benchmark_rows_per_mode(config, rendered, quick_models):
    rows = benchmark_frames([rendered[0]] * 2, ("fast",), config, quick_models, warmup=False)
    assert [r.mode for r in rows] == ["fast"] and rows[0].frames == 2
    assert rows[0].median_ms > 0 and rows[0].objects == 10 and rows[0].found_exactly_once == 1.0


@pytest.mark.slow
def test_rendered_stack_of_two_colours_comes_apart_and_same_colour_stays_one(config, quick_models):
    from robot.kinect import Kinect
    from robot.scene import parse_scene
    from robot.sim.scene import build_scene
    from robot.world import World

    spec = parse_scene({"surface": "ground", "objects": [
        {"id": "a", "name": "block", "color": "blue", "at": [-0.15, 0.70]},
        {"id": "b", "name": "block", "color": "red", "on": "a"},
        {"id": "c", "name": "block", "color": "green", "at": [0.15, 0.70]},
        {"id": "d", "name": "block", "color": "green", "on": "c"}]}, "<test>")
    with World(config) as world:
        build_scene(world, spec)
        frame = Kinect(world, config.camera).capture(np.random.default_rng(2))
    percept = Perceiver(config, quick_models).perceive(frame, attributes=False)
    ids = sorted(o.id for o in percept.objects)
    assert ids[:2] == ["a", "b"] and len(ids) == 3 and ids[2] in ("c", "d")
    green = next(o for o in percept.objects if o.id in ("c", "d"))
    assert green.height == pytest.approx(0.10, abs=0.01)          # the stack, graspable at its top
    assert green.top[2] == pytest.approx(0.10, abs=0.01)
