"""The goal-kind interface and the records inference, planning and verification exchange."""
from __future__ import annotations

from abc import ABC, abstractmethod
from dataclasses import dataclass, field, replace
from typing import Iterable, Literal

import numpy as np

from tasks.settings import TasksConfig
from tasks.definition import ObjectFilter, TaskDefinition
from tasks.facts import Location, ObjectFacts, WorldFacts, relations
from tasks.memory import Placement, container_near, is_remembered, remember


@dataclass(frozen=True)
class StepEvidence:
    """One taught step: ``moved`` was put ``relation`` ``destination`` (facts before the step)."""

    verb: str
    relation: Literal["in", "on", "ground"] | None
    moved: ObjectFacts | None
    destination: ObjectFacts | None


@dataclass(frozen=True)
class Evidence:
    """Everything inference may use: the task word, the quantifier, the steps, the final state."""

    word: str
    objects: ObjectFilter
    criterion: str | None
    steps: tuple[StepEvidence, ...]
    final: WorldFacts

    def quantified(self, min_probability: float | None = None) -> list[str]:
        return [k for k, o in self.final.objects.items() if self.objects.matches(o, min_probability)]

    def relations_used(self) -> set[str]:
        return {s.relation for s in self.steps if s.relation is not None}

    def placements(self) -> list[Placement]:
        """The taught puts in / on of objects meeting the quantifier's attribute constraints (the
        teacher's moved objects are trusted to be of the named kind: the grounding said so)."""
        return placements_of(self.steps, self.objects)

    def contents(self, settings: TasksConfig) -> dict[str, list[dict[str, str]]]:
        """Final container key -> labels of the quantified objects it holds: those perceived
        inside at the end, plus taught placements the final frame does not show (an object
        hidden in or merged with its container; see ``tasks.memory``)."""
        def member(o: ObjectFacts) -> bool:
            return self.objects.matches(o, settings.member_probability)

        final = remember(self.final, self.placements(), settings, member, self.objects.name)
        out: dict[str, list[dict[str, str]]] = {}
        for k, o in final.objects.items():
            loc = final.location(k)
            if loc.kind == "in" and (is_remembered(k) or member(o)):
                out.setdefault(loc.target, []).append(o.labels)
        return out

    def container_views(self, settings: TasksConfig) -> dict[str, ObjectFacts]:
        """Final container key -> the container as perceived when the teacher named it (its labels
        are cleaner than the final frame's, where it may be merged with what it holds)."""
        views: dict[str, ObjectFacts] = {}
        for s in self.steps:
            if s.relation == "in" and s.destination is not None:
                c = container_near(self.final, s.destination, settings.keep_within)
                if c is not None:
                    views[c] = s.destination
        return views


def placements_of(steps: Iterable[StepEvidence], objects: ObjectFilter) -> list[Placement]:
    attrs = ObjectFilter(None, objects.attributes)
    return [Placement(s.moved, s.destination, s.relation) for s in steps
            if s.relation in ("in", "on") and s.moved is not None and s.destination is not None
            and attrs.matches(s.moved)]


@dataclass(frozen=True)
class Inference:
    """The outcome of closing a teaching episode: a task (or None) and what to tell the teacher."""

    task: TaskDefinition | None
    sentence: str
    ties: tuple[str, ...] = ()


@dataclass(frozen=True)
class Binding:
    """A role bound in one frame (a group's container, the collect container, the tower base).

    Kept across re-perception by position so a replay does not change its mind mid-way.
    """

    role: str
    position: tuple[float, float, float]
    labels: dict[str, str] = field(default_factory=dict)
    width: float = 0.0

    def find(self, facts: WorldFacts, within: float) -> str | None:
        """The same object in ``facts``: same name nearby, else (a container merged with its
        contents and misread) whatever about as wide stands there."""
        same = facts.nearest(self.position, {k: v for k, v in self.labels.items() if k == "name"}, within)
        if same is not None or self.width <= 0:
            return same
        xy = np.asarray(self.position[:2])
        pool = [k for k, o in facts.objects.items() if o.width >= 0.7 * self.width
                and float(np.linalg.norm(o.xy() - xy)) <= within]
        return min(pool, default=None, key=lambda k: float(np.linalg.norm(facts.get(k).xy() - xy)))


@dataclass(frozen=True)
class Targets:
    """Where each quantified object must end up, in one frame's keys; or why that is impossible."""

    placements: dict[str, Location]
    sentence: str
    bindings: tuple[Binding, ...] = ()
    rank: dict[str, int] = field(default_factory=dict)   # preferred order (lower first)
    impossible: bool = False
    facts: WorldFacts | None = field(default=None, compare=False)   # the facts as the goal read them
    readings: dict[str, dict[str, str]] = field(default_factory=dict)   # labels it grouped objects by

    @staticmethod
    def refuse(sentence: str) -> "Targets":
        return Targets({}, sentence, impossible=True)


@dataclass(frozen=True)
class GoalCheck:
    """Does the goal hold in these facts? ``violations`` says what does not."""

    ok: bool
    sentence: str
    violations: tuple[str, ...] = ()


def binding_of(role: str, obj: ObjectFacts) -> Binding:
    return Binding(role, obj.position, dict(obj.labels), obj.width if obj.container else 0.0)


def bound_containers(facts: WorldFacts, keep: tuple[Binding, ...],
                     settings: TasksConfig) -> tuple[WorldFacts, list[str]]:
    """Perceived containers plus containers bound earlier in this replay, re-found by position.

    A re-found container that now reads as something else (merged with its contents) is
    flagged a container again and the relations recomputed, so what it holds counts as in it.
    """
    found = list(facts.containers())
    extra = []
    for b in keep:
        if b.width > 0:
            k = b.find(facts, settings.keep_within)
            if k is not None and k not in found:
                found.append(k)
                extra.append(k)
    if not extra:
        return facts, found
    objs = {k: replace(o, container=True) if k in extra else o for k, o in facts.objects.items()}
    return WorldFacts(objs, relations(objs, settings), facts.percept), found


def xy_distance(a: ObjectFacts, b: ObjectFacts) -> float:
    return float(np.linalg.norm(a.xy() - b.xy()))


def criterion_attribute(task: TaskDefinition, criterion: str | None) -> str | None:
    return criterion or task.group_by


class GoalKind(ABC):
    """One kind of goal state (an extension point: register new kinds in ``GOAL_KINDS``)."""

    name: str

    @abstractmethod
    def infer(self, evidence: Evidence, settings: TasksConfig) -> Inference | None:
        """A task explaining the teaching, a refusal sentence, or None if this kind does not apply."""

    @abstractmethod
    def targets(self, task: TaskDefinition, facts: WorldFacts, criterion: str | None,
                keep: tuple[Binding, ...], settings: TasksConfig, container: str | None = None) -> Targets:
        """Ground the task in ``facts``: the placement every quantified object must reach.

        ``keep``: bindings of an earlier frame of the same replay; ``container``: a container key
        the caller bound to the task's container role ("put away the blocks in the bucket").
        """

    @abstractmethod
    def verify(self, task: TaskDefinition, facts: WorldFacts, criterion: str | None,
               settings: TasksConfig) -> GoalCheck:
        """Whether the goal holds in re-perceived facts."""

    @abstractmethod
    def describe(self, task: TaskDefinition) -> str:
        """The task read back in one sentence."""
