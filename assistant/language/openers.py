"""What opens a request and what contrasts it: openers, "what is ..." as a reference, "not X, the other Y".

Helpers of parser.py (kept apart so the parser stays one screen of routing).
"""
from __future__ import annotations

from typing import Any

from assistant.language.lexicon import Lexicon
from assistant.language.phrase import NounPhrase
from assistant.language.tokens import match

VOCATIVES = {"robot", "hey", "ok", "okay"}
OPENERS = {"next", "first", "finally", "lastly", "after that", "and next", "now then"}   # before a verb only
WHAT_IS = ("what is", "what are", "whatever is", "what s")                   # "what is in the box": its contents


def reference_section_words(lexicon: Lexicon) -> set[str]:
    """Words of the wider reference sections ("top", "row", "between"): a typo is more likely one of these."""
    words: set[str] = set()
    for section in ("relations", "group_more", "layout", "layout_side", "support", "ordinals", "middle"):
        try:
            value = lexicon.table(section)
            phrases = [p for ps in value.values() for p in ps]
        except KeyError:
            phrases = lexicon.list(section)
        for phrase in phrases:
            words.update(phrase.split())
    return words


def strip_openers(w: list[str], parser: Any) -> list[str]:
    """(``parser``: the Parser, for its verbs, its grammar and its speaker-frame phrases.) Drop what opens a request and says nothing about it: a vocative, "next," / "first,"
    before a verb, a leading robot-frame phrase ("from your side, ..."); "whichever block is
    X" reads as "the block that is X"."""
    while True:
        if w and w[0] in VOCATIVES:
            w = w[1:]
            continue
        hit = match(w, 0, OPENERS)
        if hit and match(w, hit[2], parser.verbs):
            w = w[hit[2]:]
            continue
        hit = match(w, 0, parser.g.ext.robot_frame, max_len=9)
        if hit and len(w) > hit[2]:
            w = w[hit[2]:]
            continue
        hit = match(w, 0, parser.speaker_frame, max_len=9)
        if hit and len(w) > hit[2]:                  # "from my side, the leftmost block"
            w = w[hit[2]:]
            parser.g.speaker_frame = True
            continue
        break
    w = split_superlative(pairs(w))
    if "whichever" in w:
        k = w.index("whichever")
        w = w[:k] + ["the"] + w[k + 1:]
        for j in range(k + 1, len(w)):
            if w[j] in ("is", "are"):
                w = w[:j] + ["that"] + w[j:]
                break
    return w


def pairs(w: list[str]) -> list[str]:
    """"the red pair" is "the two red ones", "a pair of cups" / "the pair of cups" is "two cups"."""
    if "pair" not in w:
        return w
    k = w.index("pair")
    j = max((i for i in range(k) if w[i] in ("a", "the", "that", "this")), default=None)
    if j is None:
        return w
    if k + 1 < len(w) and w[k + 1] == "of":                 # "the white pair of mugs": the two white mugs
        return w[:j] + ([] if w[j] == "a" else [w[j]]) + ["two"] + w[j + 1:k] + w[k + 2:]
    return w[:j + 1] + ["two"] + w[j + 1:k] + ["ones"] + w[k + 1:]


DISTANCE_SUPERLATIVES = {"nearest", "closest", "farthest", "furthest"}


def split_superlative(w: list[str]) -> list[str]:
    """"the closest red block to the cup" reads as "the red block closest to the cup": a distance
    superlative before the noun whose landmark follows it ("to X", "from X") moves next to it, and
    "the closest to the cup" is "the one closest to the cup"."""
    for k in range(1, len(w) - 2):
        if w[k] not in DISTANCE_SUPERLATIVES or w[k - 1] != "the":
            continue
        if w[k + 1] in ("to", "from") and (k < 2 or w[k - 2] not in ("is", "are")):
            return w[:k] + ["one"] + w[k:]                  # "the closest to the cup": the one closest
        for m in range(k + 2, min(k + 5, len(w) - 1)):
            if w[m] in ("to", "from"):
                return w[:k] + w[k + 1:m] + [w[k]] + w[m:]
            if w[m] in ("of", "in", "on", "that", "which", "and"):
                break
    return w


def not_this_but_that(w: list[str], g: Any) -> NounPhrase | None:
    """"not <X>[,] <Y>": Y, excluding what X describes (and of X's kind when Y names none)."""
    for k in range(2, len(w)):
        second = g.full_reference(w, k, len(w))
        if second is None or second.anaphora:
            continue
        first = g.full_reference(w, 1, k)
        if first is None or first.anaphora:
            continue
        nameless = second.head is None
        if nameless:
            second.head = first.head
        if nameless and not (second.colors or second.shapes or second.materials):   # "..., the other one"
            second.colors, second.shapes, second.materials = list(first.colors), list(first.shapes), \
                list(first.materials)
            first.colors, first.shapes, first.materials = [], [], []
        if first.colors or first.shapes or first.materials or first.groups or first.relation:
            if g.ext.negate(first, second) is None:
                continue
        second.start = 0
        return second
    return None
