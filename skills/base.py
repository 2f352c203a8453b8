"""Skill records: the context a skill acts in, its result and statuses, the ``Skill`` base class.

A skill gets grounded PerceivedObjects from its caller (the dialog's body, assistant/dialog/session.py,
or a task replay), checks its preconditions, plans every motion (IK verified) before anything
moves, runs the arm, and returns a SkillResult whose sentence says what happened or why not.
Which words ask for which skill is the lexicon's ``verbs`` section (assistant/language/lexicon.yaml);
there is no verb registry here.
"""
from __future__ import annotations

import enum
import time
from dataclasses import dataclass, field

import numpy as np

from perception.records import PerceivedObject
from robot.body import Manipulator, Workcell
from robot.config import Config
from skills.faults import FaultPlan


class Status(enum.Enum):
    SUCCESS = "success"
    FAILURE = "failure"              # the simulation misbehaved (did not settle, blocked)
    EMPTY_HAND = "empty_hand"        # PutDown with nothing held
    HAND_FULL = "hand_full"          # PickUp while already holding something
    UNREACHABLE = "unreachable"      # no verified IK for some pose of the plan
    TOO_BIG = "too_big"              # wider than the gripper opens
    GRASP_FAILED = "grasp_failed"    # fingers closed but did not hold it, or it did not rise
    NO_PLACE = "no_place"            # no free spot for the destination


@dataclass(frozen=True)
class PutRecord:
    """Where the robot itself put an object into a container (its footprint radius): the
    camera cannot see into a tall bucket, but the next put there must keep clear of it."""

    xy: np.ndarray
    radius: float


FORGET_WITHIN = 0.03     # m: picking an object up here forgets a put record this near


@dataclass
class SkillContext:
    """What a skill acts with: the body's workcell (clock, waits) and its arm with gripper
    (robot.body protocols: the simulator's or any other body's), the configuration, what the
    robot itself put into containers (``PutDown`` adds, ``PickUp`` removes;
    ``spots_in_container`` reads), and an optional ``FaultPlan``."""

    world: Workcell
    arm: Manipulator
    config: Config
    puts: list[PutRecord] = field(default_factory=list)
    faults: FaultPlan | None = None       # injected faults (tests, soak); None in normal use

    def forget_puts_near(self, xy: np.ndarray) -> None:
        self.puts[:] = [r for r in self.puts if float(np.linalg.norm(r.xy - np.asarray(xy)[:2])) > FORGET_WITHIN]


@dataclass
class SkillResult:
    """Outcome of one skill run; ``sentence`` is the robot's reply (a reason on failure)."""

    status: Status
    sentence: str
    object: PerceivedObject | None = None      # what was picked up / put down
    body: int | None = None                    # its handle in the body (sensed by the fingers)
    position: np.ndarray | None = None         # where it was put (world xyz of its bottom centre)
    sim_seconds: float = 0.0
    wall_seconds: float = 0.0

    @property
    def ok(self) -> bool:
        return self.status is Status.SUCCESS


class Skill:
    """Base class: ``check`` returns a failing status (or None) without moving; ``run`` acts."""

    def check(self, context: SkillContext) -> SkillResult | None:
        raise NotImplementedError

    def execute(self, context: SkillContext) -> SkillResult:
        raise NotImplementedError

    def run(self, context: SkillContext) -> SkillResult:
        """Check preconditions, then plan and execute; times the whole run."""
        t0, s0 = time.perf_counter(), context.world.sim_time
        result = self.check(context)
        if result is None:
            result = self.execute(context)
        result.wall_seconds = time.perf_counter() - t0
        result.sim_seconds = context.world.sim_time - s0
        return result
