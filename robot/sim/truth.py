"""The simulator's truth about a built scene (robot.body.WorldTruth): object states, what the
hand holds, pushing an object aside (fault injection) and the oracle percept. Tests, evaluation
and fault injection only: the robot decides from its camera."""
from __future__ import annotations

import numpy as np
import pybullet as p

from robot.catalogue import NAMES
from robot.state import SUPPORT_NORMAL_Z, ObjectState, _container_box


def true_state(world) -> dict[str, ObjectState]:
    """Every scene object's state, keyed by scene id (needs a world built by build_scene)."""
    spec = getattr(world, "scene", None)
    objects = getattr(world, "objects", None) or {}
    if spec is None:
        return {}
    out: dict[str, ObjectState] = {}
    ids = {v: k for k, v in objects.items()}
    for o in spec.objects:
        if o.id not in objects:
            continue
        uid = objects[o.id]
        material, shape, size = o.resolved()
        lo, hi = (np.array(v, float) for v in p.getAABB(uid, physicsClientId=world.client))
        pos, orn = p.getBasePositionAndOrientation(uid, physicsClientId=world.client)
        yaw = float(p.getEulerFromQuaternion(orn)[2])
        if NAMES[o.name].container:
            lo, hi = _container_box(np.asarray(pos, float), yaw, size, float(lo[2]))
        out[o.id] = ObjectState(o.id, o.name, o.color, shape, material, (lo + hi) / 2, yaw, lo, hi,
                                size, spec.surface_z, uid, _supporters(world.client, uid, ids))
    return out


def _supporters(client: int, uid: int, ids: dict[int, str]) -> tuple[str, ...]:
    """Scene objects touching ``uid`` with a near-vertical contact normal pointing up at it: what
    it rests on. A tilted block's bounding box reaches below the top of the block it lies on, so
    the box test alone calls a block bridging two tilted ones loose. ``ids``: body -> scene id."""
    found = {ids[c[2]] for c in p.getContactPoints(bodyA=uid, physicsClientId=client)
             if c[2] in ids and c[2] != uid and c[7][2] >= SUPPORT_NORMAL_Z}
    return tuple(sorted(found))




class SimTruth:
    """``robot.body.WorldTruth`` over one simulator world (tests, evaluation, fault injection)."""

    def __init__(self, world) -> None:
        self.world = world

    def true_state(self) -> dict[str, ObjectState]:
        return true_state(self.world)

    def object_ids(self) -> dict[str, int]:
        return dict(getattr(self.world, "objects", None) or {})

    def holding(self, held_body: int | None) -> str | None:
        if held_body is None:
            return None
        return next((sid for sid, uid in self.object_ids().items() if uid == held_body), None)

    def displace(self, scene_id: str, dx: float, dy: float, keep_still: int | None = None) -> None:
        """Push ``scene_id`` by (dx, dy) within the workspace, then settle every object but
        ``keep_still`` (the held one), capped at 2000 steps."""
        from robot.body import WORKSPACE_X, WORKSPACE_Y

        world = self.world
        uid = world.objects[scene_id]
        pos, orn = p.getBasePositionAndOrientation(uid, physicsClientId=world.client)
        x = float(np.clip(pos[0] + dx, WORKSPACE_X[0], WORKSPACE_X[1]))
        y = float(np.clip(pos[1] + dy, WORKSPACE_Y[0], WORKSPACE_Y[1]))
        p.resetBasePositionAndOrientation(uid, [x, y, pos[2] + 0.002], orn, physicsClientId=world.client)
        world.settle(list(world.objects.values()) if keep_still is None else
                     [u for u in world.objects.values() if u != keep_still], max_steps=2000)

    def floor_penetration(self, uid: int) -> float:
        """Deepest contact distance (m, negative: inside) of ``uid`` with the floor (soak checks)."""
        world = self.world
        return min((c[8] for c in p.getContactPoints(bodyA=uid, bodyB=world.floor, physicsClientId=world.client)),
                   default=0.0)

    def body_count(self) -> int:
        """Bodies in the world (soak checks: none may be lost)."""
        return p.getNumBodies(physicsClientId=self.world.client)
