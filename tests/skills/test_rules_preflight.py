"""The on/in rule (skills/rules.py) and the pre-motion check of a whole move (skills/preflight.py)
on hand-built percepts in pybullet: a move that can't end well is refused with the arm parked."""
from __future__ import annotations

import numpy as np
import pytest

from skill_helpers import perceived_box, pose_of, spawn_block, spawn_open_box
from skills import InContainer, OnObject, Status, preflight_move
from skills.motion import settle_quietly
from skills.rules import flat_topped, is_container, refuse_in, refuse_on

CUBE = (0.05, 0.05, 0.05)


def _labelled(name, shape=None, segment=1, xy=(0.1, 0.7), size=CUBE, color="red"):
    o = perceived_box(segment, xy, size, name=name, color=color)
    if shape:
        o.labels["shape"] = {shape: 0.9, "cuboid" if shape != "cuboid" else "arch": 0.1}
    return o


@pytest.mark.parametrize("name, shape, flat", [("block", "cuboid", True), ("block", "cylinder", True),
                                               ("block", "triangular", False), ("block", "arch", True),
                                               ("apple", None, False), ("banana", None, False),
                                               ("can", None, True), ("cup", None, False)])
def test_only_flat_closed_tops_hold_an_object(name, shape, flat):
    assert flat_topped(_labelled(name, shape)) is flat
    why = refuse_on(_labelled(name, shape), 0.035, [])
    assert (why is None) is flat
    if not flat:
        assert why.startswith(f"I won't put anything on the red {name}")


def test_in_needs_an_open_container_and_a_free_top_is_required():
    assert is_container(_labelled("box")) and refuse_in(_labelled("box")) is None
    assert refuse_in(_labelled("tape"), "the tape") == \
        "The tape is not a container; I only put things into a box, a bowl or a bucket."
    lower = _labelled("block", "cuboid", segment=1)
    upper = perceived_box(2, (0.1, 0.7), CUBE, z0=0.05)
    assert refuse_on(lower, 0.035, [upper]) == "Something is already on the red block; its top is not free."
    assert "too big to stand on" in refuse_on(lower, 0.09, [], held_name="the banana")


def test_a_move_into_a_box_too_small_is_refused_before_the_pick(world, context):
    a = spawn_block(world, (-0.10, 0.62))
    box = spawn_open_box(world, (0.12, 0.80), size=(0.07, 0.07, 0.05))
    world.settle([a, box])
    block = perceived_box(0, (-0.10, 0.62), CUBE)
    small = perceived_box(1, (0.12, 0.80), (0.07, 0.07, 0.05), color="brown", name="box", open_top=True)
    joints, poses, t = context.arm.current(), {b: pose_of(world, b)[0] for b in (a, box)}, world.sim_time
    res = preflight_move(block, [block, small], InContainer(small, label="the small box"), context)
    assert res is not None and res.status is Status.NO_PLACE
    assert res.sentence == "The red block doesn't fit in the small box."
    np.testing.assert_allclose(context.arm.current().q, joints.q, atol=1e-9)
    assert world.sim_time == t and all(np.allclose(pose_of(world, b)[0], poses[b]) for b in (a, box))
    big = perceived_box(1, (0.12, 0.80), (0.20, 0.16, 0.08), name="block")
    assert preflight_move(block, [block, big], OnObject(big), context) is None      # a move that plans


def test_settling_reports_instead_of_raising(world):
    a = spawn_block(world, (0.0, 0.7), z0=0.3)                    # falling: not at rest in 5 steps
    assert settle_quietly(world, a, max_steps=5) is False
    assert settle_quietly(world, a) is True
