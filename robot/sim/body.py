"""Factories of the simulator body: a fresh world with a scene built, the arm parked, the Kinect.

``sim_body`` is what the dialog session, the tasks' sim level and the soak use to get a
``robot.body.Body`` (with its ``SimTruth``) without touching the engine themselves.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

from robot.body import Body
from robot.config import Config
from robot.scene import SceneSpec
from robot.sim.arm import Arm
from robot.sim.kinect import Kinect
from robot.sim.scene import build_scene
from robot.sim.truth import SimTruth
from robot.sim.world import World


def sim_body(config: Config, spec: SceneSpec, gui: bool = False, seed: int | None = None,
             on_step: Callable[[], None] | None = None) -> Body:
    """A new world on its own client with ``spec`` built and settled, the arm homed, the camera
    mounted (in that order: the world's random stream is the same as before the interface)."""
    world = World(config, gui=gui, seed=seed)
    try:
        arm = Arm(world, config)
        arm.on_step = on_step
        build_scene(world, spec)
        arm.home()
        kinect = Kinect(world, config.camera)
    except BaseException:
        world.close()
        raise
    return Body(workcell=world, arm=arm, camera=kinect, truth=SimTruth(world), closer=world.close)


@dataclass
class SimBodyFactory:
    """``robot.body.BodyFactory`` for the simulator: one fresh world per scene."""

    config: Config
    gui: bool = False
    seed: int | None = None

    def __call__(self, spec: SceneSpec, on_step: Callable[[], None] | None = None) -> Body:
        return sim_body(self.config, spec, gui=self.gui, seed=self.seed, on_step=on_step)
