"""Relations beyond Alg. 1 and 2, for the wider referring language (all from perceived geometry).

* support and containment: ``on[i, j]`` (i rests on top of j), ``inside[i, j]`` (i stands in the
  open container j), and the unary ``on_surface`` / ``loose`` / ``stacked`` / ``in_stack`` / ``empty`` / ``full``;
* distance: ``near`` (edge gap), ``far``; ``closest`` / ``farthest`` (a soft rank of the
  distance to a landmark among look-alikes);
* comparatives: ``bigger`` / ``smaller`` / ``taller`` / ``shorter`` / ``wider`` / ``narrower``;
* ``between[i, a, b]``: i lies near the segment from a to b, inside it (a three-place relation);
* ranks: ``ordinal_rank`` (the k-th along a superlative's axis, a Poisson-binomial of the soft
  pairwise "beats"), ``middle`` (as many look-alikes on either side);
* ``flatness``: low own height against the footprint, a form and not a catalogue shape.

Every value is a likelihood in [0, 1], so perception's uncertainty (and the look-alike weights
of the rest of the description) still counts in Eq. 3. Objects come as ObjectMetrics plus a
``Geometry`` (tops, bottoms, footprints) built once per percept.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np

from perception.records import PerceivedObject
from perception.relations import _GROUP_AXES, ObjectMetrics, _sigmoid, soft_beats

CONTAINER_LABELS = ("box", "bowl", "bucket")
STACK_TOLERANCE = 0.025       # m: a bottom this close to a top rests on it
NEAR_SCALE = 0.06             # m: edge gap at which "next to" has fallen to 1/e
FAR_SCALE = 0.20              # m: centre distance at which "far from" reaches 1 - 1/e
BETWEEN_WIDTH = 0.05          # m: lateral slack of "between" around the a-b segment
OPPOSITE = {"leftmost": "rightmost", "rightmost": "leftmost", "foremost": "backmost", "backmost": "foremost",
            "highest": "lowest", "lowest": "highest", "widest": "narrowest", "narrowest": "widest",
            "largest": "smallest", "smallest": "largest"}
COMPARATIVES = {"bigger": ("largest", 1.0), "smaller": ("largest", -1.0), "taller": ("own_height", 1.0),
                "shorter": ("own_height", -1.0), "wider": ("width", 1.0), "narrower": ("width", -1.0)}


def points_extent(obj: PerceivedObject) -> float | None:
    """The object's own vertical extent from its points (0.5-99.5 % of z, within [1 cm, height]);
    None with fewer than five finite points. ``height`` is the top above the support plane, which
    for the top of a stack includes what is below it; the spread of its own points does not."""
    pts = np.asarray(obj.points, float).reshape(-1, 3)
    pts = pts[np.all(np.isfinite(pts), axis=1)]
    if len(pts) < 5:
        return None
    z = pts[:, 2]
    return float(max(0.01, min(obj.height, np.percentile(z, 99.5) - np.percentile(z, 0.5))))


@dataclass(frozen=True)
class Geometry:
    """Per-object vertical extent and container-ness, (M,) arrays."""

    top: np.ndarray           # z of the top (world)
    bottom: np.ndarray        # z of the bottom
    own_height: np.ndarray    # the object's own vertical extent
    radius: np.ndarray        # half the largest horizontal extent
    container: np.ndarray     # p(the object is an open container) from its name labels

    @classmethod
    def of(cls, objects: Sequence[PerceivedObject]) -> "Geometry":
        tops, bottoms, owns, radii, cont = [], [], [], [], []
        for o in objects:
            c = np.asarray(o.centroid, float)
            top = float(o.top[2]) if o.top is not None else float(c[2] + o.height / 2)
            own = points_extent(o)
            if own is None:                         # oracle: the centroid is halfway up
                own = max(0.005, 2.0 * (top - float(c[2])))
            tops.append(top)
            bottoms.append(top - own)
            owns.append(own)
            radii.append(float(o.width) / 2)
            names = o.labels.get("name", {})
            cont.append(min(1.0, sum(float(names.get(k, 0.0)) for k in CONTAINER_LABELS)))
        return cls(*(np.array(v, float) for v in (tops, bottoms, owns, radii, cont)))


def _xy_distance(m: ObjectMetrics) -> np.ndarray:
    return np.hypot(m.x[:, None] - m.x[None, :], m.y[:, None] - m.y[None, :])


def on_top(m: ObjectMetrics, g: Geometry) -> np.ndarray:
    """``[i, j]``: i rests on top of j (footprints overlap, i's bottom at j's top, j no container)."""
    d = _xy_distance(m)
    overlap = _sigmoid((np.minimum(g.radius[:, None], g.radius[None, :]) + 0.005 - d) / 0.006)
    touch = _sigmoid((STACK_TOLERANCE - np.abs(g.bottom[:, None] - g.top[None, :])) / 0.005)
    above = _sigmoid((g.top[:, None] - g.top[None, :] - 0.005) / 0.003)
    out = overlap * touch * above * (1.0 - g.container[None, :])
    np.fill_diagonal(out, 0.0)
    return out


def inside(m: ObjectMetrics, g: Geometry) -> np.ndarray:
    """``[i, j]``: i stands in the open container j (centre within j's opening, bottom below its rim)."""
    d = _xy_distance(m)
    within = _sigmoid((g.radius[None, :] - d - 0.005) / 0.008)
    below_rim = _sigmoid((g.top[None, :] - g.bottom[:, None] - 0.003) / 0.004)
    smaller = _sigmoid((g.radius[None, :] - g.radius[:, None]) / 0.005)
    out = within * below_rim * smaller * g.container[None, :]
    np.fill_diagonal(out, 0.0)
    return out


def apart(m: ObjectMetrics, g: Geometry) -> np.ndarray:
    """``[i, j]``: i and j are two places on the surface, neither in or on the other.

    "The block next to the box", "between the boxes", "left of the bowl" speak of objects
    outside the landmark: a block standing in the box is not next to it (nor the box next to
    the apple it holds)."""
    held = np.maximum(inside(m, g), on_top(m, g))
    return 1.0 - np.maximum(held, held.T)


def support_unary(m: ObjectMetrics, g: Geometry) -> dict[str, np.ndarray]:
    """on_surface (stands on the support plane), stacked (rests on another), in_stack (part of a
    stack: on another or under one), loose (on the surface with nothing on it), empty (a
    container holding nothing), full, clear (nothing on it)."""
    on, ins = on_top(m, g), inside(m, g)
    resting = np.maximum(on.max(axis=1, initial=0.0), ins.max(axis=1, initial=0.0))
    holds = ins.max(axis=0, initial=0.0)
    covered = on.max(axis=0, initial=0.0)
    stacked = on.max(axis=1, initial=0.0)
    return {"on_surface": 1.0 - resting, "stacked": stacked, "in_stack": np.maximum(stacked, covered),
            "loose": (1.0 - resting) * (1.0 - covered),
            "empty": g.container * (1.0 - holds), "full": g.container * holds, "clear": 1.0 - covered}


def near(m: ObjectMetrics, g: Geometry) -> np.ndarray:
    """``[i, j]``: i is next to j: exp(-edge gap / NEAR_SCALE) (touching = 1)."""
    gap = np.maximum(0.0, _xy_distance(m) - g.radius[:, None] - g.radius[None, :])
    out = np.exp(-gap / NEAR_SCALE)
    np.fill_diagonal(out, 0.0)
    return out


def far(m: ObjectMetrics, g: Geometry) -> np.ndarray:
    """``[i, j]``: i is far from j: 1 - exp(-distance / FAR_SCALE)."""
    out = 1.0 - np.exp(-_xy_distance(m) / FAR_SCALE)
    np.fill_diagonal(out, 0.0)
    return out


def soft_rank_matrix(values: np.ndarray, tau: float, weights: np.ndarray) -> np.ndarray:
    """``[i, j]``: p(i has the largest ``values[:, j]`` among the weighted rivals, for column j)."""
    v = np.asarray(values, float)
    out = np.empty_like(v)
    w = np.clip(weights, 0.0, 1.0)
    for j in range(v.shape[1]):
        col = v[:, j]
        lose = _sigmoid((col[None, :] - col[:, None]) / tau)       # [i, k]: p(k beats i)
        factor = 1.0 - lose * w[None, :]
        np.fill_diagonal(factor, 1.0)
        factor[:, j] = 1.0                                        # the landmark is no rival
        out[:, j] = np.prod(factor, axis=1)
    np.fill_diagonal(out, 0.0)
    return out


CLOSER_TAU = 0.16          # log distance: 20 % closer is plainly closer, 6 % a toss-up (asked about)


def closest(m: ObjectMetrics, weights: np.ndarray, farthest_: bool = False) -> np.ndarray:
    """``[i, j]``: i is the closest (farthest) of the look-alikes to j. Judged on log distance, as
    people judge it: 16 vs 17 cm is as close a call as 1.6 vs 1.7 cm."""
    d = np.log(np.maximum(_xy_distance(m), 1e-3))
    return soft_rank_matrix(d if farthest_ else -d, CLOSER_TAU, weights)


def _measure(name: str, m: ObjectMetrics, g: Geometry) -> tuple[np.ndarray, float]:
    """(values, tau) compared by a comparative: log sizes with the size ratio, as people judge size."""
    if name == "own_height":
        return np.log(np.maximum(g.own_height, 1e-6)), 0.5 * np.log(1.2)
    metric, _ = _GROUP_AXES[name]
    values = m.bulk if metric == "volume" and m.bulk is not None else getattr(m, metric)
    return np.log(np.maximum(values, 1e-9)), 0.5 * np.log(1.2)


def comparative(word: str, m: ObjectMetrics, g: Geometry) -> np.ndarray:
    """``[i, j]``: i is bigger / smaller / taller / ... than j."""
    measure, sign = COMPARATIVES[word]
    q, tau = _measure(measure, m, g)
    out = _sigmoid(sign * (q[:, None] - q[None, :] - sign * np.log(1.1)) / tau)
    np.fill_diagonal(out, 0.0)
    return out


BETWEEN_CHUNK = 256       # landmark pairs per block: small temporaries stay in the cache, no page faults


def between(m: ObjectMetrics, g: Geometry) -> np.ndarray:
    """``[i, a, b]``: i lies between a and b (projection inside the a-b segment, close to its line).

    Symmetric in a and b, so it is computed once per unordered pair (a < b), in blocks of pairs
    as float32, and written to both halves: the (M, M, M) table is the solver's three-place
    factor and must stay cheap at M = 100.
    """
    n = len(m.x)
    x, y = m.x.astype(np.float32), m.y.astype(np.float32)
    ia, ib = np.triu_indices(n, k=1)
    out = np.empty((n, n * n), np.float32)                               # flat (a, b) columns
    out[:, np.arange(n) * (n + 1)] = 0.0                                  # (a, a): one object twice
    rows = np.arange(n)
    for s0 in range(0, len(ia), BETWEEN_CHUNK):
        a, b = ia[s0:s0 + BETWEEN_CHUNK], ib[s0:s0 + BETWEEN_CHUNK]
        abx, aby = x[b] - x[a], y[b] - y[a]
        length2 = np.maximum(abx * abx + aby * aby, np.float32(1e-9))
        inv = 1.0 / length2
        dx, dy = x[:, None] - x[a][None, :], y[:, None] - y[a][None, :]   # (M, pairs): p - a
        t = (dx * abx + dy * aby) * inv
        cross = dx * aby - dy * abx
        slack = np.float32(BETWEEN_WIDTH) + np.float32(0.15) * np.sqrt(length2)
        # inside the segment: a ramp from 0 at its ends to 1 at 10 % in; across: a Cauchy-like falloff
        vals = np.clip(np.minimum(t, 1.0 - t) * np.float32(10.0), 0.0, 1.0)
        vals /= (1.0 + cross * cross * (inv / (slack * slack))) ** 3
        vals[(rows[:, None] == a[None, :]) | (rows[:, None] == b[None, :])] = 0.0   # i is neither landmark
        out[:, a * n + b] = vals
        out[:, b * n + a] = vals
    return out.reshape(n, n, n)


def _count_distribution(p: np.ndarray, upto: int) -> np.ndarray:
    """Poisson-binomial: (upto + 1,) p(exactly k of the independent events happen), k <= upto."""
    dist = np.zeros(upto + 1)
    dist[0] = 1.0
    for q in p:
        dist[1:] = dist[1:] * (1.0 - q) + dist[:-1] * q
        dist[0] *= 1.0 - q
    return dist


def ordinal_rank(name: str, k: int, m: ObjectMetrics, cfg, weights: np.ndarray) -> np.ndarray:
    """p(object j is the k-th most ``name`` among the weighted look-alikes); k < 0 counts from the end."""
    if k < 0:
        name, k = OPPOSITE[name], -k
    beats = soft_beats(name, m, cfg)
    w = np.clip(np.asarray(weights, float), 0.0, 1.0)
    out = np.zeros(m.count)
    for j in range(m.count):
        p = np.delete(beats[j] * w, j)
        out[j] = _count_distribution(p, k - 1)[k - 1]
    return out


def within_first(name: str, n: int, m: ObjectMetrics, cfg, weights: np.ndarray) -> np.ndarray:
    """p(object j is among the ``n`` most ``name`` of the weighted look-alikes) ("the three at the back")."""
    beats = soft_beats(name, m, cfg)
    w = np.clip(np.asarray(weights, float), 0.0, 1.0)
    return np.array([_count_distribution(np.delete(beats[j] * w, j), max(n - 1, 0)).sum() for j in range(m.count)])


def middle(m: ObjectMetrics, cfg, weights: np.ndarray, axis: np.ndarray | None = None) -> np.ndarray:
    """p(as many weighted look-alikes lie on either side of j) along the set's long axis.

    The axis is the principal direction of the look-alikes' positions; in a row of five the
    third gets ~1, in a row of four the two inner ones share it (the dialog asks). A compact,
    two-dimensional set takes the one nearest its centre instead. ``axis`` (M,) gives the values
    to balance along instead (the tops of a tower's blocks).
    """
    w = np.clip(np.asarray(weights, float), 0.0, 1.0)
    if axis is not None:
        return _balance(np.asarray(axis, float), 0.01, w)
    xy = np.stack([m.x, m.y], axis=1)
    if w.sum() < 1e-9:
        return np.zeros(m.count)
    centre = (w[:, None] * xy).sum(0) / w.sum()
    cov = np.cov((xy - centre).T, aweights=w + 1e-9) if m.count > 1 else np.eye(2)
    vals, vecs = np.linalg.eigh(np.atleast_2d(cov))
    if m.count < 3 or vals[-1] < 4.0 * max(vals[0], 1e-9):       # compact: nearest the centre
        d = np.hypot(*(xy - centre).T)
        return soft_rank_matrix(-d[:, None], 0.01, w)[:, 0] if m.count > 1 else np.ones(1)
    return _balance(xy @ vecs[:, -1], 0.5 * cfg.delta_x, w)


def _balance(q: np.ndarray, tau: float, w: np.ndarray) -> np.ndarray:
    """p(as many weighted rivals on either side of j along ``q``) (distribution of the difference)."""
    out = np.zeros(len(q))
    for j in range(len(q)):
        after = np.delete(_sigmoid((q - q[j]) / tau) * w, j)     # rivals beyond j along the axis
        before = np.delete(_sigmoid((q[j] - q) / tau) * w, j)
        present = np.delete(w, j)
        n = len(present)
        # distribution of (#before - #after) over the rivals present (each is on one side)
        dist = np.zeros(2 * n + 1)
        dist[n] = 1.0
        for b_, a_, pr in zip(before, after, present):
            pb, pa = b_ / max(b_ + a_, 1e-12) * pr, a_ / max(b_ + a_, 1e-12) * pr
            new = dist * (1.0 - pb - pa)
            new[1:] += dist[:-1] * pb
            new[:-1] += dist[1:] * pa
            dist = new
        out[j] = dist[n] + 0.5 * (dist[n - 1] + dist[n + 1]) if n else 1.0
    return out


def flatness(m: ObjectMetrics, g: Geometry) -> np.ndarray:
    """p(flat): own height well below the footprint's width (a plate, a lid, a flat block)."""
    ratio = g.own_height / np.maximum(m.width, 1e-6)
    return _sigmoid((0.45 - ratio) / 0.06)
