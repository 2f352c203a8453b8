"""Texel-noise features on hand-built crops with known answers (perception/surface.py)."""
from __future__ import annotations

import numpy as np

from perception.surface import (CHROMA_EDGES, LEVEL_EDGES, REL_EDGES, SURFACE_FEATURES, erode4, group_histogram,
                                mean4, surface_batch)

N_REL, N_LEV, N_CHR = len(REL_EDGES) + 1, len(LEVEL_EDGES) + 1, len(CHROMA_EDGES) + 1
REL = slice(0, N_REL)                                  # brightest-channel relative residual histogram
FRAC_OK = N_REL + N_LEV + 5                            # share of the pixels with an unclipped channel
CHR = slice(FRAC_OK + 1, FRAC_OK + 1 + N_CHR)          # chromaticity residual histogram
CENTRE = int(np.searchsorted(REL_EDGES, 0.0))          # |rel| <= 0.004


def _crop(rgb, h=16, w=18):
    return np.broadcast_to(np.array(rgb, np.uint8), (h, w, 3)).copy(), np.ones((h, w), bool)


def test_mean4_and_erode4_on_small_arrays():
    x = np.arange(9, dtype=float).reshape(3, 3)
    assert mean4(x)[1, 1] == (1 + 7 + 3 + 5) / 4
    assert mean4(x)[0, 0] == (0 + 3 + 0 + 1) / 4       # edge replicated: up and left are the pixel itself
    m = np.ones((4, 5), bool)
    assert erode4(m).sum() == 2 * 3                    # the border ring goes
    m[2, 2] = False
    e = erode4(m)
    assert not e[2, 2] and not e[1, 2] and not e[2, 1] and e[1, 1]


def test_group_histogram_counts_fractions_per_group_and_zero_for_empty():
    ids = np.array([0, 0, 0, 2])
    h = group_histogram(ids, np.array([-1.0, 0.5, 3.0, 0.0]), np.array([0.0, 1.0]), 3)
    assert np.allclose(h[0], [1 / 3, 1 / 3, 1 / 3])
    assert np.allclose(h[1], 0) and np.allclose(h[2], [1, 0, 0])   # 0.0 is on an edge: lower bin


def test_a_flat_crop_has_every_residual_in_the_centre_bin():
    crop, mask = _crop((180, 60, 40))
    f = surface_batch([crop], [mask])[0]
    assert f.shape == (SURFACE_FEATURES,)
    assert f[CENTRE] == 1.0 and f[REL].sum() == 1.0
    assert f[FRAC_OK] == 1.0
    assert f[CHR][0] == 1.0                            # no chromaticity residual either


def test_stronger_texel_noise_moves_mass_out_of_the_centre():
    rng = np.random.default_rng(0)
    base = np.array([180.0, 60.0, 40.0])

    def noisy(sigma):
        shade = 1 + sigma * rng.standard_normal((30, 30))  # multiplicative, like robot/textures.py
        return np.clip(np.rint(base * shade[..., None]), 0, 255).astype(np.uint8), np.ones((30, 30), bool)

    smooth, plastic, paper = (surface_batch(*zip(noisy(s)))[0] for s in (0.0, 0.01, 0.03))
    assert smooth[CENTRE] > plastic[CENTRE] > paper[CENTRE]
    tails = [f[REL][[0, 1, -2, -1]].sum() for f in (smooth, plastic, paper)]   # |rel| > 0.08
    assert tails[0] == 0 and tails[2] > tails[1]


def test_clipped_pixels_are_not_texture():
    crop, mask = _crop((255, 255, 255))
    f = surface_batch([crop], [mask])[0]
    assert f[FRAC_OK] == 0.0 and f[REL].sum() == 0.0   # a white object washed out by the light
    crop[..., 2] = 200                                 # one channel still below the clip
    f = surface_batch([crop], [mask])[0]
    assert f[FRAC_OK] == 1.0 and f[CENTRE] == 1.0


def test_pale_pores_show_in_the_chromaticity_histogram():
    crop, mask = _crop((200, 40, 30), 20, 20)
    crop[5, 5] = crop[12, 9] = crop[8, 15] = (191, 79, 72)   # 0.7 c + 51, a fruit-skin pore
    f = surface_batch([crop], [mask])[0]
    assert f[CHR][0] < 1.0 and f[CHR][-2:].sum() > 0       # residuals above 0.025 near the pores


def test_batched_rows_equal_single_crops():
    rng = np.random.default_rng(3)
    crops, masks = [], []
    for h, w in [(12, 20), (25, 9), (7, 7), (30, 31)]:
        crops.append(rng.integers(0, 256, (h, w, 3), dtype=np.uint8))
        m = rng.random((h, w)) < 0.85
        masks.append(m)
    batch = surface_batch(crops, masks)
    for i in range(len(crops)):
        assert np.allclose(batch[i], surface_batch([crops[i]], [masks[i]])[0])
    assert surface_batch([], []).shape == (0, SURFACE_FEATURES)
