"""Labels of objects that stayed where they were, averaged over the frames that saw them.

During a replay the scene is perceived after every move, and a block nobody touched is read
afresh each time: a cube that gave "cuboid" 0.54 in two frames may give "arch" 0.54 in the third
(the Kinect's noise differs per capture), and the re-plan then sends it to another container.
``track`` pairs each object of the new frame with the same-coloured object of the previous one
standing where it stands (same footprint centre and top, within ``tasks.track_within``) and
gives it the mean of their label distributions, weighted by the frames behind each. Objects
that moved, or are new, keep their fresh reading, and so does one whose cover changed: a block
read under another (its faces half hidden, a cube once read "cylinder" 0.99 three times) is read
afresh once that one is taken off.
"""
from __future__ import annotations

from dataclasses import replace

import numpy as np

from tasks.settings import TasksConfig
from tasks.facts import ObjectFacts, WorldFacts, container_names, relations
from tasks.memory import is_remembered

TOP_WITHIN = 0.01     # m: the object's top has not moved either (nothing was stacked on or taken off)


def _same_spot(a: ObjectFacts, b: ObjectFacts, within: float) -> bool:
    return (a.labels.get("color") == b.labels.get("color")
            and float(np.linalg.norm(a.xy() - b.xy())) <= within and abs(a.height - b.height) <= TOP_WITHIN)


def _covers(facts: WorldFacts) -> dict[str, frozenset[str]]:
    """Per key, the colours of what stands on it: the same cover in two frames keys match by colour."""
    out: dict[str, set[str]] = {}
    for r in facts.relations:
        if r.kind == "on" and r.subject in facts.objects:
            out.setdefault(r.target, set()).add(str(facts.objects[r.subject].labels.get("color")))
    return {k: frozenset(v) for k, v in out.items()}


def _mean(new: ObjectFacts, old: ObjectFacts, containers: frozenset[str]) -> ObjectFacts:
    """``new`` with the label distributions of both readings averaged (``old`` weighs its views)."""
    n = old.views
    probs: dict[str, dict[str, float]] = {}
    for kind in set(new.probs) | set(old.probs):
        a, b = new.probs.get(kind, {}), old.probs.get(kind, {})
        probs[kind] = {lab: (a.get(lab, 0.0) + n * b.get(lab, 0.0)) / (n + 1) for lab in set(a) | set(b)}
    labels = {k: max(d, key=d.get) for k, d in probs.items() if d}
    confidence = {k: float(probs[k][labels[k]]) for k in labels}
    return replace(new, labels=labels, probs=probs, confidence=confidence, views=n + 1,
                   container=labels.get("name") in containers)


def track(new: WorldFacts, previous: WorldFacts | None, settings: TasksConfig) -> WorldFacts:
    """``new`` with every object that stood still since ``previous`` labelled by the mean of its
    readings; ``new`` itself when tracking is off or nothing matched."""
    if previous is None or settings.track_within <= 0:
        return new
    containers = container_names()
    objects = dict(new.objects)
    free = dict(previous.objects)
    changed = False
    was, now = _covers(previous), _covers(new)
    bare = frozenset()
    for key, obj in new.objects.items():
        match = next((k for k, o in free.items()
                      if not is_remembered(k) and _same_spot(obj, o, settings.track_within)
                      and was.get(k, bare) == now.get(key, bare)), None)
        if match is None:
            continue
        objects[key] = _mean(obj, free.pop(match), containers)
        changed = True
    if not changed:
        return new
    return WorldFacts(objects, relations(objects, settings), new.percept)
