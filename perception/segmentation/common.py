"""Pieces both segmenters share: records, gravity and support-plane estimation, colour split.

Gravity and the plane come from the cloud only (paper §4.1, after Gupta et al. 2015): the up
direction is the one most surface normals agree with; the support plane is the dominant
surface among the points whose normals agree with it.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree

from perception import fastnp
from perception.cloud import dot3, rgb_to_lab, transform
from perception.errors import PerceptionError


@dataclass
class Segment:
    """One cluster: its full-resolution pixel indices (flat, row-major). Points, colours and
    metrics are looked up from the frame's organised cloud by these indices."""

    pixels: np.ndarray                      # (K,) int64 flat indices into the image


@dataclass
class SegmentationResult:
    """Segments plus the support plane (camera frame, unit normal pointing up) and up vector."""

    segments: list[Segment]
    plane: np.ndarray                       # (4,) a, b, c, d with n.p + d = height above plane
    up: np.ndarray                          # (3,) unit, minus gravity, camera frame
    cloud: object = field(default=None, repr=False)   # cloud[flat pixels] -> (K, 3) camera points
    timing_ms: dict[str, float] = field(default_factory=dict)


def ms_since(t0: float) -> float:
    """Milliseconds since ``time.perf_counter()`` returned ``t0`` (the stages' timing rows)."""
    return (time.perf_counter() - t0) * 1e3


def estimate_up(normals: np.ndarray, rng: np.random.Generator, angle_deg: float,
                candidates: int = 48, sample: int = 2000) -> np.ndarray:
    """The direction most local normals align with (minus gravity), refined by inlier means."""
    if len(normals) < 10:
        raise PerceptionError("too few valid depth pixels to estimate gravity; "
                              "check the depth image (units: --depth-scale) and max_range")
    cos = np.cos(np.radians(angle_deg))
    cand = normals[rng.choice(len(normals), min(candidates, len(normals)), replace=False)]
    sub = normals[rng.choice(len(normals), min(sample, len(normals)), replace=False)]
    g = cand[int(np.argmax((sub @ cand.T > cos).sum(0)))]
    for _ in range(2):
        inl = fastnp.rows(normals, normals @ g > cos)
        g = inl.mean(0)
        g = g / np.linalg.norm(g)
    return g


def fit_support_plane(points: np.ndarray, up: np.ndarray, distance: float,
                      bin_size: float = 0.01, areas: np.ndarray | None = None,
                      min_area: float = 0.1, min_share: float = 0.05) -> np.ndarray:
    """Dominant plane perpendicular to ``up`` among candidate points (those whose normals agree).

    Paper form (``areas`` None): the offset is the mode of the points' heights along ``up`` (the
    surface most of them lie on). Table-aware form (``areas``: each point's surface area in m²):
    the highest horizontal surface of at least ``min_area`` m² (0.1: 32 cm square) and ``min_share`` of the largest
    one, so a table top wins over the floor around it (the floor can fill more of the image) while
    a box top never does. The plane is then refitted by least squares on its inliers, in a
    shrinking band. Returns (a, b, c, d), unit normal pointing up (towards the camera).
    """
    if len(points) < 50:
        raise PerceptionError("no support plane found: too few points face up; "
                              "is a floor or table visible in the frame?")
    h = points @ up
    lo, hi = float(h.min()), float(h.max())
    nbins = max(1, int(np.ceil((hi - lo) / bin_size)))
    hist, edges = np.histogram(h, bins=nbins, range=(lo, hi + 1e-9))
    k = int(np.argmax(hist))
    if areas is not None:
        k = _highest_surface(h, areas, edges, k, min_area, min_share)
    plane = np.array([*up, -0.5 * (edges[k] + edges[k + 1])])
    for band in (3 * bin_size, 2 * distance, distance):
        inl = fastnp.rows(points, np.abs(points @ plane[:3] + plane[3]) < band)
        if len(inl) < 3:
            break
        c = inl.mean(0)
        d = inl - c
        _, vecs = np.linalg.eigh(d.T @ d)               # smallest eigenvector = plane normal
        n = vecs[:, 0] if vecs[:, 0] @ up > 0 else -vecs[:, 0]
        plane = np.array([*n, -float(n @ c)])
    if plane[3] < 0:                                   # camera must be on the up side
        raise PerceptionError("the support plane found lies above the camera; check the depth image")
    return plane


def _highest_surface(h: np.ndarray, areas: np.ndarray, edges: np.ndarray, mode_bin: int,
                     min_area: float, min_share: float) -> int:
    """The bin of the highest height peak whose surface (its bin and both neighbours) is large
    enough; the dominant bin when none is."""
    area = np.histogram(h, bins=edges, weights=areas)[0]
    window = np.convolve(area, np.ones(3), mode="same")       # a plane's points straddle bins
    need = max(min_area, min_share * float(window.max()))
    peaks = [i for i in range(len(area)) if window[i] >= need
             and area[i] == area[max(0, i - 1):i + 2].max()]
    return max(peaks) if peaks else mode_bin


def point_areas(points: np.ndarray, up: np.ndarray, stride: int, fx: float) -> np.ndarray:
    """Surface area (m²) of a horizontal patch seen by each ``stride``-pixel block: the block's
    footprint at its depth, stretched by the grazing angle between the ray and ``up``."""
    side = stride * points[:, 2] / fx
    cos = np.abs(points @ up) / np.maximum(np.linalg.norm(points, axis=1), 1e-9)
    return side * side / np.maximum(cos, 0.05)


def merge_close(parts: list[np.ndarray], tolerance: float) -> list[list[int]]:
    """Group point sets whose closest points are within ``tolerance`` (Euclidean clustering of
    already-connected parts). Returns lists of part indices."""
    n = len(parts)
    parent = list(range(n))

    def find(i: int) -> int:
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    lo = np.array([fastnp.min0(p) for p in parts]) if n else np.zeros((0, 3))
    hi = np.array([fastnp.max0(p) for p in parts]) if n else np.zeros((0, 3))
    near = np.all((lo[:, None, :] - tolerance <= hi[None, :, :]) & (lo[None, :, :] - tolerance <= hi[:, None, :]), -1)
    for i, j in zip(*np.nonzero(np.triu(near, 1))):
        if find(i) == find(j):
            continue
        a, b = (i, j) if len(parts[i]) >= len(parts[j]) else (j, i)
        # only points inside the other part's box grown by the tolerance can be that close
        pa = parts[a][np.all((parts[a] > lo[b] - tolerance) & (parts[a] < hi[b] + tolerance), 1)]
        pb = parts[b][np.all((parts[b] > lo[a] - tolerance) & (parts[b] < hi[a] + tolerance), 1)]
        if len(pa) == 0 or len(pb) == 0:
            continue
        if len(pa) * len(pb) <= 2_000:
            d2 = ((pb[:, None, :] - pa[None, :, :]) ** 2).sum(-1)
            close = bool((d2 < tolerance ** 2).any())
        else:
            d, _ = cKDTree(pa).query(pb, k=1, distance_upper_bound=tolerance)
            close = bool(np.isfinite(d).any())
        if close:
            parent[find(i)] = find(j)
    groups: dict[int, list[int]] = {}
    for i in range(n):
        groups.setdefault(find(i), []).append(i)
    return list(groups.values())


def _kmeans2(x: np.ndarray, iters: int = 6) -> tuple[np.ndarray, np.ndarray]:
    """Deterministic 2-means (farthest-point init): labels and centres."""
    x = np.ascontiguousarray(x, np.float64)
    sq = dot3 if x.shape[1] == 3 else (lambda a, b: (a * b).sum(1))   # dot3: same sums, faster
    d0 = x - x.mean(0)
    c0 = x[np.argmax(sq(d0, d0))]
    d1 = x - c0
    c1 = x[np.argmax(sq(d1, d1))]
    centres = np.stack([c0, c1])
    lab = np.zeros(len(x), np.int64)
    prev = None
    for _ in range(iters):
        # nearer centre by the sign of the projection on the centre difference
        d = centres[1] - centres[0]
        lab = (x @ d > 0.5 * (centres[1] @ centres[1] - centres[0] @ centres[0])).astype(np.int64)
        if prev is not None and np.array_equal(lab, prev):
            break                                   # converged: the centres would not move
        prev = lab
        n = np.bincount(lab, minlength=2)
        if n.min() == 0:
            break
        dims = x.shape[1]                           # one bincount for both centres and all dims
        sums = np.bincount((lab[:, None] * dims + np.arange(dims)).ravel(), weights=x.ravel(),
                           minlength=2 * dims).reshape(2, dims)
        centres = sums / n[:, None]
    return lab, centres


LIGHTNESS_WEIGHT = 0.3      # colour_code's down-weighting of L*
ACHROMATIC_CHROMA = 10.0    # capped chroma below which both groups count as white / grey / black
ACHROMATIC_DL = 45.0        # L* apart for a stacked achromatic pair (shading of one white object: <= 35)


def colour_code(rgb: np.ndarray, chroma_cap: float = 30.0, l_weight: float = LIGHTNESS_WEIGHT) -> np.ndarray:
    """Shading-tolerant colour coordinates: CIELAB hue at a chroma capped at ``chroma_cap``
    (lit and shaded faces of one object differ in chroma and lightness, rarely in hue) plus a
    down-weighted L* (which still tells white from black)."""
    lab = rgb_to_lab(rgb)
    chroma = np.hypot(lab[..., 1], lab[..., 2])
    scale = np.minimum(chroma, chroma_cap) / np.maximum(chroma, 1e-6)
    lab[..., 1] *= scale
    lab[..., 2] *= scale
    lab[..., 0] *= l_weight
    return lab


INSIDE_MIN_FRACTION = 0.03   # an object in a box may show few pixels beside the box's walls and floor
INSIDE_DELTA_FACTOR = 0.5    # ... and a colour close to the box's (a red block in a brown box)
STACKED_DELTA_FACTOR = 0.75  # a stack splits at a closer colour (orange on yellow: 18.5); one object's
                             # two 2-means groups, stacked and 12 %+ each, measured <= 11.4 (376 segments)


def _inside_container(part: np.ndarray, rest: np.ndarray) -> bool:
    """``part`` (support-frame points) stands inside ``rest`` as in an open container: rest has
    a floor and walls (a height spread of > 3 cm), part's footprint lies within rest's, and part
    rises clearly above rest's floor."""
    if len(part) < 10 or len(rest) < 30:
        return False
    rz = np.sort(rest[:, 2])
    floor, rim = fastnp.percentile_sorted(rz, 15), fastnp.percentile_sorted(rz, 95)
    if rim - floor < 0.03 or fastnp.median(part[:, 2]) < floor + 0.02:
        return False
    rxy = fastnp.sort0(rest[:, :2])
    lo, hi = fastnp.percentile_sorted(rxy, 2), fastnp.percentile_sorted(rxy, 98)
    within = np.all((part[:, :2] >= lo) & (part[:, :2] <= hi), axis=1)
    return float(within.mean()) > 0.8


def split_apart(pix: np.ndarray, points_flat: np.ndarray, tolerance: float, sample: int = 500) -> list[np.ndarray]:
    """Pixels of one colour group split into pieces farther than ``tolerance`` apart (Euclidean
    clustering on a sample, every pixel joining its nearest sample's piece): after a colour
    split, a block inside a box and a same-coloured block outside it are two objects."""
    step = max(1, len(pix) // sample)
    pts = np.asarray(points_flat[pix[::step]], np.float64)
    if len(pts) < 2:
        return [pix]
    pairs = cKDTree(pts).query_pairs(tolerance, output_type="ndarray")
    graph = coo_matrix((np.ones(len(pairs), np.int8), (pairs[:, 0], pairs[:, 1])), shape=(len(pts),) * 2)
    n, lab = connected_components(graph, directed=False)
    if n == 1:
        return [pix]
    _, nearest = cKDTree(pts).query(np.asarray(points_flat[pix], np.float64), k=1)
    full = lab[nearest]
    return [pix[full == k] for k in range(n) if np.any(full == k)]


def _separable(qa: np.ndarray, qb: np.ndarray) -> tuple[bool, bool, bool]:
    """(stacked, apart, inside) for two groups of support-frame points: one lies above the
    other, their 1 cm footprint cells barely overlap, or the smaller stands inside the larger
    as in an open container."""
    ha, hb = qa[:, 2], qb[:, 2]
    upper, lower = (ha, hb) if fastnp.median(ha) > fastnp.median(hb) else (hb, ha)
    stacked = fastnp.percentile(upper, 10) > fastnp.percentile(lower, 90)
    cells = []
    for q in (qa, qb):
        ij = np.floor(q[:, :2] / 0.01).astype(np.int64)
        cells.append(np.unique(ij[:, 0] * 100_003 + ij[:, 1]))
    inter = len(np.intersect1d(cells[0], cells[1], assume_unique=True))
    apart = inter < 0.1 * min(len(cells[0]), len(cells[1]))
    small, big = (qa, qb) if len(qa) <= len(qb) else (qb, qa)
    return stacked, apart, _inside_container(small, big)


MIN_PIECE_PIXELS = 60     # a colour piece split off on its own has at least this many pixels ...
MIN_PIECE_RISE = 0.015    # m ... and this much height spread: an object, not a flat patch of another colour


def _separable_pieces(pix_small: np.ndarray, q_big: np.ndarray, points_flat: np.ndarray,
                      to_plane: np.ndarray, tolerance: float, minority: bool) -> list[np.ndarray]:
    """The spatial pieces of the other colour group that are separable from the rest on their
    own: 2-means puts a block in a box and another block beside it into one group, which as a
    whole is neither inside nor apart. A ``minority`` group (too few pixels to trust a stacked
    reading: a highlight on a top face) only splits where it stands apart or inside. A piece
    must be a solid (some height spread), not a flat patch on another object's surface."""
    pieces = split_apart(pix_small, points_flat, tolerance)
    if len(pieces) < 2 and not minority:
        return []                        # the group as a whole was judged already
    out = []
    for piece in pieces:
        if len(piece) < MIN_PIECE_PIXELS:
            continue
        q = transform(points_flat[piece[:: max(1, len(piece) // 300)]], to_plane)
        if float(np.ptp(q[:, 2])) < MIN_PIECE_RISE:
            continue
        stacked, apart, inside = _separable(q, q_big)
        if apart or inside or (stacked and not minority):
            out.append(piece)
    return out


MIN_COHESION = 0.6        # a colour group split off is a region: this share of its pixels has 2+ of its 4
                          # neighbours in it (texture speckle on one lit face, split by 2-means, has ~0.3)


def cohesion(pix: np.ndarray, width: int) -> float:
    """Share of the sorted flat pixel indices ``pix`` with at least two of their four image
    neighbours in ``pix``."""
    if len(pix) == 0:
        return 0.0
    cols = pix % width
    hits = np.zeros(len(pix), np.int8)
    for shift, ok in ((1, cols < width - 1), (-1, cols > 0), (width, None), (-width, None)):
        q = pix + shift
        at = np.clip(np.searchsorted(pix, q), 0, len(pix) - 1)
        found = pix[at] == q
        hits += found if ok is None else (found & ok)
    return float(np.mean(hits >= 2))


def split_by_colour(seg: Segment, rgb_flat: np.ndarray, points_flat: np.ndarray, to_plane: np.ndarray,
                    delta: float, tolerance: float, min_fraction: float = 0.12, depth: int = 3) -> list[Segment]:
    """Split a cluster into differently coloured objects that are stacked or side by side.

    2-means in shading-tolerant colour space; the split is kept only when the two colours
    differ by more than ``delta`` (0.75 ``delta`` for a stack, whose geometry is evidence
    enough: orange on yellow) AND the groups are separable in space: one lies above the
    other (stack), their footprints barely overlap, or one stands inside the other as in an open
    container (then it may be a small part of the cluster). A stack of two achromatic colours
    (black on white) also splits when their L* differ by ``ACHROMATIC_DL``, more than shading
    makes of one white object. When the other colour group as a whole is not separable, or too
    small to trust, its spatial pieces are judged one by one (a block in a box plus another
    beside it; a block's face peeking out beside a box). Both groups must be image regions
    (``cohesion``), not texture speckle on one face. Each colour
    group is then split into pieces farther than ``tolerance`` apart (see ``split_apart``).
    Recurses ``depth`` times. ``to_plane`` (4x4) maps camera points to the support frame
    (z = height above the plane).
    """
    pix = seg.pixels
    if depth <= 0 or len(pix) < 80:
        return [seg]
    step = max(1, len(pix) // 600)
    code = colour_code(rgb_flat[pix[::step]])
    lab, centres = _kmeans2(code)
    separation = float(np.linalg.norm(centres[0] - centres[1]))
    if separation < INSIDE_DELTA_FACTOR * delta:
        return [seg]
    frac = np.bincount(lab, minlength=2) / len(lab)
    if frac.min() < INSIDE_MIN_FRACTION:
        return [seg]
    q = transform(points_flat[pix[::step]], to_plane)     # decide on the sample, assign all if kept
    small = int(np.argmin(frac))
    stacked, apart, inside = _separable(q[lab == small], q[lab != small])
    chroma = np.hypot(centres[:, 1], centres[:, 2])
    light_dark = (stacked and float(chroma.max()) < ACHROMATIC_CHROMA       # black on white: the
                  and abs(float(centres[0, 0] - centres[1, 0])) / LIGHTNESS_WEIGHT >= ACHROMATIC_DL)  # L* weight hides it
    minority = frac.min() < min_fraction and not (inside or light_dark)
    close_stack = stacked and separation >= STACKED_DELTA_FACTOR * delta
    if separation < delta and not (inside or light_dark or close_stack):
        return [seg]
    full = np.argmin(((colour_code(rgb_flat[pix])[:, None, :] - centres[None]) ** 2).sum(-1), 1)
    width = getattr(points_flat, "width", None)
    if (stacked or apart or inside) and not minority:
        groups = [pix[full == k] for k in range(2)]
        if width is not None and min(cohesion(g, width) for g in groups) < MIN_COHESION:
            return [seg]                     # one colour group is speckle over the other: one object
    else:
        pieces = _separable_pieces(pix[full == small], q[lab != small], points_flat, to_plane, tolerance, minority)
        if not pieces:
            return [seg]
        taken = np.concatenate(pieces)
        groups = [np.setdiff1d(pix, taken, assume_unique=True)] + pieces
    out = []
    for group in groups:
        for piece in split_apart(group, points_flat, tolerance):
            out.extend(split_by_colour(Segment(piece), rgb_flat, points_flat, to_plane, delta, tolerance,
                                       min_fraction, depth - 1))
    return out
