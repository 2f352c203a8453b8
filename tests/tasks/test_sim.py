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
