"""PickUp / PutDown on the real arm in pybullet: on a block, into a box, on the ground by a
landmark, from a stack; and the refusals (empty hand, full hand, unreachable, no place) that
must leave everything exactly where it was."""
from __future__ import annotations

import numpy as np
import pytest

from skill_helpers import perceived_box, pose_of, spawn_block, spawn_open_box
from skills import InContainer, OnGround, OnObject, PickUp, PutDown, Status

CUBE = (0.05, 0.05, 0.05)


def snapshot(world, arm, bodies):
    return arm.current(), {b: pose_of(world, b)[0] for b in bodies}, world.sim_time


def assert_unchanged(world, arm, before, bodies):
    joints, poses, t = before
    now = arm.current()
    np.testing.assert_allclose(now.q, joints.q, atol=1e-9)
    np.testing.assert_allclose(now.base, joints.base, atol=1e-9)
    for b in bodies:
        np.testing.assert_allclose(pose_of(world, b)[0], poses[b], atol=1e-9)
    assert world.sim_time == t


def test_pick_up_and_put_on_another_block(world, context, config, camera_pixels):
    a = spawn_block(world, (-0.12, 0.62), yaw=0.3)
    b = spawn_block(world, (0.15, 0.82), color=(0.1, 0.6, 0.1, 1))
    world.settle([a, b])
    pa = perceived_box(0, (-0.12, 0.62), CUBE, yaw=0.3)
    pb = perceived_box(1, (0.15, 0.82), CUBE, color="green")
    res = PickUp(pa).run(context)
    assert res.status is Status.SUCCESS and res.sentence == "I picked up the red block."
    assert res.body == a and context.arm.held_body == a
    assert pose_of(world, a)[0][2] > 0.2                     # carried, parked
    assert camera_pixels(world, config, a) == 0              # the held block is out of the camera's view
    assert camera_pixels(world, config, context.arm.uid) == 0
    assert 3.0 < res.sim_seconds < 20.0
    res = PutDown(OnObject(pb)).run(context)
    assert res.status is Status.SUCCESS and res.sentence == "I put the red block on the green block."
    assert context.arm.held_body is None
    pos = pose_of(world, a)[0]
    assert np.linalg.norm(pos[:2] - [0.15, 0.82]) < 0.015 and pos[2] == pytest.approx(0.075, abs=0.004)


def test_put_into_an_open_box(world, context):
    a = spawn_block(world, (0.22, 0.58))
    box = spawn_open_box(world, (-0.10, 0.78))
    world.settle([a, box])
    res = PickUp(perceived_box(0, (0.22, 0.58), CUBE)).run(context)
    assert res.ok
    pbox = perceived_box(1, (-0.10, 0.78), (0.20, 0.16, 0.08), color="brown", name="box", open_top=True)
    res = PutDown(InContainer(pbox)).run(context)
    assert res.status is Status.SUCCESS and res.sentence == "I put the red block in the brown box."
    pos = pose_of(world, a)[0]
    assert abs(pos[0] + 0.10) < 0.10 - 0.025 and abs(pos[1] - 0.78) < 0.08 - 0.025   # inside the walls
    assert pos[2] < 0.06                                                                 # on the box floor


def test_put_on_the_ground_in_front_of_a_landmark_from_a_stack(world, context):
    lower = spawn_block(world, (0.0, 0.62))
    upper = spawn_block(world, (0.0, 0.62), z0=0.05, color=(0.9, 0.8, 0.1, 1))
    landmark = spawn_block(world, (0.10, 0.84), color=(0.1, 0.2, 0.9, 1))
    world.settle([lower, upper, landmark])
    p_lower = perceived_box(0, (0.0, 0.62), CUBE)
    p_upper = perceived_box(1, (0.0, 0.62), CUBE, z0=0.05, color="yellow")
    p_mark = perceived_box(2, (0.10, 0.84), CUBE, color="blue")
    res = PickUp(p_lower, others=[p_upper, p_mark]).run(context)     # the stack's top is taken
    assert res.ok and res.body == upper and res.object is p_upper
    assert res.sentence == "I picked up the yellow block."
    assert pose_of(world, lower)[0][2] == pytest.approx(0.025, abs=0.002)
    res = PutDown(OnGround(landmark=p_mark, relation="in_front_of", others=[p_lower, p_mark])).run(context)
    assert res.status is Status.SUCCESS and res.sentence == "I put the yellow block in front of the blue block."
    pos = pose_of(world, upper)[0]
    assert pos[2] == pytest.approx(0.025, abs=0.003)                  # on the ground
    assert pos[1] < 0.84 - 0.05 and abs(pos[0] - 0.10) < 0.5 * (0.84 - pos[1])
    assert np.linalg.norm(pos[:2] - [0.0, 0.62]) > 0.05                 # clear of the other block


def test_refusals_move_nothing(world, context):
    a = spawn_block(world, (0.05, 0.70))
    b = spawn_block(world, (-0.20, 0.80), color=(0.1, 0.6, 0.1, 1))
    world.settle([a, b])
    pa, pb = perceived_box(0, (0.05, 0.70), CUBE), perceived_box(1, (-0.20, 0.80), CUBE, color="green")
    bodies = [a, b]

    before = snapshot(world, context.arm, bodies)
    res = PutDown(OnObject(pb)).run(context)
    assert res.status is Status.EMPTY_HAND and res.sentence == "My hand is empty."
    assert_unchanged(world, context.arm, before, bodies)

    far = perceived_box(2, (0.0, 2.0), CUBE, color="blue")
    res = PickUp(far).run(context)
    assert res.status is Status.UNREACHABLE and res.sentence == "I can't reach the blue block."
    assert_unchanged(world, context.arm, before, bodies)

    wide = perceived_box(3, (0.05, 0.70), (0.12, 0.12, 0.05))
    res = PickUp(wide).run(context)
    assert res.status is Status.TOO_BIG and "too big" in res.sentence
    assert_unchanged(world, context.arm, before, bodies)

    assert PickUp(pa).run(context).ok
    before = snapshot(world, context.arm, bodies)
    res = PickUp(pb).run(context)
    assert res.status is Status.HAND_FULL and res.sentence == "I'm already holding something."
    assert_unchanged(world, context.arm, before, bodies)

    # the ground behind a block at the back edge of the workspace is outside it: no place
    back = perceived_box(4, (-0.20, 0.90), CUBE, color="green")
    res = PutDown(OnGround(landmark=back, relation="behind", others=[pb, back])).run(context)
    assert res.status is Status.NO_PLACE and res.sentence == "There is no free place behind the green block."
    assert_unchanged(world, context.arm, before, bodies)
    assert context.arm.held_body == a



def test_a_guarded_descent_stops_when_the_held_block_touches_down(world, context):
    # a descent planned 8 mm too low (a misjudged floor) would press the block into the floor
    # until the motion times out; the guard stops it on contact
    from skills.motion import plan_column, run_down, run_up
    from skills.place import resting

    a = spawn_block(world, (-0.12, 0.62))
    world.settle([a])
    assert PickUp(perceived_box(0, (-0.12, 0.62), CUBE)).run(context).ok
    arm = context.arm
    assert not resting(arm, a)                                              # carried: nothing below
    z_low = arm.held_info.below_tcp - 0.008
    plan = plan_column(arm, (0.10, 0.60), z_low, 0.30, 0.0)
    reached = run_down(arm, plan, lambda: resting(arm, a))
    assert reached < len(plan.down) and resting(arm, a)
    assert pose_of(world, a)[0][2] == pytest.approx(0.025, abs=0.006)       # standing on the floor
    arm.open_gripper()
    run_up(arm, plan, reached)
    arm.home()
