"""RGB-D frame → organised point cloud, support-plane frames and colour spaces.

Everything here works on any RGB-D frame (simulated Kinect or a real camera): the camera frame
is the optical one (x right, y down, z forward, metres). Nothing reads the simulator.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from perception.fastnp import dilate3x3, erode3x3
from robot.rgbd import Intrinsics


@dataclass
class RGBDFrame:
    """A frame that did not come from the simulator (``perceive --color/--depth``).

    It has the attributes perception reads from ``robot.body.Frame``; ``segmentation`` and
    ``camera_to_base`` are unknown (None), so ids are null and results are reported in a frame
    aligned to the estimated gravity.
    """

    rgb: np.ndarray                       # (H, W, 3) uint8
    depth: np.ndarray                     # (H, W) float32 metres, 0 = invalid
    intrinsics: Intrinsics
    camera_to_base: np.ndarray | None = None
    segmentation: np.ndarray | None = None
    body_ids: dict = field(default_factory=dict)


def backproject(depth: np.ndarray, intr) -> np.ndarray:
    """(H, W) depth in metres → (H, W, 3) float32 camera-frame points (invalid depth gives z=0)."""
    h, w = depth.shape
    z = depth.astype(np.float32, copy=False)
    us = (np.arange(w, dtype=np.float32) - np.float32(intr.cx)) / np.float32(intr.fx)
    vs = (np.arange(h, dtype=np.float32) - np.float32(intr.cy)) / np.float32(intr.fy)
    pts = np.empty((h, w, 3), np.float32)
    pts[..., 0] = z * us[None, :]
    pts[..., 1] = z * vs[:, None]
    pts[..., 2] = z
    return pts


class OrganisedCloud:
    """The camera-frame points of an organised depth image, back-projected on demand:
    ``cloud[flat_pixel_indices] -> (K, 3)`` (only the pixels asked for are computed)."""

    def __init__(self, depth: np.ndarray, intr) -> None:
        self.depth = depth.reshape(-1).astype(np.float32, copy=False)
        self.width = depth.shape[1]
        self.intr = intr

    def __getitem__(self, pix: np.ndarray) -> np.ndarray:
        pix = np.asarray(pix)
        z = self.depth[pix]
        v, u = np.divmod(pix, self.width)
        out = np.empty(pix.shape + (3,), np.float32)
        out[..., 0] = z * (u.astype(np.float32) - np.float32(self.intr.cx)) / np.float32(self.intr.fx)
        out[..., 1] = z * (v.astype(np.float32) - np.float32(self.intr.cy)) / np.float32(self.intr.fy)
        out[..., 2] = z
        return out

    def heights(self, plane: np.ndarray) -> np.ndarray:
        """(H*W,) signed height of every pixel's point above the plane (0-depth pixels: d)."""
        h = self.depth.shape[0] // self.width
        us = (np.arange(self.width, dtype=np.float32) - np.float32(self.intr.cx)) / np.float32(self.intr.fx)
        vs = (np.arange(h, dtype=np.float32) - np.float32(self.intr.cy)) / np.float32(self.intr.fy)
        ray_dot = (np.float32(plane[0]) * us[None, :] + np.float32(plane[1]) * vs[:, None]
                   + np.float32(plane[2]))
        return (self.depth.reshape(h, self.width) * ray_dot + np.float32(plane[3])).reshape(-1)


def valid_depth(depth: np.ndarray, max_range: float) -> np.ndarray:
    """Pixels with a usable depth reading."""
    return (depth > 0) & (depth < max_range) & np.isfinite(depth)


def block_points(depth: np.ndarray, valid: np.ndarray, intr, stride: int) -> tuple[np.ndarray, np.ndarray]:
    """Average the depth over ``stride``x``stride`` blocks (denoises and downsamples) and
    back-project each block centre. Returns (h/stride, w/stride, 3) points and a mask of blocks
    that were fully valid."""
    h, w = depth.shape
    hh, ww = h // stride, w // stride
    d = np.where(valid, depth.astype(np.float32, copy=False), np.float32(0))[: hh * stride, : ww * stride]
    v = valid[: hh * stride, : ww * stride].view(np.uint8).reshape(hh, stride, ww, stride)
    # integer counts: any order is exact (uint8 holds up to 255 per block)
    count = (_block_sum(v) if stride * stride < 256 else v.sum(axis=(1, 3), dtype=np.int64)).astype(np.int64)
    mean = _block_sum(d.reshape(hh, stride, ww, stride)) / np.maximum(count, 1)
    off = (stride - 1) / 2.0
    us = (np.arange(ww, dtype=np.float32) * stride + off - np.float32(intr.cx)) / np.float32(intr.fx)
    vs = (np.arange(hh, dtype=np.float32) * stride + off - np.float32(intr.cy)) / np.float32(intr.fy)
    pts = np.empty((hh, ww, 3), np.float32)
    pts[..., 0] = mean * us[None, :]
    pts[..., 1] = mean * vs[:, None]
    pts[..., 2] = mean
    return pts, count == stride * stride


def _block_sum(r: np.ndarray) -> np.ndarray:
    """``r.sum(axis=(1, 3))`` of an (h, s, w, s) array, adding in the order NumPy does for
    s < 8 (last axis, then axis 1, each left to right), so the same float32 values, ~10x faster."""
    s = r.shape[1]
    if s >= 8 or r.shape[3] != s:
        return r.sum(axis=(1, 3))
    rows = r[..., 0].copy()
    for k in range(1, s):
        rows += r[..., k]
    out = rows[:, 0].copy()
    for k in range(1, s):
        out += rows[:, k]
    return out


def open3x3(mask: np.ndarray) -> np.ndarray:
    """Binary opening with a 3x3 square (drops specks and 1-2 px threads): erosion then dilation."""
    return dilate3x3(erode3x3(mask))


def grid_normals(grid: np.ndarray, ok: np.ndarray, offset: int = 2,
                 max_jump: float = 0.03) -> tuple[np.ndarray, np.ndarray]:
    """Normals of an organised point grid by central differences (cross product).

    Normals point towards the camera; a normal is valid when its four neighbours are valid and
    no neighbour jumps by more than ``max_jump`` metres in depth (no normals across edges).
    """
    h, w, _ = grid.shape
    n = np.zeros_like(grid)
    nok = np.zeros((h, w), bool)
    o = offset
    if h <= 2 * o or w <= 2 * o:
        return n, nok
    c = grid[o:-o, o:-o]
    left, right = grid[o:-o, : -2 * o], grid[o:-o, 2 * o:]
    up, down = grid[: -2 * o, o:-o], grid[2 * o:, o:-o]
    dx = right - left
    dy = down - up
    cr = cross3(dx, dy)
    norm = norm3(cr)
    good = (ok[o:-o, o:-o] & ok[o:-o, : -2 * o] & ok[o:-o, 2 * o:] & ok[: -2 * o, o:-o] & ok[2 * o:, o:-o]
            & (np.abs(dx[..., 2]) < max_jump) & (np.abs(dy[..., 2]) < max_jump) & (norm > 1e-12))
    cr = cr / np.maximum(norm, 1e-12)[..., None]
    flip = dot3(cr, c) > 0                            # orient towards the camera (origin)
    cr *= np.where(flip, -1, 1).astype(cr.dtype)[..., None]     # as cr[flip] *= -1, without boolean indexing
    n[o:-o, o:-o] = cr
    nok[o:-o, o:-o] = good
    return n, nok


def dot3(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``(a * b).sum(-1)`` of (..., 3) arrays in NumPy's order for three terms (same values;
    NumPy's reductions over a last axis of length 3 are slow)."""
    return a[..., 0] * b[..., 0] + a[..., 1] * b[..., 1] + a[..., 2] * b[..., 2]


def norm3(a: np.ndarray) -> np.ndarray:
    """``np.linalg.norm(a, axis=-1)`` of (..., 3) arrays (same values, see ``dot3``)."""
    return np.sqrt(dot3(a, a))


def cross3(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``np.cross`` of (..., 3) arrays, component by component (same values, less overhead)."""
    out = np.empty(np.broadcast_shapes(a.shape, b.shape), np.result_type(a, b))
    out[..., 0] = a[..., 1] * b[..., 2] - a[..., 2] * b[..., 1]
    out[..., 1] = a[..., 2] * b[..., 0] - a[..., 0] * b[..., 2]
    out[..., 2] = a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]
    return out


def plane_heights(points: np.ndarray, plane: np.ndarray) -> np.ndarray:
    """Signed distance of points (..., 3) above the plane (a, b, c, d), unit normal pointing up."""
    return points @ plane[:3] + plane[3]


def gravity_aligned_transform(plane: np.ndarray) -> np.ndarray:
    """4x4 camera → support frame: z up the plane normal, y the optical axis on the plane, origin
    at the camera's foot on the plane. Used when no calibrated camera-to-base is known; it has
    the same axes as the robot's world frame (x right, y ahead, z up)."""
    n = plane[:3] / np.linalg.norm(plane[:3])
    ahead = np.array([0.0, 0.0, 1.0]) - n[2] * n
    if np.linalg.norm(ahead) < 1e-6:                  # camera looking straight down
        ahead = np.array([0.0, -1.0, 0.0]) - n[1] * n
    y = ahead / np.linalg.norm(ahead)
    x = np.cross(y, n)
    foot = -plane[3] * n
    t = np.eye(4)
    t[:3, :3] = np.stack([x, y, n])
    t[:3, 3] = -t[:3, :3] @ foot
    return t


def transform(points: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Apply a 4x4 rigid transform to (..., 3) points."""
    return points @ t[:3, :3].T + t[:3, 3]


def transform_plane(plane: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Express a plane (a, b, c, d) given in frame A in frame B, where ``t`` maps A → B."""
    n = t[:3, :3] @ plane[:3]
    p0 = t[:3, :3] @ (-plane[3] * plane[:3]) + t[:3, 3]
    return np.array([*n, -float(n @ p0)])


def rgb_to_lab_exact(rgb: np.ndarray) -> np.ndarray:
    """sRGB (..., 3) in 0..255 → CIELAB (D65) float32 (..., 3): L in [0, 100]."""
    c = np.asarray(rgb, np.float32) / 255.0
    c = np.where(c > 0.04045, ((c + 0.055) / 1.055) ** 2.4, c / 12.92)
    m = np.array([[0.4124, 0.3576, 0.1805], [0.2126, 0.7152, 0.0722], [0.0193, 0.1192, 0.9505]],
                 np.float32)
    xyz = c @ m.T / np.array([0.95047, 1.0, 1.08883], np.float32)
    f = np.where(xyz > 0.008856, np.cbrt(xyz), 7.787 * xyz + 16.0 / 116.0)
    lab = np.empty_like(f)
    lab[..., 0] = 116.0 * f[..., 1] - 16.0
    lab[..., 1] = 500.0 * (f[..., 0] - f[..., 1])
    lab[..., 2] = 200.0 * (f[..., 1] - f[..., 2])
    return lab


def _lab_table(bits: int = 6) -> np.ndarray:
    levels = 1 << bits
    q = (np.arange(levels, dtype=np.float32) + 0.5) * (256 / levels)
    r, g, b = np.meshgrid(q, q, q, indexing="ij")
    return rgb_to_lab_exact(np.stack([r, g, b], -1)).reshape(-1, 3)


_LAB_BITS = 6
_LAB_TABLE = _lab_table(_LAB_BITS)          # 262144 x 3 float32, built once (~20 ms)


def rgb_to_lab(rgb: np.ndarray) -> np.ndarray:
    """sRGB uint8 (..., 3) → CIELAB float32 by a 6-bit-per-channel table (error < 1.5 ΔE;
    ~10x faster than the formula, which matters at 10 objects per frame)."""
    c = np.asarray(rgb, np.uint8)
    shift = 8 - _LAB_BITS
    idx = ((c[..., 0].astype(np.int32) >> shift) << (2 * _LAB_BITS)) | \
        ((c[..., 1].astype(np.int32) >> shift) << _LAB_BITS) | (c[..., 2].astype(np.int32) >> shift)
    return _LAB_TABLE[idx]


def rgb_to_hsv(rgb: np.ndarray) -> np.ndarray:
    """sRGB uint8 (..., 3) → HSV float32 in [0, 1] (hue as a fraction of a turn)."""
    c = rgb.astype(np.float32) / 255.0
    mx = c.max(-1)
    mn = c.min(-1)
    d = mx - mn
    s = np.where(mx > 0, d / np.maximum(mx, 1e-6), 0.0)
    r, g, b = c[..., 0], c[..., 1], c[..., 2]
    dd = np.maximum(d, 1e-6)
    h = np.where(mx == r, (g - b) / dd % 6.0, np.where(mx == g, (b - r) / dd + 2.0, (r - g) / dd + 4.0))
    h = np.where(d > 0, h / 6.0, 0.0)
    return np.stack([h, s, mx], -1).astype(np.float32)


def rgb_to_sv(rgb: np.ndarray) -> np.ndarray:
    """The saturation and value channels of ``rgb_to_hsv`` (..., 2), without the hue."""
    c = rgb.astype(np.float32) / 255.0
    mx = c.max(-1)
    d = mx - c.min(-1)
    s = np.where(mx > 0, d / np.maximum(mx, 1e-6), 0.0)
    return np.stack([s, mx], -1).astype(np.float32)
