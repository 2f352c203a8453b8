"""Attribute features of one segmented object, from its RGB-D crop and support-frame points.

Our replacement of the paper's 28,000-D hierarchical-matching-pursuit codes (§4.3): a compact
hand-designed vector (202 values; all objects of a frame are featurised together) in five groups:

* colour: CIELAB statistics, a hue x chroma histogram, a lightness histogram, HSV moments and
  the colour of the well-lit top (perceptual spaces, so shading moves L* more than hue);
* texture and specularity: gradient energy, fine-scale residual, local variance, highlight
  fraction and strength, holes in the silhouette (glass loses depth readings);
* texel noise (perception/surface.py): histograms of each pixel's residual against its four
  neighbours in unclipped channels and in chromaticity, which is where the renderer's
  materials differ (plastic's fine noise, paper's fibres, fruit skin's pores, smooth glaze);
* 3-D shape: sizes and their ratios, footprint fill, column fill, PCA eigenvalue ratios,
  height histogram, folded height profiles along the footprint axes, radial profile (open
  tops of containers, domes of fruit), normal-tilt histogram (flat tops vs curved sides);
* the object's pixel area and point count per footprint area (density).

Every value is finite; the classifiers standardise them.
"""
from __future__ import annotations

import numpy as np

from perception import fastnp
from perception.cloud import cross3, norm3, rgb_to_lab, rgb_to_sv
from perception.objects import SegmentView
from perception.surface import surface_batch
from perception.texture import Atlas, texture_batch

HUE_BINS = 12
CHROMA_EDGES = (8.0, 25.0)
L_BINS = 8
Z_BINS = 8
PROFILE_BINS = 4
RADIAL_BINS = 4
TILT_BINS = 6


def _hist(values: np.ndarray, bins: int, lo: float, hi: float) -> np.ndarray:
    """Normalised histogram over [lo, hi) (values outside are clipped into the end bins)."""
    k = np.clip(((values - lo) * (bins / (hi - lo))).astype(np.int64), 0, bins - 1)
    h = np.bincount(k, minlength=bins).astype(float)
    return h / max(h.sum(), 1.0)


def colour_batch(rgbs: list[np.ndarray], heights: list[np.ndarray], height: np.ndarray) -> np.ndarray:
    """(N, 67) colour features of N objects: their (sampled) pixel colours, those pixels'
    heights above the plane and the objects' heights; all objects in one pass."""
    n = len(rgbs)
    g = fastnp.Groups(np.repeat(np.arange(n), [len(c) for c in rgbs]), n)
    rgb = np.concatenate(rgbs)
    lab = rgb_to_lab(rgb)
    L, a, b = lab[:, 0], lab[:, 1], lab[:, 2]
    chroma = np.hypot(a, b)
    hue = np.arctan2(b, a)
    hbin = np.floor((hue + np.pi) / (2 * np.pi) * HUE_BINS).astype(int) % HUE_BINS
    cbin = np.searchsorted(CHROMA_EDGES, chroma)
    bins = HUE_BINS * 3
    joint = np.bincount(g.ids * bins + hbin * 3 + cbin, minlength=n * bins).reshape(n, bins) / g.count[:, None]
    kl = np.clip((L * (L_BINS / 100)).astype(np.int64), 0, L_BINS - 1)
    lhist = np.bincount(g.ids * L_BINS + kl, minlength=n * L_BINS).reshape(n, L_BINS) / g.count[:, None]
    sv = rgb_to_sv(rgb)                                # HSV saturation and value
    top = np.concatenate(heights) >= (0.7 * np.asarray(height, float))[g.ids]
    few = np.bincount(g.ids[top], minlength=n) < 5     # too few top pixels: the whole object
    sel = top | few[g.ids]
    top_lab = fastnp.Groups(g.ids[sel], n).median(lab[sel])
    q = g.percentiles(np.column_stack([L, a, b, chroma]), [10, 50, 90])      # (n, 4 columns, 3)
    return np.column_stack([
        g.mean(lab), g.std(lab), q[:, 0, :], q[:, 1:3, 1], g.mean(chroma), q[:, 3, 1], q[:, 3, 2], g.std(chroma),
        joint, lhist, g.mean(sv), g.std(sv), top_lab, np.hypot(top_lab[:, 1], top_lab[:, 2]),
    ])


def colour_features(rgb: np.ndarray, heights: np.ndarray, height: float) -> np.ndarray:
    """Colour features of one object (``colour_batch`` of one)."""
    return colour_batch([rgb], [heights], np.array([height]))[0]


def texture_features(crop: np.ndarray, mask: np.ndarray) -> np.ndarray:
    """Surface texture and highlights of one object's pixels (perception.texture, batched)."""
    return texture_batch([crop], [mask])[0]


def _tilt_histogram(view: SegmentView, shape: tuple[int, int]) -> np.ndarray:
    """Histogram of |normal . up| from the organised crop of support-frame points."""
    x0, y0, x1, y1 = view.bbox
    w = x1 - x0
    img_w = shape[1]
    r = view.pixels // img_w - y0
    c = view.pixels % img_w - x0
    h = y1 - y0
    o = 2
    if h <= 2 * o or w <= 2 * o:
        return np.zeros(TILT_BINS)
    pos = np.full((h, w), -1, np.intp)                 # crop pixel -> row of view.local
    pos[r, c] = np.arange(len(r))
    m = pos >= 0
    ok = m[o:-o, 2 * o:] & m[o:-o, :-2 * o] & m[2 * o:, o:-o] & m[:-2 * o, o:-o]   # all 4 neighbours
    i, j = np.nonzero(ok)
    loc = view.local
    dx = loc[pos[i + o, j + 2 * o]] - loc[pos[i + o, j]]
    dy = loc[pos[i + 2 * o, j + o]] - loc[pos[i, j + o]]
    n = cross3(dx, dy)
    norm = norm3(n)
    ok = np.isfinite(norm) & (norm > 1e-12)
    if ok.sum() < 5:
        return np.zeros(TILT_BINS)
    cz = np.abs(n[ok, 2]) / norm[ok]
    return _hist(cz, TILT_BINS, 0, 1.0000001)


def _group_hist(values: np.ndarray, g: fastnp.Groups, bins: int, lo: float, hi: float) -> np.ndarray:
    """``_hist`` per group: (groups, bins)."""
    k = np.clip(((values - lo) * (bins / (hi - lo))).astype(np.int64), 0, bins - 1)
    h = np.bincount(g.ids * bins + k, minlength=len(g.count) * bins).reshape(-1, bins).astype(float)
    return h / np.maximum(h.sum(1, keepdims=True), 1.0)


def _group_profile(k: np.ndarray, g: fastnp.Groups, weights: np.ndarray, bins: int) -> np.ndarray:
    """Mean of ``weights`` per (group, bin ``k``), 0 for empty bins: (groups, bins)."""
    idx = g.ids * bins + k
    n = len(g.count) * bins
    s = np.bincount(idx, weights=weights, minlength=n).reshape(-1, bins)
    c = np.bincount(idx, minlength=n).reshape(-1, bins)
    return np.where(c > 0, s / np.maximum(c, 1), 0.0)


def shape_batch(views: list[SegmentView], locs: list[np.ndarray], image_shape: tuple[int, int],
                voxel: float) -> np.ndarray:
    """(N, 52) 3-D shape features of N objects; ``locs``: subsamples of the views'
    support-frame points. All objects in one pass except the tilt histograms."""
    n = len(views)
    h = np.maximum([v.height for v in views], 1e-3)
    long_ = np.maximum([v.footprint[0] for v in views], 1e-3)
    short = np.maximum([v.footprint[1] for v in views], 1e-3)
    vol = np.array([v.volume for v in views])
    gc = fastnp.Groups(np.repeat(np.arange(n), [len(v.cells) for v in views]), n)
    centres = (np.concatenate([v.cells for v in views]) + 0.5) * voxel
    hmax = np.concatenate([v.hmax for v in views])
    area = gc.count * voxel ** 2
    ang = np.array([v.angle for v in views])
    ca, sa = np.cos(ang)[gc.ids], np.sin(ang)[gc.ids]
    d = centres - gc.mean(centres)[gc.ids]
    u = d[:, 0] * ca + d[:, 1] * sa
    w = d[:, 1] * ca - d[:, 0] * sa
    rad = np.hypot(u / np.maximum(long_ / 2, 1e-6)[gc.ids], w / np.maximum(short / 2, 1e-6)[gc.ids])
    radial = _group_profile((np.clip(rad, 0, 0.999) * RADIAL_BINS).astype(int), gc, hmax, RADIAL_BINS) / h[:, None]

    def folded(coord: np.ndarray, half: np.ndarray) -> np.ndarray:
        r = np.clip(np.abs(coord) / np.maximum(half, 1e-6)[gc.ids], 0, 0.999)
        return _group_profile((r * PROFILE_BINS).astype(int), gc, hmax, PROFILE_BINS) / np.maximum(h, 1e-6)[:, None]

    gl = fastnp.Groups(np.repeat(np.arange(n), [len(p) for p in locs]), n)
    loc = np.concatenate(locs)
    pts = loc - gl.mean(loc)[gl.ids]
    cov = gl.sum(pts[:, :, None] * pts[:, None, :]) / np.maximum(gl.count - 1, 1)[:, None, None] + 1e-12 * np.eye(3)
    ev = np.sort(np.linalg.eigvalsh(cov), axis=1)[:, ::-1]
    obs = np.floor(np.concatenate([v.local[:, :2] for v in views]) / voxel).astype(np.int64)
    key = obs[:, 0] * 100_003 + obs[:, 1]
    key = key - key.min()
    obj = np.repeat(np.arange(n), [len(v.local) for v in views])
    seen = np.unique(obj * (int(key.max()) + 1) + key) // (int(key.max()) + 1)
    observed_frac = np.bincount(seen, minlength=n) / np.maximum(gc.count, 1)
    hn = hmax / h[gc.ids]
    hq = gc.percentiles(hn, [10, 50])
    tilt = np.array([_tilt_histogram(v, image_shape) for v in views])
    return np.column_stack([
        h, long_, short, np.cbrt(np.maximum(vol, 1e-9)), np.log(np.maximum(vol, 1e-9)),
        h / long_, short / long_, h / short, area / (long_ * short), vol / np.maximum(area * h, 1e-9),
        observed_frac, ev[:, 1] / ev[:, 0], ev[:, 2] / ev[:, 0], np.sqrt(ev[:, 0]), hq[:, 0], hq[:, 1], gc.std(hn),
        _group_hist(loc[:, 2] / h[gl.ids], gl, Z_BINS, 0, 1.05), _group_hist(hn, gc, Z_BINS, 0, 1.05),
        folded(u, long_ / 2), folded(w, short / 2), radial, tilt,
        np.array([len(v.pixels) for v in views]) / np.maximum(area * 1e4, 1e-6),
    ])


def shape_features(view: SegmentView, loc: np.ndarray, image_shape: tuple[int, int], voxel: float) -> np.ndarray:
    """3-D shape features of one object (``shape_batch`` of one)."""
    return shape_batch([view], [loc], image_shape, voxel)[0]


MAX_POINTS = 1500          # colour and height statistics use at most this many points


def frame_features(views: list[SegmentView], image_shape: tuple[int, int], voxel: float) -> np.ndarray:
    """(N, F) feature vectors of a frame's segmented objects, computed together (each row is
    the same as that object's ``object_features``)."""
    if not views:
        return np.zeros((0, 0))
    crops, masks = [v.rgb_crop for v in views], [v.mask_crop for v in views]
    atlas = Atlas(crops, masks)                        # one atlas for both image-texture groups
    tex = texture_batch(crops, masks, atlas)
    surf = surface_batch(crops, masks, atlas)
    steps = [max(1, len(v.pixels) // MAX_POINTS) for v in views]
    locs = [v.local[::k] for v, k in zip(views, steps)]
    col = colour_batch([v.colors[::k] for v, k in zip(views, steps)], [p[:, 2] for p in locs],
                       np.array([v.height for v in views]))
    shape = shape_batch(views, locs, image_shape, voxel)
    return np.nan_to_num(np.hstack([col, tex, shape, surf]).astype(np.float64), nan=0.0, posinf=0.0, neginf=0.0)


def object_features(view: SegmentView, image_shape: tuple[int, int], voxel: float) -> np.ndarray:
    """The full feature vector of one segmented object."""
    return frame_features([view], image_shape, voxel)[0]
