"""Batched texture features equal the per-crop definition, whatever the other crops."""
from __future__ import annotations

import numpy as np
import pytest
from scipy import ndimage

from perception.cloud import rgb_to_lab
from perception.texture import TEXTURE_FEATURES, texture_batch


def _box3(x):
    p = np.pad(x, 1, mode="edge")
    r = p[:, :-2] + p[:, 1:-1] + p[:, 2:]
    return (r[:-2] + r[1:-1] + r[2:]) / 9.0


def reference(crop: np.ndarray, mask: np.ndarray) -> np.ndarray:
    """The per-crop texture features as first written (one object at a time)."""
    lab = rgb_to_lab(crop)
    L = lab[..., 0]
    inner = mask.copy()
    inner[1:] &= mask[:-1]
    inner[:-1] &= mask[1:]
    inner[:, 1:] &= mask[:, :-1]
    inner[:, :-1] &= mask[:, 1:]
    if inner.sum() < 10:
        inner = mask
    gx, gy = np.zeros_like(L), np.zeros_like(L)
    gx[:, 1:-1] = L[:, 2:] - L[:, :-2]
    gy[1:-1] = L[2:] - L[:-2]
    gxi, gyi = gx[inner], gy[inner]
    grad = np.hypot(gxi, gyi)
    sxx, syy, sxy = (gxi * gxi).mean(), (gyi * gyi).mean(), (gxi * gyi).mean()
    tr = sxx + syy
    coherence = np.sqrt((sxx - syy) ** 2 + 4 * sxy ** 2) / tr if tr > 1e-9 else 0.0
    blur = _box3(L)
    resid = np.abs(L - blur)[inner]
    resid2 = np.abs(blur - _box3(blur))[inner]
    chroma = np.hypot(lab[..., 1], lab[..., 2])
    cres = np.abs(chroma - _box3(chroma))[inner]
    inten = crop.astype(np.float32).mean(-1) + 8.0
    ib = _box3(inten)
    rel = (np.abs(inten - ib) / ib)[inner]
    ib_in = ib[inner]
    rel_q = np.percentile(rel, [50, 90, 99])
    coarse = float(ib_in.std() / max(ib_in.mean(), 1e-6))
    lin = L[inner]
    qg = np.percentile(np.column_stack([grad, resid, lin]), [25, 50, 90, 99, 5], axis=0)
    med = qg[1, 2]
    highlight = lin > med + 20
    cin = chroma[inner]
    white_spot = (highlight & (cin < 0.6 * np.median(cin))).mean()
    ab = lab[..., 1:][inner]
    w = cin / max(cin.sum(), 1e-6)
    mean_dir = np.abs(((ab / np.maximum(cin, 1e-6)[:, None]) * w[:, None]).sum(0))
    hue_spread = 1.0 - float(np.hypot(*mean_dir))
    holes = (ndimage.binary_fill_holes(mask) & ~mask).sum() / max(mask.sum(), 1)
    return np.array([
        grad.mean(), grad.std(), qg[1, 0], qg[2, 0], resid.mean(), qg[0, 1], qg[1, 1], qg[2, 1],
        resid2.mean(), cres.mean(), coherence, np.log1p(resid.mean()) - np.log1p(resid2.mean()),
        highlight.mean(), (lin > 92).mean(), qg[3, 2] - med, med - qg[4, 2], lin.std(),
        white_spot, hue_spread, cin.std() / max(cin.mean(), 1.0), rel.mean(), *rel_q, coarse,
        holes, np.log1p(mask.sum())])


def _crops(rng, n):
    crops, masks = [], []
    for _ in range(n):
        h, w = rng.integers(3, 45, size=2)
        yy, xx = np.mgrid[:h, :w]
        mask = ((yy - h / 2) / (h / 2)) ** 2 + ((xx - w / 2) / (w / 2)) ** 2 < rng.uniform(0.6, 1.3)
        if rng.random() < 0.5 and h > 8 and w > 8:
            mask[h // 2 - 1:h // 2 + 2, w // 2 - 1:w // 2 + 2] = False      # a hole
        if not mask.any():
            mask[h // 2, w // 2] = True
        base = rng.integers(0, 256, 3)
        crop = np.clip(base + rng.normal(0, rng.uniform(1, 40), (h, w, 3)), 0, 255).astype(np.uint8)
        crops.append(crop)
        masks.append(mask)
    return crops, masks


def test_batch_equals_the_per_crop_definition():
    rng = np.random.default_rng(0)
    crops, masks = _crops(rng, 12)
    got = texture_batch(crops, masks)
    want = np.array([reference(c, m) for c, m in zip(crops, masks)])
    assert got.shape == (12, TEXTURE_FEATURES)
    scale = np.maximum(np.abs(want), 1e-2)
    assert np.all(np.abs(got - want) / scale < 1e-4)


def test_an_object_gets_the_same_features_alone_and_in_a_batch():
    crops, masks = _crops(np.random.default_rng(1), 6)
    together = texture_batch(crops, masks)
    for i in range(6):
        assert np.array_equal(texture_batch([crops[i]], [masks[i]])[0], together[i])


def test_hole_fraction_known_answer():
    mask = np.ones((30, 30), bool)
    mask[10:20, 10:20] = False
    flat = np.full((30, 30, 3), 128, np.uint8)
    f = texture_batch([flat], [mask])[0]
    assert f[-2] == pytest.approx(100 / mask.sum()) and f[0] == pytest.approx(0, abs=1e-6)
    assert texture_batch([], []).shape == (0, TEXTURE_FEATURES)
