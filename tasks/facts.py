"""World facts: what the robot believes about the scene, derived from one ``Percept``.

Tasks reason over symbols (top attribute labels, ``in`` / ``on`` relations), not pixels. The
facts are built from perceived centroids, heights, widths and point clouds only, never from
the scene file, so the same goal check works on a real RGB-D frame. Each object is keyed by
``s<segment>``; keys are only valid inside the facts they come from (segments are renumbered
every frame), which is why replay re-plans on every fresh perception.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Iterable, Literal

import numpy as np

from perception.records import ATTRIBUTE_KINDS, Percept, PerceivedObject
from tasks.settings import TasksConfig
from skills.geometry import footprint as min_area_footprint
from tasks.sizes import with_sizes

RelationKind = Literal["in", "on"]
LocationKind = Literal["in", "on", "ground"]
FALLBACK_CONTAINER_NAMES = frozenset({"box", "bowl", "bucket"})


def container_names() -> frozenset[str]:
    """Names of open containers: the catalogue's container flag when present, else box/bowl/bucket."""
    try:
        from robot import catalogue  # type: ignore[attr-defined]
    except ImportError:
        return FALLBACK_CONTAINER_NAMES
    names = getattr(catalogue, "CONTAINERS", None) or getattr(catalogue, "CONTAINER_NAMES", None)
    if names:
        return frozenset(names)
    specs = getattr(catalogue, "NAMES", None) or getattr(catalogue, "CATALOGUE", None)
    if isinstance(specs, dict):
        found = {n for n, s in specs.items() if getattr(s, "container", False)}
        if found:
            return frozenset(found)
    return FALLBACK_CONTAINER_NAMES


@dataclass(frozen=True)
class ObjectFacts:
    """One perceived object as symbols plus the geometry the goal checks need."""

    key: str
    labels: dict[str, str]                  # kind -> most probable label
    confidence: dict[str, float]            # kind -> probability of that label
    position: tuple[float, float, float]    # centroid, world frame (m)
    height: float                           # top above the support plane (m)
    width: float                            # largest horizontal extent (m)
    volume: float                           # m^3
    bottom: float                           # lowest perceived point (m)
    footprint: tuple[float, float, float, float]   # x0, y0, x1, y1 of the points (m)
    container: bool = False
    scene_id: str | None = None             # true scene id: scoring and reports only
    probs: dict[str, dict[str, float]] = field(default_factory=dict)   # kind -> label -> p
    outline: tuple[float, float, float, float, float] | None = None  # containers: cx, cy, yaw, long, short (m, rad)
    recalled: bool = False                  # labels from the robot's memory of picking it (tasks.memory)
    views: int = 1                          # frames whose readings its labels average (tasks.tracking)

    def label(self, kind: str) -> str | None:
        return self.labels.get(kind)

    def p(self, kind: str, label: str) -> float:
        """p(label | object) for one attribute kind (1/0 from the top label if no distribution)."""
        dist = self.probs.get(kind)
        if dist:
            return float(dist.get(label, 0.0))
        return 1.0 if self.labels.get(kind) == label else 0.0

    def describe(self) -> str:
        """'the red block' (colour + name as perceived)."""
        parts = [self.labels.get("color"), self.labels.get("name") or "object"]
        return "the " + " ".join(p for p in parts if p)

    def xy(self) -> np.ndarray:
        return np.array(self.position[:2])

    def capacity(self, item_width: float, wall: float = 0.01, gap: float = 0.006) -> int:
        """Rough count of ``item_width`` objects that fit side by side on this container's floor."""
        x0, y0, x1, y1 = self.footprint
        pitch = item_width + gap
        return max(1, int((x1 - x0 - 2 * wall) // pitch) * int((y1 - y0 - 2 * wall) // pitch))


@dataclass(frozen=True)
class Relation:
    """``subject`` is in / on ``target`` (keys of the same facts)."""

    kind: RelationKind
    subject: str
    target: str


@dataclass(frozen=True)
class Location:
    """Where an object is: inside a container, on another object, or on the ground."""

    kind: LocationKind
    target: str | None = None


@dataclass
class WorldFacts:
    """Objects and perceived relations of one frame; ``percept`` keeps the source objects."""

    objects: dict[str, ObjectFacts]
    relations: tuple[Relation, ...] = ()
    percept: Percept | None = field(default=None, repr=False, compare=False)

    def get(self, key: str) -> ObjectFacts:
        return self.objects[key]

    def keys(self) -> list[str]:
        return list(self.objects)

    def containers(self) -> list[str]:
        return [k for k, o in self.objects.items() if o.container]

    def location(self, key: str) -> Location:
        """``in`` wins over ``on`` (a block on a block inside a box is in the box)."""
        inside = [r.target for r in self.relations if r.kind == "in" and r.subject == key]
        if inside:
            return Location("in", inside[0])
        below = [r.target for r in self.relations if r.kind == "on" and r.subject == key]
        if below:
            return Location("on", below[0])
        return Location("ground")

    def support(self, key: str) -> str | None:
        """The object ``key`` rests on directly, if any."""
        return next((r.target for r in self.relations if r.kind == "on" and r.subject == key), None)

    def above(self, key: str) -> list[str]:
        """Objects resting directly on ``key``."""
        return [r.subject for r in self.relations if r.kind == "on" and r.target == key]

    def inside(self, container: str) -> list[str]:
        return [r.subject for r in self.relations if r.kind == "in" and r.target == container]

    def holds(self, kind: LocationKind, subject: str, target: str | None) -> bool:
        if kind == "ground":
            return self.location(subject).kind == "ground"
        return Relation(kind, subject, target) in self.relations

    def perceived(self, key: str) -> PerceivedObject:
        """The perceived object behind ``key`` (what skills act on)."""
        if self.percept is None:
            raise KeyError(f"these facts were not built from a percept; no perceived object for {key}")
        segment = int(key[1:])
        for o in self.percept.objects:
            if o.segment == segment:
                return o
        raise KeyError(f"no perceived segment {segment} in this percept")

    def nearest(self, position: Iterable[float], labels: dict[str, str] | None = None,
                within: float = 0.08) -> str | None:
        """Key of the object closest (xy) to ``position`` whose labels agree, within ``within`` m."""
        target = np.asarray(list(position), dtype=float)[:2]
        best, best_d = None, within
        for k, o in self.objects.items():
            if labels and any(o.labels.get(kd) != v for kd, v in labels.items() if v is not None):
                continue
            d = float(np.linalg.norm(o.xy() - target))
            if d <= best_d:
                best, best_d = k, d
        return best


def object_key(obj: PerceivedObject) -> str:
    """The facts key of a perceived object (its segment in that frame)."""
    return f"s{obj.segment}"


def _top_labels(obj: PerceivedObject) -> tuple[dict[str, str], dict[str, float]]:
    labels: dict[str, str] = {}
    conf: dict[str, float] = {}
    for kind in ATTRIBUTE_KINDS:
        dist = obj.labels.get(kind) or {}
        if dist:
            label, p = max(dist.items(), key=lambda kv: (kv[1], kv[0]))
            labels[kind], conf[kind] = str(label), float(p)     # plain str: numpy labels do not serialise
    return labels, conf


def object_facts(obj: PerceivedObject, containers: frozenset[str] | None = None) -> ObjectFacts:
    """Symbols and geometry of one perceived object (no relations: those need the whole frame)."""
    containers = container_names() if containers is None else containers
    labels, conf = _top_labels(obj)
    c = np.asarray(obj.centroid, dtype=float)
    pts = np.asarray(obj.points, dtype=float).reshape(-1, 3) if obj.points is not None else np.empty((0, 3))
    if len(pts):
        x0, y0 = pts[:, 0].min(), pts[:, 1].min()
        x1, y1 = pts[:, 0].max(), pts[:, 1].max()
        bottom = float(pts[:, 2].min())
    else:
        half = obj.width / 2.0
        x0, y0, x1, y1 = c[0] - half, c[1] - half, c[0] + half, c[1] + half
        bottom = float(max(0.0, 2 * c[2] - obj.height))
    container = labels.get("name") in containers
    outline = None
    if container and len(pts) >= 5:       # a turned box's axis-aligned bounds reach past its corners
        fp = min_area_footprint(obj)
        outline = (float(fp.centre[0]), float(fp.centre[1]), float(fp.yaw), float(fp.length), float(fp.width))
    return ObjectFacts(
        key=object_key(obj), labels=labels, confidence=conf,
        position=(float(c[0]), float(c[1]), float(c[2])), height=float(obj.height),
        width=float(obj.width), volume=float(obj.volume), bottom=bottom,
        footprint=(float(x0), float(y0), float(x1), float(y1)),
        container=container, scene_id=obj.id,
        probs={str(k): {str(lab): float(v) for lab, v in d.items()} for k, d in obj.labels.items()},
        outline=outline)


def _over_footprint(x: float, y: float, c: ObjectFacts, margin: float) -> bool:
    """Is (x, y) over container ``c``: its oriented outline when known (a box turned 45 degrees
    has axis-aligned bounds reaching 3 cm past its walls, over a block standing beside it),
    else its axis-aligned footprint."""
    if c.outline is not None:
        cx, cy, yaw, long_, short = c.outline
        dx, dy = x - cx, y - cy
        u = dx * np.cos(yaw) + dy * np.sin(yaw)
        v = -dx * np.sin(yaw) + dy * np.cos(yaw)
        return abs(u) <= long_ / 2 + margin and abs(v) <= short / 2 + margin
    x0, y0, x1, y1 = c.footprint
    return x0 - margin <= x <= x1 + margin and y0 - margin <= y <= y1 + margin


def _inside(a: ObjectFacts, c: ObjectFacts, s: TasksConfig) -> bool:
    x, y, _ = a.position
    # centre over the footprint, and its lowest point below the rim; or its top hardly above the rim:
    # an object as tall as the box's inside (a 6 cm cup on a 1 cm floor) shows no point below the
    # rim, while one resting on the rim has its whole height above it
    return (_over_footprint(x, y, c, s.in_margin)
            and (a.bottom < c.height or a.height <= c.height + s.on_tolerance))


def _on(a: ObjectFacts, b: ObjectFacts, s: TasksConfig) -> bool:
    reach = s.on_overlap * max(a.width, b.width)
    close = float(np.linalg.norm(a.xy() - b.xy())) <= reach
    return close and a.height > b.height + s.on_tolerance / 2 and a.bottom >= b.height - 2 * s.on_tolerance


def relations(objects: dict[str, ObjectFacts], settings: TasksConfig) -> tuple[Relation, ...]:
    """Perceived ``in(a, container)`` and direct ``on(a, b)`` relations."""
    out: list[Relation] = []
    items = list(objects.values())
    for a in items:
        if a.container:
            continue
        homes = [c for c in items if c.container and c.key != a.key and _inside(a, c, settings)]
        if homes:
            home = min(homes, key=lambda c: float(np.linalg.norm(a.xy() - c.xy())))
            out.append(Relation("in", a.key, home.key))
        supports = [b for b in items if not b.container and b.key != a.key and _on(a, b, settings)]
        if supports:
            top = max(supports, key=lambda b: b.height)
            out.append(Relation("on", a.key, top.key))
    return tuple(out)


def facts_from_objects(objects: Iterable[ObjectFacts], settings: TasksConfig | None = None) -> WorldFacts:
    """Facts from already-symbolic objects (relations recomputed)."""
    s = settings or TasksConfig()
    objs = {o.key: o for o in objects}
    return WorldFacts(objs, relations(objs, s))


def facts_from_percept(percept: Percept, settings: TasksConfig | None = None) -> WorldFacts:
    """Symbols and relations of every perceived object of one frame (with size classes, ``tasks.sizes``)."""
    s = settings or TasksConfig()
    names = container_names()
    objs = with_sizes({object_key(o): object_facts(o, names) for o in percept.objects})
    return WorldFacts(objs, relations(objs, s), percept)


def as_facts(value: Percept | WorldFacts, settings: TasksConfig | None = None) -> WorldFacts:
    return value if isinstance(value, WorldFacts) else facts_from_percept(value, settings)
