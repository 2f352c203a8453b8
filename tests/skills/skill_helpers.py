"""Blocks and an open box spawned directly in pybullet, and PerceivedObjects built by hand from
the same known geometry (points sampled on the faces a camera above sees), so skills are tested
on inputs with known answers independently of the perception pipeline."""
from __future__ import annotations

import math

import numpy as np
import pybullet as p

from perception.records import PerceivedObject


def spawn_block(world, xy, size=(0.05, 0.05, 0.05), yaw=0.0, z0=0.0, color=(0.8, 0.1, 0.1, 1), mass=0.1):
    c = world.client
    h = [s / 2 for s in size]
    col = p.createCollisionShape(p.GEOM_BOX, halfExtents=h, physicsClientId=c)
    vis = p.createVisualShape(p.GEOM_BOX, halfExtents=h, rgbaColor=color, physicsClientId=c)
    orn = p.getQuaternionFromEuler([0, 0, yaw])
    uid = p.createMultiBody(mass, col, vis, basePosition=[xy[0], xy[1], z0 + h[2]], baseOrientation=orn,
                            physicsClientId=c)
    p.changeDynamics(uid, -1, lateralFriction=0.8, physicsClientId=c)
    return uid


def spawn_open_box(world, xy, size=(0.20, 0.16, 0.08), wall=0.008, mass=0.6):
    """An open container from five thin boxes (floor + four walls) in one rigid body."""
    c = world.client
    sx, sy, sz = size
    halves = [[sx / 2, sy / 2, wall / 2], [wall / 2, sy / 2, sz / 2], [wall / 2, sy / 2, sz / 2],
              [sx / 2, wall / 2, sz / 2], [sx / 2, wall / 2, sz / 2]]
    pos = [[0, 0, wall / 2], [-(sx - wall) / 2, 0, sz / 2], [(sx - wall) / 2, 0, sz / 2],
           [0, -(sy - wall) / 2, sz / 2], [0, (sy - wall) / 2, sz / 2]]
    col = p.createCollisionShapeArray([p.GEOM_BOX] * 5, halfExtents=halves, collisionFramePositions=pos,
                                      physicsClientId=c)
    vis = p.createVisualShapeArray([p.GEOM_BOX] * 5, halfExtents=halves, visualFramePositions=pos,
                                   physicsClientId=c)
    uid = p.createMultiBody(mass, col, vis, basePosition=[xy[0], xy[1], 0.0], physicsClientId=c)
    p.changeDynamics(uid, -1, lateralFriction=0.8, physicsClientId=c)
    return uid


def box_points(centre_xy, size, yaw=0.0, z0=0.0, step=0.005, open_top=False):
    """Points on the top face (or rim) and the side faces of a box, world frame."""
    sx, sy, sz = size
    c, s = math.cos(yaw), math.sin(yaw)
    rot = np.array([[c, -s], [s, c]])
    pts = []
    us, vs = np.arange(-sx / 2, sx / 2 + 1e-9, step), np.arange(-sy / 2, sy / 2 + 1e-9, step)
    zs = np.arange(z0, z0 + sz + 1e-9, step)
    if not open_top:
        pts += [(u, v, z0 + sz) for u in us for v in vs]
    pts += [(u, sign * sy / 2, z) for u in us for z in zs for sign in (-1, 1)]
    pts += [(sign * sx / 2, v, z) for v in vs for z in zs for sign in (-1, 1)]
    pts = np.array(pts)
    pts[:, :2] = pts[:, :2] @ rot.T + np.asarray(centre_xy)
    return pts


def perceived_box(segment, centre_xy, size, yaw=0.0, z0=0.0, color="red", name="block", open_top=False):
    pts = box_points(centre_xy, size, yaw, z0, open_top=open_top)
    top = np.array([centre_xy[0], centre_xy[1], z0 + size[2]])
    return PerceivedObject(
        segment=segment, centroid=pts.mean(axis=0), height=z0 + size[2], width=float(max(size[0], size[1])),
        volume=float(np.prod(size)), points=pts, colors=np.zeros((len(pts), 3), np.uint8), top=top,
        labels={"color": {color: 0.9, "blue": 0.1}, "name": {name: 0.95, "box": 0.05}})


def pose_of(world, uid):
    pos, orn = p.getBasePositionAndOrientation(uid, physicsClientId=world.client)
    return np.array(pos), np.array(orn)
