"""Geometry builders: a size (x, y, z extents, metres) -> visual mesh + collision parts.

One registry ``GEOMETRIES`` (builder key -> function). Collision is either one convex hull or
a compound of primitives: open containers (box, bowl, bucket, cup, mug) get real walls made of
boxes, so objects can be put inside them; rings (tape) and arches stay open too.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from robot import meshes as M
from robot.meshes import Mesh

WALL = 0.006          # m, wall thickness of open containers


@dataclass
class CollisionPart:
    """One collision primitive in the object frame (``hull`` uses ``vertices``)."""

    kind: str                                        # box | cylinder | hull
    position: tuple[float, float, float] = (0.0, 0.0, 0.0)
    orientation: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 1.0)
    half_extents: tuple[float, float, float] = (0.0, 0.0, 0.0)
    radius: float = 0.0
    height: float = 0.0
    vertices: np.ndarray | None = field(default=None, repr=False)


@dataclass
class Geometry:
    """What a catalogue object is made of, in its frame (origin at the footprint centre, z=0 bottom)."""

    visual: Mesh
    parts: list[CollisionPart]
    fill: float            # solid fraction of the bounding box, for the mass
    floor: float | None = None   # open containers: height of the inner floor above the bottom


def _quaternion(rpy: list[float]) -> tuple[float, ...]:
    """The simulator's own Euler -> quaternion conversion (bit-identical collision shapes; a
    numpy formula differs in the last bit). Imported here, on first use, so reading the
    catalogue needs no physics engine."""
    import pybullet

    return tuple(pybullet.getQuaternionFromEuler(rpy))


def _box_part(sx, sy, sz, pos, yaw=0.0, tilt=0.0) -> CollisionPart:
    q = _quaternion([0.0, tilt, yaw])
    return CollisionPart("box", tuple(map(float, pos)), tuple(q), (sx / 2, sy / 2, sz / 2))


def _hull(mesh: Mesh, fill: float) -> Geometry:
    return Geometry(mesh, [CollisionPart("hull", vertices=mesh.vertices.copy())], fill)


def _scale_xy(mesh: Mesh, sx: float, sy: float) -> Mesh:
    """Stretch a round mesh of diameter sx to an elliptical footprint sx by sy."""
    if abs(sx - sy) < 1e-9:
        return mesh
    s = np.diag([1.0, sy / sx, 1.0])
    n = mesh.normals @ np.diag([1.0, sx / sy, 1.0])
    n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-12)
    return Mesh(mesh.vertices @ s, mesh.indices, mesh.uvs, n)


def _wall_ring(r0: float, z0: float, r1: float, z1: float, n: int = 16, t: float = WALL) -> list[CollisionPart]:
    """Boxes approximating a (possibly tapered) round wall from radius r0 at z0 to r1 at z1."""
    length = float(np.hypot(r1 - r0, z1 - z0))
    tilt = float(np.arctan2(r1 - r0, z1 - z0))          # lean outward
    rm, zm = (r0 + r1) / 2 - t / 2, (z0 + z1) / 2
    chord = 2 * max(r0, r1) * np.tan(np.pi / n) * 1.08
    parts = []
    for k in range(n):
        a = 2 * np.pi * k / n
        q = _quaternion([0.0, tilt, a])     # tilt about the local y (tangent) axis
        parts.append(CollisionPart("box", (rm * np.cos(a), rm * np.sin(a), zm), tuple(q), (t / 2, chord / 2, length / 2)))
    return parts


# ---------------------------------------------------------------- blocks and flat things
def cuboid(s: np.ndarray) -> Geometry:
    return Geometry(M.box(*s), [_box_part(*s, (0, 0, s[2] / 2))], 1.0)


def prism(s: np.ndarray) -> Geometry:
    outline = np.array([[-s[0] / 2, 0.0], [s[0] / 2, 0.0], [0.0, s[2]]])
    return _hull(M.extrude(outline, s[1]), 0.5)


def arch(s: np.ndarray) -> Geometry:
    w, d, h = s
    r = min(0.3 * w, 0.6 * h)
    corner = np.arctan2(h, w / 2)
    th = np.unique(np.concatenate([np.linspace(0, np.pi, 25), [corner, np.pi - corner]]))
    outer = []
    for t in th:
        c, sn = np.cos(t), np.sin(t)
        cands = [h / sn if sn > 1e-9 else np.inf, (w / 2) / c if c > 1e-9 else np.inf,
                 (-w / 2) / c if c < -1e-9 else np.inf]
        k = min(cands)
        outer.append([k * c, k * sn])
    outer = np.array(outer)
    inner = np.column_stack([r * np.cos(th[::-1]), r * np.sin(th[::-1])])
    outline = np.vstack([outer, inner])
    k = len(th)
    sharp = np.ones(len(outline), bool)
    sharp[k + 1:2 * k - 1] = False
    faces = []
    for i in range(k - 1):
        oi, oj = i, i + 1
        ii, ij = k + (k - 1 - i), k + (k - 1 - (i + 1))
        faces += [[oi, oj, ij], [oi, ij, ii]]
    mesh = M.extrude(outline, d, sharp=sharp, cap_faces=np.array(faces))
    leg = w / 2 - r
    parts = [_box_part(leg, d, h, (-(r + leg / 2), 0, h / 2)), _box_part(leg, d, h, (r + leg / 2, 0, h / 2)),
             _box_part(2 * r, d, h - r, (0, 0, r + (h - r) / 2))]
    return Geometry(mesh, parts, 0.7)


def cylinder(s: np.ndarray) -> Geometry:
    r, h = s[0] / 2, s[2]
    mesh = M.revolve([np.array([[0, 0], [r, 0]]), np.array([[r, 0], [r, h]]), np.array([[r, h], [0, h]])], 32)
    mesh = _scale_xy(mesh, s[0], s[1])
    if abs(s[0] - s[1]) < 1e-9:
        return Geometry(mesh, [CollisionPart("cylinder", (0, 0, h / 2), radius=r, height=h)], 0.785)
    return _hull(mesh, 0.785)


def can(s: np.ndarray) -> Geometry:
    r, h = s[0] / 2, s[2]
    lip, dip = 0.9 * r, min(0.004, 0.05 * h)
    prof = [np.array([[0, dip], [lip, dip]]), np.array([[lip, dip], [r * 0.97, 0], [r, 0.012 * h + 0.002]]),
            np.array([[r, 0.012 * h + 0.002], [r, h - 0.006]]), np.array([[r, h - 0.006], [r * 0.97, h]]),
            np.array([[r * 0.97, h], [lip, h]]), np.array([[lip, h], [lip, h - dip]]), np.array([[lip, h - dip], [0, h - dip]])]
    mesh = _scale_xy(M.revolve(prof, 32), s[0], s[1])
    return Geometry(mesh, [CollisionPart("cylinder", (0, 0, h / 2), radius=r, height=h)], 0.785)


def jar(s: np.ndarray) -> Geometry:
    r, h = s[0] / 2, s[2]
    body_top, lid_r = 0.78 * h, 0.82 * r
    t = np.linspace(0, np.pi / 2, 6)
    shoulder = np.column_stack([lid_r + (r - lid_r) * np.cos(t), body_top + 0.08 * h * np.sin(t)])
    prof = [np.array([[0, 0], [r, 0]]), np.vstack([[r, 0], shoulder[0]]), shoulder,
            np.array([[lid_r, body_top + 0.08 * h], [lid_r * 1.04, body_top + 0.09 * h]]),
            np.array([[lid_r * 1.04, body_top + 0.09 * h], [lid_r * 1.04, h]]), np.array([[lid_r * 1.04, h], [0, h]])]
    mesh = _scale_xy(M.revolve(prof, 32), s[0], s[1])
    return Geometry(mesh, [CollisionPart("cylinder", (0, 0, h / 2), radius=r, height=h)], 0.75)


def bottle(s: np.ndarray) -> Geometry:
    r, h = s[0] / 2, s[2]
    neck = 0.36 * r
    t = np.linspace(0, 1, 8)
    shoulder = np.column_stack([neck + (r - neck) * (1 - t ** 2), 0.58 * h + 0.22 * h * t])
    prof = [np.array([[0, 0], [r, 0]]), np.array([[r, 0], [r, 0.58 * h]]), shoulder,
            np.array([[neck, 0.8 * h], [neck, 0.92 * h]]), np.array([[neck * 1.15, 0.92 * h], [neck * 1.15, h]]),
            np.array([[neck * 1.15, h], [0, h]])]
    mesh = _scale_xy(M.revolve(prof, 32), s[0], s[1])
    return _hull(mesh, 0.55)


def ring(s: np.ndarray) -> Geometry:
    """A roll of tape: an annulus with its hole through (shape 'circular')."""
    r, h = s[0] / 2, s[2]
    ri = 0.62 * r
    prof = [np.array([[r, 0], [r, h]]), np.array([[r, h], [ri, h]]), np.array([[ri, h], [ri, 0]]),
            np.array([[ri, 0], [r, 0]])]
    mesh = _scale_xy(M.revolve(prof, 40), s[0], s[1])
    return Geometry(mesh, _wall_ring(r, 0, r, h, n=14, t=r - ri), 0.5)


# ---------------------------------------------------------------- open containers
def open_box(s: np.ndarray) -> Geometry:
    sx, sy, sz = s
    t = min(WALL + 0.002, 0.1 * min(sx, sy))
    pieces = [(sx, sy, t, (0, 0, t / 2)), (t, sy, sz, (-(sx - t) / 2, 0, sz / 2)), (t, sy, sz, ((sx - t) / 2, 0, sz / 2)),
              (sx - 2 * t, t, sz, (0, -(sy - t) / 2, sz / 2)), (sx - 2 * t, t, sz, (0, (sy - t) / 2, sz / 2))]
    mesh = M.merge([M.box(a, b, c, center=pos) for a, b, c, pos in pieces])
    return Geometry(mesh, [_box_part(a, b, c, pos) for a, b, c, pos in pieces], 0.15, floor=t)


def _vessel(r_bottom: float, r_top: float, h: float, t: float, curve: float, n: int = 36) -> tuple[Mesh, list[CollisionPart]]:
    """An open round vessel: flat bottom, wall from r_bottom to r_top (``curve`` > 0 bulges it)."""
    s = np.linspace(0, 1, 10)
    shape = (1 - curve) * s + curve * np.sin(s * np.pi / 2)
    outer = np.column_stack([r_bottom + (r_top - r_bottom) * shape, h * s])
    inner = outer[::-1].copy()
    inner[:, 0] -= t
    inner[-1, 1] = t
    inner[:, 1] = np.maximum(inner[:, 1], t)
    prof = [np.array([[0, 0], [r_bottom, 0]]), outer, np.array([outer[-1], [r_top - t, h]]), inner,
            np.array([[inner[-1, 0], t], [0, t]])]
    mesh = M.revolve(prof, n)
    parts = [CollisionPart("cylinder", (0, 0, t / 2), radius=r_bottom, height=t)]
    mid = len(outer) // 2
    parts += _wall_ring(outer[0, 0], 0.0, outer[mid, 0], outer[mid, 1], n=16, t=t)
    parts += _wall_ring(outer[mid, 0], outer[mid, 1], outer[-1, 0], outer[-1, 1], n=16, t=t)
    return mesh, parts


def bowl(s: np.ndarray) -> Geometry:
    r, h = s[0] / 2, s[2]
    mesh, parts = _vessel(0.5 * r, r, h, 0.005, curve=0.9)
    return Geometry(_scale_xy(mesh, s[0], s[1]), parts, 0.12, floor=0.005)


def bucket(s: np.ndarray) -> Geometry:
    r, h = s[0] / 2, s[2]
    mesh, parts = _vessel(0.8 * r, 0.97 * r, h * 0.97, 0.005, curve=0.0)
    lip = M.revolve([np.array([[0.97 * r - 0.004, 0.97 * h], [r, 0.97 * h]]), np.array([[r, 0.97 * h], [r, h]]),
                     np.array([[r, h], [0.97 * r - 0.004, h]])], 36)
    return Geometry(_scale_xy(M.merge([mesh, lip]), s[0], s[1]), parts, 0.12, floor=0.005)


def cup(s: np.ndarray) -> Geometry:
    r, h = s[0] / 2, s[2]
    mesh, parts = _vessel(0.82 * r, r, h, 0.003, curve=0.0, n=32)
    return Geometry(_scale_xy(mesh, s[0], s[1]), parts, 0.2, floor=0.003)


def mug(s: np.ndarray) -> Geometry:
    """A straight cup of diameter s[1] with a handle on +x; s[0] spans body and handle."""
    r, h = s[1] / 2, s[2]
    reach = max(s[0] - s[1], 0.012)
    mesh, parts = _vessel(r, r, h, 0.004, curve=0.0, n=32)
    a = np.linspace(-np.pi / 2, np.pi / 2, 14)
    tr = 0.0055
    path = np.column_stack([r - 0.002 + (reach - tr) * np.cos(a), np.zeros_like(a), h * 0.5 + h * 0.3 * np.sin(a)])
    handle = M.tube(path, tr, n=10)
    parts.append(_box_part(2 * tr, 2 * tr, h * 0.6, (r + reach - tr, 0, h * 0.5)))
    # centre the footprint: shift so the bounding box is centred on the origin in x
    shift = -((r + reach) - r) / 2
    mesh = M.merge([mesh, handle]).transformed(offset=(shift, 0, 0))
    parts = [CollisionPart(q.kind, (q.position[0] + shift, q.position[1], q.position[2]), q.orientation,
                           q.half_extents, q.radius, q.height) for q in parts]
    return Geometry(mesh, parts, 0.2, floor=0.004)


# ---------------------------------------------------------------- natural and soft things
def ellipsoid(s: np.ndarray) -> Geometry:
    return _hull(M.superellipsoid(*s, e=1.0, n=28, flat_bottom=0.08), 0.52)


def apple(s: np.ndarray) -> Geometry:
    r, h = s[0] / 2, s[2]
    t = np.linspace(0.0, np.pi, 24)
    rr = r * np.sin(t) * (1 + 0.07 * (t / np.pi - 0.3))
    zz = h / 2 * (1 - np.cos(t))
    zz -= 0.14 * h * np.exp(-(rr / (0.3 * r)) ** 2) * (t > np.pi / 2)      # stem dimple
    zz += 0.05 * h * np.exp(-(rr / (0.3 * r)) ** 2) * (t < np.pi / 2)      # calyx
    zz -= zz.min()
    mesh = _scale_xy(M.revolve([np.column_stack([rr, zz])], 28), s[0], s[1])
    stem = M.tube(np.array([[0, 0, zz[-1]], [0.001, 0, zz[-1] + 0.012], [0.003, 0, zz[-1] + 0.02]]), 0.0018, n=6)
    return _hull(M.merge([mesh, stem]), 0.52)


def pear(s: np.ndarray) -> Geometry:
    r, h = s[0] / 2, s[2]
    z = np.array([0, 0.02, 0.1, 0.25, 0.4, 0.55, 0.7, 0.85, 0.95, 1.0])
    rr = np.array([0, 0.55, 0.86, 1.0, 0.95, 0.76, 0.58, 0.47, 0.32, 0.0])
    zf = np.linspace(0, 1, 28)
    prof = np.column_stack([r * np.interp(zf, z, rr), h * zf])
    mesh = _scale_xy(M.revolve([prof], 28), s[0], s[1])
    stem = M.tube(np.array([[0, 0, h * 0.98], [0.002, 0, h + 0.01], [0.005, 0, h + 0.016]]), 0.0018, n=6)
    return _hull(M.merge([mesh, stem]), 0.45)


def banana(s: np.ndarray) -> Geometry:
    """A curved, tapered tube lying on its side: length s[0], bend s[1], thickness s[2]."""
    length, bend, d = s
    tip = 0.3 * d / 2
    sag = max(bend - d / 2 - tip, 0.005)
    half = length / 2 - tip
    rc = (half ** 2 + sag ** 2) / (2 * sag)
    alpha = np.arcsin(min(half / rc, 1.0))
    a = np.linspace(-alpha, alpha, 24)
    path = np.column_stack([rc * np.sin(a), rc * np.cos(a) - rc * np.cos(alpha) - sag / 2, np.full_like(a, d / 2)])
    u = np.linspace(0, 1, len(a))
    radii = d / 2 * (0.3 + 0.7 * np.sin(np.pi * u) ** 0.45)
    mesh = M.tube(path, radii, n=12)
    lo, hi = mesh.vertices.min(axis=0), mesh.vertices.max(axis=0)
    centre = np.array([(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, 0.0])
    mesh = mesh.transformed(offset=-centre)
    path = path - centre
    parts = []
    for k in range(4):
        i0, i1 = k * 6, min(k * 6 + 6, 23)
        c = (path[i0] + path[i1]) / 2
        seg = path[i1] - path[i0]
        w = 2 * radii[(i0 + i1) // 2] * 0.9
        parts.append(_box_part(float(np.linalg.norm(seg)), w, w, (c[0], c[1], w / 2), yaw=float(np.arctan2(seg[1], seg[0]))))
    return Geometry(mesh, parts, 0.35)


def bag(s: np.ndarray) -> Geometry:
    body = M.superellipsoid(s[0], s[1], s[2] * 0.9, e=0.35, n=28, pinch_top=0.75)
    crimp = M.box(s[0] * 0.9, min(0.012, s[1] * 0.3), s[2] * 0.12, center=(0, 0, s[2] * 0.94))
    return _hull(M.merge([body, crimp]), 0.6)


GEOMETRIES: dict[str, Callable[[np.ndarray], Geometry]] = {
    "cuboid": cuboid, "prism": prism, "arch": arch, "cylinder": cylinder, "can": can, "jar": jar,
    "bottle": bottle, "ring": ring, "open_box": open_box, "bowl": bowl, "bucket": bucket, "cup": cup,
    "mug": mug, "ellipsoid": ellipsoid, "apple": apple, "pear": pear, "banana": banana, "bag": bag,
}
