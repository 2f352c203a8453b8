"""The language layer's error: a sentence it cannot parse or a word it does not know.

A subclass of robot.errors.RobotAssistantError: the CLI prints it as one line and exits with ``exit_code``.
"""
from __future__ import annotations

from robot.errors import RobotAssistantError


class LanguageError(RobotAssistantError):
    """A sentence could not be parsed, or uses a word the lexicon does not know.

    ``kind`` is the machine-readable reason (``ground --json``'s ``error.kind``): by default
    "unknown_word" when ``word`` is given, else "not_understood"; raise sites may name another.
    """

    kind: str = "not_understood"

    def __init__(self, message: str, word: str | None = None, kind: str | None = None) -> None:
        super().__init__(message)
        self.word = word
        self.kind = kind or ("unknown_word" if word else type(self).kind)
