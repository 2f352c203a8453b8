"""Grammar-constrained search of pocketsphinx's word lattice.

The trigram search (``search: lm``) keeps many word hypotheses in its lattice, but its best path
and n-best list are often not sentences of the grammar ("put the to the left of a cup"). Here the
lattice (written as HTK SLF) is intersected with the grammar's minimal DFA, whose arcs carry
probabilities counted from the same seeded grammar sample the trigram is trained on: the best
lattice paths that are grammar sentences are found by a k-best Viterbi over (lattice node, DFA
state). A path scores its words' acoustic log-likelihoods + ``lw`` x the DFA log-probability +
a word insertion penalty per word + a filler penalty per silence / noise segment.
"""
from __future__ import annotations

import heapq
import math
import re
from collections import defaultdict
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from assistant.speech.fsg import Automaton

if TYPE_CHECKING:
    from assistant.speech.grammar import CommandGrammar

_FIELD = re.compile(r"(\w+)=(\S+)")
_FILLERS = {"!NULL", "!SENT_START", "!SENT_END", "<s>", "</s>", "<sil>"}


@dataclass(frozen=True)
class Lattice:
    """A word lattice: node words and start times (s), links (source, target, acoustic log-lik)."""

    words: list[str]
    times: list[float]
    links: list[tuple[int, int, float]]
    start: int
    end: int


def read_slf(text: str) -> Lattice:
    """Parse pocketsphinx's HTK SLF output (``Lattice.write_htk``): words sit on nodes and a
    link's acoustic score is that of its source node's word up to the target node's time."""
    words: dict[int, str] = {}
    times: dict[int, float] = {}
    links: list[tuple[int, int, float]] = []
    header: dict[str, str] = {}
    for line in text.splitlines():
        if not line or line.startswith("#"):
            continue
        f = dict(_FIELD.findall(line))
        if "I" in f:
            word = f.get("W", "!NULL")
            words[int(f["I"])] = word if word.startswith("!") else word.lower()
            times[int(f["I"])] = float(f.get("t", 0.0))
        elif "J" in f:
            links.append((int(f["S"]), int(f["E"]), float(f.get("a", 0.0))))
        else:
            header.update(f)
    n = max(words, default=-1) + 1
    return Lattice([words.get(i, "!NULL") for i in range(n)], [times.get(i, 0.0) for i in range(n)],
                   links, int(header.get("start", 0)), int(header.get("end", 0)))


def is_filler(word: str) -> bool:
    return word in _FILLERS or word.startswith(("[", "!"))


@dataclass
class WeightedDfa:
    """A deterministic automaton with log-probabilities on its arcs and on stopping in a state."""

    arcs: dict[int, dict[str, tuple[int, float]]]
    stop: dict[int, float]
    start: int

    @classmethod
    def from_counts(cls, dfa: Automaton, sentences: list[list[str]], alpha: float = 0.1) -> "WeightedDfa":
        """Arc probabilities counted from ``sentences`` (walked through the DFA), add-``alpha`` smoothed."""
        index: dict[int, dict[str, int]] = defaultdict(dict)
        for s, w, d in dfa.arcs:
            index[s][w] = d
        start = next(iter(dfa.starts))
        counts: dict[int, dict[str, int]] = defaultdict(lambda: defaultdict(int))
        stops: dict[int, int] = defaultdict(int)
        for words in sentences:
            q, path = start, []
            for w in words:
                if w not in index[q]:
                    path = None
                    break
                path.append((q, w))
                q = index[q][w]
            if path is None or q not in dfa.finals:
                continue
            for s, w in path:
                counts[s][w] += 1
            stops[q] += 1
        arcs: dict[int, dict[str, tuple[int, float]]] = {}
        stop: dict[int, float] = {}
        for q in set(index) | set(dfa.finals):
            options = len(index[q]) + (q in dfa.finals)
            total = sum(counts[q].values()) + stops[q] + alpha * options
            arcs[q] = {w: (d, math.log((counts[q][w] + alpha) / total)) for w, d in index[q].items()}
            if q in dfa.finals:
                stop[q] = math.log((stops[q] + alpha) / total)
        return cls(arcs, stop, start)


def grammar_paths(lat: Lattice, dfa: WeightedDfa, lw: float, wip: float, filler_penalty: float,
                  k: int = 10) -> list[tuple[str, float]]:
    """Up to ``k`` best distinct grammar sentences in the lattice, (words, score), best first."""
    order = sorted(range(len(lat.words)), key=lambda i: lat.times[i])
    out_links: dict[int, list[tuple[int, float]]] = defaultdict(list)
    for s, e, a in lat.links:
        out_links[s].append((e, a))
    # beams[(node, q)]: word tuple -> best score, at most k distinct word tuples
    beams: dict[tuple[int, int], dict[tuple[str, ...], float]] = defaultdict(dict)
    beams[(lat.start, dfa.start)][()] = 0.0
    by_node: dict[int, list[int]] = defaultdict(list)
    by_node[lat.start].append(dfa.start)
    finals: dict[tuple[str, ...], float] = {}
    for node in order:
        word = lat.words[node]
        filler = node == lat.start or is_filler(word)
        for q in by_node.get(node, []):
            hyps = beams.pop((node, q), {})
            if not hyps:
                continue
            if filler:
                nq, step, add = q, (0.0 if node == lat.start else filler_penalty), None
            else:
                arc = dfa.arcs.get(q, {}).get(word)
                if arc is None:
                    continue
                nq, step, add = arc[0], lw * arc[1] + wip, word
            for e, a in out_links.get(node, []):
                for words, score in hyps.items():
                    w2 = words + (add,) if add else words
                    total = score + a + step
                    if e == lat.end:
                        if nq in dfa.stop:
                            total += lw * dfa.stop[nq]
                            if total > finals.get(w2, -math.inf):
                                finals[w2] = total
                        continue
                    beam = beams[(e, nq)]
                    if not beam:
                        by_node[e].append(nq)
                    if total > beam.get(w2, -math.inf):
                        beam[w2] = total
                        if len(beam) > k:
                            del beam[min(beam, key=beam.get)]
    best = heapq.nlargest(k, finals.items(), key=lambda kv: kv[1])
    return [(" ".join(w), s) for w, s in best]


def free_path(lat: Lattice, word_penalty: float, filler_penalty: float) -> float:
    """Score of the best lattice path under no grammar (every word costs ``word_penalty``)."""
    best = {lat.start: 0.0}
    out_links: dict[int, list[tuple[int, float]]] = defaultdict(list)
    for s, e, a in lat.links:
        out_links[s].append((e, a))
    for node in sorted(range(len(lat.words)), key=lambda i: lat.times[i]):
        if node not in best:
            continue
        step = 0.0 if node == lat.start else (filler_penalty if is_filler(lat.words[node]) else word_penalty)
        for e, a in out_links.get(node, []):
            best[e] = max(best.get(e, -math.inf), best[node] + a + step)
    return best.get(lat.end, -math.inf)


_DFAS: dict[tuple[str, int, int], WeightedDfa] = {}


def grammar_dfa(grammar: "CommandGrammar", n_sentences: int, seed: int,
                cache_dir: Path | None = None) -> WeightedDfa:
    """The grammar's minimal DFA weighted by the LM's own seeded sample (memoised per process;
    with ``cache_dir`` the automaton is also kept on disk, as the FSG search's file)."""
    from assistant.speech.fsg import cached_dfa, minimal_dfa  # noqa: PLC0415
    from assistant.speech.lm import corpus  # noqa: PLC0415

    key = (grammar.jsgf, n_sentences, seed)
    if key not in _DFAS:
        sample = [s.split() for s in corpus(grammar, n_sentences, seed)]
        dfa = minimal_dfa(grammar.parsed) if cache_dir is None else cached_dfa(grammar.parsed, grammar.jsgf, cache_dir)
        _DFAS[key] = WeightedDfa.from_counts(dfa, sample)
    return _DFAS[key]
