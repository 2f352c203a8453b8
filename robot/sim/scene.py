"""Building a parsed scene (robot.scene.SceneSpec) into a simulator world, and clearing it."""
from __future__ import annotations

import pybullet as p

from robot.sim.objects import spawn_object
from robot.errors import CatalogueError, SimulationError
from robot.scene import SceneSpec, placements


def clear_scene(world) -> None:
    """Remove the bodies of a previously built scene (and its table) from ``world``."""
    for uid in list((getattr(world, "objects", None) or {}).values()) + list(getattr(world, "scene_fixtures", [])):
        p.removeBody(uid, physicsClientId=world.client)
    world.objects, world.scene, world.scene_fixtures = {}, None, []
    world.__dict__.pop("glass_bodies", None)


def _table(world, height: float) -> int:
    c = world.client
    half = [0.45, 0.36, height / 2]
    col = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=c)
    vis = p.createVisualShape(p.GEOM_BOX, halfExtents=half, rgbaColor=[0.74, 0.64, 0.50, 1],
                              specularColor=[0.05] * 3, physicsClientId=c)   # plain light oak top
    uid = p.createMultiBody(0, col, vis, basePosition=[0, 0.71, height / 2], physicsClientId=c)
    p.changeDynamics(uid, -1, lateralFriction=0.9, physicsClientId=c)
    return uid


def build_scene(world, spec: SceneSpec) -> dict[str, int]:
    """Spawn ``spec`` into ``world`` (replacing any previous scene), settle, return id -> uid."""
    poses = placements(spec)          # raises before anything is spawned
    clear_scene(world)
    if spec.surface == "table":
        world.scene_fixtures = [_table(world, spec.table_height)]
    objects: dict[str, int] = {}
    try:
        for o in spec.objects:
            material, shape, size = o.resolved()
            pl = poses[o.id]
            objects[o.id] = spawn_object(world, o.name, o.color, material, shape, size, pl.position, pl.yaw)
        world.objects, world.scene = objects, spec
        world.settle(list(objects.values()), what=f"scene {spec.source}")
    except (CatalogueError, SimulationError):
        world.objects = objects
        clear_scene(world)
        raise
    return dict(objects)
