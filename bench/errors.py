"""The benchmark's error: its stored data, a corpus entry or a command-line option is wrong.

A subclass of robot.errors.RobotAssistantError: the CLI prints it as one line and exits with ``exit_code``.
"""
from __future__ import annotations

from robot.errors import RobotAssistantError


class BenchError(RobotAssistantError):
    """Benchmark data missing or malformed, or bench options that do not go together."""
