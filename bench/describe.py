"""Referring-expression generation: Dale & Reiter's incremental algorithm over the true scene.

For one target and one writer (``bench.writers.Style``) it walks the writer's cue preference
order, adding a cue only when it rules out a distractor, until the target is the only object
left. Group relations are superlatives over the objects that the other cues leave (so "the
leftmost red block" is the leftmost of the red blocks); a group cue that does not hold yet is
retried after each later cue. Binary relations bring in a landmark, itself described by the
same writer without a further landmark. The result is checked with ``bench.truth.picks_out``.
"""
from __future__ import annotations

import itertools
import random

from bench.truth import Cue, Ref, TrueObject, TruthMargins, in_direction, is_extreme, is_pair_extreme, matches, picks_out
from bench.words import ATTRIBUTE_WORDS, POSITION_GROUPS, Word, name_words
from bench.writers import Style

_ATTRS = ("color", "shape", "material")
_LR = ("leftmost", "rightmost")
_FB = ("foremost", "backmost")


def choose_word(kind: str, target: TrueObject, style: Style, rng: random.Random) -> Word | None:
    """The writer's word for the target's ``kind`` label (None when people have no word for it)."""
    if kind == "name":
        options = name_words(target.name, target.color, target.shape, target.material)
        for role in style.name_roles:
            here = [w for w in options if w.role == role]
            if here:
                return here[rng.randrange(len(here))]
        return options[0]
    options = ATTRIBUTE_WORDS[kind][target.label(kind)]
    if not options:
        return None
    variants = [w for w in options[1:]]
    if variants and rng.random() < style.variant_rate:
        return variants[rng.randrange(len(variants))]
    return options[0]


def _pairs(style: Style) -> list[tuple[str, str]]:
    """Orthogonal direction pairs in the writer's order of preference."""
    rank = {d: i for i, d in enumerate(style.directions)}
    pairs = [tuple(sorted(p, key=rank.__getitem__)) for p in itertools.product(_LR, _FB)]
    return sorted(pairs, key=lambda p: (rank[p[0]], rank[p[1]]))


class _Node:
    """Mutable state of the incremental algorithm for one reference."""

    def __init__(self, target: TrueObject, objects: list[TrueObject], head: str) -> None:
        self.target = target
        self.objects = objects
        self.head = head
        self.cues: list[Cue] = []
        self.most: tuple[str, ...] = ()
        self.cand = list(objects)

    def add_cue(self, kind: str, word: Word) -> bool:
        cue = Cue(kind, self.target.label(kind), word.text, word.covers)
        if not matches(self.target, [cue]):
            return False
        left = [o for o in self.cand if matches(o, [cue])]
        if len(left) == len(self.cand):
            return False
        self.cues.append(cue)
        self.cand = left
        return True

    def try_group(self, kind: str, style: Style, m: TruthMargins) -> bool:
        if kind == "group":
            options = [(g,) for g in style.directions if g in POSITION_GROUPS]
        elif kind == "size":
            options = [(g,) for g in style.sizes]
        else:
            options = _pairs(style)
        for most in options:
            ok = (is_extreme(self.target, self.cand, most[0], m) if len(most) == 1
                  else is_pair_extreme(self.target, self.cand, most, m))
            if ok:
                self.most = most
                self.cand = [self.target]
                return True
        return False

    def ref(self) -> Ref:
        return Ref(self.head, tuple(self.cues), self.most)


def describe(target: TrueObject, objects: list[TrueObject], style: Style, level: int, m: TruthMargins,
             rng: random.Random, allow_binary: bool = True) -> Ref | None:
    """A description of ``target`` in ``style`` for instruction type ``level`` (1, 2, 3), or None."""
    head = style.head
    node = _Node(target, objects, head)
    if level == 3:
        word = choose_word("name", target, style, rng)
        node.head = word.text
        cue = Cue("name", target.name, word.text, word.covers)
        node.cues.append(cue)
        node.cand = [o for o in objects if matches(o, [cue])]
    pending: list[str] = []
    for kind in style.order(level):
        if len(node.cand) == 1:
            break
        if kind in _ATTRS:
            word = choose_word(kind, target, style, rng)
            if word is not None and node.add_cue(kind, word):
                for p in pending:
                    if len(node.cand) > 1 and node.try_group(p, style, m):
                        break
        elif kind in ("group", "size", "pair"):
            if not node.try_group(kind, style, m):
                pending.append(kind)
        elif kind == "binary" and allow_binary:
            ref = _with_landmark(node, style, level, m, rng)
            if ref is not None:
                return ref
    if len(node.cand) != 1:
        return None
    ref = node.ref()
    return ref if picks_out(ref, target, objects, m) else None


def _with_landmark(node: _Node, style: Style, level: int, m: TruthMargins, rng: random.Random) -> Ref | None:
    """"X <relation> L": the nearest landmark L that the writer can describe on its own."""
    t = node.target
    others = sorted((o for o in node.objects if o.id != t.id), key=lambda o: (o.x - t.x) ** 2 + (o.y - t.y) ** 2)
    for lm in others:
        for rel in style.relations:
            if not in_direction(t, lm, rel, m):
                continue
            lm_ref = describe(lm, node.objects, style, level, m, rng, allow_binary=False)
            if lm_ref is None:
                continue
            ref = Ref(node.head, tuple(node.cues), (), rel, lm_ref)
            if picks_out(ref, t, node.objects, m):
                return ref
    return None
