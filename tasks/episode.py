"""Teaching episodes: an unknown task word opens one; each executed instruction is recorded.

The dialog manager opens ``TeachingEpisode("sort", ObjectFilter("block"))`` on "Sort the blocks."
(after replying "What do you mean by this sort?"), calls ``record`` after every instruction it
executed with the perception before and after, then ``close()`` ("Now you achieve the sort
action") to infer a goal definition, or ``cancel()`` ("forget it") to learn nothing.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

from perception.records import Percept, PerceivedObject
from tasks.settings import TasksConfig
from tasks.definition import ObjectFilter
from tasks.facts import ObjectFacts, WorldFacts, as_facts, object_facts, object_key
from tasks.goals import Evidence, Inference, StepEvidence, infer
from tasks.goals.base import placements_of
from tasks.memory import relabel

EpisodeState = Literal["open", "closed", "cancelled"]


@dataclass(frozen=True)
class TaughtStep:
    """One executed instruction as plain data, with the world before and after it.

    ``relation``: "in" (into a container), "on" (onto an object), "ground", or None for a
    pick-up alone; ``moved`` / ``destination`` are keys of ``before``.
    """

    verb: str
    moved: str | None
    relation: Literal["in", "on", "ground"] | None
    destination: str | None
    before: WorldFacts
    after: WorldFacts
    moved_facts: ObjectFacts | None = None        # the moved object as perceived when grounded
    destination_facts: ObjectFacts | None = None

    def evidence(self) -> StepEvidence:
        """The step for inference; "on" an open container counts as "in" it ("put it on the box")."""
        get = self.before.objects.get
        dest = self.destination_facts or (get(self.destination) if self.destination else None)
        moved = self.moved_facts or (get(self.moved) if self.moved else None)
        relation = "in" if self.relation == "on" and dest is not None and dest.container else self.relation
        return StepEvidence(self.verb, relation, moved, dest)


def _key(obj: str | PerceivedObject | None) -> str | None:
    if obj is None or isinstance(obj, str):
        return obj
    return object_key(obj)


def _facts_of(obj: str | PerceivedObject | None) -> ObjectFacts | None:
    """A perceived object's own facts (valid whatever frame ``before`` is); None for a key."""
    return object_facts(obj) if isinstance(obj, PerceivedObject) else None


class TeachingEpisode:
    """Records the steps of one teaching; ``close`` infers the task, ``cancel`` drops it."""

    def __init__(self, task: str, objects: ObjectFilter, criterion: str | None = None,
                 settings: TasksConfig | None = None) -> None:
        self.task = task
        self.objects = objects
        self.criterion = criterion
        self.settings = settings or TasksConfig()
        self.steps: list[TaughtStep] = []
        self.state: EpisodeState = "open"
        self.result: Inference | None = None

    def _require_open(self) -> None:
        if self.state != "open":
            raise RuntimeError(f"the teaching of '{self.task}' is already {self.state}")

    def record(self, verb: str, moved: str | PerceivedObject | None,
               relation: Literal["in", "on", "ground"] | None,
               destination: str | PerceivedObject | None,
               before: Percept | WorldFacts, after: Percept | WorldFacts) -> TaughtStep:
        """Add one executed instruction (objects as keys of ``before`` or perceived objects)."""
        self._require_open()
        if relation not in ("in", "on", "ground", None):
            raise ValueError(f"relation must be in, on, ground or None, got {relation!r}")
        step = TaughtStep(verb, _key(moved), relation, _key(destination),
                          as_facts(before, self.settings), as_facts(after, self.settings),
                          _facts_of(moved), _facts_of(destination))
        self.steps.append(step)
        return step

    def evidence(self, final: Percept | WorldFacts | None = None) -> Evidence:
        last = as_facts(final, self.settings) if final is not None else (
            self.steps[-1].after if self.steps else WorldFacts({}))
        steps = tuple(step.evidence() for step in self.steps)
        cfg = self.settings

        def member(o: ObjectFacts) -> bool:
            return self.objects.matches(o, cfg.member_probability)

        last = relabel(last, placements_of(steps, self.objects), cfg, member, self.objects.name)   # tasks.memory
        return Evidence(self.task, self.objects, self.criterion, steps, last)

    def close(self, final: Percept | WorldFacts | None = None) -> Inference:
        """Infer the goal definition from the steps and the final state (default: after the last step)."""
        self._require_open()
        self.result = infer(self.evidence(final), self.settings)
        self.state = "closed"
        return self.result

    def cancel(self) -> str:
        """Abandon the teaching; nothing is learned."""
        self._require_open()
        self.state = "cancelled"
        self.steps.clear()
        return f"OK, I forgot what you showed me about {self.task}."
