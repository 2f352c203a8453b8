"""The LWA3 in a live world: motion accuracy, parking out of the camera's view, a real pick."""
from __future__ import annotations

import numpy as np
import pybullet as p
import pytest

from robot.arm import Arm


@pytest.fixture
def arm(world, config):
    a = Arm(world, config)
    yield a
    a.close()


def spawn_block(world, xy, size=0.05, mass=0.1, color=(0.8, 0.1, 0.1, 1)):
    c = world.client
    h = [size / 2] * 3
    col = p.createCollisionShape(p.GEOM_BOX, halfExtents=h, physicsClientId=c)
    vis = p.createVisualShape(p.GEOM_BOX, halfExtents=h, rgbaColor=color, physicsClientId=c)
    uid = p.createMultiBody(mass, col, vis, basePosition=[xy[0], xy[1], size / 2], physicsClientId=c)
    p.changeDynamics(uid, -1, lateralFriction=0.8, physicsClientId=c)
    return uid


def floor_contacts(world, arm):
    return p.getContactPoints(bodyA=arm.uid, bodyB=world.floor, physicsClientId=world.client)


def test_parked_robot_is_invisible_to_the_camera(world, config, arm, camera_pixels):
    world.step(60)
    assert camera_pixels(world, config, arm.uid) == 0
    assert not arm.model.hits_base()


def test_moves_reach_their_targets_without_touching_the_floor(world, config, arm, camera_pixels):
    for xyz, yaw in (([0.25, 0.55, 0.03], 0.3), ([-0.28, 0.90, 0.03], -1.0), ([0.0, 0.72, 0.40], 1.4)):
        arm.move_top_down(xyz, yaw)
        pose = arm.tcp_pose()
        assert np.linalg.norm(pose.position - xyz) < 0.005
        assert pose.tilt_deg < 5.0
        assert not floor_contacts(world, arm)
    arm.home()
    np.testing.assert_allclose(arm.current().q, config.arm.park, atol=0.01)
    assert camera_pixels(world, config, arm.uid) == 0


def test_gripper_opens_to_69_mm_and_closes(world, arm):
    arm.open_gripper()
    assert arm.opening() == pytest.approx(0.069, abs=0.002)
    report = arm.close_gripper()
    assert report.opening < 0.002 and report.body is None


def test_pick_lifts_a_block(world, config, arm):
    block = spawn_block(world, (0.10, 0.70))
    world.settle([block])
    arm.open_gripper()
    arm.move_top_down([0.10, 0.70, 0.05 + 0.15], 0.0)
    arm.move_linear([0.10, 0.70, 0.03], 0.0)
    report = arm.close_gripper()
    assert report.body == block
    assert report.opening == pytest.approx(0.05, abs=0.004)
    arm.attach(block)
    arm.move_linear([0.10, 0.70, 0.03 + 0.15], 0.0)
    z = p.getBasePositionAndOrientation(block, physicsClientId=world.client)[0][2]
    assert z - 0.025 > 0.14
    assert set(arm.grasp_report().both) == {block}
    # put it back down and let go: it stays where it was put
    arm.move_linear([0.10, 0.70, 0.031], 0.0)
    arm.open_gripper()
    assert arm.held_body is None
    arm.move_linear([0.10, 0.70, 0.20], 0.0)
    world.settle([block])
    pos = p.getBasePositionAndOrientation(block, physicsClientId=world.client)[0]
    assert np.linalg.norm(np.array(pos) - [0.10, 0.70, 0.025]) < 0.01


def test_unreachable_target_moves_nothing(world, arm):
    from robot.errors import UnreachableError

    before = arm.current()
    with pytest.raises(UnreachableError):
        arm.move_top_down([0.0, 2.0, 0.1], 0.0)
    after = arm.current()
    np.testing.assert_array_equal(before.q, after.q)


def test_a_trajectory_over_the_step_cap_is_refused_before_moving(world, arm):
    from robot.errors import SimulationError

    before = arm.current()
    far = arm.solve_top_down([0.2, 0.8, 0.2], 0.0).target
    with pytest.raises(SimulationError, match="cap of 10"):
        arm.follow([far], "the test move", max_steps=10)
    np.testing.assert_array_equal(arm.current().q, before.q)
