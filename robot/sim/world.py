"""A pybullet world on an explicit client id: headless by default, deterministic per seed."""
from __future__ import annotations

from typing import Iterable

import numpy as np
import pybullet as p

from robot.config import Config
from robot.errors import SimulationError

FLOOR_HALF_EXTENTS = (3.0, 3.0, 0.01)     # m, a slab whose top is z = 0
FLOOR_RGBA = (0.62, 0.60, 0.56, 1.0)
SHADOW_FLOOR_XY = ((-1.0, 1.0), (-0.2, 1.6))   # m, the floor under every object the Kinect can see
PARKED = (0.0, 0.0, 1000.0)               # m, behind every downward camera and every light from above


def make_floor(client: int, half_extents=FLOOR_HALF_EXTENTS) -> int:
    """The floor's collision slab (top at z = 0). What is drawn of it is ``make_floor_visual``; its
    own visual is a millimetre of nothing out of every view (pybullet draws a body without a
    visual shape as its collision shape)."""
    col = p.createCollisionShape(p.GEOM_BOX, halfExtents=list(half_extents), physicsClientId=client)
    vis = p.createVisualShape(p.GEOM_BOX, halfExtents=[0.001] * 3, rgbaColor=[1, 1, 1, 0],
                              visualFramePosition=list(PARKED), physicsClientId=client)
    return p.createMultiBody(0, col, vis, basePosition=[0, 0, -half_extents[2]], physicsClientId=client)


def make_floor_visual(client: int, half_extents=FLOOR_HALF_EXTENTS, rgba=FLOOR_RGBA) -> int:
    """The floor as the renderers see it: a visual-only body, so the Kinect's fast render can move
    it out of a pass without touching the physics (robot/sim/background.py)."""
    vis = p.createVisualShape(p.GEOM_BOX, halfExtents=list(half_extents), rgbaColor=list(rgba),
                              specularColor=[0.05, 0.05, 0.05], physicsClientId=client)
    return _out_of_physics(client, p.createMultiBody(0, -1, vis, basePosition=[0, 0, -half_extents[2]],
                                                     physicsClientId=client))


def make_shadow_floor(client: int, xy=SHADOW_FLOOR_XY) -> int:
    """An invisible (alpha 0) square of the floor's top, parked out of every pass: the fast render
    puts it in place so TinyRenderer's shadow map holds the floor under the objects (it draws
    alpha-0 bodies into the shadow map only) at a fraction of the whole floor's cost."""
    (x0, x1), (y0, y1) = xy
    verts = [[x0, y0, 0.0], [x1, y0, 0.0], [x1, y1, 0.0], [x0, y1, 0.0]]
    vis = p.createVisualShape(p.GEOM_MESH, vertices=verts, indices=[0, 1, 2, 0, 2, 3], normals=[[0, 0, 1]] * 4,
                              uvs=[[0, 0], [1, 0], [1, 1], [0, 1]], rgbaColor=[1, 1, 1, 0], physicsClientId=client)
    return _out_of_physics(client, p.createMultiBody(0, -1, vis, basePosition=list(PARKED), physicsClientId=client))


def _out_of_physics(client: int, uid: int) -> int:
    """Collision group and mask 0: the body is in no broadphase pair. (pybullet gives a
    visual-only body an empty collider; where it overlaps another body, the extra pair alone
    changes the contact order, and an arm's motion drifts by millimetres.)"""
    p.setCollisionFilterGroupMask(uid, -1, 0, 0, physicsClientId=client)
    return uid


class World:
    """Owns one physics client. Pass ``world.client`` to every pybullet call.

    The floor is three bodies: ``floor`` (collision), ``floor_visual`` (what is drawn; the Kinect
    reports its pixels as ``floor``) and ``shadow_floor`` (robot/sim/background.py).

    No module uses pybullet's implicit default client; several worlds can coexist.
    """

    def __init__(self, config: Config, gui: bool | None = None, seed: int | None = None) -> None:
        self.config = config
        self.gui = config.world.gui if gui is None else gui
        self.seed = config.seed if seed is None else seed
        self.rng = np.random.default_rng(self.seed)
        self.client = p.connect(p.GUI if self.gui else p.DIRECT)
        if self.client < 0:
            raise SimulationError("could not start pybullet (is a display available for --gui?)")
        p.resetSimulation(physicsClientId=self.client)
        p.setGravity(0, 0, config.world.gravity, physicsClientId=self.client)
        p.setTimeStep(config.world.time_step, physicsClientId=self.client)
        p.setPhysicsEngineParameter(deterministicOverlappingPairs=1, physicsClientId=self.client)
        self.sim_time = 0.0
        self.floor = make_floor(self.client)                   # collision only
        self.floor_visual = make_floor_visual(self.client)     # what the renderers draw of it
        self.shadow_floor = make_shadow_floor(self.client)

    def step(self, n: int = 1) -> None:
        for _ in range(n):
            p.stepSimulation(physicsClientId=self.client)
        self.sim_time += n * self.config.world.time_step

    def settle(self, bodies: Iterable[int], max_steps: int | None = None, what: str = "the scene") -> int:
        """Step until every body in ``bodies`` is at rest; raise SimulationError past the cap."""
        bodies = list(bodies)
        cap = max_steps if max_steps is not None else self.config.world.settle_max_steps
        still_needed = 10
        still = 0
        for i in range(cap):
            self.step()
            if all(self._at_rest(b) for b in bodies):
                still += 1
                if still >= still_needed:
                    return i + 1
            else:
                still = 0
        moving = [b for b in bodies if not self._at_rest(b)]
        raise SimulationError(f"{what} did not settle within {cap} steps (bodies still moving: {moving}); "
                              "check for interpenetrating objects or raise world.settle_max_steps")

    def _at_rest(self, body: int) -> bool:
        lin, ang = p.getBaseVelocity(body, physicsClientId=self.client)
        thr = self.config.world.settle_speed
        return float(np.linalg.norm(lin)) < thr and float(np.linalg.norm(ang)) < thr * 10

    def close(self) -> None:
        if self.client >= 0 and p.isConnected(self.client):
            p.disconnect(self.client)
        self.client = -1

    def __enter__(self) -> "World":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
