"""Stacks of one colour, split where the upper object's footprint stops: at the ledge.

Two red blocks, one on the other, are one cluster and the colour split has nothing to go on. Seen
in the support frame, though, a smaller block on a bigger one leaves a ledge: a band of the lower
block's top face, horizontal, well below the top, lying outside the upper block's top face. A mug's
or a bowl's inner floor is horizontal and low too, but it lies inside the rim above it; that is
not a ledge. ``split_ledges`` cuts a cluster with a ledge at the ledge's height.
"""
from __future__ import annotations

import numpy as np
from scipy.spatial import Delaunay, QhullError

from perception.cloud import transform

BIN = 0.004              # m, height histogram bins
MIN_LEVEL_SHARE = 0.10   # a horizontal level holds at least this share of the cluster's pixels
MIN_LEVEL_PIXELS = 25
MIN_TOP_SHARE = 0.15     # a flat top face (a block's) holds at least this share within a bin of it
MIN_STEP = 0.02          # m between the ledge and the top face
MIN_LEDGE = 0.02         # m above the plane (lower: the support's own edge, shadows)
MAX_INSIDE = 0.1         # a ledge has at most this share of its points inside the top face
CUT_ABOVE = 0.004        # m: pixels higher than the ledge plus this belong to the upper object
MIN_PIECE_SHARE = 0.12   # both pieces at least this share of the cluster


def _levels(h: np.ndarray) -> list[float]:
    """Heights of the horizontal surfaces: histogram peaks holding enough pixels (top first)."""
    lo, hi = float(h.min()), float(h.max())
    if hi - lo < MIN_STEP + BIN:
        return []
    counts, edges = np.histogram(h, bins=int(np.ceil((hi - lo) / BIN)), range=(lo, hi + 1e-9))
    win = np.convolve(counts, np.ones(2), mode="same")
    need = max(MIN_LEVEL_PIXELS, MIN_LEVEL_SHARE * len(h))
    peaks = [i for i in range(len(counts)) if win[i] >= need and counts[i] == counts[max(0, i - 1):i + 2].max()]
    return sorted((0.5 * (edges[i] + edges[i + 1]) for i in peaks), reverse=True)


def split_ledges(pix: np.ndarray, cloud, to_plane: np.ndarray) -> list[np.ndarray]:
    """``pix`` cut into an upper and a lower object at a ledge, or ``[pix]`` when there is none."""
    if len(pix) < 2 * MIN_LEVEL_PIXELS:
        return [pix]
    q = transform(cloud[pix], to_plane)
    h = q[:, 2]
    levels = _levels(h)
    if len(levels) < 2:
        return [pix]
    top = levels[0]
    top_xy = q[np.abs(h - top) < BIN, :2]
    if len(top_xy) < max(MIN_LEVEL_PIXELS, MIN_TOP_SHARE * len(h)):
        return [pix]
    try:
        hull = Delaunay(top_xy)
    except QhullError:
        return [pix]
    for ledge in levels[1:]:
        if ledge < MIN_LEDGE or top - ledge < MIN_STEP:
            continue
        band = np.abs(h - ledge) < BIN
        inside = float((hull.find_simplex(q[band, :2]) >= 0).mean())
        if inside > MAX_INSIDE:
            continue
        upper = h > ledge + CUT_ABOVE
        share = upper.mean()
        if MIN_PIECE_SHARE <= share <= 1 - MIN_PIECE_SHARE:
            return [*split_ledges(pix[upper], cloud, to_plane), pix[~upper]]
    return [pix]
