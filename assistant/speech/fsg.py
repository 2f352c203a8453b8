"""The command grammar as a minimal word automaton, written in pocketsphinx's FSG format.

pocketsphinx turns JSGF into an FSG by copying every rule at every reference, which on our
lexicon grammar gives a huge, epsilon-laden automaton that takes seconds per sentence. The
language is small, though: here the JSGF tree is compiled to an NFA (Thompson), made
deterministic (subset construction) and minimal (Brzozowski: determinise the reverse twice),
so every state is a distinct "what may follow" and the decoder searches far fewer arcs.
"""
from __future__ import annotations

import hashlib
from collections import defaultdict
from dataclasses import dataclass
from pathlib import Path

from assistant.speech.jsgf import JsgfGrammar, Node
from robot.files import atomic_write

EPS = ""


@dataclass
class Automaton:
    """States 0..n-1, arcs (src, word, dst) with word "" for epsilon, start states, final states."""

    n: int
    arcs: list[tuple[int, str, int]]
    starts: set[int]
    finals: set[int]

    def accepts(self, words: list[str]) -> bool:
        cur = _closure(self.starts, _eps_index(self))
        index = _word_index(self)
        for w in words:
            cur = _closure({d for s in cur for d in index[s].get(w, ())}, _eps_index(self))
            if not cur:
                return False
        return bool(cur & self.finals)


def _eps_index(a: Automaton) -> dict[int, list[int]]:
    out: dict[int, list[int]] = defaultdict(list)
    for s, w, d in a.arcs:
        if w == EPS:
            out[s].append(d)
    return out


def _word_index(a: Automaton) -> dict[int, dict[str, list[int]]]:
    out: dict[int, dict[str, list[int]]] = defaultdict(lambda: defaultdict(list))
    for s, w, d in a.arcs:
        if w != EPS:
            out[s][w].append(d)
    return out


def _closure(states: set[int], eps: dict[int, list[int]]) -> set[int]:
    """``states`` and every state reached from them by epsilon arcs (only states with epsilon
    arcs are walked: a reversed DFA has none, and the subsets there are large)."""
    stack, seen = [s for s in states if s in eps], set(states)
    while stack:
        for d in eps.get(stack.pop(), ()):
            if d not in seen:
                seen.add(d)
                stack.append(d)
    return seen


def to_nfa(grammar: JsgfGrammar, rule: str | None = None,
           memo: dict[str, Automaton] | None = None) -> Automaton:
    """Thompson construction of one rule (default: the public rules); each referenced rule is
    embedded as its own minimal DFA (built bottom-up and memoised), which keeps the NFA small."""
    memo = {} if memo is None else memo
    arcs: list[tuple[int, str, int]] = []
    count = [0]

    def new() -> int:
        count[0] += 1
        return count[0] - 1

    def embed(sub: Automaton, s: int, t: int) -> None:
        base = count[0]
        count[0] += sub.n
        arcs.extend((base + a, w, base + b) for a, w, b in sub.arcs)
        arcs.extend((s, EPS, base + a) for a in sub.starts)
        arcs.extend((base + f, EPS, t) for f in sub.finals)

    def build(node: Node) -> tuple[int, int]:
        s, t = new(), new()
        k = node.kind
        if k == "word":
            arcs.append((s, node.value, t))
        elif k == "ref":
            if node.value not in memo:
                memo[node.value] = minimize(to_nfa(grammar, node.value, memo))
            embed(memo[node.value], s, t)
        elif k == "seq":
            cur = s
            for child in node.children:
                a, b = build(child)
                arcs.append((cur, EPS, a))
                cur = b
            arcs.append((cur, EPS, t))
        elif k == "alt":
            for child in node.children:
                a, b = build(child)
                arcs.extend([(s, EPS, a), (b, EPS, t)])
        else:  # opt / star / plus
            a, b = build(node.children[0])
            arcs.extend([(s, EPS, a), (b, EPS, t)])
            if k in ("opt", "star"):
                arcs.append((s, EPS, t))
            if k in ("star", "plus"):
                arcs.append((b, EPS, a))
        return s, t

    start, final = new(), new()
    if rule is not None:
        a, b = build(grammar.rules[rule])
        arcs.extend([(start, EPS, a), (b, EPS, final)])
    else:
        for name in grammar.public:
            a, b = build(Node("ref", name))
            arcs.extend([(start, EPS, a), (b, EPS, final)])
    return Automaton(count[0], arcs, {start}, {final})


def determinize(a: Automaton) -> Automaton:
    """Subset construction: an epsilon-free deterministic automaton with one start state."""
    eps, index = _eps_index(a), _word_index(a)
    first = frozenset(_closure(a.starts, eps))
    ids = {first: 0}
    todo = [first]
    arcs: list[tuple[int, str, int]] = []
    finals: set[int] = set()
    while todo:
        subset = todo.pop()
        sid = ids[subset]
        if subset & a.finals:
            finals.add(sid)
        moves: dict[str, set[int]] = defaultdict(set)
        for s in subset:
            for w, ds in index[s].items():
                moves[w].update(ds)
        for w, ds in sorted(moves.items()):
            target = frozenset(_closure(ds, eps))
            if target not in ids:
                ids[target] = len(ids)
                todo.append(target)
            arcs.append((sid, w, ids[target]))
    return Automaton(len(ids), arcs, {0}, finals)


def reverse(a: Automaton) -> Automaton:
    return Automaton(a.n, [(d, w, s) for s, w, d in a.arcs], set(a.finals), set(a.starts))


def minimize(a: Automaton) -> Automaton:
    """Brzozowski's algorithm: the minimal DFA of the language of ``a``."""
    return determinize(reverse(determinize(reverse(a))))


def minimal_dfa(grammar: JsgfGrammar) -> Automaton:
    """The grammar's minimal DFA; one public rule is already minimised while the NFA is built."""
    memo: dict[str, Automaton] = {}
    nfa = to_nfa(grammar, memo=memo)
    if len(grammar.public) == 1:
        return memo[grammar.public[0]]
    return minimize(nfa)


def read_fsg(text: str) -> Automaton:
    """The automaton of an FSG file written by ``fsg_text`` (its extra final state dropped)."""
    n = start = final = 0
    arcs: list[tuple[int, str, int]] = []
    finals: set[int] = set()
    for line in text.splitlines():
        parts = line.split()
        if not parts:
            continue
        if parts[0] == "NUM_STATES":
            n = int(parts[1])
        elif parts[0] == "START_STATE":
            start = int(parts[1])
        elif parts[0] == "FINAL_STATE":
            final = int(parts[1])
        elif parts[0] == "TRANSITION":
            src, dst = int(parts[1]), int(parts[2])
            if len(parts) == 4 and dst == final:
                finals.add(src)
            else:
                arcs.append((src, parts[4], dst))
    return Automaton(n - 1, arcs, {start}, finals)


def cached_dfa(grammar: JsgfGrammar, jsgf_text: str, cache_dir: Path) -> Automaton:
    """The grammar's minimal DFA, read back from its cached FSG file (built on first use: the
    conversation grammar takes tens of seconds to minimise here)."""
    return read_fsg(cached_fsg(grammar, jsgf_text, cache_dir).read_text(encoding="utf-8"))


def fsg_text(dfa: Automaton, name: str = "commands") -> str:
    """pocketsphinx FSG file text: one extra final state reached by epsilon from every final."""
    final = dfa.n
    out_degree: dict[int, int] = defaultdict(int)
    for s, _, _ in dfa.arcs:
        out_degree[s] += 1
    for f in dfa.finals:
        out_degree[f] += 1
    lines = [f"FSG_BEGIN {name}", f"NUM_STATES {dfa.n + 1}", f"START_STATE {next(iter(dfa.starts))}",
             f"FINAL_STATE {final}"]
    for s, w, d in dfa.arcs:
        lines.append(f"TRANSITION {s} {d} {1.0 / out_degree[s]:.6f} {w}")
    for f in sorted(dfa.finals):
        lines.append(f"TRANSITION {f} {final} {1.0 / out_degree[f]:.6f}")
    lines.append("FSG_END")
    return "\n".join(lines) + "\n"


FSG_VERSION = "1"


def cached_fsg(grammar: JsgfGrammar, jsgf_text: str, cache_dir: Path) -> Path:
    """The FSG file of the grammar's minimal DFA under ``cache_dir`` (built on first use, atomically)."""
    key = hashlib.sha1(f"{FSG_VERSION}|".encode() + jsgf_text.encode()).hexdigest()[:16]
    path = cache_dir / f"commands-{key}.fsg"
    if not path.is_file():
        atomic_write(path, fsg_text(minimal_dfa(grammar)))
    return path
