"""Catalogue objects as simulator bodies: visual mesh, collision shape, mass, friction, texture."""
from __future__ import annotations

import numpy as np
import pybullet as p

from robot.catalogue import Size, build_geometry, resolve
from robot.errors import CatalogueError
from robot.geometry import Geometry
from robot.materials import MATERIALS
from robot.textures import load_texture


def spawn_object(world, name: str, color: str, material: str | None = None, shape: str | None = None,
                 size: Size | None = None, position=(0.0, 0.0, 0.0), yaw: float = 0.0) -> int:
    """Create the body in ``world`` with its bottom at ``position`` (x, y, z); return its uid."""
    entry, material, shape, size = resolve(name, color, material, shape, size)
    geo = build_geometry(name, shape, size)
    c = world.client
    mat = MATERIALS[material]
    spec = mat.specular if color != "transparent" else 1.0
    if color == "silver":
        spec = max(spec, 0.8)
    m = geo.visual
    vis = p.createVisualShape(p.GEOM_MESH, vertices=m.vertices.tolist(), indices=m.indices.reshape(-1).tolist(),
                              uvs=m.uvs.tolist(), normals=m.normals.tolist(), rgbaColor=[1, 1, 1, 1],
                              specularColor=[spec] * 3, physicsClientId=c)
    col = _collision(world, geo)
    mass = float(np.clip(mat.density * np.prod(size) * geo.fill, 0.02, 1.5))
    z_com = size[2] * (0.35 if entry.container else 0.5)
    body = p.createMultiBody(mass, col, vis, basePosition=list(position),
                             baseOrientation=p.getQuaternionFromEuler([0, 0, yaw]),
                             baseInertialFramePosition=[0, 0, z_com], physicsClientId=c)
    if vis < 0 or col < 0 or body < 0:
        raise CatalogueError(f"pybullet could not build a {color} {name} ({shape}, size {list(size)})")
    p.changeVisualShape(body, -1, textureUniqueId=load_texture(world, material, color), physicsClientId=c)
    p.changeDynamics(body, -1, lateralFriction=0.9, spinningFriction=0.002, rollingFriction=0.0005,
                     restitution=0.0, physicsClientId=c)
    glass = world.__dict__.setdefault("glass_bodies", set())
    glass.discard(body)                      # pybullet reuses the uids of removed bodies
    if material == "glass" or color == "transparent":
        glass.add(body)
    return body


def _collision(world, geo: Geometry) -> int:
    c = world.client
    if len(geo.parts) == 1 and geo.parts[0].kind == "hull":
        return p.createCollisionShape(p.GEOM_MESH, vertices=geo.parts[0].vertices.tolist(), physicsClientId=c)
    if len(geo.parts) == 1 and geo.parts[0].kind == "cylinder":
        q = geo.parts[0]
        return p.createCollisionShape(p.GEOM_CYLINDER, radius=q.radius, height=q.height,
                                      collisionFramePosition=list(q.position), physicsClientId=c)
    if any(q.kind == "hull" for q in geo.parts):
        raise CatalogueError("a compound collision may only combine boxes and cylinders")
    types = [p.GEOM_BOX if q.kind == "box" else p.GEOM_CYLINDER for q in geo.parts]
    return p.createCollisionShapeArray(
        types, radii=[q.radius for q in geo.parts], halfExtents=[list(q.half_extents) for q in geo.parts],
        lengths=[q.height for q in geo.parts], collisionFramePositions=[list(q.position) for q in geo.parts],
        collisionFrameOrientations=[list(q.orientation) for q in geo.parts], physicsClientId=c)
