"""Naming objects in replies: a description that picks the object out in this scene.

``refer(obj, percept)`` -> "the red block on the left", "the biggest red block", "the cup in
the brown box", with "probably" when perception is unsure of the name ("the white object,
probably a mug"). ``where(obj, percept)`` -> "in the brown box" / "on the green block" / "to
the left of the bowl, on the left side of the table": landmarks first, metres never alone.
"""
from __future__ import annotations

import functools

import numpy as np

from assistant.grounding.describe import describe_candidates
from perception.records import PerceivedObject, Percept
from perception.relations import improved_binary, ObjectMetrics
from perception.spatial import Geometry, inside, on_top
from perception.settings import RelationsConfig

SURE = 0.6            # a top label this likely is said plainly; below it, "probably"
HOLDS = 0.5           # a support / containment likelihood above this is a fact for replies
_DIRECTIONS = {"left": "to the left of", "right": "to the right of", "in_front_of": "in front of",
               "behind": "behind"}


def top(obj: PerceivedObject, kind: str) -> tuple[str | None, float]:
    dist = obj.labels.get(kind) or {}
    if not dist:
        return None, 0.0
    label, p = max(dist.items(), key=lambda kv: kv[1])
    return label, float(p)


def short_name(obj: PerceivedObject) -> str:
    """"red block" (colour when sure, name when sure, else "object")."""
    color, pc = top(obj, "color")
    name, pn = top(obj, "name")
    words = ([color] if color and pc >= 0.5 else []) + [name if name and pn >= SURE else "object"]
    return " ".join(words)


def hedge(obj: PerceivedObject) -> str:
    """", probably a mug" when the name is unsure but has a favourite; "" when sure."""
    name, p = top(obj, "name")
    if name is None or p >= SURE:
        return ""
    article = "an" if name[0] in "aeiou" else "a"
    return f", probably {article} {name}" if p >= 0.3 else f" (I am not sure what it is; maybe {article} {name})"


class Layout:
    """Support, containment and directions of one percept, computed once for all replies."""

    def __init__(self, percept: Percept, config: RelationsConfig | None = None) -> None:
        self.objects = list(percept.objects)
        self.percept = percept
        self.config = config or RelationsConfig()
        self.index = {o.segment: i for i, o in enumerate(self.objects)}
        self.metrics = ObjectMetrics.of(self.objects)
        self.geometry = Geometry.of(self.objects)
        self.on, self.inside = on_top(self.metrics, self.geometry), inside(self.metrics, self.geometry)
        self.xy = np.stack([self.metrics.x, self.metrics.y], axis=1)

    @functools.cached_property
    def binary(self) -> dict[str, np.ndarray]:
        """The improved direction relations (only "where" replies need them)."""
        return improved_binary(self.metrics, self.config)

    def _i(self, obj: PerceivedObject) -> int:
        return self.index[obj.segment]

    def container_of(self, obj: PerceivedObject) -> PerceivedObject | None:
        row = self.inside[self._i(obj)]
        j = int(np.argmax(row)) if row.size else -1
        return self.objects[j] if j >= 0 and row[j] > HOLDS else None

    def support_of(self, obj: PerceivedObject) -> PerceivedObject | None:
        row = self.on[self._i(obj)]
        j = int(np.argmax(row)) if row.size else -1
        return self.objects[j] if j >= 0 and row[j] > HOLDS else None

    def contents(self, obj: PerceivedObject) -> list[PerceivedObject]:
        col = self.inside[:, self._i(obj)]
        return [self.objects[i] for i in np.argsort(-col) if col[i] > HOLDS]

    def on_it(self, obj: PerceivedObject) -> list[PerceivedObject]:
        col = self.on[:, self._i(obj)]
        return [self.objects[i] for i in np.argsort(-col) if col[i] > HOLDS]

    def loose(self, obj: PerceivedObject) -> bool:
        return self.container_of(obj) is None and self.support_of(obj) is None

    def refer(self, obj: PerceivedObject, depth: int = 0, known_box: PerceivedObject | None = None) -> str:
        """The shortest description of ``obj`` that no other object here also fits (``known_box``:
        the reply already says it is in that container, so that does not tell it apart)."""
        name = short_name(obj)
        alike = [o for o in self.objects if o.segment != obj.segment and short_name(o) == name]
        phrase = f"the {name}"
        if alike and depth == 0:
            box = self.container_of(obj)
            if box is not None and box is not known_box and not any(self.container_of(o) is box for o in alike):
                return f"{phrase} in {self.refer(box, depth + 1)}"
            group = alike + [obj]
            said = describe_candidates(group, self.percept, None)[-1]
            phrase = _merge(said, name)
        return phrase + hedge(obj) if depth == 0 else phrase

    def where(self, obj: PerceivedObject) -> tuple[str, PerceivedObject | None]:
        """Where ``obj`` is, relative to a landmark, and that landmark."""
        box = self.container_of(obj)
        if box is not None:
            return f"in {self.refer(box, 1)}", box
        under = self.support_of(obj)
        if under is not None:
            return f"on {self.refer(under, 1)}", under
        i = self._i(obj)
        others = [j for j, o in enumerate(self.objects) if j != i and self.loose(o)]
        region = table_region(obj)
        if not others:
            return region, None
        d = np.linalg.norm(self.xy[others] - self.xy[i], axis=1)
        j = others[int(np.argmin(d))]
        rel = max(_DIRECTIONS, key=lambda r: self.binary[r][i, j])
        if self.binary[rel][i, j] < 0.05:
            return f"next to {self.refer(self.objects[j], 1)}, {region}", self.objects[j]
        return f"{_DIRECTIONS[rel]} {self.refer(self.objects[j], 1)}, {region}", self.objects[j]


def _merge(said: str, name: str) -> str:
    """describe_candidates' "the one on the left" / "the biggest one" / "the second one from the
    left" with the name put in ("the red block on the left", "the biggest red block")."""
    if said.startswith("the one "):
        return f"the {name} {said[len('the one '):]}"
    if said.startswith("the ") and said.endswith(" one"):
        return f"the {said[len('the '):-len(' one')]} {name}"
    if said.startswith("the ") and " one " in said:
        first, rest = said[len("the "):].split(" one ", 1)
        return f"the {first} {name} {rest}"
    return said if said.startswith("the ") else f"the {name}"


def table_region(obj: PerceivedObject) -> str:
    """"on the left side of the table, near me" in the robot's frame."""
    x, y = (float(v) for v in obj.centroid[:2])
    side = "on my left" if x < -0.08 else "on my right" if x > 0.08 else "in the middle"
    depth = "near me" if y < 0.62 else "at the back" if y > 0.78 else ""
    return f"{side}{', ' + depth if depth else ''}"


def listing(phrases: list[str]) -> str:
    """"a, b and c"."""
    if not phrases:
        return "nothing"
    if len(phrases) == 1:
        return phrases[0]
    return ", ".join(phrases[:-1]) + " and " + phrases[-1]
