"""The minimal word automaton accepts exactly the grammar's language; FSG text is well formed."""
from __future__ import annotations

import random

from assistant.speech.fsg import determinize, fsg_text, minimal_dfa, to_nfa
from assistant.speech.jsgf import JsgfGrammar

TOY = """#JSGF V1.0;
grammar toy;
public <s> = <verb> <np> [<pp>] | cancel;
<verb> = pick up | grab;
<np> = the [<adj> ([and] <adj>)*] (block | cup);
<adj> = red | leftmost;
<pp> = on <np>;
"""


def test_minimal_dfa_has_the_grammar_language():
    g = JsgfGrammar.parse(TOY)
    nfa, dfa, small = to_nfa(g), determinize(to_nfa(g)), minimal_dfa(g)
    rng = random.Random(0)
    samples = [g.sample(rng) for _ in range(200)]
    near_misses = [s[:-1] for s in samples if len(s) > 1] + [s + ["cup"] for s in samples] + [["pick", "up"], ["the", "cup"]]
    for words in samples:
        assert nfa.accepts(words) and dfa.accepts(words) and small.accepts(words)
    for words in near_misses:
        assert small.accepts(words) == g.accepts(" ".join(words)), words
    assert small.n <= dfa.n
    # deterministic: at most one arc per (state, word)
    keys = [(s, w) for s, w, _ in small.arcs]
    assert len(keys) == len(set(keys))


def test_fsg_text_format():
    text = fsg_text(minimal_dfa(JsgfGrammar.parse(TOY)), "toy")
    lines = text.splitlines()
    assert lines[0] == "FSG_BEGIN toy" and lines[-1] == "FSG_END"
    n = int(lines[1].split()[1])
    final = int(lines[3].split()[1])
    assert final == n - 1
    outgoing: dict[int, float] = {}
    for line in lines[4:-1]:
        parts = line.split()
        assert parts[0] == "TRANSITION" and 0 <= int(parts[1]) < n and 0 <= int(parts[2]) < n
        outgoing[int(parts[1])] = outgoing.get(int(parts[1]), 0.0) + float(parts[3])
    assert all(abs(p - 1.0) < 1e-3 for p in outgoing.values())


def test_the_cached_automaton_reads_back_as_the_minimal_dfa(tmp_path):
    from assistant.speech.fsg import cached_dfa, read_fsg  # noqa: PLC0415

    g = JsgfGrammar.parse(TOY)
    small = minimal_dfa(g)
    back = read_fsg(fsg_text(small))
    assert (back.n, sorted(back.arcs), back.starts, back.finals) == (small.n, sorted(small.arcs), small.starts, small.finals)
    assert sorted(cached_dfa(g, TOY, tmp_path).arcs) == sorted(small.arcs)
    assert sorted(cached_dfa(g, TOY, tmp_path).arcs) == sorted(small.arcs)     # the second time from the file
