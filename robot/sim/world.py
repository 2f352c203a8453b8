"""A pybullet world on an explicit client id: headless by default, deterministic per seed."""
from __future__ import annotations

from typing import Iterable

import numpy as np
import pybullet as p

from robot.config import Config
from robot.errors import SimulationError

FLOOR_HALF_EXTENTS = (3.0, 3.0, 0.01)     # m, a slab whose top is z = 0
FLOOR_RGBA = (0.62, 0.60, 0.56, 1.0)


def make_floor(client: int, half_extents=FLOOR_HALF_EXTENTS, rgba=FLOOR_RGBA) -> int:
    """The floor slab (top at z = 0) on ``client``; also what robot.sim.background renders on its own."""
    col = p.createCollisionShape(p.GEOM_BOX, halfExtents=list(half_extents), physicsClientId=client)
    vis = p.createVisualShape(p.GEOM_BOX, halfExtents=list(half_extents), rgbaColor=list(rgba),
                              specularColor=[0.05, 0.05, 0.05], physicsClientId=client)
    return p.createMultiBody(0, col, vis, basePosition=[0, 0, -half_extents[2]], physicsClientId=client)


class World:
    """Owns one physics client. Pass ``world.client`` to every pybullet call.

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
        self.floor = make_floor(self.client)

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
