"""Defining a task in words as a sequence of learned tasks.

"tidy up means put away the blocks and then stack the cups" and "to tidy up, first put away
the blocks, then stack the cups" name a task word and its steps. Each step is read by the
command parser and must be a task command ("stack the cups": the task word with its own
objects and criterion); whether the word is known, and whether the task would contain itself,
is ``tasks.composite.compose``'s to judge. A sentence whose first step is no task command
("ruby means red") is not a definition: it is left to the other readers.
"""
from __future__ import annotations

import re
from dataclasses import dataclass

from assistant.language.command import Command
from assistant.language.errors import LanguageError
from assistant.language.parser import parse, task_lemma
from tasks.definition import ObjectFilter, TaskStep

_WORD = r"[a-z]+(?: [a-z]+){0,2}?"
_FORMS = (re.compile(rf"^(?:to )?(?P<word>{_WORD}) (?:means|is when you|is when i want you to) (?:to )?(?P<body>.+)$"),
          re.compile(rf"^to (?P<word>{_WORD})(?:,| first| you| i want you to) ,?(?P<body>.+)$"))
_JOINS = re.compile(r"\s*(?:,\s*(?:and\s+)?then\b|\band then\b|\bthen\b|\band after that\b|\bafter that\b|"
                    r"\band finally\b|\bfinally\b|\bnext\b|;|,)\s*")
_LEAD = re.compile(r"^(?:first(?: of all)?|you|please)\s+")


@dataclass(frozen=True)
class Definition:
    """A task word and its steps as said (``refusal``: a step that is not a task command)."""

    word: str
    steps: tuple[TaskStep, ...]
    refusal: str | None = None


def _clean(text: str) -> str:
    s = text.lower().strip().rstrip(".!")
    return re.sub(r"\s+", " ", s)


def _pieces(body: str) -> list[str]:
    parts = [_LEAD.sub("", p.strip()) for p in _JOINS.split(body)]
    return [p for p in parts if p and p not in ("and", "first")]


def _as_step(cmd: Command) -> TaskStep:
    objects: ObjectFilter | None = object_filter(cmd) if cmd.target is not None else None
    return TaskStep(cmd.task or cmd.verb, objects, cmd.criterion)


def _read_step(text: str, lexicon, config) -> Command | None:
    """The task command of one step; "A and B" is two steps when neither half alone is one."""
    try:
        cmd = parse(text, lexicon, config)
    except LanguageError:
        return None
    return cmd if cmd.kind == "task" else None


def read_definition(text: str, lexicon, config) -> Definition | None:
    """The definition ``text`` states, or None when it is no task definition."""
    s = _clean(text)
    for form in _FORMS:
        m = form.match(s)
        if m is None:
            continue
        word = task_lemma(m.group("word"))
        pieces: list[tuple[str, Command | None]] = []     # a piece, and its task command if already read
        for p in _pieces(m.group("body")):
            read = _read_step(p, lexicon, config)
            if read is None and " and " in p:
                pieces += [(q.strip(), None) for q in p.split(" and ") if q.strip()]
            else:
                pieces.append((p, read))
        if not pieces:
            continue
        steps: list[TaskStep] = []
        for i, (piece, read) in enumerate(pieces):
            try:
                cmd = read or parse(piece, lexicon, config)
            except LanguageError as e:
                if i == 0:
                    break
                return Definition(word, tuple(steps), f"In step {i + 1} of {word} (\"{piece}\"): {e}")
            if cmd.kind != "task":
                if i == 0:
                    break                        # "ruby means red": not a task definition
                return Definition(word, tuple(steps), f"Step {i + 1} of {word} (\"{piece}\") is not a task I "
                                                      "could learn; each step must be a task such as "
                                                      "\"stack the cups\" or \"sort the blocks by size\".")
            steps.append(_as_step(cmd))
        else:
            return Definition(word, tuple(steps))
    return None


def object_filter(cmd: Command) -> ObjectFilter:
    """The objects a task word quantifies over, from its noun phrase ("the red blocks")."""
    ref = cmd.target
    if ref is None or ref.chain is None:
        return ObjectFilter()
    node = ref.chain.target_node
    attrs = {k: v for k, v in (("color", node.color), ("shape", node.shape), ("material", node.material)) if v}
    return ObjectFilter(name=node.name if node.name not in (None, "object") else None, attributes=attrs)
