"""Eq. 3 factors of the wider referring language (chain nodes filled by language/modifiers.py).

Per reference, in the order chain_tables applies them:
  1. restrictive factors that narrow the description: negations ``1 - p(cue)``, form
     properties ("flat"; a taught property word such as "wobbly" is its recognised likelihood),
     support ("on the floor", "empty"), "within the first n" ("of the three at the back"),
     layout membership ("in the back row", "on the diagonal"), "other" (not the object meant
     before);
  2. rank factors taken among the look-alikes of that description: ordinals ("the second from
     the left"), "middle", superlatives said in the speaker's frame ("on my left");
  3. a relation to landmark(s): support, containment, distance, comparatives, closest /
     farthest (pairwise edges) and "between" (a three-place factor); "not ..." takes 1 - R.
Everything stays a likelihood in [0, 1], so uncertain perception still counts.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Sequence

import numpy as np

from perception import layout, spatial
from perception.records import PerceivedObject
from perception.relations import BINARY_RELATIONS, Relations

SPEAKER_ACROSS = {"leftmost": "rightmost", "rightmost": "leftmost", "foremost": "backmost", "backmost": "foremost"}
APART_RELATIONS = ("near", "far", "closest", "farthest")   # between applies it to both landmarks
NEGATION_FLOOR = 0.02          # 1 - p never reaches exactly 0 (the Eq. 3 product stays informative)


@dataclass
class Scene:
    """What the wider factors need of the percept, computed on first use."""

    objects: Sequence[PerceivedObject]
    relations: Relations
    speaker: str = "across"
    previous: int | None = None                # index of the object the dialog meant before
    _geometry: spatial.Geometry | None = field(default=None, repr=False)
    _cache: dict = field(default_factory=dict, repr=False)

    @property
    def metrics(self):
        return self.relations.metrics

    @property
    def geometry(self) -> spatial.Geometry:
        if self._geometry is None:
            self._geometry = spatial.Geometry.of(self.objects)
        return self._geometry

    def cached(self, key: str, make):
        if key not in self._cache:
            self._cache[key] = make()
        return self._cache[key]

    def support(self, name: str) -> np.ndarray:
        return self.cached("support", lambda: spatial.support_unary(self.metrics, self.geometry))[name]


def robot_group(group: str, speaker: str) -> str:
    """A superlative said in the speaker's frame, in the robot's ("my left" across the table = right)."""
    return SPEAKER_ACROSS.get(group, group) if speaker == "across" else group


def restrictive(node, scene: Scene, attribute, head_weights: np.ndarray) -> list[tuple[str, str, np.ndarray]]:
    """(kind, word, values) factors that narrow the description of one reference.

    ``attribute(kind, word)`` is the (M,) likelihood of an attribute word (likelihood.py).
    """
    out: list[tuple[str, str, np.ndarray]] = []
    for conj in node.negations:
        p = np.ones(len(scene.objects))
        words: dict[str, list[str]] = {}
        for kind, label in conj:
            if kind == "layout":
                p = p * layout.membership(label.in_robot_frame(scene.speaker), scene.metrics, head_weights)
            elif kind in ("group", "speaker"):      # "not the big one": the largest of the look-alikes
                g = robot_group(label, scene.speaker) if kind == "speaker" else label
                p = p * scene.relations.group_among(g, head_weights)
            else:
                words.setdefault(kind, []).append(label)
        for kind, labels in words.items():           # "neither white nor brown": one pooled word per kind
            p = p * attribute(kind, labels)
        out.append(("not", "not " + " ".join(getattr(label, "label", lambda: str(label))() for _, label in conj),
                    np.maximum(1.0 - p, NEGATION_FLOOR)))
    for prop in node.props:
        if prop == "flat":
            out.append(("property", prop, spatial.flatness(scene.metrics, scene.geometry)))
        elif prop != "medium":           # a taught word: its recognised likelihood (medium: a rank, ranks())
            out.append(("property", prop, taught_property(scene.objects, prop)))
    for s in node.support:
        negated = s.startswith("not_")
        values = scene.support(s[4:] if negated else s)
        out.append(("support", s, np.maximum(1.0 - values, NEGATION_FLOOR) if negated else values))
    for n, group in node.firsts:                     # "the middle one of the three at the back"
        out.append(("first", f"first {n} {group}",
                    spatial.within_first(group, n, scene.metrics, scene.relations.config, head_weights)))
    for lay in node.layouts:
        out.append(("layout", lay.label(),
                    layout.membership(lay.in_robot_frame(scene.speaker), scene.metrics, head_weights)))
    if node.other and scene.previous is not None:
        values = np.ones(len(scene.objects))
        values[scene.previous] = NEGATION_FLOOR
        if node.name in (None, "object"):           # "the other one": another of the same kind
            names = scene.objects[scene.previous].labels.get("name", {})
            if names:
                kind = max(names.items(), key=lambda kv: kv[1])[0]
                values = values * np.array([max(NEGATION_FLOOR, float(o.labels.get("name", {}).get(kind, 0.0)))
                                            for o in scene.objects])
        out.append(("other", "other", values))
    return out


def taught_property(objects: Sequence[PerceivedObject], word: str) -> np.ndarray:
    """(M,) p(word | obj) of a property word the user taught: the likelihood the user lexicon
    added to each object's labels of kind "property" (0 for an object it was not added to)."""
    return np.array([float(o.labels.get("property", {}).get(word, 0.0)) for o in objects])


def ranks(node, scene: Scene, weights: np.ndarray) -> list[tuple[str, str, np.ndarray]]:
    """Ordinal, middle and speaker-frame superlative factors among the weighted look-alikes."""
    cfg = scene.relations.config
    out: list[tuple[str, str, np.ndarray]] = []
    for group in node.speaker_most:
        g = robot_group(group, scene.speaker)
        out.append(("group", g, scene.relations.group_among(g, weights)))
    for k, group in node.ordinals:
        if group is None:
            column = any(lay.kind == "column" for lay in node.layouts)
            group = "foremost" if column else "leftmost"
        elif group.startswith("speaker_"):          # "the second cup from my left"
            group = robot_group(group[len("speaker_"):], scene.speaker)
        out.append(("ordinal", f"{k}:{group}", spatial.ordinal_rank(group, k, scene.metrics, cfg, weights)))
    if "medium" in node.props:                       # "the medium-sized green block": middle by size
        m = scene.metrics
        bulk = m.bulk if m.bulk is not None else m.volume
        out.append(("middle", "medium", spatial.middle(m, cfg, weights, axis=np.log(np.maximum(bulk, 1e-9)))))
    if node.middle:
        vertical = any(lay.kind == "stack" for lay in node.layouts)
        axis = scene.geometry.top if vertical else None       # the middle block of a tower
        out.append(("middle", "middle", spatial.middle(scene.metrics, cfg, weights, axis=axis)))
    return out


def relation_matrix(node, scene: Scene, child_weights: np.ndarray, plural: bool = False) -> np.ndarray:
    """``[i, j]`` (or ``[i, a, b]`` for between) likelihood of the node's relation.

    ``plural``: for a set ("all the blocks next to the cup") near and far hold for every object
    close (far) enough, not only for the closest (farthest) look-alike."""
    rel, m, g = node.relation, scene.metrics, scene.geometry if node.relation not in BINARY_RELATIONS else None
    if rel in BINARY_RELATIONS:
        mat = scene.relations.binary[rel]
    elif rel == "on":
        mat = scene.cached("on", lambda: spatial.on_top(m, g))
    elif rel == "under":
        mat = scene.cached("on", lambda: spatial.on_top(m, g)).T
    elif rel == "in":
        mat = scene.cached("in", lambda: spatial.inside(m, g))
    elif rel == "contains":
        mat = scene.cached("in", lambda: spatial.inside(m, g)).T
    elif rel == "near":            # "next to X": the look-alike closest to X, and close by
        mat = spatial.near(m, g) * (1.0 if plural else spatial.closest(m, child_weights))
    elif rel == "far":             # "far from X": the look-alike farthest from X
        mat = spatial.far(m, g) * (1.0 if plural else spatial.closest(m, child_weights, farthest_=True))
    elif rel in ("closest", "farthest"):
        mat = spatial.closest(m, child_weights, farthest_=rel == "farthest")
    elif rel in spatial.COMPARATIVES:
        mat = spatial.comparative(rel, m, g)
    elif rel == "between":
        def make() -> np.ndarray:
            sep = spatial.apart(m, g).astype(np.float32)
            out = spatial.between(m, g)           # (M, M, M) float32: scaled in place, no temporaries
            out *= sep[:, :, None]
            out *= sep[:, None, :]
            return out
        mat = scene.cached("between", make)
    else:
        raise KeyError(rel)
    if rel in APART_RELATIONS:
        mat = mat * scene.cached("apart", lambda: spatial.apart(m, g))
    return mat


def negated_relation(node, scene: Scene, landmark_description: np.ndarray, child_weights: np.ndarray) -> np.ndarray:
    """(M,) "not in the box": the relation holds for no object fitting the landmark's description."""
    mat = relation_matrix(node, scene, child_weights)
    if mat.ndim == 3:
        mat = mat.max(axis=2)
    land = np.clip(landmark_description, 0.0, 1.0)
    holds = 1.0 - np.prod(1.0 - mat * land[None, :], axis=1)
    return np.maximum(1.0 - holds, NEGATION_FLOOR)
