"""What the robot remembers putting where, for judgements the camera cannot make alone.

A block seen from the side in a tower, or partly hidden by a box's walls, is read less well than
one standing free (the classifiers learn from free-standing views), and two same-coloured blocks
side by side in a box are one segment to the camera (the 5 cm clustering tolerance is wider than
the room a box leaves between them). So after the robot (or the teacher through it) put objects
somewhere, the frame under-reports or misreads them. Two remedies:

- ``relabel``: an object perceived where something was put (resting on the object it was put
  on, or inside the container it was put in, same colour, not one that was there before) keeps
  the labels the placed object had when it was picked, even when it is still read as a member:
  a cylinder seen on another block in a box reads as a cuboid, and the re-plan would move it
  again. Where the plan grouped it by another value than it read (a lone misread merged into
  a group), it keeps that value: that is the box it went to. Such objects are marked
  ``recalled`` (a sort never merges their value away as a lone misread).
- ``remember``: besides, each put into a container the frame does not account for adds a
  remembered object there (key ``m0``, ``m1`` ...; for checks only, never for skills).

Objects perceived elsewhere are never overridden.
"""
from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Callable, Iterable, Literal

import numpy as np

from tasks.settings import TasksConfig
from tasks.facts import ObjectFacts, Relation, WorldFacts, relations

TWIN_KINDS = ("color", "shape")     # a perceived content "is" a placed object when these agree


@dataclass(frozen=True)
class Placement:
    """One put: the object and where it went (a container, or the object it was stacked on), as
    perceived before the move."""

    moved: ObjectFacts
    dest: ObjectFacts
    relation: Literal["in", "on"] = "in"
    before: tuple[ObjectFacts, ...] = ()     # what was already in the container then (not this put)
    reading: dict[str, str] = field(default_factory=dict)   # labels the plan grouped it by (Targets.readings)


Member = Callable[[ObjectFacts], bool]


def _named(src: ObjectFacts, name: str | None) -> tuple[dict[str, str], dict[str, dict[str, float]]]:
    """``src``'s labels and distributions, with the task's noun as its name if given."""
    if name is None:
        return dict(src.labels), dict(src.probs)
    return {**src.labels, "name": name}, {**src.probs, "name": {name: 1.0}}


def as_planned(obj: ObjectFacts, reading: dict[str, str]) -> ObjectFacts:
    """``obj`` with the labels the plan grouped it by: a cylinder read "cuboid" 0.57 that the plan
    took for a cylinder (its group's value) went into the cylinders' box, and recalling its raw
    reading afterwards would send it on to a cuboids' box."""
    if all(obj.labels.get(k) == v for k, v in reading.items()):
        return obj
    confidence = {**obj.confidence, **{k: float(obj.probs.get(k, {}).get(v, 0.0)) for k, v in reading.items()}}
    return replace(obj, labels={**obj.labels, **reading}, confidence=confidence)


def _take_labels(target: ObjectFacts, src: ObjectFacts, name: str | None) -> ObjectFacts:
    labels, probs = _named(src, name)
    return replace(target, labels=labels, probs=probs, confidence=dict(src.confidence), container=False,
                   recalled=True)


def _stand_in(facts: WorldFacts, obj: ObjectFacts, within: float) -> str | None:
    """The non-container object of ``facts`` standing where ``obj`` stood: within ``within`` (xy),
    the one whose top is nearest ``obj``'s (in a tower all levels share one xy)."""
    pool = [k for k, o in facts.objects.items() if not o.container
            and float(np.linalg.norm(o.xy() - obj.xy())) <= within]
    return min(pool, default=None, key=lambda k: abs(facts.get(k).height - obj.height))


PREVIOUS_WITHIN = 0.02    # m: a content this near where a same-coloured one stood before the put is that one


def _was_there(obj: ObjectFacts, before: tuple[ObjectFacts, ...]) -> bool:
    return any(b.labels.get("color") == obj.labels.get("color")
               and float(np.linalg.norm(b.xy() - obj.xy())) <= PREVIOUS_WITHIN for b in before)


def relabel(facts: WorldFacts, placements: Iterable[Placement], settings: TasksConfig,
            member: Member, name: str | None = None) -> WorldFacts:
    """Objects perceived where the robot put something take the placed object's labels from when
    it was picked (and a stacked-on object its own, from when it was the destination); members
    only when their colour agrees, non-members first; each perceived object stands for one put."""
    objects = dict(facts.objects)
    claimed: set[str] = set()
    changed = False

    def claim(key: str | None, src: ObjectFacts, reading: dict[str, str] | None = None) -> None:
        """``key`` is the object ``src`` became: a member only if the colour agrees (as read, not
        as the plan grouped it); it takes ``src``'s labels and the plan's ``reading``."""
        nonlocal changed
        if key is None or key in claimed:
            return
        seen = objects[key]
        if member(seen) and seen.labels.get("color") != src.labels.get("color"):
            return
        claimed.add(key)
        new = as_planned(_take_labels(seen, src, name), reading or {})
        if new.labels != seen.labels or new.container != seen.container:
            objects[key] = new
            changed = True

    for p in placements:
        if p.relation == "on":
            base = _stand_in(facts, p.dest, settings.keep_within)
            if base is None:
                continue
            claim(base, p.dest)
            tops = facts.above(base)
            claim(tops[0] if tops else None, p.moved)
        else:
            c = container_near(facts, p.dest, settings.keep_within)
            same = [k for k in (facts.inside(c) if c else []) if k not in claimed
                    and facts.get(k).labels.get("color") == p.moved.labels.get("color")
                    and not _was_there(facts.get(k), p.before)]
            same.sort(key=lambda k: member(facts.get(k)))          # non-members first (stable)
            claim(same[0] if same else None, p.moved, p.reading)
    if not changed:
        return facts
    return WorldFacts(objects, relations(objects, settings), facts.percept)


def container_near(facts: WorldFacts, obj: ObjectFacts, within: float) -> str | None:
    """The object of ``facts`` standing where container ``obj`` stood: a container, or anything
    about as wide (a box merged with its contents may be misread as another kind of object).
    A container in reach wins over a nearer wide object: contents merged into one wide segment
    (two same-coloured blocks side by side) can sit nearer the box's old centre than the box."""
    def dist(k: str) -> float:
        return float(np.linalg.norm(facts.get(k).xy() - obj.xy()))

    for pool in ([k for k, o in facts.objects.items() if o.container],
                 [k for k, o in facts.objects.items() if o.width >= 0.7 * obj.width]):
        best = min((k for k in pool if dist(k) <= within), default=None, key=dist)
        if best is not None:
            return best
    return None


def _unaccounted(placed: list[ObjectFacts], seen: list[ObjectFacts]) -> list[ObjectFacts]:
    """Placed objects without a perceived twin inside, at most as many as the frame is short of."""
    pool = list(seen)
    unmatched = []
    for p in placed:
        twin = next((s for s in pool if all(s.labels.get(k) == p.labels.get(k) for k in TWIN_KINDS)), None)
        if twin is None:
            unmatched.append(p)
        else:
            pool.remove(twin)
    return unmatched[:max(0, len(placed) - len(seen))]


def remember(facts: WorldFacts, placements: Iterable[Placement], settings: TasksConfig,
             member: Member, name: str | None = None) -> WorldFacts:
    """``relabel``, then a remembered object (key ``m0``, ``m1`` ...) in its container for every
    put into a container the frame does not show. ``member`` tells which perceived objects count
    as placed ones; ``name`` (the task's noun) is given to relabelled and remembered objects,
    which were members when they were moved."""
    placements = list(placements)
    facts = relabel(facts, placements, settings, member, name)
    by_container: dict[str, list[ObjectFacts]] = {}
    for p in placements:
        c = container_near(facts, p.dest, settings.keep_within) if p.relation == "in" else None
        if c is not None:
            by_container.setdefault(c, []).append(as_planned(p.moved, p.reading))   # as relabel left it
    objects = dict(facts.objects)
    extra: list[Relation] = []
    for c, placed in by_container.items():
        seen = [facts.get(k) for k in facts.inside(c) if member(facts.get(k))]
        for obj in _unaccounted(placed, seen):
            key = f"m{len(extra)}"
            labels, probs = _named(obj, name)
            home = facts.get(c)
            objects[key] = replace(obj, key=key, labels=labels, probs=probs, position=home.position,
                                   footprint=home.footprint, container=False)
            extra.append(Relation("in", key, c))
    if not extra:
        return facts
    return WorldFacts(objects, facts.relations + tuple(extra), facts.percept)


def is_remembered(key: str) -> bool:
    """Keys ``remember`` made up (no perceived segment behind them)."""
    return key.startswith("m")
