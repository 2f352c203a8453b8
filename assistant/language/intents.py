"""Conversation turns that are not commands: greetings, thanks, help, history, undo, "again", "the other one".

The acts and their wordings are the lexicon's ``conversation`` section; ``<n>`` is a count
("undo the last two moves"), ``<x>`` a description ("again with the blue block", "no, the left
one"). They are read before questions and commands, so "help" or "thanks" never opens a
teaching episode.
"""
from __future__ import annotations

import functools
from dataclasses import dataclass, field

from assistant.language.command import Reference
from assistant.language.lexicon import Lexicon
from assistant.language.tokens import normalise
from assistant.language.wordings import DescriptionSlots, bindings, compile_wordings, strip_prefixes

ACTS = ("greet", "thanks", "help", "abilities", "history", "undo", "put_back", "again", "other")
PREFIXES = ["robot", "hey robot", "ok", "okay", "please", "so", "oh", "ah", "um", "uh", "well", "and"]


@dataclass
class Intent:
    """One conversation act: its kind (an ACTS key), a count, and a description if it names one."""

    act: str
    text: str
    count: int | None = None            # "undo the last two moves" -> 2; "undo everything" -> -1 (all)
    reference: Reference | None = None  # "again with the blue block", "no, the left one"
    wording: str = ""
    corrections: list = field(default_factory=list)


class IntentReader:
    """The compiled conversation wordings of one lexicon."""

    def __init__(self, lexicon: Lexicon, parser) -> None:
        self.parser = parser
        self.numbers = {p: k for k, ps in lexicon.table("numbers").items() for p in ps}
        self.tables = {"<n>": self.numbers}
        self.wordings = compile_wordings(lexicon.table("conversation"), {"<n>"})

    def read(self, text: str) -> Intent | None:
        words, fixes = self.parser.speller.correct(normalise(text).split())
        words = strip_prefixes(words, PREFIXES, ("please", "robot", "now", "thanks"))
        if not words:
            return None
        slots = DescriptionSlots(self.parser)
        for w in self.wordings:
            for b in bindings(w.parts, words, self.tables):
                ref = slots.reference(b["<x>"]) if "<x>" in b else None
                if "<x>" in b and ref is None:
                    continue
                count = int(self.numbers[b["<n>"]]) if "<n>" in b else None
                if w.key == "undo" and any(t in w.parts for t in ("everything", "all")):
                    count = -1
                return Intent(w.key, text, count=count, reference=ref, wording=w.text, corrections=fixes)
        return None


@functools.lru_cache(maxsize=8)
def _reader(lexicon: Lexicon, model: str) -> IntentReader:
    from assistant.language.parser import _parser

    return IntentReader(lexicon, _parser(lexicon, model))


def parse_intent(text: str, lexicon: Lexicon | None = None, config=None) -> Intent | None:
    """The conversation act ``text`` is, or None (then it is a question or a command)."""
    from assistant.language.lexicon import load_lexicon
    from assistant.language.parser import _default_config

    config = config or _default_config()
    lexicon = lexicon or load_lexicon(config)
    return _reader(lexicon, config.language.spacy_model).read(text)
