"""A small JSGF reader: one grammar text, used as an acceptance test and a sentence sampler.

The command grammar is generated as JSGF (``grammar.py``). This module reads it back into a
tree so that the same grammar gives (a) ``accepts(text)`` (a memoised chart parse), the in-grammar check of every back
end, (b) ``sample(rng)``, random sentences that train the decoder's n-gram language model, and
(c) ``words()``, the vocabulary (pronunciations, the Vosk word list). Supported: words,
<rule> references, ( ), [ ], |, * and +; weights (/w/) set sampling odds; recursion is refused.
"""
from __future__ import annotations

import random
import re
from dataclasses import dataclass

from assistant.speech.errors import SpeechError

_RULE = re.compile(r"^\s*(public\s+)?<([\w.]+)>\s*=\s*(.*?);\s*$", re.S)
_TOKEN = re.compile(r"<[\w.]+>|/[^/]*/|[()\[\]|*+]|[^\s()\[\]|*+<>/;]+")


@dataclass(frozen=True)
class Node:
    """One expansion: kind is word | ref | seq | alt | opt | star | plus."""

    kind: str
    value: str = ""
    children: tuple["Node", ...] = ()
    weights: tuple[float, ...] = ()          # alt only: JSGF /w/ weights (sampling odds)


def _parse_expansion(tokens: list[str], rule: str) -> Node:
    pos = 0

    def alternatives() -> Node:
        nonlocal pos
        alts: list[Node] = []
        weights: list[float] = []
        weight = 1.0
        seq: list[Node] = []
        while pos < len(tokens) and tokens[pos] not in ")]":
            tok = tokens[pos]
            pos += 1
            if tok.startswith("/"):
                try:
                    weight = float(tok.strip("/"))
                except ValueError:
                    raise SpeechError(f"JSGF: bad weight {tok} in rule <{rule}>") from None
            elif tok == "|":
                alts.append(Node("seq", children=tuple(seq)))
                weights.append(weight)
                seq, weight = [], 1.0
            elif tok in "([":
                inner = alternatives()
                close = ")" if tok == "(" else "]"
                if pos >= len(tokens) or tokens[pos] != close:
                    raise SpeechError(f"JSGF: missing '{close}' in rule <{rule}>")
                pos += 1
                seq.append(inner if tok == "(" else Node("opt", children=(inner,)))
            elif tok in "*+":
                if not seq:
                    raise SpeechError(f"JSGF: '{tok}' with nothing before it in rule <{rule}>")
                seq[-1] = Node("star" if tok == "*" else "plus", children=(seq[-1],))
            elif tok.startswith("<"):
                seq.append(Node("ref", tok[1:-1]))
            else:
                seq.append(Node("word", tok.lower()))
        alts.append(Node("seq", children=tuple(seq)))
        weights.append(weight)
        return alts[0] if len(alts) == 1 else Node("alt", children=tuple(alts), weights=tuple(weights))

    node = alternatives()
    if pos != len(tokens):
        raise SpeechError(f"JSGF: unbalanced brackets in rule <{rule}>")
    return node


@dataclass
class JsgfGrammar:
    """Rules of one JSGF grammar as expansion trees, and the public (top) rule names."""

    rules: dict[str, Node]
    public: tuple[str, ...]

    @classmethod
    def parse(cls, text: str) -> "JsgfGrammar":
        body = "\n".join(line for line in text.splitlines()
                         if not line.strip().startswith(("#JSGF", "grammar ", "//")))
        rules: dict[str, Node] = {}
        public: list[str] = []
        for stmt in body.split(";"):
            if not stmt.strip():
                continue
            m = _RULE.match(stmt + ";")
            if not m:
                raise SpeechError(f"JSGF: cannot read the rule '{stmt.strip()[:60]}'")
            tokens = _TOKEN.findall(m.group(3))
            rules[m.group(2)] = _parse_expansion(tokens, m.group(2))
            if m.group(1):
                public.append(m.group(2))
        if not public:
            raise SpeechError("JSGF: the grammar has no public rule")
        grammar = cls(rules, tuple(public))
        for name in public:
            grammar._check(name, ())
        return grammar

    def _check(self, name: str, stack: tuple[str, ...]) -> None:
        if name in stack:
            raise SpeechError(f"JSGF: rule <{name}> is recursive ({' -> '.join(stack + (name,))})")
        if name not in self.rules:
            raise SpeechError(f"JSGF: rule <{name}> is used but not defined")
        for ref in _refs(self.rules[name]):
            self._check(ref, stack + (name,))

    def words(self) -> set[str]:
        """Every terminal word of the grammar."""
        out: set[str] = set()
        for node in self.rules.values():
            out.update(_words(node))
        return out

    def accepts(self, text: str) -> bool:
        """Is the whitespace-normalised lower-case ``text`` a sentence of the grammar?"""
        words = tuple(text.lower().split())
        if not words:
            return False
        memo: dict[tuple[int, int], frozenset[int]] = {}
        return any(len(words) in self._ends(Node("ref", n), words, 0, memo) for n in self.public)

    def _ends(self, node: Node, words: tuple[str, ...], i: int,
              memo: dict[tuple[int, int], frozenset[int]]) -> frozenset[int]:
        """Positions where ``node`` can end when it starts at word ``i`` (memoised chart parse)."""
        key = (id(node), i)
        if key in memo:
            return memo[key]
        k = node.kind
        if k == "word":
            out = frozenset({i + 1}) if i < len(words) and words[i] == node.value else frozenset()
        elif k == "ref":
            out = self._ends(self.rules[node.value], words, i, memo)
        elif k == "seq":
            cur = frozenset({i})
            for child in node.children:
                cur = frozenset().union(*(self._ends(child, words, j, memo) for j in cur)) if cur else cur
            out = cur
        elif k == "alt":
            out = frozenset().union(*(self._ends(c, words, i, memo) for c in node.children))
        elif k == "opt":
            out = frozenset({i}) | self._ends(node.children[0], words, i, memo)
        else:  # star / plus: closure over repetitions that consume words
            reached: set[int] = set() if k == "plus" else {i}
            frontier = {i}
            while frontier:
                nxt = set()
                for j in frontier:
                    nxt |= {e for e in self._ends(node.children[0], words, j, memo) if e > j}
                frontier = nxt - reached
                reached |= nxt
            out = frozenset(reached)
        memo[key] = out
        return out

    def sample(self, rng: random.Random, rule: str | None = None, p_optional: float = 0.5,
               p_repeat: float = 0.3, odds: dict[str, float] | None = None) -> list[str]:
        """One random sentence: alternatives by weight, loops geometric, optionals with
        ``odds[last symbol of the optional]`` (a rule name or word) or else ``p_optional``."""
        out: list[str] = []
        self._odds = odds or {}
        self._emit(Node("ref", rule or self.public[0]), rng, p_optional, p_repeat, out)
        return out

    def _emit(self, node: Node, rng, p_opt: float, p_rep: float, out: list[str]) -> None:
        k = node.kind
        if k == "word":
            out.append(node.value)
        elif k == "ref":
            self._emit(self.rules[node.value], rng, p_opt, p_rep, out)
        elif k == "seq":
            for child in node.children:
                self._emit(child, rng, p_opt, p_rep, out)
        elif k == "alt":
            self._emit(rng.choices(node.children, weights=node.weights)[0], rng, p_opt, p_rep, out)
        elif k == "opt":
            if rng.random() < self._odds.get(_last_symbol(node), p_opt):
                self._emit(node.children[0], rng, p_opt, p_rep, out)
        else:  # star / plus: at least one for plus, then repeat with p_rep (capped at 4)
            n = 1 if k == "plus" else 0
            while n < 4 and rng.random() < p_rep:
                n += 1
            for _ in range(n):
                self._emit(node.children[0], rng, p_opt, p_rep, out)

def _last_symbol(node: Node) -> str:
    """The last rule name or word inside an expansion (keys the sampling odds of optionals)."""
    if node.kind in ("word", "ref"):
        return node.value
    for child in reversed(node.children):
        found = _last_symbol(child)
        if found:
            return found
    return ""


def _refs(node: Node) -> set[str]:
    if node.kind == "ref":
        return {node.value}
    return set().union(*(_refs(c) for c in node.children)) if node.children else set()


def _words(node: Node) -> set[str]:
    if node.kind == "word":
        return {node.value}
    return set().union(*(_words(c) for c in node.children)) if node.children else set()
