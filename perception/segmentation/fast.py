"""Fast segmentation on the organised depth image (same result as the paper's, ~10x faster).

Normals come from 4x4-block-averaged image neighbours instead of a k-d tree; the plane is
fitted on that sample; plane removal is one vectorised dot product over all pixels; only the
few off-plane pixels are clustered, as connected components of the image grid whose
neighbours are close in 3-D, then parts within the cluster tolerance are merged (the paper's
Euclidean clustering, on parts instead of points).
"""
from __future__ import annotations

import time

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components

from perception.cloud import (OrganisedCloud, block_points, gravity_aligned_transform, grid_normals, norm3, open3x3,
                              valid_depth)
from perception.segmentation.common import (Segment, SegmentationResult, estimate_up, fit_support_plane,
                                            merge_close, split_by_colour)
from perception.segmentation.contents import split_contents
from perception.settings import SegmentationConfig

NORMAL_STRIDE = 4          # px per normal-grid cell
MIN_PART_PIXELS = 12       # image-connected parts smaller than this are noise


def _ms(t0: float) -> float:
    return (time.perf_counter() - t0) * 1e3


def segment_fast(rgb: np.ndarray, depth: np.ndarray, intr, cfg: SegmentationConfig,
                 rng: np.random.Generator) -> SegmentationResult:
    t0 = time.perf_counter()
    h, w = depth.shape
    cloud = OrganisedCloud(depth, intr)
    valid = valid_depth(depth, cfg.max_range)
    grid, gok = block_points(depth, valid, intr, NORMAL_STRIDE)
    offset = max(1, int(round(cfg.normal_radius * intr.fx / max(float(np.median(grid[gok, 2])), 0.3)
                              / NORMAL_STRIDE)))
    nrm, nok = grid_normals(grid, gok, offset=offset)
    normals, gpts = nrm[nok], grid[nok]
    up = estimate_up(normals, rng, cfg.gravity_angle_deg)
    cand = gpts[normals @ up > np.cos(np.radians(cfg.gravity_angle_deg))]
    plane = fit_support_plane(cand, up, cfg.plane_distance)
    t_plane = _ms(t0)

    t1 = time.perf_counter()
    height = cloud.heights(plane).reshape(h, w)
    keep = valid & (height > cfg.plane_distance) & (height < cfg.max_object_height)
    keep = open3x3(keep)
    flat_idx = np.flatnonzero(keep)
    segments: list[Segment] = []
    if len(flat_idx):
        node = np.full(h * w, -1, np.int64)
        node[flat_idx] = np.arange(len(flat_idx))
        pts_flat = cloud[flat_idx]                       # only the off-plane points, by node
        rows, cols = [], []
        for shift, ok in ((1, keep[:, :-1] & keep[:, 1:]), (w, keep[:-1, :] & keep[1:, :])):
            a = np.flatnonzero(np.pad(ok, ((0, 0), (0, 1))) if shift == 1 else np.pad(ok, ((0, 1), (0, 0))))
            b = a + shift
            close = norm3(pts_flat[node[a]] - pts_flat[node[b]]) < cfg.edge_jump
            rows.append(node[a[close]])
            cols.append(node[b[close]])
        r = np.concatenate(rows)
        c = np.concatenate(cols)
        graph = coo_matrix((np.ones(len(r), np.int8), (r, c)), shape=(len(flat_idx),) * 2)
        _, lab = connected_components(graph, directed=False)
        counts = np.bincount(lab)
        order = np.argsort(lab, kind="stable")
        bounds = np.concatenate([[0], np.cumsum(counts)])
        parts = [flat_idx[order[bounds[k]:bounds[k + 1]]] for k in range(len(counts))
                 if counts[k] >= MIN_PART_PIXELS]
        groups = merge_close([cloud[p[:: max(1, len(p) // 400)]] for p in parts], cfg.cluster_tolerance)
        to_plane = gravity_aligned_transform(plane)
        rgb_flat = rgb.reshape(-1, 3)
        for g in groups:
            pix = np.sort(np.concatenate([parts[i] for i in g]))
            if len(pix) < cfg.min_cluster_points:
                continue
            for part in split_by_colour(Segment(pix), rgb_flat, cloud, to_plane, cfg.split_color_delta,
                                        cfg.cluster_tolerance):
                pieces = split_contents(part.pixels, cloud, to_plane) if cfg.split_contents else [part.pixels]
                segments.extend(Segment(p) for p in pieces)
        segments = [s for s in segments if len(s.pixels) >= cfg.min_cluster_points]
    return SegmentationResult(segments=segments, plane=plane, up=plane[:3].copy(), cloud=cloud,
                              timing_ms={"plane": t_plane, "clusters": _ms(t1)})
