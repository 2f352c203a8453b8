"""Grounding solvers for Eq. 3: the belief over all assignments of N references to M objects.

``b(g) = prod_n unary[n][g_n] * prod_edges R_e[g_child, g_parent]`` where ``unary[n]`` is the
product of variable n's attribute and group-relation likelihoods and each binary relation is
an edge between a reference and its landmark. Distinct objects for linked variables: the
diagonal of every edge matrix is zeroed (a landmark is never the object it locates); both
solvers apply exactly this constraint, so they agree.

* ``exhaustive`` -- the paper: evaluate all M^N assignments (vectorised enumeration).
* ``factorized`` -- ours: exact max-product and sum-product on the tree the chain forms,
  rooted at the target, O(N * M^2). Same numbers as ``exhaustive`` up to rounding.

Both return the target's max-marginal (best joint belief with the target fixed) and marginal
(sum over the other variables), and the best assignment of every variable for each target value.
"""
from __future__ import annotations

from collections import deque
from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from assistant.grounding.errors import GroundingError

EXHAUSTIVE_LIMIT = 20_000_000      # joint-table entries the exhaustive solver will enumerate


@dataclass
class Edge:
    """A binary relation: ``matrix[i, j]`` = p(relation | child = object i, parent = object j)."""

    child: int
    parent: int
    matrix: np.ndarray


@dataclass
class Triple:
    """A three-place relation: ``tensor[i, a, b]`` = p(relation | child = i, landmarks = a, b)."""

    child: int
    a: int
    b: int
    tensor: np.ndarray


@dataclass
class Factors:
    """Everything Eq. 3 needs, independent of language: N variables over M objects."""

    unary: np.ndarray                     # (N, M)
    edges: list[Edge] = field(default_factory=list)
    target: int = 0
    triples: list[Triple] = field(default_factory=list)

    @property
    def shape(self) -> tuple[int, int]:
        n, m = self.unary.shape
        return int(n), int(m)


@dataclass
class SolverResult:
    """Unnormalised target max-marginal and marginal; per-target-value best assignments."""

    max_marginal: np.ndarray              # (M,) max over the others of b(g) with g_target = m
    marginal: np.ndarray                  # (M,) sum over the others
    assignments: np.ndarray               # (M, N) best full assignment given g_target = m
    solver: str

    @property
    def best_belief(self) -> float:
        return float(self.max_marginal.max()) if self.max_marginal.size else 0.0


def _distinct(matrix: np.ndarray) -> np.ndarray:
    out = np.array(matrix, dtype=float, copy=True)
    np.fill_diagonal(out, 0.0)
    return out


def _distinct3(tensor: np.ndarray) -> np.ndarray:
    """The three-place table with every entry naming one object twice zeroed (a copy unless already so)."""
    idx = np.arange(tensor.shape[0])
    if not (tensor[idx, idx, :].any() or tensor[idx, :, idx].any() or tensor[:, idx, idx].any()):
        return tensor
    out = np.array(tensor, copy=True)
    out[idx, idx, :] = 0.0
    out[idx, :, idx] = 0.0
    out[:, idx, idx] = 0.0
    return out


def solve_exhaustive(f: Factors) -> SolverResult:
    """All M^N assignments (the paper's Eq. 2-3), as one joint table."""
    n, m = f.shape
    if float(m) ** n > EXHAUSTIVE_LIMIT:
        raise GroundingError(f"the exhaustive solver would enumerate {m}^{n} assignments; "
                             "set grounding.solver: factorized")
    joint = np.ones((m,) * n)
    for k in range(n):
        shape = [1] * n
        shape[k] = m
        joint = joint * f.unary[k].reshape(shape)
    for e in f.edges:
        mat = _distinct(e.matrix)
        if e.child > e.parent:
            mat = mat.T
        shape = [1] * n
        shape[e.child] = m
        shape[e.parent] = m
        joint = joint * mat.reshape(shape)
    for t in f.triples:
        scope = (t.child, t.a, t.b)
        ten = np.moveaxis(_distinct3(t.tensor), [0, 1, 2], list(np.argsort(np.argsort(scope))))
        shape = [1] * n
        for k in scope:
            shape[k] = m
        joint = joint * ten.reshape(shape)
    flat = np.moveaxis(joint, f.target, 0).reshape(m, -1)
    best = flat.argmax(axis=1)
    others = [k for k in range(n) if k != f.target]
    assign = np.zeros((m, n), dtype=int)
    assign[:, f.target] = np.arange(m)
    if others:
        idx = np.unravel_index(best, (m,) * (n - 1))
        for col, k in zip(idx, others):
            assign[:, k] = col
    return SolverResult(max_marginal=flat.max(axis=1), marginal=flat.sum(axis=1),
                        assignments=assign, solver="exhaustive")


def _factor_list(f: Factors) -> list[tuple[tuple[int, ...], np.ndarray]]:
    """Every pairwise and three-place factor as (scope, table with axes in scope order)."""
    out: list[tuple[tuple[int, ...], np.ndarray]] = [((e.child, e.parent), _distinct(e.matrix)) for e in f.edges]
    out += [((t.child, t.a, t.b), _distinct3(t.tensor)) for t in f.triples]
    return out


def solve_factorized(f: Factors) -> SolverResult:
    """Exact max-product and sum-product over the factor forest (root: the target).

    Pairwise edges cost O(M^2), a three-place "between" O(M^3); the references form a tree
    of factors (a variable is the landmark of at most one factor path), so both are exact.
    """
    n, m = f.shape
    factors = _factor_list(f)
    var_factors: list[list[int]] = [[] for _ in range(n)]
    for fi, (scope, _) in enumerate(factors):
        if len(set(scope)) != len(scope):
            raise GroundingError("a relation names the same reference twice")
        for v in scope:
            var_factors[v].append(fi)
    assign = np.zeros((m, n), dtype=int)
    seen_v = np.zeros(n, dtype=bool)
    seen_f = np.zeros(len(factors), dtype=bool)
    max_const, sum_const = 1.0, 1.0
    root_max = root_sum = None
    for root in [f.target] + [k for k in range(n) if k != f.target]:
        if seen_v[root]:
            continue
        order = _tree_order(root, factors, var_factors, seen_v, seen_f)
        bmax = {v: f.unary[v].astype(float).copy() for v in _variables(root, order)}
        bsum = {v: bmax[v].copy() for v in bmax}
        back: dict[int, tuple[tuple[int, ...], np.ndarray]] = {}
        for fi, parent, children in reversed(order):      # leaves first
            scope, table = factors[fi]
            axes = [scope.index(parent)] + [scope.index(c) for c in children]
            t = np.transpose(table, axes)                  # [parent, child1, (child2)]
            if len(children) == 2:                         # three-place: max and sum one child at a time
                flat, mmax, msum = _triple_message(t, bmax[children[0]], bmax[children[1]],
                                                   bsum[children[0]], bsum[children[1]])
                back[fi] = (tuple(children), flat)
                bmax[parent] = bmax[parent] * mmax
                bsum[parent] = bsum[parent] * msum
                continue
            tmax, tsum = t.copy(), t.copy()
            for k, c in enumerate(children):
                shape = [1] * t.ndim
                shape[k + 1] = m
                tmax = tmax * bmax[c].reshape(shape)
                tsum = tsum * bsum[c].reshape(shape)
            flat = tmax.reshape(m, -1)
            back[fi] = (tuple(children), flat.argmax(axis=1))
            bmax[parent] = bmax[parent] * flat.max(axis=1)
            bsum[parent] = bsum[parent] * tsum.reshape(m, -1).sum(axis=1)
        if root == f.target:
            root_max, root_sum = bmax[root], bsum[root]
            assign[:, root] = np.arange(m)
        else:
            best = int(bmax[root].argmax())
            max_const *= float(bmax[root][best])
            sum_const *= float(bsum[root].sum())
            assign[:, root] = best
        for fi, parent, children in order:                 # root first: fill in the best children
            kids, arg = back[fi]
            picked = arg[assign[:, parent]]
            values = np.unravel_index(picked, (m,) * len(kids))
            for c, val in zip(kids, values):
                assign[:, c] = val
    return SolverResult(max_marginal=root_max * max_const, marginal=root_sum * sum_const,
                        assignments=assign, solver="factorized")


def _triple_message(t: np.ndarray, max1: np.ndarray, max2: np.ndarray, sum1: np.ndarray, sum2: np.ndarray):
    """Messages of a three-place factor ``t[p, a, b]`` to p: max_{a,b} t * max1[a] * max2[b] (with the
    best (a, b) per p) and sum_{a,b} t * sum1[a] * sum2[b], in O(M^3) with one full-size temporary."""
    m = t.shape[0]
    tm = t * max2.astype(t.dtype)[None, None, :]
    arg_b = tm.argmax(axis=2)                                     # (p, a): best b
    best_b = np.take_along_axis(tm, arg_b[..., None], axis=2)[..., 0].astype(float)
    scored = best_b * max1[None, :]
    arg_a = scored.argmax(axis=1)
    rows = np.arange(m)
    flat = arg_a * m + arg_b[rows, arg_a]                         # index into (a, b) as unravel_index reads it
    # einsum's own loops, not BLAS: a BLAS call leaves its threads spinning on this 2-core machine
    inner = np.einsum("pab,b->pa", t, sum2.astype(t.dtype), optimize=False)
    msum = np.einsum("pa,a->p", inner.astype(float), sum1, optimize=False)
    return flat, scored[rows, arg_a], msum


def _variables(root: int, order: list[tuple[int, int, list[int]]]) -> list[int]:
    return [root] + [c for _, _, children in order for c in children]


def _tree_order(root: int, factors, var_factors, seen_v: np.ndarray, seen_f: np.ndarray):
    """Breadth-first (factor, parent variable, child variables) from ``root``; raises on a cycle."""
    order: list[tuple[int, int, list[int]]] = []
    seen_v[root] = True
    queue = deque([root])
    while queue:
        v = queue.popleft()
        for fi in var_factors[v]:
            if seen_f[fi]:
                continue
            seen_f[fi] = True
            children = [u for u in factors[fi][0] if u != v]
            if any(seen_v[u] for u in children):
                raise GroundingError("the reference chain has a cycle; each reference may name one landmark")
            for u in children:
                seen_v[u] = True
                queue.append(u)
            order.append((fi, v, children))
    return order


SOLVERS: dict[str, Callable[[Factors], SolverResult]] = {
    "exhaustive": solve_exhaustive,
    "factorized": solve_factorized,
}


def solve(f: Factors, solver: str) -> SolverResult:
    """Run the named solver (a key of SOLVERS)."""
    if solver not in SOLVERS:
        raise GroundingError(f"unknown grounding.solver {solver!r}; use one of {', '.join(SOLVERS)}")
    if f.shape[1] == 0:
        raise GroundingError("I see no objects at all.")
    return SOLVERS[solver](f)
