"""Compound commands: several steps in one utterance.

"pick up the red block and put it on the green one" and "put the cup in the box, then stack
..." split before a verb (``parser.parse_sequence``); "put the red block and the blue block in
the box" shares its verb and destination between two objects: it becomes one command per
object. "pick up X and Y" asks for two things in one hand: ``OneHand`` says so, so the dialog
can ask which first. An utterance the command grammar reads whole ("the block between the cup
and the box") is not split.
"""
from __future__ import annotations

from dataclasses import dataclass, replace

from assistant.language.command import Command
from assistant.language.parser import parse, parse_sequence
from assistant.language.tokens import normalise
from assistant.language.errors import LanguageError

_JOINS = (" and ", " then ", ",")
ACTIONS = ("pick", "put", "move")


@dataclass
class OneHand:
    """"pick up X and Y": two objects for one gripper."""

    first: Command
    second: Command


def split_compound(text: str, lexicon, config) -> list[Command] | OneHand | None:
    """The steps of a compound command, or None when ``text`` is one command (or not a command)."""
    norm = normalise(text)
    if not any(j in f" {norm} " or j in text for j in _JOINS):
        return None
    try:
        steps = parse_sequence(text, lexicon, config)
    except LanguageError:
        steps = []
    if len(steps) > 1 and all(s.kind in ACTIONS or s.kind == "task" for s in steps):
        return steps
    try:
        whole = parse(text, lexicon, config)
        if whole.kind in ACTIONS and whole.target is not None:
            return None
    except LanguageError:
        pass
    return _shared_verb(norm.split(), lexicon, config)


def _shared_verb(words: list[str], lexicon, config) -> list[Command] | OneHand | None:
    """"VERB A and B [DEST]" -> [VERB A DEST, VERB B DEST] (A read as a description, so "put
    the block on the right and ..." keeps "on the right" in A)."""
    for i, w in enumerate(words):
        if w != "and" or i == 0 or i == len(words) - 1:
            continue
        try:
            first = parse(" ".join(words[:i]), lexicon, config)
        except LanguageError:
            continue
        if first.kind not in ACTIONS or first.target is None or not first.verb:
            continue
        n = len(first.verb.split())
        if words[:n] != first.verb.split():
            continue
        try:
            second = parse(" ".join(words[:n] + words[i + 1:]), lexicon, config)
            alone = parse(" ".join(words[n:i]), lexicon, config)          # A as a bare description
        except LanguageError:
            continue
        if second.kind not in ACTIONS or second.target is None or alone.kind != "answer" or alone.target is None:
            continue
        if second.destination is None and second.kind == "pick":
            return OneHand(replace(first, destination=None, kind="pick", target=alone.target), second)
        first = Command(second.kind, first.verb, target=alone.target, destination=second.destination,
                        text=" ".join(words[:i]), references=[alone.target])
        return [first, second]
    return None
