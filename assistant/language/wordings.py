"""Whole-utterance wordings with slots: the matcher behind questions and conversation turns.

A wording ("what is in <y>", "undo the last <n> moves") is literal words and slots. ``<x>`` /
``<y>`` take any words (the caller checks they parse as descriptions), ``<w>`` one word; a constrained slot
(``<rel>``, ``<cmp>``, ``<n>``) takes only a phrase of its table. Wordings are tried most
literal words first (a constrained slot counts half), ties in section order.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Iterator

FREE_SLOTS = ("<x>", "<y>")
WORD_SLOTS = ("<w>",)        # exactly one word, any (a word being taught)


@dataclass(frozen=True)
class Wording:
    """One compiled wording of a section key (a question form or a conversation act)."""

    key: str
    text: str
    parts: tuple[str, ...]
    literal: float


def compile_wordings(table: dict[str, list[str]], constrained: set[str]) -> list[Wording]:
    """The wordings of a lexicon table, in matching order."""
    keys = list(table)
    out = []
    for key, phrases in table.items():
        for phrase in phrases:
            parts = tuple(phrase.split())
            literal = sum(1.0 for p in parts if not p.startswith("<")) + sum(0.5 for p in parts if p in constrained)
            out.append(Wording(key, phrase, parts, literal))
    return sorted(out, key=lambda w: (-w.literal, keys.index(w.key)))


def bindings(parts: tuple[str, ...], words: list[str], tables: dict[str, dict[str, str]],
             i: int = 0, bound: dict[str, str] | None = None) -> Iterator[dict[str, str]]:
    """Every way ``words[i:]`` matches ``parts``; a free slot takes its longest span first (a
    relation word said late splits "the block on the left | to the right of | the cup" before
    "the block | on | the left ...")."""
    bound = {} if bound is None else bound
    if not parts:
        if i == len(words):
            yield dict(bound)
        return
    head, rest = parts[0], parts[1:]
    if head in WORD_SLOTS:
        if i < len(words):
            bound[head] = words[i]
            yield from bindings(rest, words, tables, i + 1, bound)
            del bound[head]
        return
    if head in FREE_SLOTS:
        for end in range(len(words) - len(rest), i, -1):
            bound[head] = " ".join(words[i:end])
            yield from bindings(rest, words, tables, end, bound)
            del bound[head]
        return
    if head in tables:
        for n in range(min(6, len(words) - i), 0, -1):
            phrase = " ".join(words[i:i + n])
            if phrase in tables[head]:
                bound[head] = phrase
                yield from bindings(rest, words, tables, i + n, bound)
                del bound[head]
        return
    if i < len(words) and words[i] == head:
        yield from bindings(rest, words, tables, i + 1, bound)


def strip_prefixes(words: list[str], prefixes: list[str], suffixes: tuple[str, ...] = ()) -> list[str]:
    """Drop leading ``prefixes`` (longest first, repeatedly) and trailing ``suffixes`` (words or
    phrases, longest first: "right now" goes whole, not leaving "right"), never emptying the
    utterance."""
    split = [p.split() for p in sorted(prefixes, key=len, reverse=True)]
    changed = True
    while changed and words:
        changed = False
        for p in split:
            if words[:len(p)] == p and len(words) > len(p):
                words, changed = words[len(p):], True
                break
    ends = [e.split() for e in sorted(suffixes, key=lambda e: len(e.split()), reverse=True)]
    changed = True
    while changed:
        changed = False
        for e in ends:
            if len(words) > len(e) and words[-len(e):] == e:
                words, changed = words[:-len(e)], True
                break
    return words


class DescriptionSlots:
    """Parses a free slot's words as a description with the command parser, cached per phrase."""

    def __init__(self, parser) -> None:
        self.parser = parser
        self.cache: dict[str, object] = {}

    def reference(self, phrase: str):
        if phrase not in self.cache:
            from assistant.language.errors import LanguageError
            try:
                cmd = self.parser.parse(phrase)
                ok = cmd.kind == "answer" and cmd.target is not None and cmd.destination is None
                self.cache[phrase] = cmd.target if ok else None
            except LanguageError:
                self.cache[phrase] = None
        return self.cache[phrase]
