"""The task layer's errors: the task library file, composing tasks of tasks.

Subclasses of robot.errors.RobotAssistantError: the CLI prints them as one line and exits with ``exit_code``.
"""
from __future__ import annotations

from robot.errors import RobotAssistantError


class TaskLibraryError(RobotAssistantError):
    """The task library file is corrupt or unwritable."""


class TaskCompositionError(RobotAssistantError):
    """A task made of tasks cannot be defined as said (an unknown step, a step that contains the task)."""
