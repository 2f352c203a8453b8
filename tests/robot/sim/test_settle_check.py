"""A 20-object cluttered scene builds and settles in pybullet with nothing moved; a falling stack is caught."""
from __future__ import annotations

from robot.scene import ObjectSpec, SceneSpec
from robot.scene_clutter import clutter_scene, structure
from robot.sim.settle_check import settle_problems
from robot.sim.truth import true_state


def test_a_twenty_object_cluttered_scene_settles_with_nothing_fallen(world):
    spec = clutter_scene(20, 1)
    assert structure(spec)["stacks"] and structure(spec)["filled"]
    assert settle_problems(world, spec) == []
    states = true_state(world)
    assert len(states) == 20
    for o in spec.objects:
        if o.on is not None:
            assert o.on in states[o.id].supported_by, o.id


def test_a_block_on_an_apple_is_reported(world):
    spec = SceneSpec("ground", 0.4, [
        ObjectSpec("a", "apple", "red", at=(0.0, 0.7)),
        ObjectSpec("b", "block", "blue", size=(0.06, 0.06, 0.06), on="a"),
    ], "<falling>")
    problems = settle_problems(world, spec)
    assert any("object b" in p for p in problems), problems
