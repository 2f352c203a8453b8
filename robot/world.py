"""Shim: the simulator's world moved to robot/sim/world.py (kept for old imports)."""
from robot.sim.world import World

__all__ = ["World"]
