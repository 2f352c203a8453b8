"""The benchmark's own truth semantics over the true scene: what a description really picks out.

Independent of the robot's relations and grounding: these are crisp, human-style readings with
clear margins, used to write instructions (each must pick out its target uniquely) and to check
them again on the settled simulator state.

- attribute cues: the object's catalogue label is inside the word's coverage (bench.words);
- group relation ("leftmost"): applied to the objects matching the node's attribute cues, the
  target's coordinate beats every other one's by ``group_margin`` (x right, y ahead);
- two orthogonal group relations ("the leftmost and foremost"): nobody else is more than
  ``pair_slack`` beyond the target on either axis, and each one is beaten by ``group_margin``
  on at least one of them;
- size relations ("biggest", "tallest"): the target's volume/height/width is at least
  ``size_ratio`` times (and ``size_margin`` more than) every other one's;
- binary relation ("X to the left of L"): L must be denoted uniquely; X lies in that direction
  by at least ``binary_margin`` within a cone (lateral offset <= ``cone_ratio`` x the offset
  along the direction), and is the *nearest* such object to L by a gap of ``nearest_gap``.
"""
from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import Any, Iterable

from bench.words import POSITION_GROUPS, SIZE_GROUPS


@dataclass(frozen=True)
class TrueObject:
    """One object of the true scene, as the benchmark sees it (metres, world frame)."""

    id: str
    name: str
    color: str
    shape: str
    material: str
    x: float
    y: float
    height: float
    width: float
    volume: float

    def label(self, kind: str) -> str:
        return getattr(self, kind)


@dataclass(frozen=True)
class TruthMargins:
    """How clear a relation must be before a writer may use it."""

    group_margin: float = 0.05
    pair_slack: float = 0.02
    size_ratio: float = 1.4
    size_margin: float = 0.02
    binary_margin: float = 0.04
    cone_ratio: float = 1.0
    nearest_gap: float = 0.05


@dataclass(frozen=True)
class Cue:
    """One attribute cue of a reference: the target's label and the words used for it."""

    kind: str                    # name | color | shape | material
    label: str                   # the referent's catalogue label
    word: str                    # the surface words ("soda can", "grey")
    covers: frozenset[str]       # labels a listener may read into the word


@dataclass(frozen=True)
class Ref:
    """A referring expression: one node, optionally related to a landmark node."""

    head: str                                  # head noun as written ("object", "fruit", ...)
    cues: tuple[Cue, ...] = ()
    most: tuple[str, ...] = ()                 # group relations
    relation: str | None = None                # left | right | in_front_of | behind
    landmark: "Ref | None" = None

    def nodes(self) -> list["Ref"]:
        return [self] + (self.landmark.nodes() if self.landmark else [])

    def cue_counts(self) -> dict[str, int]:
        """Occurrences per cue kind over all nodes (paper Fig. 8)."""
        counts = {"name": 0, "color": 0, "shape": 0, "material": 0, "group": 0, "binary": 0}
        for node in self.nodes():
            for c in node.cues:
                counts[c.kind] += 1
            counts["group"] += len(node.most)
            counts["binary"] += int(node.relation is not None)
        return counts

    def to_dict(self) -> dict[str, Any]:
        return {"head": self.head,
                "cues": [{"kind": c.kind, "label": c.label, "word": c.word, "covers": sorted(c.covers)}
                         for c in self.cues],
                "most": list(self.most), "relation": self.relation,
                "landmark": self.landmark.to_dict() if self.landmark else None}

    @staticmethod
    def from_dict(d: dict[str, Any]) -> "Ref":
        return Ref(head=d["head"],
                   cues=tuple(Cue(c["kind"], c["label"], c["word"], frozenset(c["covers"])) for c in d["cues"]),
                   most=tuple(d["most"]), relation=d["relation"],
                   landmark=Ref.from_dict(d["landmark"]) if d["landmark"] else None)


# --- geometry ------------------------------------------------------------------------------

_AXIS = {"leftmost": ("x", -1.0), "rightmost": ("x", 1.0), "foremost": ("y", -1.0), "backmost": ("y", 1.0)}
_SIZE = {"largest": ("volume", 1.0), "smallest": ("volume", -1.0), "highest": ("height", 1.0),
         "lowest": ("height", -1.0), "widest": ("width", 1.0), "narrowest": ("width", -1.0)}
_BINARY = {"left": ("x", -1.0, "y"), "right": ("x", 1.0, "y"), "in_front_of": ("y", -1.0, "x"),
           "behind": ("y", 1.0, "x")}


def _score(o: TrueObject, group: str) -> float:
    axis, sign = _AXIS[group]
    return sign * getattr(o, axis)


def is_extreme(t: TrueObject, others: Iterable[TrueObject], group: str, m: TruthMargins) -> bool:
    """Is ``t`` clearly the most ``group`` one (position or size) among ``others``?"""
    others = [o for o in others if o.id != t.id]
    if group in _AXIS:
        return all(_score(t, group) - _score(o, group) >= m.group_margin for o in others)
    attr, sign = _SIZE[group]
    tv = getattr(t, attr)
    for o in others:
        ov = getattr(o, attr)
        big, small = (tv, ov) if sign > 0 else (ov, tv)
        if big < m.size_ratio * small:
            return False
        if attr != "volume" and big - small < m.size_margin:
            return False
    return True


def is_pair_extreme(t: TrueObject, others: Iterable[TrueObject], groups: tuple[str, str], m: TruthMargins) -> bool:
    """"The leftmost and foremost": the corner object along two orthogonal directions."""
    g1, g2 = groups
    for o in others:
        if o.id == t.id:
            continue
        d1, d2 = _score(t, g1) - _score(o, g1), _score(t, g2) - _score(o, g2)
        if d1 < -m.pair_slack or d2 < -m.pair_slack:
            return False
        if max(d1, d2) < m.group_margin:
            return False
    return True


def in_direction(x: TrueObject, lm: TrueObject, relation: str, m: TruthMargins) -> bool:
    """Is ``x`` clearly ``relation`` of landmark ``lm`` (inside the direction's cone)?"""
    axis, sign, lateral = _BINARY[relation]
    along = sign * (getattr(x, axis) - getattr(lm, axis))
    side = abs(getattr(x, lateral) - getattr(lm, lateral))
    return along >= m.binary_margin and side <= m.cone_ratio * along


def distance(a: TrueObject, b: TrueObject) -> float:
    return math.hypot(a.x - b.x, a.y - b.y)


# --- denotation ----------------------------------------------------------------------------

def matches(o: TrueObject, cues: Iterable[Cue]) -> bool:
    return all(o.label(c.kind) in c.covers for c in cues)


def denote(ref: Ref, objects: list[TrueObject], m: TruthMargins) -> list[TrueObject]:
    """The objects ``ref`` picks out under the truth semantics (exactly one when it works)."""
    cand = [o for o in objects if matches(o, ref.cues)]
    if ref.relation is not None:
        if ref.landmark is None:
            return []
        lms = denote(ref.landmark, objects, m)
        if len(lms) != 1:
            return []
        lm = lms[0]
        cand = sorted((o for o in cand if o.id != lm.id and in_direction(o, lm, ref.relation, m)),
                      key=lambda o: distance(o, lm))
        if len(cand) >= 2 and distance(cand[1], lm) - distance(cand[0], lm) < m.nearest_gap:
            return cand                       # no clear nearest one: ambiguous
        cand = cand[:1]
    if len(ref.most) == 1:
        cand = [t for t in cand if is_extreme(t, cand, ref.most[0], m)]
    elif len(ref.most) == 2:
        pair = (ref.most[0], ref.most[1])
        cand = [t for t in cand if is_pair_extreme(t, cand, pair, m)]
    elif len(ref.most) > 2:
        return []
    return cand


def picks_out(ref: Ref, target: TrueObject, objects: list[TrueObject], m: TruthMargins) -> bool:
    """True iff the description denotes exactly the target, and every landmark uniquely."""
    got = denote(ref, objects, m)
    return len(got) == 1 and got[0].id == target.id


def referents(ref: Ref, objects: list[TrueObject], m: TruthMargins) -> list[tuple[Ref, TrueObject | None]]:
    """Each node of ``ref`` (target first, then its landmarks) with the object it denotes."""
    out = []
    for node in ref.nodes():
        got = denote(node, objects, m)
        out.append((node, got[0] if len(got) == 1 else None))
    return out


# --- building the truth from a scene ---------------------------------------------------------

def objects_from_states(states: dict[str, Any]) -> list[TrueObject]:
    """From ``robot.sim.truth.true_state(world)`` (the settled simulator truth, for re-checking)."""
    out = []
    for sid, s in states.items():
        lo, hi = [float(v) for v in s.aabb_min], [float(v) for v in s.aabb_max]
        size = [float(v) for v in s.size]
        out.append(TrueObject(id=sid, name=s.name, color=s.color, shape=s.shape, material=s.material,
                              x=float(s.position[0]), y=float(s.position[1]), height=hi[2] - max(lo[2], 0.0),
                              width=max(hi[0] - lo[0], hi[1] - lo[1]), volume=size[0] * size[1] * size[2]))
    return sorted(out, key=lambda o: o.id)


def objects_from_spec(spec: Any, stacked: bool = False) -> list[TrueObject]:
    """From a ``robot.scene.SceneSpec`` (all objects on the ground, as RBT-SCENE has; with
    ``stacked``, as RBT-SCENE-sim-20 has, objects ``on`` others or in containers too, at their
    spawn x, y from ``robot.scene.placements``; height stays the object's own, as in
    ``objects_from_states``).

    Missing material, shape and size take the catalogue defaults (``ObjectSpec.resolved``).
    """
    out = []
    poses = None
    if stacked:
        from robot.scene import placements

        poses = placements(spec)
    for o in spec.objects:
        if getattr(o, "at", None) is None and poses is None:
            raise ValueError(f"benchmark scenes keep every object on the ground; object {o.id} is stacked")
        at = o.at if poses is None else poses[o.id].position[:2]
        material, shape, size = o.resolved()
        size = [float(v) for v in size]
        yaw = math.radians(float(getattr(o, "yaw_deg", 0.0) or 0.0))
        c, s = abs(math.cos(yaw)), abs(math.sin(yaw))
        ext_x, ext_y = c * size[0] + s * size[1], s * size[0] + c * size[1]
        out.append(TrueObject(id=o.id, name=o.name, color=o.color, shape=shape, material=material,
                              x=float(at[0]), y=float(at[1]), height=size[2], width=max(ext_x, ext_y),
                              volume=size[0] * size[1] * size[2]))
    return out


def margins_from_config(config: Any) -> TruthMargins:
    """The margins of ``config.bench`` when that section exists, else the defaults."""
    bench = getattr(config, "bench", None)
    if bench is None:
        return TruthMargins()
    names = {f for f in TruthMargins.__dataclass_fields__}
    return TruthMargins(**{k: v for k, v in asdict(bench).items() if k in names})


__all__ = ["TrueObject", "TruthMargins", "Cue", "Ref", "denote", "picks_out", "is_extreme", "is_pair_extreme",
           "in_direction", "referents", "objects_from_spec", "objects_from_states", "margins_from_config",
           "POSITION_GROUPS", "SIZE_GROUPS"]
