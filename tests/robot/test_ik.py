"""Top-down IK over the workspace: reached within 5 mm and 5 deg, inside the limits, off the floor."""
from __future__ import annotations

import math

import numpy as np
import pytest

from robot import lwa3
from robot.errors import UnreachableError
from robot.ik import JointTarget, KinematicModel, TopDownIK


@pytest.fixture(scope="module")
def ik(config):
    model = KinematicModel(config.resolve(config.arm.urdf), lwa3.MobileLWA3Geometry())
    yield TopDownIK(model, config.arm, config.seed)
    model.close()


def base_for(ik, xyz, config):
    g = ik.model.geometry
    b = np.array([xyz[0] - g.mount_xy[0], xyz[1] - config.arm.reach_radius - g.mount_xy[1]])
    return np.clip(b, ik.model.base_lower, ik.model.base_upper)


def test_committed_urdf_matches_the_generator(config):
    assert config.resolve(config.arm.urdf).read_text() == lwa3.build_urdf(lwa3.MobileLWA3Geometry())


def test_urdf_has_the_lwa3_joints_and_limits(ik):
    m = ik.model
    assert len(m.arm) == 7 and len(m.base) == 2 and len(m.fingers) == 2
    np.testing.assert_allclose(m.arm_upper, [3.1415, 1.97, 3.1415, 1.97, 3.1415, 1.97, 3.1415])
    np.testing.assert_allclose(m.arm_lower, -m.arm_upper)
    # straight arm: shoulder to flange is 0.250 + 0.408 + 0.3165 + 0.1927 above the mount
    m.set(np.zeros(2), np.zeros(7))
    g = m.geometry
    flange_z = m.link_pose(m.link_index[lwa3.PALM_LINK]).position[2]
    assert flange_z == pytest.approx(g.base_z[1] + 0.250 + 0.408 + 0.3165 + 0.1927, abs=1e-6)


def test_workspace_grid_reached_top_down(ik, config):
    """7 x 5 points over the floor workspace at three heights (floor grasp, stack top, approach)."""
    worst_pos, worst_tilt, n = 0.0, 0.0, 0
    for i, x in enumerate(np.linspace(-0.30, 0.30, 7)):
        for j, y in enumerate(np.linspace(0.50, 0.92, 5)):
            for z in (0.02, 0.25, 0.40):
                yaw = ((i * 5 + j) * 0.7) % math.pi - math.pi / 2
                sol = ik.solve([x, y, z], yaw, base_for(ik, (x, y), config))
                assert sol.position_error <= 0.005 and sol.tilt_deg <= 5.0 and sol.yaw_error_deg <= 5.0
                assert np.all(sol.target.q >= ik.model.arm_lower) and np.all(sol.target.q <= ik.model.arm_upper)
                assert sol.min_link_z >= config.arm.floor_clearance
                # independent FK check on the kinematic copy
                ik.model.set(sol.target.base, sol.target.q)
                pose = ik.model.tcp_pose()
                assert np.linalg.norm(pose.position - [x, y, z]) <= 0.005
                worst_pos, worst_tilt, n = max(worst_pos, sol.position_error), max(worst_tilt, sol.tilt_deg), n + 1
    assert n == 105
    assert worst_pos < 0.002 and worst_tilt < 1.0


def test_far_point_is_unreachable_with_its_coordinates_named(ik, config):
    with pytest.raises(UnreachableError, match=r"\(0\.000, 2\.000, 0\.100\)"):
        ik.solve([0.0, 2.0, 0.1], 0.0, base_for(ik, (0.0, 2.0), config))


def test_point_below_the_floor_is_unreachable(ik, config):
    with pytest.raises(UnreachableError, match="floor"):
        ik.solve([0.1, 0.7, -0.02], 0.0, base_for(ik, (0.1, 0.7), config))


def test_dls_converges_from_a_perturbed_seed(ik, config):
    """The DLS refinement itself (not only the analytic seed) reaches the pose."""
    xyz, yaw = np.array([0.12, 0.75, 0.10]), 0.4
    base = base_for(ik, xyz, config)
    exact = ik.analytic_seed(xyz, yaw, base)
    rng = np.random.default_rng(3)
    q, _ = ik._refine(exact + rng.normal(0, 0.25, 7), xyz, yaw, base, exact)
    sol = ik.verify(JointTarget(base, q), xyz, yaw)
    assert sol.position_error < 0.001 and sol.tilt_deg < 0.5


def test_solutions_are_deterministic(ik, config):
    a = ik.solve([0.05, 0.6, 0.2], 1.0, base_for(ik, (0.05, 0.6), config), seed_q=np.zeros(7))
    b = ik.solve([0.05, 0.6, 0.2], 1.0, base_for(ik, (0.05, 0.6), config), seed_q=np.zeros(7))
    np.testing.assert_array_equal(a.target.q, b.target.q)


def test_base_placement_reaches_a_table_height_column(ik, config):
    """A 0.4 m table: grasp at 0.45 m and approach at 0.65 m from one base placement."""
    from robot.base import placement, reach_shell

    g = ik.model.geometry
    assert reach_shell(g) == pytest.approx((0.4077, 0.7245), abs=1e-4)
    base = placement(g, ik.model.base_lower, ik.model.base_upper, config.arm.reach_radius, (0.1, 0.7, 0.45), 0.65)
    assert np.all(base >= ik.model.base_lower) and np.all(base <= ik.model.base_upper)
    for z in (0.45, 0.65):
        sol = ik.solve([0.1, 0.7, z], 0.3, base)
        assert sol.position_error < 0.002
    # the floor column keeps the nominal reach radius straight behind the target
    floor_base = placement(g, ik.model.base_lower, ik.model.base_upper, config.arm.reach_radius, (0.1, 0.7, 0.02), 0.40)
    np.testing.assert_allclose(floor_base, [0.1 - g.mount_xy[0], 0.7 - config.arm.reach_radius - g.mount_xy[1]])
