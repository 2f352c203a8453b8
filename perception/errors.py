"""Perception's errors: a frame that cannot be read or segmented, attribute models that cannot be used.

Subclasses of robot.errors.RobotAssistantError: the CLI prints them as one line and exits with ``exit_code``.
"""
from __future__ import annotations

from robot.errors import RobotAssistantError


class PerceptionError(RobotAssistantError):
    """An RGB-D frame could not be read or segmented (e.g. no support plane found)."""


class ModelError(RobotAssistantError):
    """A trained model is missing, stale or unreadable."""
