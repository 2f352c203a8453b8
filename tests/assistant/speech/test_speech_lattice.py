"""Grammar-constrained lattice search, the weighted DFA and the calibrated confidence."""
from __future__ import annotations

import math

import numpy as np
import pytest

from assistant.speech.confidence import Calibration, fit_logistic, lattice_posterior
from assistant.speech.fsg import minimal_dfa
from assistant.speech.jsgf import JsgfGrammar
from assistant.speech.lattice import WeightedDfa, free_path, grammar_paths, read_slf

TOY = """#JSGF V1.0;
grammar toy;
public <s> = put it down | put the cup down | pick up the cup;
"""

# start -> put -> {it, the -> cup} -> down / to -> end; "to" is not a grammar word after "it"
SLF = """VERSION=1.0
start=0
end=8
N=9\tL=11
I=0\tt=0.00\tW=!SENT_START\tv=1
I=1\tt=0.10\tW=put\tv=1
I=2\tt=0.30\tW=it\tv=1
I=3\tt=0.30\tW=the\tv=1
I=4\tt=0.40\tW=cup\tv=1
I=5\tt=0.50\tW=down\tv=1
I=6\tt=0.50\tW=to\tv=1
I=7\tt=0.80\tW=!NULL\tv=1
I=8\tt=0.90\tW=!SENT_END\tv=1
J=0\tS=0\tE=1\ta=-5.0
J=1\tS=1\tE=2\ta=-20.0
J=2\tS=1\tE=3\ta=-22.0
J=3\tS=2\tE=5\ta=-30.0
J=4\tS=2\tE=6\ta=-10.0
J=5\tS=3\tE=4\ta=-15.0
J=6\tS=4\tE=5\ta=-20.0
J=7\tS=5\tE=7\ta=-25.0
J=8\tS=6\tE=7\ta=-20.0
J=9\tS=7\tE=8\ta=-4.0
J=10\tS=5\tE=8\ta=-40.0
"""


def _dfa() -> WeightedDfa:
    g = JsgfGrammar.parse(TOY)
    return WeightedDfa.from_counts(minimal_dfa(g), [["put", "it", "down"]] * 3 + [["put", "the", "cup", "down"]])


def test_read_slf():
    lat = read_slf(SLF)
    assert lat.start == 0 and lat.end == 8 and lat.words[2] == "it" and len(lat.links) == 11


def test_weighted_dfa_counts_and_normalises():
    dfa = _dfa()
    q = dfa.arcs[dfa.start]["put"][0]
    probs = {w: math.exp(lp) for w, (_, lp) in dfa.arcs[q].items()}
    assert probs["it"] > probs["the"] > 0.0
    assert sum(probs.values()) + math.exp(dfa.stop.get(q, -math.inf)) == pytest.approx(1.0)


def test_grammar_paths_skip_non_grammar_words_and_rank_by_score():
    lat, dfa = read_slf(SLF), _dfa()
    paths = grammar_paths(lat, dfa, lw=1.0, wip=0.0, filler_penalty=-1.0, k=5)
    words = [w for w, _ in paths]
    # "put it to" scores best acoustically but is not a sentence; both grammar readings are found
    assert set(words) == {"put it down", "put the cup down"}
    assert paths[0][1] >= paths[1][1]
    assert free_path(lat, 0.0, -1.0) > paths[0][1]       # the free path may use "to"


def test_lattice_posterior_shares_by_key():
    paths = [("put it down", -10.0), ("put the cup down", -10.0)]
    assert lattice_posterior(paths, "put it down", lambda w: w, 1.0) == pytest.approx(0.5)
    assert lattice_posterior(paths, "put it down", lambda w: "put", 1.0) == pytest.approx(1.0)
    assert lattice_posterior([], "put it down", lambda w: w, 1.0) == 0.0


def test_fit_logistic_separates_and_calibration_applies_it():
    rng = np.random.default_rng(0)
    x = rng.normal(size=(400, 2))
    y = (x[:, 0] - 0.5 * x[:, 1] + 0.3 * rng.normal(size=400) > 0).astype(float)
    w, b = fit_logistic(x, y, l2=1.0)
    assert w[0] > 0 > w[1]
    cal = Calibration({"a": float(w[0]), "b": float(w[1])}, b)
    assert cal({"a": 3.0, "b": -3.0}) > 0.95 and cal({"a": -3.0, "b": 3.0}) < 0.05
