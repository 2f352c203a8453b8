"""The base of every user-caused failure, RobotAssistantError, and the robot layer's own errors.

The CLI prints ``str(error)`` of any RobotAssistantError without a traceback and exits with
``error.exit_code``. Messages name the file, key or word at fault and say how to fix it.
Each layer defines its errors next to the code that raises them (perception/errors.py,
tasks/errors.py, assistant/{language,grounding,dialog,speech}/errors.py, bench/errors.py);
this module holds only the base and what robot/ raises (config, scene, catalogue, simulation,
reach, job engine), so the bottom layer does not know the layers above it.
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
