"""Shared fixtures: the repository config, a headless world closed after each test, and a
segmentation-render pixel counter for "is it in the camera's view" checks."""
from __future__ import annotations

import os
from pathlib import Path

import pytest

from robot.config import Config, load_config

# Hermetic and stable: the tests keep their state in the repository (config.yaml, .cache/models with
# the trained classifiers, tasks.yaml), never in the user's directories (robot/paths.py).
os.environ["ROBOT_ASSISTANT_HOME"] = str(Path(__file__).resolve().parent.parent)


@pytest.fixture(scope="session")
def config() -> Config:
    return load_config()


@pytest.fixture
def world(config):
    from robot.world import World

    w = World(config)
    yield w
    w.close()


def _camera_pixels(world, config: Config, uid: int, w: int = 160, h: int = 120) -> int:
    """Pixels of body ``uid`` in a segmentation render from the configured Kinect pose."""
    import math

    import numpy as np
    import pybullet as p

    cam = config.camera
    view = p.computeViewMatrix(cam.mount_xyz, cam.look_at, [0, 0, 1], physicsClientId=world.client)
    fov = math.degrees(2 * math.atan(cam.height / 2 / cam.fy))
    proj = p.computeProjectionMatrixFOV(fov, cam.width / cam.height, 0.2, 8.0, physicsClientId=world.client)
    _, _, _, _, seg = p.getCameraImage(w, h, view, proj, renderer=p.ER_TINY_RENDERER, physicsClientId=world.client)
    seg = np.asarray(seg).reshape(h, w)
    return int(np.sum((seg >= 0) & ((seg & ((1 << 24) - 1)) == uid)))


@pytest.fixture(scope="session")
def camera_pixels():
    """``camera_pixels(world, config, uid)``: how many pixels of ``uid`` the Kinect sees."""
    return _camera_pixels

