"""Procedural triangle meshes (with UVs and normals) for catalogue objects.

Every builder returns a ``Mesh`` in the object's local frame: origin at the centre of the
footprint on the supporting surface, z up, so ``z = 0`` is the bottom. Faces wind
counter-clockwise seen from outside; normals are per-vertex, with vertices duplicated along
sharp edges so flat faces shade flat. pybullet takes them via
``createVisualShape(GEOM_MESH, vertices=..., indices=..., uvs=..., normals=...)``.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass
class Mesh:
    vertices: np.ndarray   # (N, 3) float
    indices: np.ndarray    # (M, 3) int, CCW from outside
    uvs: np.ndarray        # (N, 2) in [0, 1]
    normals: np.ndarray    # (N, 3) unit

    def transformed(self, rotation: np.ndarray | None = None, offset=(0.0, 0.0, 0.0)) -> "Mesh":
        r = np.eye(3) if rotation is None else np.asarray(rotation, float)
        return Mesh(self.vertices @ r.T + np.asarray(offset, float), self.indices.copy(),
                    self.uvs.copy(), self.normals @ r.T)

    @property
    def extent(self) -> np.ndarray:
        return self.vertices.max(axis=0) - self.vertices.min(axis=0)


def merge(meshes: list[Mesh]) -> Mesh:
    """One mesh from several (indices re-based)."""
    verts, idx, uvs, nrm, base = [], [], [], [], 0
    for m in meshes:
        verts.append(m.vertices)
        idx.append(m.indices + base)
        uvs.append(m.uvs)
        nrm.append(m.normals)
        base += len(m.vertices)
    return Mesh(np.vstack(verts), np.vstack(idx), np.vstack(uvs), np.vstack(nrm))


def smooth_normals(vertices: np.ndarray, indices: np.ndarray) -> np.ndarray:
    """Area-weighted vertex normals of a CCW mesh."""
    tri = vertices[indices]
    fn = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    n = np.zeros_like(vertices)
    for k in range(3):
        np.add.at(n, indices[:, k], fn)
    length = np.linalg.norm(n, axis=1)
    lonely = length < 1e-12            # vertices of collapsed faces only (poles): point away from the centre
    if lonely.any():
        n[lonely] = vertices[lonely] - vertices.mean(axis=0)
        n[lonely & (np.linalg.norm(n, axis=1) < 1e-12)] = (0.0, 0.0, 1.0)
        length = np.linalg.norm(n, axis=1)
    return n / length[:, None]


def _quad_faces(a, b, c, d) -> list[list[int]]:
    return [[a, b, c], [a, c, d]]


def _grid_faces(rows: int, n: int) -> np.ndarray:
    """Triangles of a (rows x n+1) vertex grid wrapped around (revolved or swept surfaces)."""
    if rows < 2 or n < 1:
        return np.array([])
    i = np.arange(rows - 1)[:, None]
    j = np.arange(n)[None, :]
    a, b = i * (n + 1) + j, i * (n + 1) + j + 1
    c, d = (i + 1) * (n + 1) + j + 1, (i + 1) * (n + 1) + j
    tri = np.stack([np.stack([a, b, c], -1), np.stack([a, c, d], -1)], 2)   # quads (a b c) (a c d)
    return tri.reshape(-1, 3).astype(np.int64)


def _drop_degenerate(verts: np.ndarray, idx: np.ndarray) -> np.ndarray:
    """Triangles of non-zero area only (poles and axes collapse grid cells)."""
    tri = verts[idx]
    area = np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1)
    return idx[area > 1e-14]


def box(sx: float, sy: float, sz: float, center=(0.0, 0.0, None)) -> Mesh:
    """Closed cuboid with extents (sx, sy, sz); bottom at z=0 unless a centre z is given."""
    cz = sz / 2 if center[2] is None else center[2]
    c = np.array([center[0], center[1], cz])
    h = np.array([sx, sy, sz]) / 2
    faces = [((1, 0, 0), (0, 1, 0), (0, 0, 1)), ((-1, 0, 0), (0, -1, 0), (0, 0, 1)),
             ((0, 1, 0), (-1, 0, 0), (0, 0, 1)), ((0, -1, 0), (1, 0, 0), (0, 0, 1)),
             ((0, 0, 1), (1, 0, 0), (0, 1, 0)), ((0, 0, -1), (-1, 0, 0), (0, 1, 0))]
    verts, uvs, nrm, idx = [], [], [], []
    for n, a, b in faces:
        n, a, b = np.array(n, float), np.array(a, float), np.array(b, float)
        base = len(verts)
        for u, v in ((0, 0), (1, 0), (1, 1), (0, 1)):
            verts.append(c + h * (n + (2 * u - 1) * a + (2 * v - 1) * b))
            uvs.append((u, v))
            nrm.append(n)
        idx += _quad_faces(base, base + 1, base + 2, base + 3)
    return Mesh(np.array(verts), np.array(idx), np.array(uvs, float), np.array(nrm))


def extrude(outline: np.ndarray, depth: float, sharp: np.ndarray | None = None,
            cap_faces: np.ndarray | None = None) -> Mesh:
    """Extrude a CCW polygon in the x-z plane along y (centred). ``sharp[i]``: split normals at i.

    ``cap_faces`` (K, 3) triangulates the outline; default is a fan (convex outlines only).
    """
    pts = np.asarray(outline, float)
    n = len(pts)
    sharp = np.ones(n, bool) if sharp is None else np.asarray(sharp, bool)
    y0, y1 = -depth / 2, depth / 2
    meshes = []
    # side walls: one quad per edge; flat normals (smoothness comes from fine sampling)
    verts, idx, uvs = [], [], []
    perim = np.concatenate([[0], np.cumsum(np.linalg.norm(np.roll(pts, -1, 0) - pts, axis=1))])
    for i in range(n):
        a, b = pts[i], pts[(i + 1) % n]
        base = len(verts)
        verts += [[a[0], y1, a[1]], [b[0], y1, b[1]], [b[0], y0, b[1]], [a[0], y0, a[1]]]
        ua, ub = perim[i] / perim[-1], perim[i + 1] / perim[-1]
        uvs += [[ua, 1], [ub, 1], [ub, 0], [ua, 0]]
        idx += _quad_faces(base, base + 1, base + 2, base + 3)
    side = Mesh(np.array(verts), np.array(idx), np.array(uvs, float), np.zeros((len(verts), 3)))
    side.normals = smooth_normals(side.vertices, side.indices)
    if not sharp.all():      # smooth the walls that meet at non-sharp outline vertices
        for i in np.nonzero(~sharp)[0]:
            prev_i, next_i = 4 * ((i - 1) % n) + 1, 4 * i            # top copies of vertex i
            avg = side.normals[prev_i] + side.normals[next_i]
            avg /= max(np.linalg.norm(avg), 1e-12)
            side.normals[[prev_i, next_i, prev_i + 1, next_i + 3]] = avg
    meshes.append(side)
    tri = np.array([[0, i, i + 1] for i in range(1, n - 1)]) if cap_faces is None else np.asarray(cap_faces)
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    uv = (pts - lo) / np.maximum(hi - lo, 1e-9)
    front = np.column_stack([pts[:, 0], np.full(n, y0), pts[:, 1]])     # faces -y
    back = np.column_stack([pts[:, 0], np.full(n, y1), pts[:, 1]])      # faces +y
    meshes.append(Mesh(front, tri.copy(), uv.copy(), np.tile([0.0, -1.0, 0.0], (n, 1))))
    meshes.append(Mesh(back, tri[:, ::-1].copy(), uv.copy(), np.tile([0.0, 1.0, 0.0], (n, 1))))
    return merge(meshes)


def revolve(segments: list[np.ndarray], n: int = 32, u_scale: float = 1.0) -> Mesh:
    """Surface of revolution about z of (r, z) polylines; each segment is shaded smooth.

    A profile running upward on the outside (or inward across a top) faces outward.
    """
    meshes = []
    total = sum(float(np.linalg.norm(np.diff(s, axis=0), axis=1).sum()) for s in segments)
    acc = 0.0
    ang = np.linspace(0.0, 2 * np.pi, n + 1)
    for seg in segments:
        seg = np.asarray(seg, float)
        m = len(seg)
        arc = np.concatenate([[0], np.cumsum(np.linalg.norm(np.diff(seg, axis=0), axis=1))])
        r, z = seg[:, 0], seg[:, 1]
        verts = np.stack([np.outer(r, np.cos(ang)), np.outer(r, np.sin(ang)),
                          np.repeat(z[:, None], n + 1, axis=1)], axis=-1).reshape(-1, 3)
        vv = (acc + arc) / max(total, 1e-9)
        uvs = np.stack(np.meshgrid(ang / (2 * np.pi) * u_scale % 1.0001, vv), axis=-1).reshape(-1, 2)
        idx = _drop_degenerate(verts, _grid_faces(m, n))   # triangles collapsed at the axis
        mesh = Mesh(verts, idx, uvs, np.zeros_like(verts))
        mesh.normals = _revolve_normals(seg, ang)
        meshes.append(mesh)
        acc += arc[-1]
    return merge(meshes)


def _revolve_normals(seg: np.ndarray, ang: np.ndarray) -> np.ndarray:
    """Analytic normals of a revolved polyline: the profile tangent turned clockwise."""
    t = np.gradient(seg, axis=0) if len(seg) > 2 else np.repeat(np.diff(seg, axis=0), 2, axis=0)
    nr, nz = t[:, 1], -t[:, 0]
    length = np.maximum(np.hypot(nr, nz), 1e-12)
    nr, nz = nr / length, nz / length
    out = np.stack([np.outer(nr, np.cos(ang)), np.outer(nr, np.sin(ang)),
                    np.repeat(nz[:, None], len(ang), axis=1)], axis=-1)
    return out.reshape(-1, 3)


def tube(path: np.ndarray, radii: np.ndarray, n: int = 16, cap: bool = True) -> Mesh:
    """A tube of varying radius along a 3-D polyline (banana, mug handle); capped ends."""
    path = np.asarray(path, float)
    radii = np.broadcast_to(np.asarray(radii, float), (len(path),))
    tang = np.gradient(path, axis=0)
    tang /= np.linalg.norm(tang, axis=1, keepdims=True)
    ref = np.array([0.0, 0.0, 1.0]) if abs(tang[0, 2]) < 0.9 else np.array([1.0, 0.0, 0.0])
    ang = np.linspace(0, 2 * np.pi, n + 1)
    verts, nrm = [], []
    normal = np.cross(ref, tang[0])
    normal /= np.linalg.norm(normal)
    for k in range(len(path)):
        normal = normal - tang[k] * normal.dot(tang[k])       # parallel transport
        normal /= np.linalg.norm(normal)
        binormal = np.cross(tang[k], normal)
        for a in ang:
            d = np.cos(a) * normal + np.sin(a) * binormal
            verts.append(path[k] + radii[k] * d)
            nrm.append(d)
    idx = _grid_faces(len(path), n)
    v = np.linspace(0, 1, len(path))
    uvs = np.stack(np.meshgrid(ang / (2 * np.pi), v), axis=-1).reshape(-1, 2)
    body = Mesh(np.array(verts), idx, uvs, np.array(nrm))
    if not cap:
        return body
    caps = []
    for k, sign in ((0, -1.0), (len(path) - 1, 1.0)):
        ring = body.vertices[k * (n + 1):(k + 1) * (n + 1) - 1]
        cverts = np.vstack([path[k], ring])
        tri = np.array([[0, j + 1, (j + 1) % n + 1] for j in range(n)])
        if sign < 0:
            tri = tri[:, ::-1]
        caps.append(Mesh(cverts, tri, np.full((n + 1, 2), 0.5), np.tile(sign * tang[k], (n + 1, 1))))
    return merge([body] + caps)


def superellipsoid(sx: float, sy: float, sz: float, e: float = 1.0, n: int = 24,
                   flat_bottom: float = 0.0, pinch_top: float = 0.0) -> Mesh:
    """A superellipsoid of extents (sx, sy, sz) on z=0 (e<1 boxier, e=1 ellipsoid).

    ``flat_bottom`` clips that fraction of the height off the bottom (so fruit rest, not roll);
    ``pinch_top`` narrows y towards the top (a bag's crimped opening).
    """
    th = np.linspace(-np.pi / 2, np.pi / 2, n // 2 + 1)
    ph = np.linspace(-np.pi, np.pi, n + 1)
    sgn = lambda x: np.sign(x) * np.abs(x) ** e     # noqa: E731
    ct, st = sgn(np.cos(th)), sgn(np.sin(th))
    cp, sp = sgn(np.cos(ph)), sgn(np.sin(ph))
    x = np.outer(ct, cp) * sx / 2
    y = np.outer(ct, sp) * sy / 2
    z = np.repeat(st[:, None], n + 1, axis=1) * sz / 2 + sz / 2
    if pinch_top:
        y = y * (1 - pinch_top * (z / sz) ** 2)
    if flat_bottom:
        zc = flat_bottom * sz
        z = np.maximum(z, zc) - zc
        z *= sz / (sz - zc)
    verts = np.stack([x, y, z], axis=-1).reshape(-1, 3)
    idx = _drop_degenerate(verts, _grid_faces(len(th), n))
    uvs = np.stack(np.meshgrid((ph + np.pi) / (2 * np.pi), (th + np.pi / 2) / np.pi), axis=-1).reshape(-1, 2)
    mesh = Mesh(verts, idx, uvs, np.zeros_like(verts))
    mesh.normals = smooth_normals(verts, idx)
    return mesh


def rot_z(yaw: float) -> np.ndarray:
    c, s = np.cos(yaw), np.sin(yaw)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
