"""Geometry of perceived objects that grasping and placing need: top, footprint, grasp axis.

Everything here is computed from what perception reports (points, centroid, height, top),
never from the simulator's state.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from perception.records import PerceivedObject
from perception.spatial import points_extent

ANGLES = np.radians(np.arange(0.0, 180.0, 2.0))


@dataclass(frozen=True)
class Footprint:
    """Minimum-area rectangle around an object's points seen from above."""

    centre: np.ndarray        # (2,) x, y
    yaw: float                # direction of the rectangle's long side
    length: float             # extent along yaw
    width: float              # extent across (the narrow side)

    @property
    def radius(self) -> float:
        """Radius of the circle through the rectangle's corners (conservative clearance)."""
        return 0.5 * math.hypot(self.length, self.width)


def describe(obj: PerceivedObject | None) -> str:
    """'the red block' from the most probable colour and name labels ('it' without labels)."""
    if obj is None:
        return "it"
    words = []
    for kind in ("color", "name"):
        dist = obj.labels.get(kind) or {}
        if dist:
            words.append(max(dist.items(), key=lambda kv: kv[1])[0])
    if not words:
        return "that object"
    if len(words) == 1 and "name" not in obj.labels:
        words.append("object")
    return "the " + " ".join(words)


def _xy(obj: PerceivedObject, sample: int = 3000) -> np.ndarray:
    pts = np.asarray(obj.points, float).reshape(-1, 3)
    pts = pts[np.all(np.isfinite(pts), axis=1)]
    if len(pts) > sample:
        pts = pts[np.linspace(0, len(pts) - 1, sample).astype(int)]
    return pts[:, :2]


def top_point(obj: PerceivedObject) -> np.ndarray:
    """Top centre: ``obj.top`` when perception gives it, else the footprint centre at the highest points."""
    if obj.top is not None:
        return np.asarray(obj.top, float)
    pts = np.asarray(obj.points, float).reshape(-1, 3)
    pts = pts[np.all(np.isfinite(pts), axis=1)]
    if len(pts):
        z = float(np.percentile(pts[:, 2], 98))
        c = footprint(obj).centre
        return np.array([c[0], c[1], z])
    c = np.asarray(obj.centroid, float)
    return np.array([c[0], c[1], c[2] + obj.height / 2])


def own_height(obj: PerceivedObject) -> float:
    """The object's own vertical extent. ``obj.height`` is its top above the support plane, which
    for the top object of a stack includes the objects below it; the spread of its own points
    (or, without points, volume over footprint area) is not."""
    own = points_extent(obj)
    if own is not None:
        return own
    if obj.width > 0 and obj.volume > 0:
        return float(min(obj.height, obj.volume / (obj.width * obj.width)))
    return float(obj.height)


def bottom_z(obj: PerceivedObject) -> float:
    """Height of the object's bottom: its top minus its own height."""
    return float(top_point(obj)[2] - own_height(obj))


def footprint(obj: PerceivedObject) -> Footprint:
    """Min-area rectangle of the points' floor projection (2 deg search; robust for squares,
    unlike PCA); without points, a square of the perceived width at the centroid."""
    xy = _xy(obj)
    if len(xy) < 5:
        c = np.asarray(obj.centroid, float)[:2]
        return Footprint(c, 0.0, float(obj.width), float(obj.width))
    dirs = np.stack([np.cos(ANGLES), np.sin(ANGLES)], axis=1)          # (A, 2)
    proj = xy @ dirs.T                                                   # (P, A)
    lo, hi = np.percentile(proj, 2, axis=0), np.percentile(proj, 98, axis=0)
    ext = hi - lo
    perp = (np.arange(len(ANGLES)) + len(ANGLES) // 2) % len(ANGLES)     # index of angle + 90 deg
    area = ext * ext[perp]
    i = int(np.argmin(area))
    j = int(perp[i])
    if ext[i] < ext[j]:
        i, j = j, i                                                      # i: long side
    mid_i, mid_j = (lo[i] + hi[i]) / 2, (lo[j] + hi[j]) / 2
    centre = dirs[i] * mid_i + dirs[j] * mid_j
    return Footprint(centre, float(ANGLES[i]), float(ext[i]), float(ext[j]))


def grasp_axis(obj: PerceivedObject) -> tuple[float, float]:
    """(yaw of the fingers' closing direction, object width along it): across the narrow side."""
    fp = footprint(obj)
    return (fp.yaw + math.pi / 2) % math.pi, fp.width


def stacked_on(upper: PerceivedObject, lower: PerceivedObject, tol: float = 0.02) -> bool:
    """True if ``upper`` rests on ``lower``: footprints overlap and its bottom is at lower's top."""
    a, b = footprint(upper), footprint(lower)
    close = np.linalg.norm(a.centre - b.centre) < 0.5 * (min(a.length, a.width) + min(b.length, b.width))
    return bool(close and abs(bottom_z(upper) - top_point(lower)[2]) < tol and top_point(upper)[2] > top_point(lower)[2])
