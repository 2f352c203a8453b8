"""Solver timing rows for the benchmark: exhaustive (paper) vs factorized, same run.

Each row times grounding one chain of N references over M objects: the relation tables, the
likelihood tables and the solve (``ground_chain`` end to end), median over ``repeats`` random
seeded scenes. Exhaustive is marked infeasible past ``solver.EXHAUSTIVE_LIMIT`` entries
(M = 100, N = 5 would be 10^10 assignments).
"""
from __future__ import annotations

import dataclasses
import time
from dataclasses import dataclass
from typing import Sequence

import numpy as np

from assistant.grounding.ground import ground_chain
from assistant.grounding.solver import EXHAUSTIVE_LIMIT, SOLVERS
from perception.records import PerceivedObject, Percept
from robot.config import Config, load_config

_NAMES = ("block", "cup", "box", "can", "bowl")
_COLORS = ("red", "green", "blue", "yellow", "white")
_RELATIONS = ("right", "behind", "left", "in_front_of")


@dataclass
class SolverTiming:
    """One benchmark row."""

    objects: int              # M
    references: int           # N
    solver: str
    feasible: bool
    median_ms: float | None   # None when infeasible
    assignments: float        # M^N
    agree: bool | None        # same target as the other solver (rows where both ran)
    chain: str = "binary"     # binary: pairwise relations only; between: one three-place relation in it


class _Words:
    """Identity lexicon over the synthetic labels (each word covers its own label)."""

    def label_weights(self, kind: str, word: str) -> dict[str, float]:
        return {word: 1.0}


def synthetic_scene(m: int, rng: np.random.Generator) -> Percept:
    """M objects in the workspace with soft random labels (seeded)."""
    objs = []
    for i in range(m):
        size = float(rng.uniform(0.03, 0.1))
        labels = {}
        for kind, pool in (("name", _NAMES), ("color", _COLORS)):
            p = rng.dirichlet(np.full(len(pool), 0.3))
            labels[kind] = dict(zip(pool, p.tolist()))
        objs.append(PerceivedObject(segment=i, centroid=np.array([rng.uniform(-.3, .3), rng.uniform(.5, .92), size / 2]),
                                    height=size, width=size, volume=size ** 3, points=np.zeros((0, 3)),
                                    colors=np.zeros((0, 3), np.uint8), labels=labels, id=f"o{i}"))
    return Percept(objects=objs)


def synthetic_chain(n: int, rng: np.random.Generator, between: bool = False):
    """A chain "name(rel(name(rel(... leftmost(name)))))" of N references; with ``between`` (N >= 3)
    the third reference lies between the first two, which have no relation of their own."""
    from assistant.language.chain import ChainNode, ReferenceChain

    nodes = []
    for k in range(n):
        node = ChainNode(variable=f"X{k + 1}", name=str(rng.choice(_NAMES)), color=str(rng.choice(_COLORS)))
        if k == 0:
            node.most = ["leftmost"]
        elif between and k == 1:
            node.most = ["backmost"]
        elif between and k == 2:
            node.relation, node.landmark, node.landmark2 = "between", "X1", "X2"
        else:
            node.relation, node.landmark = _RELATIONS[k % 4], f"X{k}"
        node.labels = [node.name, node.color] + node.most + ([node.relation] if node.relation else [])
        nodes.append(node)
    return ReferenceChain(nodes=nodes, target=f"X{n}", annotation=f"synthetic chain of {n}")


def benchmark_solvers(rows: Sequence[tuple[int, int]] = ((10, 3), (100, 5)), repeats: int = 21,
                      config: Config | None = None, seed: int = 0, between: bool = False) -> list[SolverTiming]:
    """Median ms of ``ground_chain`` per (M, N) row and solver; see the module docstring.

    ``between``: the chains hold a three-place relation (the factorized solver's O(M^3) factor)."""
    config = config or load_config()
    words = _Words()
    out: list[SolverTiming] = []
    for m, n in rows:
        rng = np.random.default_rng([seed, m, n])
        cases = [(synthetic_scene(m, rng), synthetic_chain(n, rng, between and n >= 3)) for _ in range(repeats)]
        kind = "between" if between and n >= 3 else "binary"
        targets: dict[str, list] = {}
        for solver in SOLVERS:
            feasible = solver != "exhaustive" or float(m) ** n <= EXHAUSTIVE_LIMIT
            if not feasible:
                out.append(SolverTiming(m, n, solver, False, None, float(m) ** n, None, kind))
                continue
            cfg = dataclasses.replace(config, grounding=dataclasses.replace(config.grounding, solver=solver))
            times, picked = [], []
            for percept, chain in cases:
                t0 = time.perf_counter()
                g = ground_chain(chain, percept, words, cfg)
                times.append((time.perf_counter() - t0) * 1e3)
                picked.append(g.target_id)
            targets[solver] = picked
            out.append(SolverTiming(m, n, solver, True, float(np.median(times)), float(m) ** n, None, kind))
        if len(targets) == 2:
            same = targets["exhaustive"] == targets["factorized"]
            for row in out[-2:]:
                row.agree = same
    return out


if __name__ == "__main__":      # python -m assistant.grounding.timing
    for tri in (False, True):
        for r in benchmark_solvers(rows=((10, 3), (10, 4), (6, 5), (100, 3), (100, 5)), between=tri):
            ms = "infeasible" if not r.feasible else f"{r.median_ms:8.3f} ms"
            print(f"M={r.objects:4d} N={r.references} {r.chain:8s} {r.solver:10s} {ms}  M^N={r.assignments:.0e}  "
                  f"agree={r.agree}")
