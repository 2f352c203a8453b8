"""Stacks named as wholes in questions: "the tower of three", "the left stack", "how many towers".

The command grammar reads "the stack on the left" as the set of objects in it (what a command
acts on); a question about a stack as one thing ("what is on top of the stack of two?", "how
many towers are there?", "what is between the tower of three and the tower of two?") needs the
stack itself. ``read_stack_phrase`` reads such a slot: an optional article, an optional side
or size word (the lexicon's ``layout_side``), a stack word (``layout: stack``: stack, tower,
pile, heap, or its plural), an optional "of <number>" (``numbers``; "of three blocks" too) and
an optional trailing "on the left" / "on my right" (the speaker's right: the robot's left).
Anything else is not a stack phrase.
"""
from __future__ import annotations

from dataclasses import dataclass

from assistant.language.lexicon import Lexicon, plural

ARTICLES = {"the", "a", "an", "any", "some", "that", "this"}
MIRROR = {"left": "right", "right": "left", "front": "back", "back": "front"}   # the speaker faces the robot
PIECES = {"blocks", "objects", "things", "items", "pieces", "cans", "high", "tall"}


@dataclass(frozen=True)
class StackPhrase:
    """A stack (or stacks) named as a whole: its size when said, a side or size word, plural."""

    size: int | None = None          # "of three": three objects
    side: str | None = None          # a layout_side key in the robot's frame: left, right, front, back, tall, short
    plural: bool = False             # "towers": every stack that fits


def read_stack_phrase(phrase: str, lexicon: Lexicon) -> StackPhrase | None:
    """The stack ``phrase`` names, or None when it is not (only) a stack phrase."""
    words = phrase.split()
    heads = {w: False for w in lexicon.table("layout").get("stack", []) if " " not in w}
    heads.update({plural(w): True for w in list(heads)})
    sides = {w: k for k, ws in lexicon.table("layout_side").items() for w in ws if " " not in w}
    numbers = {w: int(k) for k, ws in lexicon.table("numbers").items() if k.isdigit() for w in ws}
    i = 1 if words[:1] and words[0] in ARTICLES else 0
    side = None
    if i < len(words) and words[i] in sides and i + 1 < len(words) and words[i + 1] in heads:
        side, i = sides[words[i]], i + 1
    if i >= len(words) or words[i] not in heads:
        return None
    many, i = heads[words[i]], i + 1
    size = None
    if words[i:i + 1] == ["of"] and i + 1 < len(words) and words[i + 1] in numbers:
        size, i = numbers[words[i + 1]], i + 2
        if i < len(words) and words[i] in PIECES:
            i += 1
    elif words[i:i + 1] == ["of"] and i + 1 < len(words) and words[i + 1] in PIECES:   # "stacks of blocks"
        i += 2
    rest = words[i:]
    if len(rest) == 3 and rest[0] in ("on", "at", "to", "in") and rest[1] in ("the", "my", "your") \
            and rest[2] in MIRROR:
        side, i = (MIRROR[rest[2]] if rest[1] == "my" else rest[2]), len(words)
    return StackPhrase(size, side, many) if i == len(words) else None
