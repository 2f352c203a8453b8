"""The one exceptions module: every user-caused failure is a RobotAssistantError.

The CLI prints ``str(error)`` without a traceback and exits with ``error.exit_code``.
Messages name the file, key or word at fault and say how to fix it.
"""
from __future__ import annotations


class RobotAssistantError(Exception):
    """Base class; ``exit_code`` is what the CLI returns (2 = bad input)."""

    exit_code = 2


class ConfigError(RobotAssistantError):
    """config.yaml has an unknown key or a bad value."""


class SceneError(RobotAssistantError):
    """A scene file breaks the scene contract (unknown key or label, overlap, outside workspace)."""


class CatalogueError(RobotAssistantError):
    """An object name, color, shape or material is not in the catalogue."""


class SimulationError(RobotAssistantError):
    """The simulator did not settle or behaved unexpectedly within its step cap."""

    exit_code = 1


class UnreachableError(RobotAssistantError):
    """A pose the arm cannot reach (reported, never executed)."""

    exit_code = 1


class PerceptionError(RobotAssistantError):
    """An RGB-D frame could not be read or segmented (e.g. no support plane found)."""


class ModelError(RobotAssistantError):
    """A trained model is missing, stale or unreadable."""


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


class GroundingError(RobotAssistantError):
    """Nothing in the scene fits a reference (``kind``: "no_match" by default, e.g. "ambiguous")."""

    exit_code = 1
    kind: str = "no_match"

    def __init__(self, message: str = "", kind: str | None = None, word: str | None = None) -> None:
        super().__init__(message)
        self.word = word
        if kind:
            self.kind = kind


class SkillError(RobotAssistantError):
    """A skill's precondition failed (empty hand, full hand, unreachable target)."""

    exit_code = 1


class TaskLibraryError(RobotAssistantError):
    """The task library file is corrupt or unwritable."""


class DialogScriptError(RobotAssistantError):
    """A dialog script breaks the dialog-script contract."""


class SpeechError(RobotAssistantError):
    """A speech back end is unavailable or an audio file cannot be read."""


class EngineError(RobotAssistantError):
    """The job engine (Dask distributed) cannot start, reach its scheduler or find workers."""

    exit_code = 1


class BodyError(RobotAssistantError):
    """The robot's body (robot.body: arm, gripper, camera) cannot do what was asked."""

    exit_code = 1


class RecordingError(BodyError):
    """A body recording (robot/replay, docs/ROBOTS.md) is missing, malformed or of another version."""

    exit_code = 2


class BodyCannotMoveError(BodyError):
    """A motion was commanded on a body that cannot move (a replay of a recording)."""
