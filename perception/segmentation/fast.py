"""Fast segmentation on the organised depth image (same result as the paper's, ~10x faster).

Normals come from 4x4-block-averaged image neighbours instead of a k-d tree; the plane is
fitted on that sample; plane removal is one vectorised dot product over all pixels; only the
few off-plane pixels are clustered, as connected components of the image grid whose
neighbours are close in 3-D, then parts within the cluster tolerance are merged (the paper's
Euclidean clustering, on parts instead of points).
"""
from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components

from perception import fastnp
from perception.cloud import (OrganisedCloud, block_points, gravity_aligned_transform, grid_normals, norm3, open3x3,
                              valid_depth)
from perception.segmentation.common import (Segment, SegmentationResult, estimate_up, fit_support_plane,
                                            merge_close, ms_since, point_areas, split_by_colour)
from perception.segmentation.contents import split_contents
from perception.settings import SegmentationConfig

NORMAL_STRIDE = 4          # px per normal-grid cell
DROPOUT_FILL = 4           # a pixel without depth with this many off-plane pixels around it counts as
                           # one for the opening (glass loses 15 % of its readings, scattered: eroding
                           # at every dropout took half of a glass cup's pixels)
MIN_PART_PIXELS = 12       # image-connected parts smaller than this are noise


@dataclass
class Support:
    """The plane stage's output: the organised cloud, the support plane and the off-plane mask."""

    cloud: OrganisedCloud
    plane: np.ndarray
    keep: np.ndarray            # (H, W) bool: valid pixels between the plane and the height cap
    valid: np.ndarray           # (H, W) bool: pixels with a depth reading in range
    height: np.ndarray          # (H, W) height above the plane (m)
    ms: float
    flat_idx: np.ndarray        # (K,) flat indices of the kept pixels, the graph's nodes in order
    node: np.ndarray            # (H*W,) each pixel's node number, -1 where not kept


def support_stage(depth: np.ndarray, intr, cfg: SegmentationConfig, rng: np.random.Generator,
                  fill_dropouts: bool = False) -> Support:
    """Gravity from block normals, the support plane (``cfg.support``), the off-plane pixels;
    with ``fill_dropouts`` (edges mode), scattered missing readings do not erode the opening."""
    t0 = time.perf_counter()
    h, w = depth.shape
    cloud = OrganisedCloud(depth, intr)
    valid = valid_depth(depth, cfg.max_range)
    grid, gok = block_points(depth, valid, intr, NORMAL_STRIDE)
    offset = max(1, int(round(cfg.normal_radius * intr.fx / max(float(np.median(grid[gok, 2])), 0.3)
                              / NORMAL_STRIDE)))
    nrm, nok = grid_normals(grid, gok, offset=offset)
    normals, gpts = fastnp.rows(nrm, nok), fastnp.rows(grid, nok)
    up = estimate_up(normals, rng, cfg.gravity_angle_deg)
    cand = fastnp.rows(gpts, normals @ up > np.cos(np.radians(cfg.gravity_angle_deg)))
    areas = point_areas(cand, up, NORMAL_STRIDE, intr.fx) if cfg.support == "highest" else None
    plane = fit_support_plane(cand, up, cfg.plane_distance, areas=areas)
    height = cloud.heights(plane).reshape(h, w)
    cand = valid & (height > cfg.plane_distance) & (height < cfg.max_object_height)
    keep = open3x3(cand | (~valid & (box3x3_count(cand) >= DROPOUT_FILL)) if fill_dropouts else cand) & cand
    flat_idx = np.flatnonzero(keep)
    node = np.full(keep.size, -1, np.int64)
    node[flat_idx] = np.arange(len(flat_idx))
    return Support(cloud, plane, keep, valid, height, ms_since(t0), flat_idx, node)


def box3x3_count(mask: np.ndarray) -> np.ndarray:
    """How many of each pixel's 3x3 neighbourhood (itself included) are set in ``mask``."""
    m = np.pad(mask.astype(np.uint8), 1)
    h, w = mask.shape
    return sum(m[i:i + h, j:j + w] for i in range(3) for j in range(3))


def grid_edges(keep: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Flat pixel index pairs (a, b) of right and down neighbours that are both kept."""
    w = keep.shape[1]
    pairs = []
    for shift, ok in ((1, keep[:, :-1] & keep[:, 1:]), (w, keep[:-1, :] & keep[1:, :])):
        a = np.flatnonzero(np.pad(ok, ((0, 0), (0, 1))) if shift == 1 else np.pad(ok, ((0, 1), (0, 0))))
        pairs.append((a, a + shift))
    return np.concatenate([p[0] for p in pairs]), np.concatenate([p[1] for p in pairs])


def components(n: int, r: np.ndarray, c: np.ndarray) -> np.ndarray:
    """Connected-component label of each of ``n`` nodes joined by the edges (r, c)."""
    graph = coo_matrix((np.ones(len(r), np.int8), (r, c)), shape=(n, n))
    return connected_components(graph, directed=False)[1]


class Pieces:
    """Nodes grouped by a dense label (every label 0..n-1 has a node): one stable sort, then each
    piece's members and exact per-piece minima and maxima by ``reduceat`` (``ufunc.at`` is ~10x
    slower, and masks ``lab == k`` per piece cost a pass over all nodes each)."""

    def __init__(self, lab: np.ndarray) -> None:
        self.n = int(lab.max()) + 1 if len(lab) else 0
        self.size = np.bincount(lab, minlength=self.n)
        self.order = np.argsort(lab, kind="stable")
        self.start = np.cumsum(self.size) - self.size

    def members(self, k: int) -> np.ndarray:
        """Node indices of piece ``k`` in ascending order (``np.flatnonzero(lab == k)``)."""
        s = int(self.start[k])
        return self.order[s:s + int(self.size[k])]

    def min(self, values: np.ndarray) -> np.ndarray:
        """(n, ...) per-piece minimum of the nodes' ``values`` (in their dtype)."""
        return np.minimum.reduceat(values[self.order], self.start, axis=0)

    def max(self, values: np.ndarray) -> np.ndarray:
        """(n, ...) per-piece maximum of the nodes' ``values``."""
        return np.maximum.reduceat(values[self.order], self.start, axis=0)


def label_parts(flat_idx: np.ndarray, lab: np.ndarray, min_pixels: int) -> list[np.ndarray]:
    """Pixel sets (flat indices) of the labels with at least ``min_pixels`` nodes."""
    pieces = Pieces(lab)
    return [flat_idx[pieces.members(k)] for k in np.flatnonzero(pieces.size >= min_pixels)]


def finish_segments(groups: list[np.ndarray], rgb: np.ndarray, cloud, plane: np.ndarray,
                    cfg: SegmentationConfig, tolerance: float, absorb_below: int = 0) -> list[Segment]:
    """Colour split and contents split of each pixel group; pieces under ``absorb_below`` pixels
    go back to their group's largest piece (splits leave crumbs on glass and shaded floors);
    small pieces dropped."""
    to_plane = gravity_aligned_transform(plane)
    rgb_flat = rgb.reshape(-1, 3)
    segments: list[Segment] = []
    for pix in groups:
        if len(pix) < cfg.min_cluster_points:
            continue
        found: list[np.ndarray] = []
        for part in split_by_colour(Segment(pix), rgb_flat, cloud, to_plane, cfg.split_color_delta, tolerance):
            pieces = split_contents(part.pixels, cloud, to_plane) if cfg.split_contents else [part.pixels]
            found.extend(pieces)
        crumbs = [p for p in found if len(p) < absorb_below]
        if crumbs and len(crumbs) < len(found):
            found = [p for p in found if len(p) >= absorb_below]
            big = int(np.argmax([len(p) for p in found]))
            found[big] = np.sort(np.concatenate([found[big], *crumbs]))
        segments.extend(Segment(p) for p in found)
    return [s for s in segments if len(s.pixels) >= cfg.min_cluster_points]


def segment_fast(rgb: np.ndarray, depth: np.ndarray, intr, cfg: SegmentationConfig,
                 rng: np.random.Generator) -> SegmentationResult:
    sup = support_stage(depth, intr, cfg, rng)
    t1 = time.perf_counter()
    cloud, plane = sup.cloud, sup.plane
    flat_idx, node = sup.flat_idx, sup.node
    segments: list[Segment] = []
    if len(flat_idx):
        pts_flat = cloud[flat_idx]                       # only the off-plane points, by node
        a, b = grid_edges(sup.keep)
        close = norm3(pts_flat[node[a]] - pts_flat[node[b]]) < cfg.edge_jump
        lab = components(len(flat_idx), node[a[close]], node[b[close]])
        parts = label_parts(flat_idx, lab, MIN_PART_PIXELS)
        groups = merge_close([cloud[p[:: max(1, len(p) // 400)]] for p in parts], cfg.cluster_tolerance)
        groups = [np.sort(np.concatenate([parts[i] for i in g])) for g in groups]
        segments = finish_segments(groups, rgb, cloud, plane, cfg, cfg.cluster_tolerance)
    return SegmentationResult(segments=segments, plane=plane, up=plane[:3].copy(), cloud=cloud,
                              timing_ms={"plane": sup.ms, "clusters": ms_since(t1)})
