"""Shared fixtures: the repository config and a headless world closed after each test."""
from __future__ import annotations

import pytest

from robot.config import Config, load_config


@pytest.fixture(scope="session")
def config() -> Config:
    return load_config()


@pytest.fixture
def world(config):
    from robot.world import World

    w = World(config)
    yield w
    w.close()
