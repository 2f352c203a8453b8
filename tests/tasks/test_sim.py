"""Teach and replay through pybullet with the real skills (oracle percept isolates planning)."""
from __future__ import annotations

import pytest

from tasks.generalisation import TEACHING, run_setup, teach
from tasks.setups import Setup
from tasks.simrun import sim_world_factory


@pytest.mark.slow
def test_stack_taught_on_three_is_rebuilt_with_four_in_pybullet(config):
    factory = sim_world_factory(config, "oracle")
    try:
        scene, word, steps, criterion = TEACHING["stack"]
        learned = teach(factory(scene, 0), word, steps, criterion, config.tasks).close()
        assert learned.task.goal == "stack" and learned.task.taught_objects == 3
        setup = Setup("stack", 0, [
            {"id": "b1", "name": "block", "color": "yellow", "shape": "cuboid", "at": [-0.2, 0.58]},
            {"id": "b2", "name": "block", "color": "purple", "shape": "cuboid", "on": "b1"},
            {"id": "b3", "name": "block", "color": "orange", "shape": "cuboid", "at": [0.05, 0.62]},
            {"id": "b4", "name": "block", "color": "pink", "shape": "cuboid", "at": [0.2, 0.56]},
            {"id": "d1", "name": "cup", "color": "white", "at": [-0.05, 0.56]}])
        out = run_setup(factory(setup.scene(), 1), learned.task, "stack", setup, config.tasks)
        assert out.ok, out.cause
        assert out.moves == out.minimum == 2          # the two-block tower is kept and grown
    finally:
        factory.close()


@pytest.mark.slow
def test_learned_sort_replays_by_shape_in_pybullet(config):
    from tasks.generalisation import symbolic_world

    scene, word, steps, criterion = TEACHING["sort"]
    task = teach(symbolic_world(scene, 0), word, steps, criterion, config.tasks).close().task
    setup = Setup("sort_shape", 0, [
        {"id": "c1", "name": "box", "color": "red", "size": [0.2, 0.16, 0.07], "at": [-0.15, 0.82]},
        {"id": "c2", "name": "box", "color": "blue", "size": [0.2, 0.16, 0.07], "at": [0.15, 0.82]},
        {"id": "b1", "name": "block", "color": "green", "shape": "triangular", "at": [-0.18, 0.6]},
        {"id": "b2", "name": "block", "color": "green", "shape": "cuboid", "at": [0.16, 0.58]}])
    factory = sim_world_factory(config, "oracle")
    try:
        out = run_setup(factory(setup.scene(), 2), task, "sort_shape", setup, config.tasks)
    finally:
        factory.close()
    assert out.ok, out.cause
    assert out.moves == out.minimum == 2
