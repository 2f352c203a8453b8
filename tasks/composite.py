"""Tasks made of learned tasks: "tidy up means put away the blocks and then stack the cups".

A composed task is a ``TaskDefinition`` with goal ``sequence`` and ``steps`` (``TaskStep``: a
known task word with its own objects and criterion), stored in the same task library. It has no
goal state of its own: ``run_sequence`` plans and replays each step in order on a fresh
perception (a step's plan sees what the earlier steps did), stops at the first step that fails
and says which step it was, what the earlier steps achieved and what state the failed one left.
``compose`` refuses (``TaskCompositionError``, nothing stored) a step word the library does not
know and a task that would contain itself, directly or through another composed task.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

from tasks.definition import SEQUENCE, ObjectFilter, TaskDefinition, TaskStep
from tasks.errors import TaskCompositionError
from tasks.facts import as_facts
from tasks.planner import plan
from tasks.replay import PerceiveFn, StepFn, execute
from tasks.settings import TasksConfig

Lookup = Callable[[str], "TaskDefinition | None"]


def _path_to(task: TaskDefinition, target: str, get: Lookup, seen: frozenset[str] = frozenset()) -> list[str] | None:
    """The words from ``task`` down to a step ``target`` through composed tasks, or None."""
    for step in task.steps:
        if step.word == target:
            return [task.word, target]
        inner = get(step.word)
        if inner is not None and inner.goal == SEQUENCE and step.word not in seen:
            below = _path_to(inner, target, get, seen | {task.word})
            if below is not None:
                return [task.word, *below]
    return None


def compose(word: str, steps: list[TaskStep], get: Lookup) -> TaskDefinition:
    """The composed task ``word`` made of ``steps``; ``TaskCompositionError`` says what to change."""
    if not steps:
        raise TaskCompositionError(f"Tell me the steps of {word}, for example \"{word} means put away the "
                                   "blocks and then stack the cups\".")
    for i, step in enumerate(steps, 1):
        if step.word == word:
            raise TaskCompositionError(f"{word} can't be a step of itself (step {i}); say its steps with "
                                       "tasks I already know.")
        known = get(step.word)
        if known is None:
            raise TaskCompositionError(f"I don't know how to {step.word} yet, so it can't be a step of {word}. "
                                       f"Teach me to {step.word} first (say \"{step.word} the blocks\" and "
                                       "show me), then tell me again.")
        if known.goal != SEQUENCE:
            continue
        if step.objects is not None or step.criterion is not None:
            raise TaskCompositionError(f"{step.word} is made of other tasks, each with its own objects; "
                                       f"say \"{step.word}\" alone as a step of {word}.")
        path = _path_to(known, word, get)
        if path is not None:
            raise TaskCompositionError(f"{word} can't contain itself: {word} contains "
                                       + " contains ".join(path) + f". Say the steps of {word} without it.")
    return TaskDefinition(word=word, goal=SEQUENCE, objects=ObjectFilter(), steps=tuple(steps))


def leaves(task: TaskDefinition, get: Lookup, seen: tuple[str, ...] = ()) -> list[TaskStep]:
    """The steps of ``task`` with composed steps expanded, in order (a hand-edited cycle is refused)."""
    if task.word in seen:
        raise TaskCompositionError(f"{task.word} contains itself ({' -> '.join([*seen, task.word])}); "
                                   f"tell me its steps again or forget {seen[0]}.")
    out: list[TaskStep] = []
    for step in task.steps:
        inner = get(step.word)
        if inner is not None and inner.goal == SEQUENCE:
            out += leaves(inner, get, (*seen, task.word))
        else:
            out.append(step)
    return out


@dataclass(frozen=True)
class StepReport:
    """How one step of a composed task went."""

    step: TaskStep
    ok: bool
    sentence: str              # the step's own outcome (goal check, refusal or failure)
    moves: int = 0


@dataclass
class SequenceResult:
    """How a composed task went: every step run (up to the failed one), in order."""

    ok: bool
    sentence: str
    reports: list[StepReport] = field(default_factory=list)
    total: int = 0             # leaf steps of the task
    failed: int | None = None  # 1-based number of the step that failed

    @property
    def moves(self) -> int:
        return sum(r.moves for r in self.reports)


def _clause(sentence: str) -> str:
    s = sentence.strip()
    if s.startswith("Done: "):
        s = s[len("Done: "):]
    if s.startswith("Nothing to do: "):
        s = "already done, " + s[len("Nothing to do: "):]
    s = s.rstrip(".")
    return s[:1].lower() + s[1:] if s and not s.startswith("I ") else s


def run_step(step: TaskStep, task: TaskDefinition, step_fn: StepFn, perceive_fn: PerceiveFn,
             settings: TasksConfig) -> StepReport:
    """Plan ``step`` (its objects and criterion) on a fresh perception and replay it."""
    facts = as_facts(perceive_fn(), settings)
    first = plan(task, facts, step.criterion, settings=settings, objects=step.objects)
    if first.impossible:
        return StepReport(step, False, first.sentence)
    if not first.moves:
        return StepReport(step, True, first.sentence or "It is already done.")
    result = execute(task, first, step_fn, perceive_fn, settings)
    return StepReport(step, result.ok, result.sentence, len(result.moves))


def run_sequence(task: TaskDefinition, get: Lookup, step_fn: StepFn, perceive_fn: PerceiveFn,
                 settings: TasksConfig | None = None) -> SequenceResult:
    """Run the steps of ``task`` in order, each re-planned on a fresh perception; stop at a failure."""
    s = settings or TasksConfig()
    steps = leaves(task, get)
    reports: list[StepReport] = []
    for i, step in enumerate(steps, 1):
        known = get(step.word)
        if known is None:
            report = StepReport(step, False, f"I no longer know how to {step.word}; teach it to me again.")
        else:
            report = run_step(step, known, step_fn, perceive_fn, s)
        reports.append(report)
        if not report.ok:
            return SequenceResult(False, _failure(task, steps, reports, i), reports, len(steps), i)
    done = " ".join(f"{i}. {r.step.describe()}: {_clause(r.sentence)}." for i, r in enumerate(reports, 1))
    return SequenceResult(True, f"Done, {task.word} in {len(steps)} steps: {done}", reports, len(steps))


def _failure(task: TaskDefinition, steps: list[TaskStep], reports: list[StepReport], i: int) -> str:
    bad = reports[-1]
    out = [f"I stopped {task.word} at step {i} of {len(steps)} ({bad.step.describe()}): {bad.sentence.rstrip('.')}."]
    for j, r in enumerate(reports[:-1], 1):
        out.append(f"Step {j} ({r.step.describe()}) is done: {_clause(r.sentence)}.")
    rest = steps[i:]
    if rest:
        out.append("Not started: " + ", ".join(s.describe() for s in rest) + ".")
    return " ".join(out)
