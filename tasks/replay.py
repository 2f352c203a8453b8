"""Replay: execute a plan move by move, re-perceiving and re-planning after every move.

Object keys are only valid in the frame they come from, so after each move the scene is
perceived again and the task re-planned, keeping the roles already bound (containers, tower
base) by position. A failed or unconfirmed move counts against ``tasks.max_replans``; the
total number of moves is capped too. Objects that stood still keep the mean of their readings
(``tasks.tracking``). The goal is verified on the last perception, plus the objects this replay
put into containers that the frame no longer tells apart (``tasks.memory``).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

from perception.records import Percept
from tasks.settings import TasksConfig
from robot.errors import RobotAssistantError
from tasks.definition import TaskDefinition
from tasks.facts import ObjectFacts, WorldFacts, as_facts
from tasks.goals import GoalCheck
from tasks.goals.base import bound_containers
from tasks.memory import Placement, is_remembered, relabel, remember
from tasks.planner import Move, Plan, plan
from tasks.tracking import track
from tasks.verify import verify


@dataclass(frozen=True)
class StepOutcome:
    """What the caller's step function reports for one move."""

    ok: bool
    sentence: str = ""


StepFn = Callable[[Move, WorldFacts], "StepOutcome | bool"]
PerceiveFn = Callable[[], "Percept | WorldFacts"]


@dataclass
class ReplayResult:
    """How a replay went: goal reached?, moves made, failed moves (``replans``: each re-planned), the check."""

    ok: bool
    sentence: str
    moves: list[Move] = field(default_factory=list)
    replans: int = 0
    check: GoalCheck | None = None
    failures: list[str] = field(default_factory=list)
    planned_moves: int = 0          # moves of the first plan (the minimum it found)
    unconfirmed: int = 0            # moves the step function reported done but the next frame did not show


def _confirmed(move: Move, before: WorldFacts, after: WorldFacts, settings: TasksConfig) -> bool:
    """Does the new frame show something in / on the move's destination (re-found by position)?"""
    if move.dest_kind == "ground" or move.dest is None:
        return True
    dest = before.get(move.dest)
    new_dest = after.nearest(dest.position, {"name": dest.labels.get("name")}, settings.keep_within)
    if new_dest is None:
        return False
    near = after.inside(new_dest) if move.dest_kind == "in" else after.above(new_dest)
    return bool(near)


def execute(task: TaskDefinition, first: Plan, step_fn: StepFn, perceive_fn: PerceiveFn,
            settings: TasksConfig | None = None) -> ReplayResult:
    """Run ``first`` with ``step_fn`` (binds a move to PickUp + PutDown), closing the loop with ``perceive_fn``."""
    s = settings or TasksConfig()
    if first.impossible:
        return ReplayResult(False, first.sentence, planned_moves=0)
    criterion = first.criterion
    task = first.definition or task          # the task as planned (objects may have been replaced)
    facts = first.facts if first.facts is not None else as_facts(perceive_fn(), s)
    current = first
    done: list[Move] = []
    failures: list[str] = []
    replans = unconfirmed = 0
    placed: list[Placement] = []            # what went in / on what (tasks.memory)

    def member(o: ObjectFacts) -> bool:
        return task.objects.matches(o, s.member_probability)

    cap = 2 * len(first.moves) + s.max_replans + 2
    while current.moves:
        if len(done) >= cap:
            failures.append(f"stopped after {len(done)} moves (cap {cap})")
            break
        move = current.moves[0]
        try:
            outcome = step_fn(move, facts)
        except RobotAssistantError as e:
            outcome = StepOutcome(False, str(e))
        if isinstance(outcome, bool):
            outcome = StepOutcome(outcome)
        done.append(move)
        new_facts = as_facts(perceive_fn(), s)
        if not outcome.ok:
            replans += 1
            failures.append(outcome.sentence or f"could not {move.describe(facts)}")
            if replans > s.max_replans:
                facts = new_facts
                break
        else:
            if move.dest_kind in ("in", "on") and move.dest is not None:
                before = tuple(facts.get(k) for k in facts.inside(move.dest)) if move.dest_kind == "in" else ()
                placed.append(Placement(facts.get(move.obj), facts.get(move.dest), move.dest_kind, before,
                                        current.readings.get(move.obj, {})))
            if not _confirmed(move, facts, new_facts, s):
                unconfirmed += 1     # e.g. an object hidden in its container; the re-plan decides
        # what stood still keeps its readings so far, what it put the labels it had when picked
        facts = relabel(track(new_facts, facts, s), placed, s, member, task.objects.name)
        current = plan(task, facts, criterion, keep=current.bindings, settings=s)   # roles kept by position
        if current.impossible:
            failures.append(current.sentence)
            break
    facts, _ = bound_containers(facts, current.bindings, s)   # containers bound during the replay
    facts = remember(facts, placed, s, member, task.objects.name)   # contents the camera can't tell apart
    check = verify(task, facts, criterion, s)
    visible = any(member(o) for o in facts.objects.values())
    recalled = sum(1 for k in facts.objects if is_remembered(k))
    if check.ok:
        sentence = f"Done: {check.sentence[0].lower()}{check.sentence[1:]}"
        if recalled:
            sentence += (f" ({recalled} of them I can't make out inside the containers any more;"
                         f" I go by where I put {'it' if recalled == 1 else 'them'}.)")
    elif done and not visible and replans == 0:
        sentence = (f"I made {len(done)} move{'s' if len(done) != 1 else ''}, but now I can't see "
                    f"{task.objects.noun()} any more to check the result (they may be hidden in the containers).")
    elif failures:
        sentence = f"I could not finish: {failures[-1].rstrip('.')}. {check.sentence}"
    else:
        sentence = check.sentence
    return ReplayResult(check.ok, sentence, done, replans, check, failures, len(first.moves), unconfirmed)
