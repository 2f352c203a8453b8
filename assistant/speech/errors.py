"""The speech layer's error: a back end that is unavailable, audio or a speech profile that cannot be read.

A subclass of robot.errors.RobotAssistantError: the CLI prints it as one line and exits with ``exit_code``.
"""
from __future__ import annotations

from robot.errors import RobotAssistantError


class SpeechError(RobotAssistantError):
    """A speech back end is unavailable or an audio file cannot be read."""
