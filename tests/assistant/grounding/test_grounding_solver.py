"""Exhaustive (paper Eq. 3) and factorized solvers agree on thousands of random instances."""
from __future__ import annotations

import itertools

import numpy as np
import pytest

from assistant.grounding.solver import SOLVERS, Edge, Factors, solve, solve_exhaustive, solve_factorized
from assistant.grounding.errors import GroundingError


def random_factors(rng: np.random.Generator, n: int, m: int) -> Factors:
    """A random chain/tree: variable k > 0 links to a random earlier variable (or none)."""
    unary = rng.random((n, m)) ** rng.uniform(0.5, 4.0)
    unary[rng.random((n, m)) < 0.15] = 0.0
    edges = []
    for k in range(1, n):
        if rng.random() < 0.85:
            edges.append(Edge(child=k, parent=int(rng.integers(0, k)), matrix=rng.random((m, m)) ** 2))
    return Factors(unary=unary, edges=edges, target=int(rng.integers(0, n)))


def brute_force(f: Factors) -> tuple[np.ndarray, np.ndarray]:
    """Literal loop over all M^N assignments (the paper's wording), for the reference numbers."""
    n, m = f.shape
    mx, sm = np.zeros(m), np.zeros(m)
    for g in itertools.product(range(m), repeat=n):
        b = np.prod([f.unary[k, g[k]] for k in range(n)])
        for e in f.edges:
            b *= 0.0 if g[e.child] == g[e.parent] else e.matrix[g[e.child], g[e.parent]]
        mx[g[f.target]] = max(mx[g[f.target]], b)
        sm[g[f.target]] += b
    return mx, sm


def belief(f: Factors, g: np.ndarray) -> float:
    b = float(np.prod([f.unary[k, g[k]] for k in range(f.shape[0])]))
    for e in f.edges:
        b *= 0.0 if g[e.child] == g[e.parent] else float(e.matrix[g[e.child], g[e.parent]])
    return b


def test_solvers_agree_on_random_instances():
    rng = np.random.default_rng(1234)
    for trial in range(3000):
        f = random_factors(rng, int(rng.integers(1, 5)), int(rng.integers(1, 7)))
        ex, fa = solve_exhaustive(f), solve_factorized(f)
        np.testing.assert_allclose(fa.max_marginal, ex.max_marginal, rtol=1e-9, atol=1e-300)
        np.testing.assert_allclose(fa.marginal, ex.marginal, rtol=1e-9, atol=1e-300)
        if ex.best_belief > 0:
            top = ex.max_marginal.max()
            if np.sum(ex.max_marginal >= top * (1 - 1e-9)) == 1:    # unique argmax
                assert int(fa.max_marginal.argmax()) == int(ex.max_marginal.argmax())
            for t in range(f.shape[1]):                             # each assignment attains its max-marginal
                assert belief(f, fa.assignments[t]) == pytest.approx(ex.max_marginal[t], rel=1e-9, abs=1e-300)
                assert belief(f, ex.assignments[t]) == pytest.approx(ex.max_marginal[t], rel=1e-9, abs=1e-300)
                assert fa.assignments[t, f.target] == t


def test_solvers_match_literal_enumeration():
    rng = np.random.default_rng(7)
    for _ in range(200):
        f = random_factors(rng, int(rng.integers(1, 4)), int(rng.integers(1, 5)))
        mx, sm = brute_force(f)
        for name in SOLVERS:
            r = solve(f, name)
            np.testing.assert_allclose(r.max_marginal, mx, rtol=1e-9, atol=1e-300)
            np.testing.assert_allclose(r.marginal, sm, rtol=1e-9, atol=1e-300)


def test_landmark_is_never_the_target_itself():
    # one object fits both descriptions far better than the other: the solver must still split them
    f = Factors(unary=np.array([[0.9, 0.1], [0.9, 0.1]]),
                edges=[Edge(child=1, parent=0, matrix=np.ones((2, 2)))], target=1)
    for name in SOLVERS:
        r = solve(f, name)
        assert r.max_marginal.tolist() == pytest.approx([0.9 * 0.1, 0.1 * 0.9])
        assert r.assignments[0].tolist() == [1, 0]


def test_exhaustive_refuses_huge_tables_and_unknown_solver():
    f = Factors(unary=np.ones((5, 100)), edges=[], target=0)
    with pytest.raises(GroundingError, match="factorized"):
        solve(f, "exhaustive")
    assert solve(f, "factorized").marginal.shape == (100,)
    with pytest.raises(GroundingError, match="grounding.solver"):
        solve(f, "greedy")


def test_benchmark_rows_shape_and_agreement(config):
    from assistant.grounding.timing import benchmark_solvers

    rows = benchmark_solvers(rows=((6, 3), (100, 5)), repeats=3, config=config)
    assert [(r.objects, r.references, r.solver, r.feasible) for r in rows] == [
        (6, 3, "exhaustive", True), (6, 3, "factorized", True),
        (100, 5, "exhaustive", False), (100, 5, "factorized", True)]
    assert rows[0].agree is True and rows[1].agree is True
    assert rows[2].median_ms is None and rows[3].median_ms > 0
