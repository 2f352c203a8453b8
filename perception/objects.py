"""Segments → PerceivedObject records with the paper's metrics (§4.1-4.2).

All metrics are computed in the support frame (z = height above the estimated plane), then the
object is expressed in the world frame through the calibrated ``camera_to_base`` (or, for a
real frame without one, in the gravity-aligned support frame itself).

Hidden parts: a single view sees only the top and the camera-facing sides, so the object is
completed as in the paper's "estimate the hidden parts": every 3 mm footprint cell is filled as
a column of voxels from the highest visible surface point down to the plane. ``volume`` is that
voxel count x voxel volume; the centroid is the centroid of that filled model (not of the
visible surface, which is biased towards the camera); containers keep their visible interior
floor, so their volume counts walls and floor, not the empty inside.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from perception import fastnp
from perception.cloud import OrganisedCloud, gravity_aligned_transform, transform, transform_plane
from perception.records import PerceivedObject
from perception.segmentation.common import Segment, SegmentationResult

EDGE_TRIM = 1.0            # % of surface points trimmed per side when measuring extents
TOP_LAYER = 0.01           # m below the highest surface that still counts as the top


@dataclass
class SegmentView:
    """What features need of one segment: support-frame points, colours, image crop."""

    local: np.ndarray = field(repr=False)    # (P, 3) support frame: x, y on the plane, z height
    colors: np.ndarray = field(repr=False)   # (P, 3) uint8
    pixels: np.ndarray = field(repr=False)   # (P,) flat pixel indices
    bbox: tuple[int, int, int, int]
    rgb_crop: np.ndarray = field(repr=False)     # (h, w, 3) uint8
    mask_crop: np.ndarray = field(repr=False)    # (h, w) bool
    height: float
    width: float
    volume: float
    footprint: tuple[float, float]           # long and short extents along the footprint axes
    angle: float                             # direction of the long footprint axis (support frame)
    cells: np.ndarray = field(repr=False)    # (C, 2) int footprint cells (voxel units)
    hmax: np.ndarray = field(repr=False)     # (C,) highest surface over each cell


@dataclass
class FrameGeometry:
    """Per-frame context: the organised cloud and the frame transforms."""

    points: OrganisedCloud                   # points[flat pixels] -> (K, 3) camera frame
    rgb: np.ndarray                          # (H, W, 3)
    to_plane: np.ndarray                     # 4x4 camera → support frame
    to_world: np.ndarray                     # 4x4 camera → world (or support) frame
    plane_world: np.ndarray                  # (4,) support plane in the output frame


def frame_geometry(frame, result: SegmentationResult) -> FrameGeometry:
    pts = result.cloud if result.cloud is not None else OrganisedCloud(frame.depth, frame.intrinsics)
    to_plane = gravity_aligned_transform(result.plane)
    cam = getattr(frame, "camera_to_base", None)
    to_world = np.asarray(cam, float) if cam is not None else to_plane
    return FrameGeometry(pts, frame.rgb, to_plane, to_world, transform_plane(result.plane, to_world))


def hull_2d(xy: np.ndarray) -> np.ndarray:
    """Indices of the convex hull's vertices, counter-clockwise (Andrew's monotone chain;
    collinear points are dropped). Exact for integer coordinates; cheaper than qhull for the
    few dozen points of a footprint's row extremes."""
    order = np.lexsort((xy[:, 1], xy[:, 0])).tolist()
    pts = [tuple(p) for p in xy.tolist()]

    def chain(idx: list[int]) -> list[int]:
        out: list[int] = []
        for i in idx:
            px, py = pts[i]
            while len(out) >= 2:
                ax, ay = pts[out[-2]]
                bx, by = pts[out[-1]]
                if (bx - ax) * (py - ay) - (by - ay) * (px - ax) > 0:
                    break
                out.pop()
            out.append(i)
        return out

    lower, upper = chain(order), chain(order[::-1])
    return np.array(lower[:-1] + upper[:-1], np.intp)


def min_area_rectangle(xy: np.ndarray) -> tuple[float, float, float]:
    """Sides (long, short) and angle of the minimum-area rectangle around 2-D points."""
    if len(xy) < 3:
        ext = np.ptp(xy, 0) if len(xy) else np.zeros(2)
        return float(ext.max()), float(ext.min()), 0.0
    vert = hull_2d(xy)
    if len(vert) < 3:                                  # all points on one line
        ext = np.ptp(xy, 0)
        return float(ext.max()), float(ext.min()), 0.0
    hull = xy[vert]
    edges = np.diff(np.vstack([hull, hull[:1]]), axis=0)
    ang = np.arctan2(edges[:, 1], edges[:, 0])
    c, s = np.cos(ang), np.sin(ang)
    rx = hull @ np.stack([c, s])                   # (V, E) coordinates along each edge direction
    ry = hull @ np.stack([-s, c])
    w = np.ptp(rx, 0)
    h = np.ptp(ry, 0)
    k = int(np.argmin(w * h))
    long_, short = (w[k], h[k]) if w[k] >= h[k] else (h[k], w[k])
    a = float(ang[k] if w[k] >= h[k] else ang[k] + np.pi / 2)
    return float(long_), float(short), (a + np.pi / 2) % np.pi - np.pi / 2     # axis: [-pi/2, pi/2)


def _row_extremes(cells: np.ndarray) -> np.ndarray:
    """Cell centres that can be convex-hull vertices of row-major ``cells`` (as ``columns``
    gives them): the first and last cell of every row, less those with a row above and a row
    below reaching at least as far out on the same side (they lie inside the hull or on it).
    Row-major order is kept, which is the order the hull scan wants."""
    new_row = cells[1:, 0] != cells[:-1, 0]
    first, last = cells[np.r_[True, new_row]], cells[np.r_[new_row, True]]
    lo, hi = first[:, 1].astype(float), last[:, 1].astype(float)
    inf = np.array([np.inf])
    out_lo = (lo < np.r_[inf, np.minimum.accumulate(lo)[:-1]]) | \
        (lo < np.r_[np.minimum.accumulate(lo[::-1])[:-1][::-1], inf])
    out_hi = (hi > np.r_[-inf, np.maximum.accumulate(hi)[:-1]]) | \
        (hi > np.r_[np.maximum.accumulate(hi[::-1])[:-1][::-1], -inf])
    both = np.empty((2 * len(first), 2), cells.dtype)
    both[0::2], both[1::2] = first, last
    keep = np.empty(2 * len(first), bool)
    keep[0::2], keep[1::2] = out_lo, out_hi & (last[:, 1] != first[:, 1])
    return (both[keep] + 0.5).astype(float)


def robust_extents(xy: np.ndarray, angle: float, trim: float = 0.5) -> tuple[float, float]:
    """Long and short extents along ``angle`` and its normal, trimming ``trim`` % per side
    (a few noisy edge points must not widen the object)."""
    c, s = np.cos(angle), np.sin(angle)
    q = fastnp.percentile(xy @ np.array([[c, -s], [s, c]]), [trim, 100 - trim])
    a, b = q[1] - q[0]
    return (float(a), float(b)) if a >= b else (float(b), float(a))


def columns(local: np.ndarray, voxel: float) -> tuple[np.ndarray, np.ndarray]:
    """Footprint cells (C, 2) int and the highest visible surface height over each.

    Cells the sampling missed inside the footprint (pixels are sparser than 3 mm far away) are
    filled by closing the footprint and taking the neighbours' maximum height.
    """
    cell = np.floor(local[:, :2] / voxel).astype(np.int64)
    lo = fastnp.min0(cell) - 2
    ij = cell - lo
    shape = tuple(fastnp.max0(ij) + 3)
    grid = np.full(shape, -np.inf)
    np.maximum.at(grid, (ij[:, 0], ij[:, 1]), local[:, 2])
    occ = np.isfinite(grid)
    filled = fastnp.fill_holes(fastnp.close3x3(occ))
    i, j = np.nonzero(filled)
    hmax = grid[i, j]
    miss = ~occ[i, j]
    if miss.any():                     # filled-in cells: the 3x3 neighbours' maximum (0 if none)
        mi, mj = i[miss], j[miss]
        near = np.max([grid[mi + di, mj + dj] for di in (-1, 0, 1) for dj in (-1, 0, 1)], axis=0)
        hmax[miss] = np.where(np.isfinite(near), near, 0.0)
    return np.stack([i, j], 1) + lo, np.maximum(hmax, 0.0)


BASE_PERCENTILE = 3     # % of a segment's heights: where its visible bottom is
LIFTED = 0.02           # m: a segment whose bottom is this far above the plane rests on something


def measure(seg: Segment, geo: FrameGeometry, voxel: float, index: int,
            frame=None) -> tuple[PerceivedObject, SegmentView]:
    """Metrics of one segment: world centroid, height, width, volume, top, bbox, mask, id.

    The view the classifiers get measures an object that rests on another one (the top of a
    tower, a block on a box's floor seen above its walls) from its own visible bottom, so a
    block on a block has a block's height and volume, not a tower's (the object's own
    ``height`` stays the height of its top above the plane, for grounding and grasping)."""
    pix = seg.pixels
    cam_pts = geo.points[pix]
    local = transform(cam_pts, geo.to_plane)
    z = local[:, 2]
    zs = np.sort(z)
    zmax = float(fastnp.percentile_sorted(zs, 99))
    top_layer = z >= zmax - TOP_LAYER
    height = float(fastnp.median(z[top_layer]))
    cells, hmax = columns(local, voxel)
    n_vox = np.maximum(np.ceil(hmax / voxel - 0.5), 1)          # voxels per column, rounded
    volume = float(n_vox.sum() * voxel ** 3)
    centres = (cells + 0.5) * voxel
    wts = n_vox / n_vox.sum()
    centroid_local = np.array([*(centres * wts[:, None]).sum(0), float((n_vox * voxel / 2 * wts).sum())])
    angle = min_area_rectangle(_row_extremes(cells))[2]      # in cell units: exact hull, same angle
    long_, short = robust_extents(local[:, :2], angle, EDGE_TRIM)
    width = long_
    top_xy = local[top_layer, :2].mean(0)
    back = np.linalg.inv(geo.to_plane)
    cam_to_out = geo.to_world @ back                         # support frame → output frame
    centroid = transform(centroid_local, cam_to_out)
    top = transform(np.array([*top_xy, height]), cam_to_out)
    h_img, w_img = geo.rgb.shape[:2]
    rows, cols = pix // w_img, pix % w_img
    bbox = (int(cols.min()), int(rows.min()), int(cols.max()) + 1, int(rows.max()) + 1)
    mask = np.zeros(h_img * w_img, bool)
    mask[pix] = True
    mask = mask.reshape(h_img, w_img)
    colors = geo.rgb.reshape(-1, 3)[pix]
    obj = PerceivedObject(segment=index, centroid=centroid, height=height, width=float(width),
                          volume=volume, points=transform(cam_pts, geo.to_world), colors=colors, bbox=bbox,
                          pixel_mask=mask, top=top, id=true_id(frame, pix) if frame is not None else None)
    x0, y0, x1, y1 = bbox
    base = float(fastnp.percentile_sorted(zs, BASE_PERCENTILE))
    if base > LIFTED:                  # resting on something: describe its own shape from its bottom up
        local = local - np.array([0.0, 0.0, base])
        hmax = np.maximum(hmax - base, 0.0)
        height -= base
        volume = float(np.maximum(np.ceil(hmax / voxel - 0.5), 1).sum() * voxel ** 3)
    view = SegmentView(local=local, colors=colors, pixels=pix, bbox=bbox,
                       rgb_crop=geo.rgb[y0:y1, x0:x1], mask_crop=mask[y0:y1, x0:x1], height=height,
                       width=float(width), volume=volume, footprint=(long_, short), angle=angle,
                       cells=cells, hmax=hmax)
    return obj, view


def true_id(frame, pix: np.ndarray) -> str | None:
    """Scene id of the true object covering most of the segment's pixels (scoring only)."""
    seg = getattr(frame, "segmentation", None)
    ids = getattr(frame, "body_ids", None) or {}
    if seg is None or not ids:
        return None
    vals, counts = np.unique(seg.reshape(-1)[pix], return_counts=True)
    best, best_n = None, 0
    for v, n in zip(vals.tolist(), counts.tolist()):       # the most frequent known body
        if v in ids and n > best_n:
            best, best_n = v, n
    return None if best is None else ids[best]


def build_objects(frame, result: SegmentationResult, voxel: float) -> tuple[list[PerceivedObject], list[SegmentView], FrameGeometry]:
    """Measure every segment of a frame; objects are numbered in segment order."""
    geo = frame_geometry(frame, result)
    objs, views = [], []
    for i, seg in enumerate(result.segments):
        o, v = measure(seg, geo, voxel, i, frame)
        objs.append(o)
        views.append(v)
    return objs, views, geo
