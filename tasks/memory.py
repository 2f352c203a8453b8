"""What the robot remembers putting into containers, for checks the camera cannot make alone.

Objects inside a box are partly hidden by its walls, and two same-coloured blocks side by side
in it are one segment to the camera (the 5 cm clustering tolerance is wider than the room a box
leaves between them), so the final frame of a teaching episode or a replay under-reports what a
container holds. ``remember`` adds back each placement the frame does not account for: a put
into a container that is still seen, unless an object perceived inside it already matches the
placed one by colour and shape. Objects perceived outside any container are never overridden.
"""
from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Callable, Iterable

import numpy as np

from robot.config import TasksConfig
from tasks.facts import ObjectFacts, Relation, WorldFacts

TWIN_KINDS = ("color", "shape")     # a perceived content "is" a placed object when these agree


@dataclass(frozen=True)
class Placement:
    """One put-into-container move: the object and the container as perceived before it."""

    moved: ObjectFacts
    container: ObjectFacts


def container_near(facts: WorldFacts, obj: ObjectFacts, within: float) -> str | None:
    """The object of ``facts`` standing where container ``obj`` stood: a container, or anything
    about as wide (a box merged with its contents may be misread as another kind of object)."""
    pool = [k for k, o in facts.objects.items() if o.container or o.width >= 0.7 * obj.width]
    best = min(pool, default=None, key=lambda c: float(np.linalg.norm(facts.get(c).xy() - obj.xy())))
    if best is None or float(np.linalg.norm(facts.get(best).xy() - obj.xy())) > within:
        return None
    return best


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
             member: Callable[[ObjectFacts], bool], name: str | None = None) -> WorldFacts:
    """``facts`` plus a remembered object (key ``m0``, ``m1`` ...) in its container for every
    placement the frame does not show. ``member`` tells which perceived objects inside count as
    placed ones; ``name`` (the task's noun) is given to the remembered objects, which were
    chosen as members when they were moved."""
    by_container: dict[str, list[ObjectFacts]] = {}
    for p in placements:
        c = container_near(facts, p.container, settings.keep_within)
        if c is not None:
            by_container.setdefault(c, []).append(p.moved)
    objects = dict(facts.objects)
    extra: list[Relation] = []
    for c, placed in by_container.items():
        seen = [facts.get(k) for k in facts.inside(c) if member(facts.get(k))]
        for obj in _unaccounted(placed, seen):
            key = f"m{len(extra)}"
            labels = dict(obj.labels) if name is None else {**obj.labels, "name": name}
            probs = dict(obj.probs) if name is None else {**obj.probs, "name": {name: 1.0}}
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
