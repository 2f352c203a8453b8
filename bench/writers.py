"""Twelve instruction writers: the simulated people of NL-INST-1/2/3 and their phrasing.

Each ``Style`` is one person: which cues they reach for first (their Dale & Reiter preference
order per instruction type), which directions and relations they think in, how they word
names (basic word, brand-ish synonym, hypernym), whether they say "the red one" or "the red
thing", superlatives before the noun ("the leftmost block") or after it ("the block on the
left"), relative clauses ("that is to the left of") or bare prepositions ("left of"), and the
sentence they wrap it in (terse noun phrase vs polite request). ``render`` turns a ``Ref``
into that person's words; ``WRITERS`` is the one registry.
"""
from __future__ import annotations

import random
from dataclasses import dataclass

from bench.truth import Ref
from bench.words import BINARY_WORDS, GROUP_WORDS, SIZE_GROUPS

LEVEL_KINDS = {
    1: ("group", "pair", "size", "binary"),
    2: ("color", "shape", "material", "group", "pair", "size", "binary"),
    3: ("name", "color", "shape", "material", "group", "pair", "size", "binary"),
}


@dataclass(frozen=True)
class Style:
    """One writer's habits (all choices that are not forced by the scene)."""

    key: str
    persona: str
    order1: tuple[str, ...]                # cue preference, type 1 (relations only)
    order2: tuple[str, ...]                # type 2 (attributes without names + relations)
    order3: tuple[str, ...]                # type 3 (all cues; "name" is always the head)
    directions: tuple[str, ...] = ("leftmost", "rightmost", "foremost", "backmost")
    sizes: tuple[str, ...] = ("largest", "smallest", "highest", "lowest")
    relations: tuple[str, ...] = ("left", "right", "in_front_of", "behind")
    head: str = "object"                   # nameless head for types 1 and 2
    name_roles: tuple[str, ...] = ("basic",)   # preferred wording of names: basic | synonym | hypernym
    variant_rate: float = 0.0              # how often a variant word is used ("grey", "clear")
    group_form: str = "pre"                # pre: "the leftmost block"; post: "the block on the left"
    group_word: int = 0                    # preferred wording index inside bench.words.GROUP_WORDS
    binary_word: int = 0                   # preferred wording index inside bench.words.BINARY_WORDS
    clause: str = ""                       # "" | "that is " | "which is " before post-modifiers
    attr_order: tuple[str, ...] = ("color", "shape", "material")
    frames: tuple[str, ...] = ("{np}",)    # sentence frames around the noun phrase

    def order(self, level: int) -> tuple[str, ...]:
        """Preference order for ``level``, completed with the cues the writer falls back on."""
        own = {1: self.order1, 2: self.order2, 3: self.order3}[level]
        allowed = LEVEL_KINDS[level]
        bad = [k for k in own if k not in allowed]
        if bad:
            raise ValueError(f"writer {self.key}: cue(s) {bad} not allowed in type-{level} instructions")
        return tuple(own) + tuple(k for k in allowed if k not in own and k != "name")


WRITERS: dict[str, Style] = {s.key: s for s in (
    Style("paper", "writes like the paper's Fig. 5 examples",
          order1=("group", "pair", "binary", "size"), order2=("color", "shape", "group", "material", "pair", "binary"),
          order3=("color", "group", "shape", "material", "binary")),
    Style("terse", "few words, 'the red one'",
          order1=("group", "pair", "size", "binary"), order2=("color", "group", "shape"),
          order3=("color", "group"), head="one", directions=("rightmost", "leftmost", "backmost", "foremost")),
    Style("polite", "please, and superlatives after the noun",
          order1=("group", "binary", "pair"), order2=("group", "color", "shape", "material"),
          order3=("group", "color", "material"), head="thing", group_form="post", group_word=0,
          frames=("please pick up {np}", "please pick up {np}.", "pick up {np}, please")),
    Style("relative", "relative clauses, likes landmarks",
          order1=("group", "binary", "pair", "size"), order2=("color", "binary", "group", "shape"),
          order3=("color", "binary", "group", "shape"), clause="that is ", binary_word=0, group_form="post",
          group_word=1, frames=("pick up {np}", "pick up {np}")),
    Style("hypernym", "calls things by their kind: fruit, container",
          order1=("group", "pair", "binary"), order2=("color", "group", "material"),
          order3=("color", "group", "shape"), head="item", name_roles=("hypernym", "basic"),
          directions=("foremost", "backmost", "leftmost", "rightmost"), frames=("take {np}", "take {np}")),
    Style("brand", "everyday names: soda can, roll of tape, cube",
          order1=("group", "pair", "size", "binary"), order2=("color", "shape", "group"),
          order3=("color", "material", "group"), name_roles=("synonym", "basic"), variant_rate=0.3,
          group_word=1, frames=("grab {np}", "grab {np}")),
    Style("shape", "sees shapes first",
          order1=("group", "size", "pair", "binary"), order2=("shape", "color", "group", "material"),
          order3=("shape", "color", "group"), head="thing", attr_order=("color", "shape", "material"),
          directions=("backmost", "foremost", "rightmost", "leftmost"), variant_rate=0.4),
    Style("material", "notices what things are made of",
          order1=("group", "pair", "binary"), order2=("material", "color", "group", "shape"),
          order3=("material", "color", "group"), attr_order=("color", "material", "shape"), variant_rate=0.3,
          frames=("get {np}", "get {np}")),
    Style("wordy", "long polite requests with 'which is'",
          order1=("group", "binary", "pair", "size"), order2=("color", "group", "shape", "material", "binary"),
          order3=("color", "group", "shape", "material"), head="item", group_form="post", group_word=2,
          clause="which is ", binary_word=3,
          frames=("could you please pick up {np}?", "would you pick up {np} for me?", "can you get me {np}?")),
    Style("spatial", "thinks front and back, uses landmarks",
          order1=("binary", "group", "pair"), order2=("group", "color", "binary"),
          order3=("group", "binary", "color"), directions=("foremost", "backmost", "leftmost", "rightmost"),
          relations=("in_front_of", "behind", "left", "right"), binary_word=1, frames=("pick up {np}",)),
    Style("size", "talks about size",
          order1=("size", "group", "pair", "binary"), order2=("size", "color", "group", "shape"),
          order3=("size", "color", "group"), sizes=("largest", "smallest", "highest", "narrowest", "lowest", "widest"),
          group_word=2, frames=("lift {np}", "pick up {np}")),
    Style("casual", "casual words: grey, green for dark green, 'thing'",
          order1=("group", "pair", "binary"), order2=("color", "group", "shape"),
          order3=("color", "group", "material"), head="thing", variant_rate=0.7, group_form="post", group_word=2,
          binary_word=2, frames=("grab {np}", "get {np}", "grab {np}")),
)}


def _pick(options: tuple[str, ...], preferred: int, rng: random.Random, spread: float = 0.25) -> str:
    """The writer's preferred wording, now and then another one."""
    if rng.random() < spread:
        return options[rng.randrange(len(options))]
    return options[preferred % len(options)]


def group_phrase(most: tuple[str, ...], style: Style, rng: random.Random) -> tuple[str, str]:
    """(pre-modifier, post-modifier) wording of the group relations of one node."""
    if not most:
        return "", ""
    size = any(g in SIZE_GROUPS for g in most)
    post = style.group_form == "post" and not size
    words = [_pick(GROUP_WORDS[g][1 if post else 0], style.group_word, rng) for g in most]
    phrase = " and ".join(words)
    return ("", phrase) if post else (phrase, "")


def noun_phrase(ref: Ref, style: Style, rng: random.Random) -> str:
    """The writer's noun phrase for ``ref`` (landmarks recursively)."""
    pre, post = group_phrase(ref.most, style, rng)
    attrs = {c.kind: c.word for c in ref.cues if c.kind != "name"}
    words = ([pre] if pre else []) + [attrs[k] for k in style.attr_order if k in attrs] + [ref.head]
    np = "the " + " ".join(words)
    tail = []
    if post:
        tail.append(style.clause + post)
    if ref.relation is not None and ref.landmark is not None:
        rel = _pick(BINARY_WORDS[ref.relation], style.binary_word, rng, spread=0.15)
        tail.append(style.clause + rel + " " + noun_phrase(ref.landmark, style, rng))
    return " ".join([np] + tail)


def render(ref: Ref, style: Style, rng: random.Random) -> str:
    """The whole instruction: the noun phrase inside one of the writer's sentence frames."""
    np = noun_phrase(ref, style, rng)
    frame = style.frames[rng.randrange(len(style.frames))]
    return frame.format(np=np)
