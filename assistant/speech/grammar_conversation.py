"""The spoken conversation: questions, first contact, history / undo / corrections, taught words.

Rules added to the command grammar (grammar.py), generated from the lexicon sections the typed
readers match: ``conversation`` and ``numbers`` (assistant/language/intents.py), ``questions``
with ``question_prefixes`` / ``question_relations`` / ``question_comparatives`` /
``question_attributes`` (questions.py) and ``teach_words`` (assistant/dialog/teach_words.py),
with each reader's own prefix words. A wording's slots become rules: ``<x>`` / ``<y>`` a
description (``<about>``: a referring expression with one landmark, or a pronoun), ``<rel>``,
``<cmp>``, ``<attr>`` and ``<n>`` their tables, ``<k>`` a word the lexicon knows and ``<w>`` a
word the user has taught. A word never taught is not in the recogniser's vocabulary, so it
cannot be heard: it is taught typed (or in a script) first, then it can be spoken.

Every JSGF reference becomes its own copy in the word automaton of the lattice search
(assistant/speech/fsg.py), so wordings that share what follows a description share one copy
of it ("what is in | what is inside | show me what is in" + <about>).
"""
from __future__ import annotations

import re
from typing import Iterable

from assistant.language.lexicon import Lexicon

# The typed readers' slots and the rule each becomes here.
SLOT_RULES = {"<x>": "about", "<y>": "about", "<rel>": "q_rel", "<cmp>": "q_cmp", "<attr>": "q_attr",
              "<n>": "number", "<k>": "known", "<w>": "taught"}
DESCRIPTION = "<about>"
_WORD = re.compile(r"^[a-z][a-z']*$")

Seq = tuple[str, ...]


def _tokens(phrase: str, available: set[str]) -> Seq | None:
    """A wording as JSGF tokens; None when a word cannot be spoken or a slot has no words."""
    out: list[str] = []
    for part in phrase.lower().split():
        if part.startswith("<"):
            rule = SLOT_RULES.get(part)
            if rule is None or rule not in available:
                return None
            out.append(f"<{rule}>")
        elif _WORD.match(part):
            out.append(part)
        else:
            return None
    return tuple(out) or None


def _seq_alt(seqs: Iterable[Seq]) -> str:
    """A grouped alternation of token sequences; an empty sequence among them makes it optional."""
    uniq = sorted(set(seqs))
    empty = () in uniq
    body = " | ".join(" ".join(s) for s in uniq if s)
    if not body:
        return ""
    return f"[{body}]" if empty else f"({body})"


def factor(seqs: Iterable[Seq]) -> list[tuple[str, int]]:
    """JSGF alternatives of the wordings, each with the number of wordings it covers (its sampling
    weight). Wordings without a description are listed as they are; the others are grouped by
    what follows their first description, and groups with the same words before it are merged,
    so ``(heads) <about> (tails)`` is one copy of the description; tails are factored again."""
    plain: list[Seq] = []
    tails: dict[Seq, set[Seq]] = {}
    for s in dict.fromkeys(seqs):
        if DESCRIPTION not in s:
            plain.append(s)
            continue
        i = s.index(DESCRIPTION)
        tails.setdefault(s[i + 1:], set()).add(s[:i])
    out = [(" ".join(s), 1) for s in plain if s]
    merged: dict[frozenset[Seq], list[Seq]] = {}
    for tail, heads in tails.items():
        merged.setdefault(frozenset(heads), []).append(tail)
    for heads, group in sorted(merged.items(), key=lambda kv: sorted(kv[0])):
        head = _seq_alt(heads)
        inner = factor(group)
        if not inner:
            rest = ""
        else:
            body = " | ".join(f"/{n}/ {text}" for text, n in inner)
            rest = f"[{body}]" if () in group else f"({body})"
        out.append((" ".join(p for p in (head, DESCRIPTION, rest) if p), len(heads) * len(group)))
    return out


def _alternation(pairs: list[tuple[str, int]]) -> str:
    return " | ".join(f"/{n}/ {text}" for text, n in pairs)


def _table_words(lex: Lexicon, section: str) -> list[str]:
    return [p for v in lex.table(section).values() for p in v if all(_WORD.match(w) for w in p.split())]


def _words_alt(phrases: Iterable[str]) -> str:
    return " | ".join(sorted({" ".join(p.split()) for p in phrases
                              if p.strip() and all(_WORD.match(w) for w in p.split())}))


def conversation_rules(lex: Lexicon, taught: Iterable[str], intent_prefixes: Iterable[str],
                       teach_prefixes: Iterable[str]) -> dict[str, str]:
    """Rule name -> JSGF expansion of the conversation rules, ending with ``talk``: their
    weighted alternation (one of the utterance's alternatives). ``taught``: the user's taught
    words; the prefixes: the words each typed reader strips before a wording."""
    r: dict[str, str] = {}
    r["q_rel"] = _words_alt(_table_words(lex, "question_relations"))
    r["q_cmp"] = _words_alt(_table_words(lex, "question_comparatives"))
    r["q_attr"] = _words_alt(_table_words(lex, "question_attributes"))
    r["number"] = _words_alt(_table_words(lex, "numbers"))
    r["known"] = "<name> | <color> | <shape> | <material>"
    r["taught"] = _words_alt(taught)
    r["about"] = "/4/ <ref0> | /1/ <anaphor>"
    r = {k: v for k, v in r.items() if v}
    available = set(r)
    sections = {"question": ("questions", lex.list("question_prefixes")),
                "intent": ("conversation", list(intent_prefixes)),
                "teach_word": ("teach_words", list(teach_prefixes))}
    talk: list[tuple[str, int]] = []
    for rule, (section, prefixes) in sections.items():
        seqs = [t for phrases in lex.table(section).values() for p in phrases
                if (t := _tokens(p, available)) is not None]
        if not seqs:
            continue
        r[rule] = _alternation(factor(seqs))
        pre = _words_alt(prefixes)
        if pre:
            r[f"{rule}_prefix"] = pre
        lead = f"[<{rule}_prefix>] " if pre else ""
        talk.append((f"{lead}<{rule}>", len(seqs)))
    if talk:
        r["talk"] = " | ".join(f"/{w}/ {text}" for text, w in _share(talk))
    return r


# Share of the conversation's sampled sentences per part, whatever its number of wordings
# (questions have ~800 expanded wordings, the teaching forms ~100).
TALK_SHARE = {"<question>": 5, "<intent>": 3, "<teach_word>": 1}


def _share(talk: list[tuple[str, int]]) -> list[tuple[str, int]]:
    return [(text, next((w for k, w in TALK_SHARE.items() if text.endswith(k)), 1)) for text, _ in talk]
