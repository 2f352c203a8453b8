"""The task layer's errors: the task library file.

Subclasses of robot.errors.RobotAssistantError: the CLI prints them as one line and exits with ``exit_code``.
"""
from __future__ import annotations

from robot.errors import RobotAssistantError


class TaskLibraryError(RobotAssistantError):
    """The task library file is corrupt or unwritable."""
