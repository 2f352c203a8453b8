"""Spatial and size relations between segmented objects (paper §4.2, Algorithms 1 and 2).

World frame: x to the robot's right, y straight ahead (away from the robot). "in front of"
means nearer the robot (smaller y), "behind" farther, as seen from the robot's camera.

Two modes, chosen by ``perception.relations.mode`` (both live in ``RELATION_MODES``):

``paper`` -- exactly the published algorithms as we read them (paper §4.2):
  * Alg. 1: ``h = exp(-10|x_i-x_j|)``, ``v = exp(-10|y_i-y_j|)``; ``left[i,j] = sqrt(h*v)`` if
    ``x_i < x_j`` else 0 (object i is to the left of object j); right, in_front_of (y_i < y_j)
    and behind likewise.
  * Alg. 2: ``leftmost[j] = #{i != j : x_i - x_j >= delta_x} / (M-1)`` and the nine others;
    M = 1 gives 1.0.

``improved`` -- ours, meant to read relations the way people use them:
  * binary: a smooth direction *cone* (half-angle ``cone_deg``) around the named direction,
    times a gate requiring at least ~1 cm of displacement along it, times a proximity
    preference ``exp(-distance / distance_scale)``. An object far off to the side is no longer
    "to the left" just because its x is smaller, and among several objects in the cone the
    nearest wins.
  * group: a soft rank. ``leftmost[j] = prod_{i != j} (1 - w_i * sigmoid((q_i - q_j) / tau))``
    with q = -x for leftmost etc.: the probability that j beats every competitor. Positions use
    ``tau = delta / 2``; sizes compare log values with ``tau = log(size_ratio) / 2`` (relative,
    as people judge size; "largest"/"smallest" compare the bounding volume, footprint rectangle x
    height, rather than the solid voxel volume). The extreme object clearly wins, near-ties
    share the belief (so the dialog can ask), and M = 2 gives about (1, 0) instead of a hard count. The competitor
    weights ``w_i`` (default 1) let grounding ask for "the leftmost *red block*": the leftmost
    among the objects that fit the rest of the description (``Relations.group_among``).
Objects inside containers or stacked use their centroids as they are.
"""
from __future__ import annotations

from dataclasses import dataclass
from collections.abc import Mapping
from typing import Callable, Sequence

import numpy as np

from perception.records import PerceivedObject
from perception.settings import RelationsConfig

BINARY_RELATIONS = ("left", "right", "in_front_of", "behind")
GROUP_RELATIONS = ("leftmost", "rightmost", "foremost", "backmost", "highest", "lowest",
                   "widest", "narrowest", "largest", "smallest")

# superlative -> (metric, sign): larger sign*metric is "more" of the superlative
_GROUP_AXES: dict[str, tuple[str, float]] = {
    "leftmost": ("x", -1.0), "rightmost": ("x", 1.0),
    "foremost": ("y", -1.0), "backmost": ("y", 1.0),
    "highest": ("height", 1.0), "lowest": ("height", -1.0),
    "widest": ("width", 1.0), "narrowest": ("width", -1.0),
    "largest": ("volume", 1.0), "smallest": ("volume", -1.0),
}
_SIZE_METRICS = ("height", "width", "volume")


@dataclass(frozen=True)
class ObjectMetrics:
    """Per-object quantities the relations use, each an (M,) array in metres / m^3."""

    x: np.ndarray
    y: np.ndarray
    height: np.ndarray
    width: np.ndarray
    volume: np.ndarray
    bulk: np.ndarray | None = None    # bounding volume (footprint rectangle x height); None = volume

    @property
    def count(self) -> int:
        return int(self.x.shape[0])

    @classmethod
    def of(cls, objects: Sequence[PerceivedObject]) -> "ObjectMetrics":
        c = np.array([np.asarray(o.centroid, float)[:2] for o in objects]).reshape(-1, 2)
        return cls(x=c[:, 0].copy(), y=c[:, 1].copy(),
                   height=np.array([o.height for o in objects], float),
                   width=np.array([o.width for o in objects], float),
                   volume=np.array([o.volume for o in objects], float),
                   bulk=np.array([bounding_volume(o) for o in objects], float))

    def take(self, index: np.ndarray) -> "ObjectMetrics":
        """The metrics of a subset of objects (index array), in that order."""
        bulk = None if self.bulk is None else self.bulk[index]
        return ObjectMetrics(*(getattr(self, k)[index] for k in ("x", "y", "height", "width", "volume")), bulk)


def bounding_volume(o: PerceivedObject) -> float:
    """Footprint rectangle (principal axes of the points' x, y, 2-98 %) x height; else ``volume``.

    People judge "the biggest" by overall size: a bowl or a bottle is big although the solid
    volume under its visible surface is small. Used by ``improved`` largest/smallest.
    """
    pts = np.asarray(o.points, float)
    if pts.ndim != 2 or len(pts) < 20:
        return float(o.volume)
    xy = pts[:, :2] - pts[:, :2].mean(0)
    _, vecs = np.linalg.eigh(np.cov(xy.T))
    proj = xy @ vecs
    lo, hi = np.percentile(proj, [2, 98], axis=0)
    return float(np.prod(hi - lo) * o.height)


@dataclass
class Relations:
    """Relation likelihoods of one set of M objects.

    ``binary[r][i, j]`` = p(object i is ``r`` of object j), e.g. binary["left"][i, j] for
    "i is to the left of j"; ``group[s][j]`` = p(object j is the ``s``, e.g. "leftmost").
    """

    mode: str
    binary: dict[str, np.ndarray]
    group: Mapping[str, np.ndarray]          # GroupVectors: computed lazily, all ten keys
    metrics: ObjectMetrics
    config: RelationsConfig

    def group_among(self, name: str, weights: np.ndarray | None = None) -> np.ndarray:
        """``group[name]`` recomputed with competitor weights w_i in [0, 1] (1 = full rival).

        Used for superlatives restricted to a description or to a candidate set.
        """
        if weights is None:
            return self.group[name]
        return GROUP_MODES[self.mode](name, self.metrics, self.config, np.asarray(weights, float))


# ---------------------------------------------------------------- paper (Alg. 1 and 2)

def paper_binary(m: ObjectMetrics, cfg: RelationsConfig) -> dict[str, np.ndarray]:
    """Algorithm 1 as published: gated sqrt(h * v) similarities (diagonal is 0)."""
    dx = m.x[:, None] - m.x[None, :]          # x_i - x_j
    dy = m.y[:, None] - m.y[None, :]
    sim = np.sqrt(np.exp(-10.0 * np.abs(dx)) * np.exp(-10.0 * np.abs(dy)))
    return {"left": np.where(dx < 0, sim, 0.0), "right": np.where(dx > 0, sim, 0.0),
            "in_front_of": np.where(dy < 0, sim, 0.0), "behind": np.where(dy > 0, sim, 0.0)}


def _delta(name: str, cfg: RelationsConfig) -> float:
    metric = _GROUP_AXES[name][0]
    return {"x": cfg.delta_x, "y": cfg.delta_y, "height": cfg.delta_height,
            "width": cfg.delta_width, "volume": cfg.delta_volume}[metric]


def paper_group(name: str, m: ObjectMetrics, cfg: RelationsConfig,
                weights: np.ndarray | None = None) -> np.ndarray:
    """Algorithm 2: fraction of the other objects that j beats by at least delta.

    With ``weights`` the count is a weighted fraction over the competitors (all 1 = the paper).
    """
    metric, sign = _GROUP_AXES[name]
    q = sign * getattr(m, metric)
    w = np.ones(m.count) if weights is None else weights
    beats = (q[:, None] - q[None, :]) >= _delta(name, cfg) - 1e-12    # [j, i]: j beats i by delta
    off = ~np.eye(m.count, dtype=bool)
    num = (beats & off).astype(float) @ w
    den = off.astype(float) @ w
    return np.where(den > 0, num / np.where(den > 0, den, 1.0), 1.0)


# ---------------------------------------------------------------- improved (ours)

def _sigmoid(z: np.ndarray) -> np.ndarray:
    return 0.5 * (1.0 + np.tanh(0.5 * z))


def improved_binary(m: ObjectMetrics, cfg: RelationsConfig) -> dict[str, np.ndarray]:
    """Cone x displacement gate x proximity; see the module docstring."""
    dx = m.x[:, None] - m.x[None, :]          # x_i - x_j
    dy = m.y[:, None] - m.y[None, :]
    dist = np.hypot(dx, dy)
    near = np.exp(-dist / cfg.distance_scale)
    cone = np.radians(cfg.cone_deg)
    width = np.radians(cfg.cone_width_deg)
    out: dict[str, np.ndarray] = {}
    for name, along, across in (("left", -dx, dy), ("right", dx, dy),
                                ("in_front_of", -dy, dx), ("behind", dy, dx)):
        angle = np.arctan2(np.abs(across), along)           # 0 = exactly in that direction
        direction = _sigmoid((cone - angle) / width) * _sigmoid((along - 0.01) / 0.004)
        r = direction * near
        np.fill_diagonal(r, 0.0)
        out[name] = r
    return out


def soft_beats(name: str, m: ObjectMetrics, cfg: RelationsConfig) -> np.ndarray:
    """``[j, i]``: p(object i is more ``name`` than j), the soft pairwise comparison of the
    improved superlatives (positions with ``tau = delta / 2``, sizes on a log scale)."""
    metric, sign = _GROUP_AXES[name]
    values = getattr(m, metric)
    if metric == "volume" and m.bulk is not None:
        values = m.bulk
    if metric in _SIZE_METRICS:
        q = sign * np.log(np.maximum(values, 1e-12))
        tau = 0.5 * np.log(cfg.size_ratio)
    else:
        q = sign * values
        tau = 0.5 * _delta(name, cfg)
    return _sigmoid((q[None, :] - q[:, None]) / tau)


def improved_group(name: str, m: ObjectMetrics, cfg: RelationsConfig,
                   weights: np.ndarray | None = None) -> np.ndarray:
    """Soft rank: probability that j beats every (weighted) competitor; M = 1 gives 1.0."""
    w = np.ones(m.count) if weights is None else np.clip(weights, 0.0, 1.0)
    lose = soft_beats(name, m, cfg)                        # [j, i]: p(i beats j)
    factor = 1.0 - lose * w[None, :]
    np.fill_diagonal(factor, 1.0)
    return np.prod(factor, axis=1)


def binary_predicate(m: ObjectMetrics, cfg: RelationsConfig) -> dict[str, np.ndarray]:
    """Crisp "i is r of j" (bool (M, M)): at least 1 cm along r and within the ``cone_deg`` cone.

    For plurals ("the blocks to the left of the box": all of them, no nearest-first preference).
    """
    dx = m.x[:, None] - m.x[None, :]
    dy = m.y[:, None] - m.y[None, :]
    cone = np.radians(cfg.cone_deg)
    out: dict[str, np.ndarray] = {}
    for name, along, across in (("left", -dx, dy), ("right", dx, dy),
                                ("in_front_of", -dy, dx), ("behind", dy, dx)):
        out[name] = (along >= 0.01) & (np.arctan2(np.abs(across), along) <= cone)
    return out


class GroupVectors(Mapping):
    """The ten group-relation vectors, each computed on first use (grounding needs one or two)."""

    def __init__(self, compute: Callable[[str], np.ndarray]) -> None:
        self._compute = compute
        self._cache: dict[str, np.ndarray] = {}

    def __getitem__(self, name: str) -> np.ndarray:
        if name not in self._cache:
            if name not in _GROUP_AXES:
                raise KeyError(name)
            self._cache[name] = self._compute(name)
        return self._cache[name]

    def __iter__(self):
        return iter(GROUP_RELATIONS)

    def __len__(self) -> int:
        return len(GROUP_RELATIONS)


GroupFn = Callable[[str, ObjectMetrics, RelationsConfig, "np.ndarray | None"], np.ndarray]
BinaryFn = Callable[[ObjectMetrics, RelationsConfig], dict[str, np.ndarray]]
BINARY_MODES: dict[str, BinaryFn] = {"paper": paper_binary, "improved": improved_binary}
GROUP_MODES: dict[str, GroupFn] = {"paper": paper_group, "improved": improved_group}
RELATION_MODES = tuple(BINARY_MODES)


def relations_from_metrics(metrics: ObjectMetrics, cfg: RelationsConfig, mode: str | None = None) -> Relations:
    """All 4 binary matrices and 10 group vectors for ``metrics`` in ``mode`` (default cfg.mode)."""
    mode = cfg.mode if mode is None else mode
    if mode not in BINARY_MODES:
        raise ValueError(f"unknown relations mode {mode!r}; use one of {', '.join(RELATION_MODES)}")
    group = GroupVectors(lambda g: GROUP_MODES[mode](g, metrics, cfg, None))
    return Relations(mode=mode, binary=BINARY_MODES[mode](metrics, cfg), group=group,
                     metrics=metrics, config=cfg)


def compute_relations(objects: Sequence[PerceivedObject], cfg: RelationsConfig,
                      mode: str | None = None) -> Relations:
    """Relations of perceived objects (centroid x, y; height; width; volume)."""
    return relations_from_metrics(ObjectMetrics.of(objects), cfg, mode)
