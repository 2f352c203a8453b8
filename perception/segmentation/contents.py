"""Objects standing in an open container, split off by geometry where colour cannot.

A block in a box of its own colour (a red block in the red box), or of a close one (pink in red,
purple in blue), is one cluster with the box and the colour split has nothing to go on. Seen
in the support frame, though, the box is a floor with walls round it, and a block is a compact
piece rising well above that floor, away from the walls. ``split_contents`` finds such pieces
and returns them as segments of their own; anything else is left as it was.
"""
from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

from perception import fastnp
from perception.cloud import transform
from perception.segmentation.common import split_apart

WALL_BAND = 0.015        # m inside the footprint's edge that still counts as wall
MIN_SIDE = 0.09          # m: footprints narrower than this are not containers with room inside
MIN_WALL = 0.03          # m the rim rises above the inner floor
MAX_FLOOR = 0.03         # m above the plane: an inner floor is low
FLOOR_SHARE = 0.2        # of the interior points lie on the floor (a bowl's curved inside does not)
RISE = 0.02              # m above the floor: a content's points
MAX_CONTENT = 0.5        # a content's footprint at most this share of the container's long side
MIN_CONTENT_SHARE = 0.03  # of the cluster's points, at least
PIECE_GAP = 0.015        # m between points of one content piece (pieces this far apart are two)
ANGLES = np.deg2rad(np.arange(0.0, 90.0, 5.0))
ROTATIONS = [np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]]) for a in ANGLES]
ALL_ROTATIONS = np.concatenate(ROTATIONS, 1)         # (2, 2 * angles): one product for every angle


def _axes(xy: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Centre and 2x2 rotation of the smallest-area bounding rectangle over 5-degree steps."""
    lo, hi = (v.reshape(-1, 2) for v in fastnp.percentile(xy @ ALL_ROTATIONS, [1, 99]))
    ext = hi - lo
    k = int(np.argmin(ext[:, 0] * ext[:, 1]))        # the first smallest, as a strict-< scan
    r = ROTATIONS[k]
    return (lo[k] + hi[k]) / 2 @ r.T, r


def _candidates(local: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, float] | None:
    """Points rising above the inner floor of an open container (inside the ellipse its walls
    inscribe; and inside the whole inner rectangle), the points in the container's rectangle
    frame and its long side; None when the cluster is no open container."""
    centre, r = _axes(local[:, :2])
    q = (local[:, :2] - centre) @ r
    lo, hi = fastnp.percentile(q, [1, 99])
    half = (hi - lo) / 2
    if float(half.min()) * 2 < MIN_SIDE:
        return None
    shrunk = np.maximum(half - WALL_BAND, 1e-3)
    inside = np.all(np.abs(q) < shrunk, axis=1)
    interior = ((q / shrunk) ** 2).sum(1) < 1.0          # a box's corners are left out: a round rim is no content
    if interior.sum() < 30:
        return None
    z = local[:, 2]
    floor = float(fastnp.percentile(z[interior], 10))
    rim = float(fastnp.percentile(z, 95))
    if floor > MAX_FLOOR or rim - floor < MIN_WALL:
        return None
    if float(np.mean(z[interior] < floor + 0.01)) < FLOOR_SHARE:
        return None
    high = z > floor + RISE
    rising = interior & high
    if rising.mean() < MIN_CONTENT_SHARE:
        return None
    return rising, inside & high, q, float(2 * half.max())


def split_contents(pix: np.ndarray, points_flat: np.ndarray, to_plane: np.ndarray) -> list[np.ndarray]:
    """``pix`` (sorted flat pixel indices) as [container, content, ...] when it is an open
    container with compact pieces standing inside it (each at least ``MIN_CONTENT_SHARE`` of the
    cluster, at most ``MAX_CONTENT`` of its long side across); otherwise ``[pix]``."""
    if len(pix) < 200:
        return [pix]
    step = max(1, len(pix) // 400)
    if float(np.ptp(transform(points_flat[pix[::step]], to_plane)[:, :2], axis=0).min()) < MIN_SIDE:
        return [pix]                                     # cheap test first: most objects are small
    local = transform(points_flat[pix], to_plane)
    found = _candidates(local)
    if found is None:
        return [pix]
    rising, reach, q, long_side = found
    contents = []
    spare = np.flatnonzero(reach & ~rising)            # a content's part in a box's corner
    for piece in split_apart(pix[rising], points_flat, PIECE_GAP):
        at = np.searchsorted(pix, piece)
        if len(piece) < MIN_CONTENT_SHARE * len(pix) or float(np.ptp(q[at], axis=0).max()) > MAX_CONTENT * long_side:
            continue
        if len(spare):
            d, _ = cKDTree(local[at]).query(local[spare], k=1, distance_upper_bound=PIECE_GAP)
            at = np.union1d(at, spare[np.isfinite(d)])
        contents.append(at)
    if not contents:
        return [pix]
    taken = np.zeros(len(pix), bool)
    for at in contents:
        taken[at] = True
    return [pix[~taken], *(pix[at] for at in contents)]
