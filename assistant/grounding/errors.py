"""The grounding layer's error: nothing in the scene fits a reference, or more than one thing does.

A subclass of robot.errors.RobotAssistantError: the CLI prints it as one line and exits with ``exit_code``.
"""
from __future__ import annotations

from robot.errors import RobotAssistantError


class GroundingError(RobotAssistantError):
    """Nothing in the scene fits a reference (``kind``: "no_match" by default, e.g. "ambiguous")."""

    exit_code = 1
    kind: str = "no_match"

    def __init__(self, message: str = "", kind: str | None = None, word: str | None = None) -> None:
        super().__init__(message)
        self.word = word
        if kind:
            self.kind = kind
