"""Rendered frames for perception's training and timing: catalogue objects in a simulator world,
captured by the simulated Kinect."""
from __future__ import annotations

import dataclasses

import numpy as np
import pybullet as p

from robot.config import Config
from robot.sim.kinect import Kinect
from robot.sim.objects import spawn_object
from robot.sim.world import World


class FrameRenderer:
    """One simulator world reused across frames: spawn specs (perception.training.ObjectSpec), capture, remove."""

    def __init__(self, config: Config) -> None:
        self.config = config
        self.world = World(config)

    def render(self, specs: list, cam, rng: np.random.Generator):
        uids = {}
        for s in specs:
            uid = spawn_object(self.world, s.name, s.color, s.material, s.shape, s.size, (s.x, s.y, s.z), s.yaw)
            uids[uid] = s
        # A new camera and light every view: nothing for the fast render to reuse, so one pass
        # (the same pixels, robot/sim/background.py).
        frame = Kinect(self.world, dataclasses.replace(cam, render="full")).capture(rng)
        for uid in uids:
            p.removeBody(uid, physicsClientId=self.world.client)
        glass = getattr(self.world, "glass_bodies", None)
        if glass:
            glass.difference_update(uids)
        return frame, uids

    def close(self) -> None:
        self.world.close()


def render_random_frames(config: Config, n_frames: int, n_objects: int = 10, seed: int = 0) -> list:
    """Frames of random scenes (robot.scene_gen) captured by the robot's Kinect."""
    from robot.scene_gen import random_scene
    from robot.sim.scene import build_scene

    frames = []
    with World(config, seed=seed) as world:
        cam = Kinect(world)
        for i in range(n_frames):
            build_scene(world, random_scene(n_objects, seed + i))
            frames.append(cam.capture(np.random.default_rng([seed, i])))
    return frames
