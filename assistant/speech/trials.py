"""The spoken-command test set and its scoring records: what a command means, what was heard.

The bottom of the speech evaluation's line: tuneset (the tuning and adaptation sentences, disjoint
from this set) -> enrol (synthetic voices' profiles) -> report (docs/SPEECH.md) -> evaluate (decodes
and scores), each importing only the ones before it.
"""
from __future__ import annotations

import statistics
from dataclasses import dataclass, field
from pathlib import Path

import yaml

from assistant.language.errors import LanguageError
from assistant.speech.base import Hypothesis
from assistant.speech.synth import Voice

COMMANDS = Path(__file__).resolve().parents[2] / "tests" / "assistant" / "speech" / "commands.yaml"


@dataclass(frozen=True)
class CommandSet:
    """The spoken-command test set: in-grammar commands and out-of-grammar utterances."""

    commands: tuple[str, ...]
    out_of_grammar: tuple[str, ...]


def load_commands(path: Path = COMMANDS) -> CommandSet:
    data = yaml.safe_load(path.read_text(encoding="utf-8"))
    return CommandSet(tuple(str(c) for c in data["commands"]), tuple(str(c) for c in data.get("out_of_grammar", [])))


def frame(text: str) -> str | None:
    """The action frame summary of a text, None when it does not parse."""
    from assistant.language.parser import parse  # noqa: PLC0415

    try:
        command = parse(text)
    except LanguageError:
        return None
    return None if command.kind == "unknown" else command.summary()


@dataclass
class Trial:
    typed: str
    heard: Hypothesis
    expected: str | None
    got: str | None

    @property
    def correct(self) -> bool:
        return self.expected is not None and self.got == self.expected and not self.heard.needs_confirmation

    @property
    def executed_wrongly(self) -> bool:
        """Would run a different action without asking: the worst outcome."""
        return not self.correct and self.got is not None and not self.heard.needs_confirmation


@dataclass
class VoiceResult:
    voice: Voice
    trials: list[Trial] = field(default_factory=list)
    rejected: list[Trial] = field(default_factory=list)      # out-of-grammar trials

    @property
    def accuracy(self) -> float:
        return sum(t.correct for t in self.trials) / max(1, len(self.trials))

    @property
    def wrong_executions(self) -> int:
        return sum(t.executed_wrongly for t in self.trials)

    @property
    def median_ms(self) -> float:
        return statistics.median(t.heard.decode_ms for t in self.trials) if self.trials else 0.0

    @property
    def oog_rejected(self) -> int:
        return sum(t.heard.silent or t.heard.needs_confirmation for t in self.rejected)
