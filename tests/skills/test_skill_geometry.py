"""Perceived-object geometry on hand-built point sets with known answers."""
from __future__ import annotations

import math

import numpy as np
import pytest

from skills.geometry import describe, footprint, grasp_axis, own_height, stacked_on, top_point
from skill_helpers import perceived_box


def test_footprint_of_a_rotated_rectangle():
    obj = perceived_box(0, (0.1, 0.7), (0.08, 0.04, 0.03), yaw=0.5)
    fp = footprint(obj)
    np.testing.assert_allclose(fp.centre, [0.1, 0.7], atol=0.003)
    assert fp.length == pytest.approx(0.08, abs=0.004) and fp.width == pytest.approx(0.04, abs=0.004)
    assert abs(((fp.yaw - 0.5) + math.pi / 2) % math.pi - math.pi / 2) < math.radians(3)


def test_grasp_closes_across_the_narrow_side():
    yaw, width = grasp_axis(perceived_box(0, (0.0, 0.6), (0.06, 0.03, 0.05), yaw=0.0))
    assert abs(((yaw - math.pi / 2) + math.pi / 2) % math.pi - math.pi / 2) < math.radians(3)
    assert width == pytest.approx(0.03, abs=0.004)


def test_square_gets_an_edge_aligned_grasp():
    """PCA is undefined on a square; the min-area rectangle still finds the faces."""
    yaw, width = grasp_axis(perceived_box(0, (0.0, 0.6), (0.05, 0.05, 0.05), yaw=0.3))
    assert width == pytest.approx(0.05, abs=0.003)
    d = (yaw - 0.3) % (math.pi / 2)
    assert min(d, math.pi / 2 - d) < math.radians(3)


def test_stack_geometry():
    lower = perceived_box(0, (0.0, 0.7), (0.05, 0.05, 0.05))
    upper = perceived_box(1, (0.0, 0.7), (0.05, 0.05, 0.05), z0=0.05)
    assert upper.height == pytest.approx(0.10)            # top above the floor
    assert own_height(upper) == pytest.approx(0.05, abs=0.003)
    assert stacked_on(upper, lower) and not stacked_on(lower, upper)
    assert not stacked_on(perceived_box(2, (0.2, 0.7), (0.05, 0.05, 0.05)), lower)
    np.testing.assert_allclose(top_point(upper), [0.0, 0.7, 0.10])


def test_describe_uses_the_most_probable_labels():
    assert describe(perceived_box(0, (0, 0.6), (0.05, 0.05, 0.05), color="green", name="block")) == "the green block"
    assert describe(None) == "it"


def test_finger_clearance_measures_from_the_finger_centres_along_the_closing_direction():
    import math

    from skills.place import Spot, finger_clearance

    wall = np.array([[0.10, y] for y in np.linspace(-0.05, 0.05, 11)])     # a wall at x = 10 cm
    spot = Spot(np.array([0.0, 0.0]), 0.0, "in the box", wall)
    # jaws 6 cm apart along x, fingers 1.2 cm thick: centres at x = +-3.6 cm, 6.4 cm from the wall
    assert math.isclose(finger_clearance(spot, 0.0, 0.06, 0.012), 0.064, abs_tol=1e-9)
    # turned a quarter the fingers sit at y = +-3.6 cm; the nearest wall sample is (10, 4) cm
    assert math.isclose(finger_clearance(spot, 0.5 * math.pi, 0.06, 0.012), math.hypot(0.10, 0.004), abs_tol=1e-9)
    assert finger_clearance(Spot(np.zeros(2), 0.0, "on the ground"), 0.0, 0.06, 0.012) == float("inf")
