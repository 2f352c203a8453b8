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

from robot.errors import GroundingError

EXHAUSTIVE_LIMIT = 20_000_000      # joint-table entries the exhaustive solver will enumerate


@dataclass
class Edge:
    """A binary relation: ``matrix[i, j]`` = p(relation | child = object i, parent = object j)."""

    child: int
    parent: int
    matrix: np.ndarray


@dataclass
class Factors:
    """Everything Eq. 3 needs, independent of language: N variables over M objects."""

    unary: np.ndarray                     # (N, M)
    edges: list[Edge] = field(default_factory=list)
    target: int = 0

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


def solve_factorized(f: Factors) -> SolverResult:
    """Exact max-product and sum-product over the forest of references (root: the target)."""
    n, m = f.shape
    adj: list[list[tuple[int, np.ndarray]]] = [[] for _ in range(n)]
    for e in f.edges:
        mat = _distinct(e.matrix)
        adj[e.child].append((e.parent, mat))       # psi[child value, parent value]
        adj[e.parent].append((e.child, mat.T))     # oriented [this-node value, neighbour value]
    assign = np.zeros((m, n), dtype=int)
    seen = np.zeros(n, dtype=bool)
    max_const, sum_const = 1.0, 1.0
    root_max = root_sum = None
    for root in [f.target] + [k for k in range(n) if k != f.target]:
        if seen[root]:
            continue
        order, parent, psi = _bfs(root, adj, seen)
        bmax = {k: f.unary[k].astype(float).copy() for k in order}
        bsum = {k: f.unary[k].astype(float).copy() for k in order}
        argtab: dict[int, np.ndarray] = {}
        for u in reversed(order[1:]):              # leaves first
            v = parent[u]
            scored = bmax[u][:, None] * psi[u]     # [u value, v value]
            argtab[u] = scored.argmax(axis=0)
            bmax[v] = bmax[v] * scored.max(axis=0)
            bsum[v] = bsum[v] * (bsum[u] @ psi[u])
        if root == f.target:
            root_max, root_sum = bmax[root], bsum[root]
            assign[:, root] = np.arange(m)
        else:
            best = int(bmax[root].argmax())
            max_const *= float(bmax[root][best])
            sum_const *= float(bsum[root].sum())
            assign[:, root] = best
        for u in order[1:]:
            assign[:, u] = argtab[u][assign[:, parent[u]]]
    return SolverResult(max_marginal=root_max * max_const, marginal=root_sum * sum_const,
                        assignments=assign, solver="factorized")


def _bfs(root: int, adj: list[list[tuple[int, np.ndarray]]], seen: np.ndarray):
    order, parent, psi = [root], {root: -1}, {}
    seen[root] = True
    queue = deque([root])
    while queue:
        v = queue.popleft()
        for u, mat in adj[v]:
            if seen[u]:
                if parent.get(v) != u:
                    raise GroundingError("the reference chain has a cycle; each reference may name one landmark")
                continue
            seen[u] = True
            parent[u] = v
            psi[u] = mat.T                       # [u value, v value]
            order.append(u)
            queue.append(u)
    return order, parent, psi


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
