"""Fault injection for skills and the robot body: one explicit, seeded ``FaultPlan``.

A plan is passed in the ``SkillContext`` (and to ``RobotBody``); nothing is monkeypatched.
Each hook counts its own calls, so a fault is named by which call it hits ("the second put
plan fails"); ``FaultPlan.random`` draws faults per call from its own seeded generator (soak).
``fired`` records every fault that happened, in order, for tests and reports.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from robot.errors import UnreachableError

FAULT_KINDS = ("slip", "ik", "lose", "displace")


@dataclass
class FaultPlan:
    """Which calls fail. ``slip``: pick attempts (0-based) whose grasp slips as it lifts;
    ``ik``: stage ("pick" | "put" | "return") -> its plan calls whose IK fails; ``lose``:
    perception frame -> scene id missing from it ("*" any one object); ``displace``: successful
    pick -> (scene id, dx, dy) that object is pushed by while the robot carries (``"landmark"``
    for the destination of the move). ``rate`` > 0 draws every kind at that rate instead."""

    slip: set[int] = field(default_factory=set)
    ik: dict[str, set[int]] = field(default_factory=dict)
    lose: dict[int, str] = field(default_factory=dict)
    displace: dict[int, tuple[str, float, float]] = field(default_factory=dict)
    rate: float = 0.0
    seed: int = 0
    fired: list[str] = field(default_factory=list)
    counts: dict[str, int] = field(default_factory=dict)

    def __post_init__(self) -> None:
        self.rng = np.random.default_rng(self.seed)

    @classmethod
    def random(cls, seed: int, rate: float) -> "FaultPlan":
        """Every hook fires with probability ``rate`` (seeded)."""
        return cls(rate=rate, seed=seed)

    def _next(self, key: str) -> int:
        n = self.counts.get(key, 0)
        self.counts[key] = n + 1
        return n

    def _draw(self) -> bool:
        return self.rate > 0 and bool(self.rng.random() < self.rate)

    def slips(self) -> bool:
        """Called once per grasp (after the fingers close): does this one slip?"""
        n = self._next("slip")
        hit = n in self.slip or self._draw()
        if hit:
            self.fired.append(f"slip: pick {n}")
        return hit

    def plan(self, stage: str) -> None:
        """Called before each executed plan of ``stage``; raises UnreachableError on a fault."""
        n = self._next("ik:" + stage)
        if n in self.ik.get(stage, set()) or self._draw():
            self.fired.append(f"ik: {stage} plan {n}")
            raise UnreachableError(f"no inverse-kinematics solution for the {stage} (injected fault)")

    def lost(self, ids: list[str]) -> str | None:
        """Called once per perception frame with the ids seen; the id to drop, or None."""
        n = self._next("frame")
        want = self.lose.get(n)
        if want is None and self._draw() and ids:
            want = "*"
        if want == "*":
            want = ids[int(self.rng.integers(len(ids)))] if ids else None
        if want is not None and want in ids:
            self.fired.append(f"lose: {want} in frame {n}")
            return want
        return None

    def push(self, landmark: str | None) -> tuple[str, float, float] | None:
        """Called after each successful pick; (scene id, dx, dy) to push, or None."""
        n = self._next("pick")
        hit = self.displace.get(n)
        if hit is None and self._draw() and landmark is not None:
            angle = float(self.rng.uniform(0, 2 * np.pi))
            hit = (landmark, 0.08 * float(np.cos(angle)), 0.08 * float(np.sin(angle)))
        if hit is not None and hit[0] == "landmark":
            hit = None if landmark is None else (landmark, hit[1], hit[2])
        if hit is not None:
            self.fired.append(f"displace: {hit[0]} by ({hit[1]:+.2f}, {hit[2]:+.2f}) m after pick {n}")
        return hit
