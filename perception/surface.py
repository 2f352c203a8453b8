"""Texel-noise features of all objects of a frame: what tells materials apart in the renderer.

TinyRenderer ignores a body's specular colour (every material gets the same highlights), so a
material shows only through its procedural texture (robot/textures.py), sampled nearest-texel:
at 20-60 px an object covers several texels per pixel, so a texture's per-texel noise survives
as per-pixel noise while its larger patterns blur into shading. Plastic has 1 % Gaussian
texel noise, ceramic and fruit skin none (but skin has sparse pale pores and blotches of a
warmer hue), paper 3 % plus dark fibres, foam deep pores, fabric and wood strong patterns.
Shading is multiplicative and smooth, so the residual of a pixel against the mean of its four
neighbours, relative to that mean, measures the texture's own noise:

* relative residual histogram of the brightest channel that is neither clipped (255: white
  and yellow objects under a bright light) nor dark, with its quantiles and level;
* absolute residual histogram in grey levels (dark objects, where quantisation dominates);
* the same relative and level histograms for the channel sum where no channel clips (black
  and grey objects: three channels carry the same texture factor);
* chromaticity residual histogram and spread (pores and warm blotches change the hue;
  shading, fibres and plain noise do not).

Pixels used: the object's mask eroded once (all four neighbours on the object), or the whole
mask for tiny objects. Computed on the texture atlas of perception.texture (edge-replicated
rings, so every crop's four-neighbour means are its own).
"""
from __future__ import annotations

import numpy as np

from perception.fastnp import Groups
from perception.texture import Atlas

REL_EDGES = np.array([-0.15, -0.08, -0.04, -0.02, -0.01, -0.004, 0.004, 0.01, 0.02, 0.04, 0.08, 0.15])
LEVEL_EDGES = np.array([0.3, 0.6, 1.1, 2.1, 4.1])          # grey levels of one channel
SUM_LEVEL_EDGES = np.array([0.5, 1.1, 2.1, 4.1, 8.1])      # grey levels of the channel sum
CHROMA_EDGES = np.array([0.003, 0.006, 0.012, 0.025, 0.05])
DARK, CLIPPED = 6.0, 254.0        # channel values outside [DARK, CLIPPED] carry no texture
SUM_DARK = 2.0
BRIGHT_SUM = 45.0                 # chromaticity is measured on pixels brighter than this sum
MIN_INNER = 12                    # fewer eroded pixels: use the whole mask
SURFACE_FEATURES = (len(REL_EDGES) + 1) + (len(LEVEL_EDGES) + 1) + 6 + (len(CHROMA_EDGES) + 1) + 4 \
    + (len(REL_EDGES) + 1) + (len(SUM_LEVEL_EDGES) + 1) + 2


def mean4(x: np.ndarray) -> np.ndarray:
    """Mean of the four edge neighbours of every pixel (edge-replicated at the array border)."""
    p = np.pad(x, [(1, 1), (1, 1)] + [(0, 0)] * (x.ndim - 2), mode="edge")
    return (p[:-2, 1:-1] + p[2:, 1:-1] + p[1:-1, :-2] + p[1:-1, 2:]) / 4.0


def erode4(mask: np.ndarray) -> np.ndarray:
    """Pixels of ``mask`` whose four edge neighbours are in ``mask`` (outside the array is not)."""
    out = mask.copy()
    out[1:] &= mask[:-1]
    out[:-1] &= mask[1:]
    out[:, 1:] &= mask[:, :-1]
    out[:, :-1] &= mask[:, 1:]
    out[0] = out[-1] = False
    out[:, 0] = out[:, -1] = False
    return out


def group_histogram(ids: np.ndarray, values: np.ndarray, edges: np.ndarray, n: int) -> np.ndarray:
    """(n, len(edges) + 1) fraction of each group's values per bin (bins split at ``edges``,
    a value equal to an edge falls in the lower bin); a group without values is all zeros."""
    bins = len(edges) + 1
    k = np.searchsorted(edges, values)
    h = np.bincount(ids * bins + k, minlength=n * bins).reshape(n, bins).astype(np.float64)
    return h / np.maximum(h.sum(1, keepdims=True), 1.0)


def _present(ids: np.ndarray, n: int) -> tuple[np.ndarray, Groups | None]:
    """Groups over the objects that have rows (``ids`` sorted), and which objects those are."""
    have = np.flatnonzero(np.bincount(ids, minlength=n) > 0)
    if len(have) == 0:
        return have, None
    remap = np.zeros(n, np.intp)
    remap[have] = np.arange(len(have))
    return have, Groups(remap[ids], len(have))


def surface_batch(crops: list[np.ndarray], masks: list[np.ndarray], atlas: Atlas | None = None) -> np.ndarray:
    """(N, SURFACE_FEATURES) texel-noise features of N objects' RGB crops and masks.

    Only the used pixels and their four neighbours are read (flat offsets into the atlas,
    whose rings repeat each crop's edge), one plane per channel: NumPy's reductions over a
    last axis of three are slow."""
    n = len(masks)
    if n == 0:
        return np.zeros((0, SURFACE_FEATURES))
    at = atlas if atlas is not None else Atlas(crops, masks)
    obj = at.obj.reshape(-1)
    inner = erode4(at.mask).reshape(-1)
    mask = at.mask.reshape(-1)
    few = np.bincount(obj[inner], minlength=n) < MIN_INNER
    use = inner | (mask & few[np.maximum(obj, 0)])
    pix = np.flatnonzero(use)
    ids = obj[pix]
    order = np.argsort(ids, kind="stable")
    pix, ids = pix[order], ids[order]
    n_use = np.maximum(np.bincount(ids, minlength=n), 1)
    w = at.shape[1]
    nbr = np.stack([pix - w, pix + w, pix - 1, pix + 1])            # up, down, left, right
    flat = at.rgb.reshape(-1, 3)
    planes = []
    for c in range(3):
        p = flat[:, c].astype(np.float64)
        p[at.ring_dst] = p[at.ring_src]                              # each crop's edge repeated
        planes.append(p)
    x = [p[pix] for p in planes]                                     # (K,) per channel
    xn = [p[nbr] for p in planes]                                    # (4, K) per channel
    nb = [(v[0] + v[1] + v[2] + v[3]) / 4.0 for v in xn]
    unclipped = [v <= CLIPPED for v in x]
    unclipped_n = [(v <= CLIPPED).all(0) for v in xn]

    # brightest usable channel (itself and its four neighbours unclipped, not dark): residuals
    best_lev = np.full(len(pix), -1.0)
    best_x = np.zeros(len(pix))
    for c in range(3):
        good = (x[c] >= DARK) & unclipped[c] & ((xn[c] >= DARK) & (xn[c] <= CLIPPED)).all(0)
        better = good & (nb[c] > best_lev)
        best_lev = np.where(better, nb[c], best_lev)
        best_x = np.where(better, x[c], best_x)
    sel = best_lev > 0
    sid = ids[sel]
    frac_ok = np.bincount(sid, minlength=n) / n_use
    base = best_lev[sel]
    r = best_x[sel] - base
    rel = r / base
    h_rel = group_histogram(sid, rel, REL_EDGES, n)
    h_lev = group_histogram(sid, np.abs(r), LEVEL_EDGES, n)
    quant = np.zeros((n, 5))
    quant[:, :4] = np.log(1e-3)
    have, g = _present(sid, n)
    if g is not None:
        q = g.percentiles(np.abs(rel), [25, 50, 75, 90])
        quant[have, :4] = np.log(q + 1e-3)
        quant[have, 4] = np.log1p(g.median(base))

    # chromaticity residuals and spread
    total = x[0] + x[1] + x[2]
    total_n = xn[0] + xn[1] + xn[2]
    chrom = [v / np.maximum(total, 1.0) for v in x]
    cres = np.zeros(len(pix))
    for c in range(3):
        cn = xn[c] / np.maximum(total_n, 1.0)
        np.maximum(cres, np.abs(chrom[c] - (cn[0] + cn[1] + cn[2] + cn[3]) / 4.0), out=cres)
    all_unclipped = unclipped[0] & unclipped[1] & unclipped[2]
    bright = (total > BRIGHT_SUM) & all_unclipped
    sid = ids[bright]
    h_chr = group_histogram(sid, cres[bright], CHROMA_EDGES, n)
    spread = np.zeros((n, 4))
    have, g = _present(sid, n)
    if g is not None:
        cb = np.column_stack([ch[bright] for ch in chrom])
        dom_k = g.mean(cb).argmax(1)
        dom = cb[np.arange(len(cb)), dom_k[g.ids]]
        p = g.percentiles(dom, [1, 10, 50, 90, 99])
        spread[have] = np.column_stack([g.std(cb).max(1), p[:, 3] - p[:, 1], p[:, 4] - p[:, 2], p[:, 2] - p[:, 0]])

    # the channel sum where no channel clips or is black, here and at the four neighbours
    ok = all_unclipped & (x[0] >= SUM_DARK) & (x[1] >= SUM_DARK) & (x[2] >= SUM_DARK)
    ok &= unclipped_n[0] & unclipped_n[1] & unclipped_n[2]
    ok &= ((xn[0] >= SUM_DARK) & (xn[1] >= SUM_DARK) & (xn[2] >= SUM_DARK)).all(0)
    sid = ids[ok]
    base = ((total_n[0] + total_n[1] + total_n[2] + total_n[3]) / 4.0)[ok]
    r = total[ok] - base
    h_srel = group_histogram(sid, r / np.maximum(base, 1.0), REL_EDGES, n)
    h_slev = group_histogram(sid, np.abs(r), SUM_LEVEL_EDGES, n)
    sum_stats = np.zeros((n, 2))
    sum_stats[:, 0] = np.bincount(sid, minlength=n) / n_use
    have, g = _present(sid, n)
    if g is not None:
        sum_stats[have, 1] = np.log1p(g.median(base))
    return np.column_stack([h_rel, h_lev, quant[:, :4], quant[:, 4], frac_ok, h_chr, spread,
                            h_srel, h_slev, sum_stats])
