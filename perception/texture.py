"""Texture and specularity features of all objects of a frame at once (see perception.features).

The objects' image crops are packed into one atlas, each inside a one-pixel ring that is
refreshed with the crop's edge pixels before every 3x3 filter, so every per-pixel map (CIELAB,
gradients, box blurs, relative intensity, holes) is computed once per frame with the same
values as per crop; the per-object statistics are then group reductions over the objects'
inner pixels. A frame's ten objects of a few hundred pixels each cost a handful of array calls
instead of a hundred per object.
"""
from __future__ import annotations

import numpy as np
from scipy import ndimage

from perception.cloud import rgb_to_lab
from perception.fastnp import CROSS, Groups

TEXTURE_FEATURES = 27


class Atlas:
    """Crops packed on shelves, each with a one-pixel ring (edge replication)."""

    def __init__(self, crops: list[np.ndarray], masks: list[np.ndarray]) -> None:
        shapes = [m.shape for m in masks]
        area = sum((h + 2) * (w + 2) for h, w in shapes)
        width = max(max(w for _, w in shapes) + 2, int(np.sqrt(area) * 1.3))
        pos: list[tuple[int, int]] = [(0, 0)] * len(shapes)
        x = y = row_h = 0
        for i in sorted(range(len(shapes)), key=lambda i: -shapes[i][0]):
            h, w = shapes[i]
            if x + w + 2 > width:
                y, x, row_h = y + row_h, 0, 0
            pos[i] = (y + 1, x + 1)
            x += w + 2
            row_h = max(row_h, h + 2)
        self.shape = (y + row_h, width)
        self.rgb = np.zeros(self.shape + (3,), np.uint8)
        self.mask = np.zeros(self.shape, bool)
        self.obj = np.full(self.shape, -1, np.int64)
        self.xedge = np.zeros(self.shape, bool)          # first/last column of a crop
        self.yedge = np.zeros(self.shape, bool)          # first/last row of a crop
        dst, src = [], []
        W = width
        for i, ((h, w), (y0, x0)) in enumerate(zip(shapes, pos)):
            self.rgb[y0:y0 + h, x0:x0 + w] = crops[i]
            self.mask[y0:y0 + h, x0:x0 + w] = masks[i]
            self.obj[y0:y0 + h, x0:x0 + w] = i
            self.xedge[y0:y0 + h, x0] = self.xedge[y0:y0 + h, x0 + w - 1] = True
            self.yedge[y0, x0:x0 + w] = self.yedge[y0 + h - 1, x0:x0 + w] = True
            rows = np.arange(y0, y0 + h) * W
            cols = np.arange(x0 - 1, x0 + w + 1)
            cols_in = np.concatenate([[x0], np.arange(x0, x0 + w), [x0 + w - 1]])
            top, bottom = (y0 - 1) * W, (y0 + h) * W
            dst += [top + cols, bottom + cols, rows + x0 - 1, rows + x0 + w]
            src += [y0 * W + cols_in, (y0 + h - 1) * W + cols_in, rows + x0, rows + x0 + w - 1]
        self.ring_dst = np.concatenate(dst)
        self.ring_src = np.concatenate(src)

    def box3(self, x: np.ndarray) -> np.ndarray:
        """3x3 mean of each crop with edge replication (fastnp.box3 per crop, same values)."""
        p = x.copy()
        flat = p.reshape(-1)
        flat[self.ring_dst] = flat[self.ring_src]
        r = p[:, :-2] + p[:, 1:-1] + p[:, 2:]
        out = np.zeros_like(p)
        out[1:-1, 1:-1] = (r[:-2] + r[1:-1] + r[2:]) / 9.0
        return out


def _erode_inside(mask: np.ndarray, outside: np.ndarray) -> np.ndarray:
    """4-neighbour erosion where pixels outside the crops do not erode (as at a crop's edge)."""
    m = mask | outside
    out = m.copy()
    out[1:] &= m[:-1]
    out[:-1] &= m[1:]
    out[:, 1:] &= m[:, :-1]
    out[:, :-1] &= m[:, 1:]
    return out & mask


def texture_batch(crops: list[np.ndarray], masks: list[np.ndarray], atlas: Atlas | None = None) -> np.ndarray:
    """(N, 27) texture features of N objects' RGB crops and masks (inner pixels only, so the
    silhouette edge is not counted as texture); ``atlas``: these crops' atlas, if built already."""
    n = len(masks)
    if n == 0:
        return np.zeros((0, TEXTURE_FEATURES))
    at = atlas if atlas is not None else Atlas(crops, masks)
    lab = rgb_to_lab(at.rgb)
    L = lab[..., 0]
    inner = _erode_inside(at.mask, at.obj < 0)
    n_inner = np.bincount(at.obj[inner], minlength=n)
    few = n_inner < 10
    if few.any():                                        # too small to erode: use every pixel
        inner |= at.mask & few[np.maximum(at.obj, 0)]
    gx = np.zeros_like(L)
    gy = np.zeros_like(L)
    gx[:, 1:-1] = L[:, 2:] - L[:, :-2]
    gy[1:-1] = L[2:] - L[:-2]
    gx[at.xedge] = 0.0
    gy[at.yedge] = 0.0
    blur = at.box3(L)
    blur2 = at.box3(blur)
    chroma = np.hypot(lab[..., 1], lab[..., 2])
    cbox = at.box3(chroma)
    inten = at.rgb.astype(np.float32).mean(-1) + 8.0                  # multiplicative texture
    ib = at.box3(inten)

    pix = np.flatnonzero(inner)
    pix = pix[np.argsort(at.obj.reshape(-1)[pix], kind="stable")]    # by object, crop order within
    g = Groups(at.obj.reshape(-1)[pix], n)
    take = lambda a: a.reshape(-1)[pix]                              # noqa: E731
    gxi, gyi, lin, cin = take(gx), take(gy), take(L), take(chroma)
    grad = np.hypot(gxi, gyi)
    sxx, syy, sxy = g.mean(gxi * gxi), g.mean(gyi * gyi), g.mean(gxi * gyi)
    tr = sxx + syy
    coherence = np.where(tr > 1e-9, np.sqrt((sxx - syy) ** 2 + 4 * sxy ** 2) / np.maximum(tr, 1e-300), 0.0)
    resid = np.abs(lin - take(blur))
    resid2 = np.abs(take(blur) - take(blur2))
    cres = np.abs(cin - take(cbox))
    ib_in = take(ib)
    rel = np.abs(take(inten) - ib_in) / ib_in
    rel_q = g.percentiles(rel, [50, 90, 99])
    coarse = g.std(ib_in) / np.maximum(g.mean(ib_in), 1e-6)
    qgrad, qres, qlin = g.percentiles(np.column_stack([grad, resid, lin]), [25, 50, 90, 99, 5]).transpose(1, 0, 2)
    med = qlin[:, 1]
    highlight = lin > (med + 20)[g.ids]
    white_spot = g.mean(highlight & (cin < (0.6 * g.median(cin))[g.ids]))  # desaturated specular spots
    ab = np.stack([take(lab[..., 1]), take(lab[..., 2])], 1)
    w = cin / np.maximum(g.sum(cin), 1e-6)[g.ids]
    mean_dir = np.abs(g.sum((ab / np.maximum(cin, 1e-6)[:, None]) * w[:, None]))
    hue_spread = 1.0 - np.hypot(mean_dir[:, 0], mean_dir[:, 1])       # circular spread of hue
    lab_bg, _ = ndimage.label(~at.mask, structure=CROSS)
    outside = np.zeros(lab_bg.max() + 1, bool)
    outside[lab_bg[at.obj < 0]] = True
    holes = ~at.mask & ~outside[lab_bg] & (at.obj >= 0)
    area = np.bincount(at.obj[at.mask], minlength=n)
    hole_frac = np.bincount(at.obj[holes], minlength=n) / np.maximum(area, 1)
    r_mean, r2_mean = g.mean(resid), g.mean(resid2)
    c_mean = g.mean(cin)
    return np.column_stack([
        g.mean(grad), g.std(grad), qgrad[:, 1], qgrad[:, 2], r_mean, qres[:, 0], qres[:, 1], qres[:, 2],
        r2_mean, g.mean(cres), coherence, np.log1p(r_mean) - np.log1p(r2_mean),
        g.mean(highlight), g.mean(lin > 92), qlin[:, 3] - med, med - qlin[:, 4], g.std(lin),
        white_spot, hue_spread, g.std(cin) / np.maximum(c_mean, 1.0), g.mean(rel), rel_q, coarse,
        hole_frac, np.log1p(area),
    ])
