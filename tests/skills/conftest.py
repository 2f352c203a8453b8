"""Fixtures for skill tests: an Arm in the test world and a SkillContext."""
from __future__ import annotations

import pytest

from robot.arm import Arm
from skills import SkillContext


@pytest.fixture
def arm(world, config):
    a = Arm(world, config)
    yield a
    a.close()


@pytest.fixture
def context(world, arm, config):
    return SkillContext(world=world, arm=arm, config=config)
