"""Plan-then-move over one floor spot: transit from park, straight down, straight up.

``plan_column`` solves every pose (FK-verified IK) before the arm moves, so an unreachable spot
is reported with nothing moved; the ``run_*`` helpers then execute the stored joint targets.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np

from robot.body import JointTarget, Manipulator as Arm, Workcell
from robot.errors import SimulationError, UnreachableError
from skills.faults import FaultPlan

TRANSIT_SAMPLES = 16
TRANSIT_DIP = 0.03          # m the TCP may sink below the lower end of a transit


@dataclass(frozen=True)
class ColumnPlan:
    """Joint targets over one spot: ``via`` above it, ``down`` to the low point, ``up`` back to via height."""

    xy: np.ndarray
    yaw: float
    z_low: float
    z_via: float
    via: JointTarget
    down: list[JointTarget]
    up: list[JointTarget]


def plan_column(arm: Arm, xy, z_low: float, z_via: float, yaw: float) -> ColumnPlan:
    """Every pose of a vertical visit of ``xy`` (raises UnreachableError, nothing moves)."""
    x, y = float(xy[0]), float(xy[1])
    base = arm.base_for([x, y, z_low], z_top=z_via)
    via = arm.solve_top_down([x, y, z_via], yaw, base=base, seed_q=arm.park_q).target
    check_transit(arm, arm.current(), via)
    down = arm.plan_linear([x, y, z_via], [x, y, z_low], yaw, base, via.q)
    up = arm.plan_linear([x, y, z_low], [x, y, z_via], yaw, base, down[-1].q)
    return ColumnPlan(np.array([x, y]), yaw, z_low, z_via, via, down, up)


def run_down(arm: Arm, plan: ColumnPlan, touched: Callable[[], bool] | None = None,
             faults: FaultPlan | None = None, stage: str = "") -> int:
    """Transit (joints and base together) to the via pose, then straight down; with ``touched``
    the descent is guarded and stops once ``touched()`` (the held object rests on something: a
    put onto contents the camera under-reported sets the object down on them instead of pushing
    the container away). Returns the down waypoints reached. ``faults`` may fail the descent's
    plan once the arm is over the spot (UnreachableError: an IK failure mid-plan)."""
    cap = arm.config.skills.max_motion_steps
    arm.follow([plan.via], "moving over the target", max_steps=cap)
    if faults is not None:
        faults.plan(stage)
    if touched is None:
        arm.follow(plan.down, "descending", linear=True, max_steps=cap)
        return len(plan.down)
    return arm.follow_until(plan.down, touched, "descending", max_steps=cap)


def run_up(arm: Arm, plan: ColumnPlan, reached: int | None = None) -> None:
    """Straight up to the via height; after a descent halted at ``reached`` waypoints, only the
    part of ``plan.up`` above where the hand stopped."""
    path = plan.up if reached is None else plan.up[len(plan.down) - reached:]
    if path:
        arm.follow(path, "rising", linear=True, max_steps=arm.config.skills.max_motion_steps)


def check_transit(arm: Arm, start: JointTarget, end: JointTarget) -> None:
    """The joint-space move start -> end keeps the TCP high (no dip below its lower end) and the
    arm off its own base; checked on the kinematic copy at evenly spaced samples."""
    m = arm.model
    m.set(start.base, start.q)
    z_start = m.tcp_pose().position[2]
    m.set(end.base, end.q)
    floor = min(z_start, m.tcp_pose().position[2]) - TRANSIT_DIP
    for t in np.linspace(0.0, 1.0, TRANSIT_SAMPLES)[1:-1]:
        m.set(start.base + (end.base - start.base) * t, start.q + (end.q - start.q) * t)
        pos = m.tcp_pose().position
        if pos[2] < floor or m.hits_base():
            why = "near its own base" if pos[2] >= floor else f"low, at z = {pos[2]:.2f} m"
            raise UnreachableError(f"the move to the spot above the target would pass {why}")


def settle_quietly(world: Workcell, body: int | None, max_steps: int | None = None) -> bool:
    """Wait (capped) until ``body`` is at rest; False if it was still moving at the cap (the
    caller words the sentence: the world's own message lists body handles)."""
    if body is None:
        return True
    try:
        world.settle([body], max_steps=max_steps)
    except SimulationError:
        return False
    return True
