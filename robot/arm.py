"""Shim: the simulated arm moved to robot/sim/arm.py, its records to robot/body.py."""
from robot.body import GraspReport, HoldInfo
from robot.sim.arm import Arm, geometry_for

__all__ = ["Arm", "GraspReport", "HoldInfo", "geometry_for"]
