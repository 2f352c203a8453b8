"""The factorized solver stays exact with a three-place factor ("between"): same numbers as exhaustive."""
from __future__ import annotations

import numpy as np
import pytest

from assistant.grounding.solver import Edge, Factors, Triple, solve_exhaustive, solve_factorized


@pytest.mark.parametrize("seed", range(12))
def test_triple_matches_exhaustive(seed):
    rng = np.random.default_rng(seed)
    m = int(rng.integers(3, 7))
    # X1, X2 landmarks; X3 between them; X4 left of X3; X5 a free landmark of X4's landmark chain
    unary = rng.random((5, m))
    f = Factors(unary=unary, target=3,
                edges=[Edge(child=3, parent=2, matrix=rng.random((m, m))),
                       Edge(child=4, parent=0, matrix=rng.random((m, m)))],
                triples=[Triple(child=2, a=0, b=1, tensor=rng.random((m, m, m)))])
    a, b = solve_exhaustive(f), solve_factorized(f)
    np.testing.assert_allclose(a.max_marginal, b.max_marginal, rtol=1e-9)
    np.testing.assert_allclose(a.marginal, b.marginal, rtol=1e-9)


@pytest.mark.parametrize("seed", range(6))
def test_float32_between_table_keeps_the_argmax(seed):
    """perception.spatial.between is float32 (speed at M = 100): same answer, sums to 1e-5."""
    rng = np.random.default_rng(100 + seed)
    m = 8
    f = Factors(unary=rng.random((3, m)), target=2,
                triples=[Triple(child=2, a=0, b=1, tensor=rng.random((m, m, m)).astype(np.float32))])
    a, b = solve_exhaustive(f), solve_factorized(f)
    np.testing.assert_allclose(a.max_marginal, b.max_marginal, rtol=1e-5)
    np.testing.assert_allclose(a.marginal, b.marginal, rtol=1e-5)
    assert int(a.max_marginal.argmax()) == int(b.max_marginal.argmax())
    best = int(a.max_marginal.argmax())
    assert list(a.assignments[best]) == list(b.assignments[best])
