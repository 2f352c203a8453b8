"""Rows, columns and groups found in the perceived layout ("the back row", "the left group").

Look-alikes (objects whose weight — e.g. the head noun's likelihood — is at least one half)
are clustered by single linkage: rows along y (objects of one row share their distance from
the robot), columns along x, groups in the plane. A layout reference names one cluster by its
side ("back", "front", "left", "right", "middle"), by its place counted from the front or the
left (an int), or none (the largest cluster). Membership is a likelihood: IN inside the named
cluster, OUT elsewhere, so a wrong clustering costs belief but never makes Eq. 3 impossible.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from perception.relations import ObjectMetrics

LAYOUT_KINDS = ("row", "column", "group", "stack", "line", "diagonal")
LINE_TOLERANCE = 0.025  # m: centres this close to a straight line are on it ("the line", "the diagonal")
LINE_GAP = 2.5          # a line breaks where a step exceeds this many times its median step
DIAGONAL = (20.0, 70.0) # degrees from the robot's x axis that make a line a diagonal
STACK_GAP = 0.03        # m: centres this close in the plane are one stack (a tower of blocks)
ROW_GAP = 0.05          # m: objects farther apart than this along the row's normal are other rows
GROUP_GAP = 0.13        # m: centre distance that still links two objects into one group
IN, OUT = 0.97, 0.03
MIRRORED = {"left": "right", "right": "left", "front": "back", "back": "front"}
SIDE_OF_GROUP = {"leftmost": "left", "rightmost": "right", "foremost": "front", "backmost": "back"}


@dataclass(frozen=True)
class LayoutRef:
    """Which cluster: kind (row | column | group) and side (back, front, left, right, middle,
    an int counted from the front / the left, or None for the main one)."""

    kind: str
    side: str | int | None = None
    speaker: bool = False     # the side was said in the speaker's frame ("the group on my left")
    robot_said: bool = False  # the side was said in the robot's frame ("the row nearest you")

    def label(self) -> str:
        return self.kind if self.side is None else f"{'my_' if self.speaker else ''}{self.side}_{self.kind}"

    def in_robot_frame(self, speaker: str) -> "LayoutRef":
        """The same cluster named in the robot's frame (``speaker`` as in ``language.speaker``:
        ``across`` mirrors left/right and front/back, ``beside`` keeps them)."""
        if not self.speaker:
            return self
        side = MIRRORED.get(self.side, self.side) if speaker == "across" else self.side
        return LayoutRef(self.kind, side)


def _chain_clusters(values: np.ndarray, gap: float) -> list[np.ndarray]:
    """1-D single linkage, cut at gaps over ``gap`` and over half the widest gap (rows that people
    set out apart are split where the layout is clearly split, not at every jitter)."""
    order = np.argsort(values, kind="stable")
    steps = np.diff(values[order])
    if len(steps):
        gap = max(gap, 0.5 * float(steps.max()))
    clusters, cur = [], [order[0]]
    for a, b in zip(order[:-1], order[1:]):
        if values[b] - values[a] > gap:
            clusters.append(np.array(cur))
            cur = []
        cur.append(b)
    clusters.append(np.array(cur))
    return clusters


def _plane_clusters(xy: np.ndarray, gap: float, adaptive: bool = True) -> list[np.ndarray]:
    """Single linkage, cut at ``gap`` or at 1.6 x the median link of the set, whichever is longer
    (people space a group's members evenly and leave a clearly wider gap between groups)."""
    n = len(xy)
    label = -np.ones(n, int)
    d = np.hypot(*(xy[:, None, :] - xy[None, :, :]).transpose(2, 0, 1))
    if n > 2 and adaptive:
        from scipy.sparse.csgraph import minimum_spanning_tree

        links = minimum_spanning_tree(d).data
        if len(links):
            gap = max(gap, 1.6 * float(np.median(links)))
    k = 0
    for s in range(n):
        if label[s] >= 0:
            continue
        stack, label[s] = [s], k
        while stack:
            u = stack.pop()
            for v in np.nonzero((d[u] <= gap) & (label < 0))[0]:
                label[v] = k
                stack.append(int(v))
        k += 1
    return [np.nonzero(label == c)[0] for c in range(k)]


def _line_through(xy: np.ndarray, pool: list[int], a: int, b: int) -> tuple[list[int], float]:
    """The unbroken run of ``pool`` points on the straight line through a and b, and its angle
    (degrees from x, 0-90)."""
    u = xy[b] - xy[a]
    u = u / max(float(np.hypot(*u)), 1e-9)
    rel = xy[pool] - xy[a]
    off = np.abs(rel[:, 0] * u[1] - rel[:, 1] * u[0])
    on = [p for p, d in zip(pool, off) if d <= LINE_TOLERANCE]
    t = (xy[on] - xy[a]) @ u
    order = [on[k] for k in np.argsort(t, kind="stable")]
    steps = np.diff(np.sort(t))
    run: list[int] = [order[0]]
    limit = LINE_GAP * float(np.median(steps)) if len(steps) else 0.0
    best: list[int] = []
    for k, step in enumerate(steps):          # keep the run that holds a and b
        if step > limit:
            best = run if a in run and b in run else best
            run = []
        run.append(order[k + 1])
    best = run if a in run and b in run else best
    angle = float(np.degrees(np.arctan2(abs(u[1]), abs(u[0]))))
    return best, angle


def _line_clusters(xy: np.ndarray, diagonal: bool) -> list[np.ndarray]:
    """Straight lines of at least three centres, longest first and taken greedily (of equal
    length, the one nearest an axis); a diagonal leans 20-70 degrees from the robot's x axis, a
    line any way ("the line" of things set out diagonally). Points on no line are singletons."""
    pool = list(range(len(xy)))
    lines: list[np.ndarray] = []
    while len(pool) >= 3:
        best: tuple = ()
        for ia, a in enumerate(pool):
            for b in pool[ia + 1:]:
                run, angle = _line_through(xy, pool, a, b)
                if (diagonal and not DIAGONAL[0] <= angle <= DIAGONAL[1]) or len(run) < 3:
                    continue
                score = (len(run), -min(angle, 90.0 - angle) if not diagonal else 0.0)
                if not best or score > best[0]:
                    best = (score, run)
        if not best:
            break
        lines.append(np.array(sorted(best[1])))
        pool = [p for p in pool if p not in best[1]]
    return lines + [np.array([p]) for p in pool]


def clusters(kind: str, m: ObjectMetrics, members: np.ndarray) -> list[np.ndarray]:
    """Clusters (indices into the objects) of the member objects, for one layout kind."""
    idx = np.nonzero(members)[0]
    if len(idx) == 0:
        return []
    if kind == "row":
        parts = _chain_clusters(m.y[idx], ROW_GAP)
    elif kind == "column":
        parts = _chain_clusters(m.x[idx], ROW_GAP)
    elif kind in ("line", "diagonal"):
        parts = _line_clusters(np.stack([m.x[idx], m.y[idx]], axis=1), diagonal=kind == "diagonal")
    elif kind == "stack":
        parts = _plane_clusters(np.stack([m.x[idx], m.y[idx]], axis=1), STACK_GAP, adaptive=False)
    else:
        parts = _plane_clusters(np.stack([m.x[idx], m.y[idx]], axis=1), GROUP_GAP)
    return [idx[p] for p in parts]


def _choose(ref: LayoutRef, m: ObjectMetrics, parts: list[np.ndarray]) -> list[np.ndarray]:
    if not parts:
        return []
    multi = [p for p in parts if len(p) > 1] or ([] if ref.kind in ("line", "diagonal") else parts)
    if not multi:                                   # a line needs three: none among these
        return []
    if ref.side is None or ref.side in ("tall", "short"):
        size = (min if ref.side == "short" else max)(len(p) for p in multi)
        chosen = [p for p in multi if len(p) == size]
        if ref.side is not None and len(chosen) > 1:      # the tallest / shortest of equal counts
            tops = [float(m.height[p].max()) for p in chosen]
            chosen = [chosen[int(np.argmax(tops) if ref.side == "tall" else np.argmin(tops))]]
        return chosen
    axis = m.y if ref.kind == "row" or ref.side in ("back", "front") else m.x
    if ref.kind == "column" and ref.side in ("back", "front"):
        axis = m.y
    if ref.kind == "row" and ref.side in ("left", "right"):
        axis = m.x
    centres = np.array([axis[p].mean() for p in multi])
    order = np.argsort(centres, kind="stable")
    if isinstance(ref.side, int):
        k = ref.side - 1 if ref.side > 0 else len(order) + ref.side
        return [multi[order[k]]] if 0 <= k < len(order) else []
    if ref.side in ("back", "right"):
        return [multi[order[-1]]]
    if ref.side in ("front", "left"):
        return [multi[order[0]]]
    if ref.side == "middle" and len(order) % 2 == 1 and len(order) >= 3:
        return [multi[order[len(order) // 2]]]
    return []


def membership(ref: LayoutRef, m: ObjectMetrics, weights: np.ndarray) -> np.ndarray:
    """(M,) likelihood that each object belongs to the referenced row / column / group."""
    members = np.asarray(weights, float) >= 0.5
    chosen = _choose(ref, m, clusters(ref.kind, m, members))
    if not chosen and not members.all():       # "the middle row" of the whole scene, not of the blocks
        chosen = _choose(ref, m, clusters(ref.kind, m, np.ones(m.count, bool)))
    out = np.full(m.count, OUT)
    for part in chosen:
        out[part] = IN
    return out
