"""A question the robot asked back ("which cup?"), waiting for the user's answer.

The dialog manager holds at most one; the conversation front (conversation.py) sets one too, so
the record lives here, below both, rather than in manager.py.
"""
from __future__ import annotations

from dataclasses import dataclass, field

from assistant.language.command import Command
from perception.records import PerceivedObject, Percept


@dataclass
class Pending:
    """A question we asked: which candidate did the user mean, for which role of which command."""

    command: Command
    role: str                                   # "target" | "landmark"
    candidates: list[PerceivedObject]
    percept: Percept
    chosen: dict[str, list[PerceivedObject]] = field(default_factory=dict)
    names: list[str] = field(default_factory=list)   # the words for each candidate, when not the command's
