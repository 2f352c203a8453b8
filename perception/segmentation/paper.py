"""The paper's segmentation (§4.1), point-cloud based with Open3D.

Voxel grid (3 mm) → k-d-tree normals → up = the direction most normals agree with → support
plane from the voxels whose normals agree with up → drop voxels on/below it → Euclidean
clustering with the cluster tolerance (DBSCAN with min_points = 1 is exactly that), after a
radius outlier filter that drops the isolated depth-noise voxels (else 5 cm chains them). Clusters
map back to full-resolution pixels through the voxel index of every pixel.
"""
from __future__ import annotations

import time

import numpy as np
import open3d as o3d

from perception.cloud import backproject, gravity_aligned_transform, valid_depth
from perception.segmentation.common import (Segment, SegmentationResult, estimate_up, fit_support_plane,
                                            ms_since, split_by_colour)
from perception.segmentation.contents import split_contents
from perception.settings import SegmentationConfig


OUTLIER_RADIUS = 0.01      # m: depth-noise voxels left above the plane have almost no neighbours
OUTLIER_NEIGHBOURS = 8     # ... while object surfaces at 3 mm have ~30 within 1 cm


def voxelise(points: np.ndarray, size: float) -> tuple[np.ndarray, np.ndarray]:
    """Voxel centroids of (N, 3) points and each point's voxel index."""
    keys = np.floor(points / size).astype(np.int64)
    keys -= keys.min(0)
    span = keys.max(0) + 1
    code = (keys[:, 0] * span[1] + keys[:, 1]) * span[2] + keys[:, 2]
    _, inverse, counts = np.unique(code, return_inverse=True, return_counts=True)
    centres = np.stack([np.bincount(inverse, weights=points[:, k]) for k in range(3)], 1) / counts[:, None]
    return centres, inverse


def segment_paper(rgb: np.ndarray, depth: np.ndarray, intr, cfg: SegmentationConfig,
                  rng: np.random.Generator) -> SegmentationResult:
    t0 = time.perf_counter()
    pts = backproject(depth, intr).reshape(-1, 3)
    valid_idx = np.flatnonzero(valid_depth(depth, cfg.max_range))
    centres, inverse = voxelise(pts[valid_idx].astype(np.float64), cfg.voxel_size)
    pcd = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(centres))
    pcd.estimate_normals(o3d.geometry.KDTreeSearchParamHybrid(radius=cfg.normal_radius, max_nn=30))
    pcd.orient_normals_towards_camera_location(np.zeros(3))
    normals = np.asarray(pcd.normals)
    up = estimate_up(normals, rng, cfg.gravity_angle_deg)
    cand = centres[normals @ up > np.cos(np.radians(cfg.gravity_angle_deg))]
    plane = fit_support_plane(cand, up, cfg.plane_distance)
    t_plane = ms_since(t0)

    t1 = time.perf_counter()
    height = centres @ plane[:3] + plane[3]
    kept = np.flatnonzero((height > cfg.plane_distance) & (height < cfg.max_object_height))
    segments: list[Segment] = []
    if len(kept):
        obj = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(centres[kept]))
        _, inl = obj.remove_radius_outlier(nb_points=OUTLIER_NEIGHBOURS, radius=OUTLIER_RADIUS)
        kept = kept[np.asarray(inl, np.int64)]
        obj = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(centres[kept]))
        lab = np.asarray(obj.cluster_dbscan(eps=cfg.cluster_tolerance, min_points=1))
        voxel_label = np.full(len(centres), -1, np.int64)
        voxel_label[kept] = lab
        pix_label = voxel_label[inverse]
        on = pix_label >= 0
        order = np.argsort(pix_label[on], kind="stable")
        pix_sorted = valid_idx[on][order]
        counts = np.bincount(pix_label[on])
        bounds = np.concatenate([[0], np.cumsum(counts)])
        to_plane = gravity_aligned_transform(plane)
        rgb_flat = rgb.reshape(-1, 3)
        for k in range(len(counts)):
            if counts[k] < cfg.min_cluster_points:
                continue
            seg = Segment(np.sort(pix_sorted[bounds[k]:bounds[k + 1]]))
            for part in split_by_colour(seg, rgb_flat, pts, to_plane, cfg.split_color_delta, cfg.cluster_tolerance):
                pieces = split_contents(part.pixels, pts, to_plane) if cfg.split_contents else [part.pixels]
                segments.extend(Segment(p) for p in pieces)
        segments = [s for s in segments if len(s.pixels) >= cfg.min_cluster_points]
    return SegmentationResult(segments=segments, plane=plane, up=plane[:3].copy(), cloud=pts,
                              timing_ms={"plane": t_plane, "clusters": ms_since(t1)})
