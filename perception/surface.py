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


class _Refresh:
    """Edge-replicated four-neighbour means on an atlas (every crop as if alone)."""

    def __init__(self, at: Atlas) -> None:
        self.at = at

    def __call__(self, x: np.ndarray) -> np.ndarray:
        p = x.copy()
        flat = p.reshape((-1,) + p.shape[2:])
        flat[self.at.ring_dst] = flat[self.at.ring_src]
        out = np.zeros_like(p)
        out[1:-1, 1:-1] = (p[:-2, 1:-1] + p[2:, 1:-1] + p[1:-1, :-2] + p[1:-1, 2:]) / 4.0
        return out


def surface_batch(crops: list[np.ndarray], masks: list[np.ndarray], atlas: Atlas | None = None) -> np.ndarray:
    """(N, SURFACE_FEATURES) texel-noise features of N objects' RGB crops and masks."""
    n = len(masks)
    if n == 0:
        return np.zeros((0, SURFACE_FEATURES))
    at = atlas if atlas is not None else Atlas(crops, masks)
    m4 = _Refresh(at)
    x = at.rgb.astype(np.float64)
    obj = at.obj
    inner = erode4(at.mask)
    few = np.bincount(obj[inner], minlength=n) < MIN_INNER
    use = inner | (at.mask & few[np.maximum(obj, 0)])

    # brightest usable channel, relative and level residuals
    ok = (x >= DARK) & (x <= CLIPPED)
    okn = m4(ok.astype(np.float64)) > 0.999
    nb = m4(x)
    lev = np.where(ok & okn & use[..., None], nb, -1.0)
    ch = lev.argmax(-1)
    sel = lev.max(-1) > 0
    frac_ok = np.bincount(obj[sel], minlength=n) / np.maximum(np.bincount(obj[use], minlength=n), 1)
    pix = np.flatnonzero(sel.reshape(-1))
    pix = pix[np.argsort(obj.reshape(-1)[pix], kind="stable")]
    ids = obj.reshape(-1)[pix]
    k = ch.reshape(-1)[pix]
    base = nb.reshape(-1, 3)[pix, k]
    r = x.reshape(-1, 3)[pix, k] - base
    rel = r / base
    h_rel = group_histogram(ids, rel, REL_EDGES, n)
    h_lev = group_histogram(ids, np.abs(r), LEVEL_EDGES, n)
    quant = np.zeros((n, 5))
    quant[:, :4] = np.log(1e-3)
    have, g = _present(ids, n)
    if g is not None:
        q = g.percentiles(np.abs(rel), [25, 50, 75, 90])
        quant[have, :4] = np.log(q + 1e-3)
        quant[have, 4] = np.log1p(g.median(base))

    # chromaticity residuals and spread
    s = x.sum(-1)
    chrom = x / np.maximum(s, 1.0)[..., None]
    cres = np.abs(chrom - m4(chrom)).max(-1)
    bright = use & (s > BRIGHT_SUM) & ~(x > CLIPPED).any(-1)
    pix = np.flatnonzero(bright.reshape(-1))
    pix = pix[np.argsort(obj.reshape(-1)[pix], kind="stable")]
    ids = obj.reshape(-1)[pix]
    h_chr = group_histogram(ids, cres.reshape(-1)[pix], CHROMA_EDGES, n)
    spread = np.zeros((n, 4))
    have, g = _present(ids, n)
    if g is not None:
        c = chrom.reshape(-1, 3)[pix]
        dom_k = g.mean(c).argmax(1)
        dom = c[np.arange(len(c)), dom_k[g.ids]]
        p = g.percentiles(dom, [1, 10, 50, 90, 99])
        spread[have] = np.column_stack([g.std(c).max(1), p[:, 3] - p[:, 1], p[:, 4] - p[:, 2], p[:, 2] - p[:, 0]])

    # the channel sum where no channel clips
    ok = ((x >= SUM_DARK) & (x <= CLIPPED)).all(-1)
    okn = m4(ok.astype(np.float64)) > 0.999
    nbs = m4(s)
    sel = ok & okn & use
    pix = np.flatnonzero(sel.reshape(-1))
    pix = pix[np.argsort(obj.reshape(-1)[pix], kind="stable")]
    ids = obj.reshape(-1)[pix]
    base = nbs.reshape(-1)[pix]
    r = s.reshape(-1)[pix] - base
    h_srel = group_histogram(ids, r / np.maximum(base, 1.0), REL_EDGES, n)
    h_slev = group_histogram(ids, np.abs(r), SUM_LEVEL_EDGES, n)
    sum_stats = np.zeros((n, 2))
    sum_stats[:, 0] = np.bincount(ids, minlength=n) / np.maximum(np.bincount(obj[use], minlength=n), 1)
    have, g = _present(ids, n)
    if g is not None:
        sum_stats[have, 1] = np.log1p(g.median(base))
    return np.column_stack([h_rel, h_lev, quant[:, :4], quant[:, 4], frac_ok, h_chr, spread,
                            h_srel, h_slev, sum_stats])
