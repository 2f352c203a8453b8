"""The Python API (``from assistant import Session, ground``): thin wrappers over what the CLI runs.

``Session`` is assistant.dialog.session.Session with the config optional (the one the CLI would
read) and scenes given by path or by a shipped scene's name; ``say`` returns the reply text.
``ground`` is `robot-assistant ground --json` as a function: one record per instruction.
"""
from __future__ import annotations

from pathlib import Path

from assistant.dialog.session import Session as _DialogSession
from robot.config import Config, load_config
from robot.paths import scene_file


def _config(config: Config | str | Path | None) -> Config:
    return config if isinstance(config, Config) else load_config(config)


class Session(_DialogSession):
    """A conversation with the simulated robot (world, arm, Kinect, perception, dialog, task library).

    ``Session(scene="figure2")``; ``config`` is a Config or a config file (default: as the CLI);
    ``tasks`` the task-library file (default: ``tasks.library`` in the user data directory).
    Close it (or use ``with``) to free the simulator.
    """

    def __init__(self, scene: str | Path | None = None, *, config: Config | str | Path | None = None,
                 tasks: str | Path | None = None, gui: bool = False) -> None:
        super().__init__(_config(config), scene=scene, tasks_path=tasks, gui=gui)

    def load_scene(self, path: str | Path) -> None:
        """Build a fresh scene (a path, or a shipped scene's name); learned tasks are kept."""
        super().load_scene(scene_file(path))

    def say(self, text: str) -> str:
        """The robot's reply to one utterance (it acts first when the utterance is a command)."""
        return self.handle(text).reply


def ground(scene: str | Path, instructions: list[str] | str, perception: str = "full",
           config: Config | str | Path | None = None) -> list[dict]:
    """The ``ground --json`` record of each instruction (``target`` None and ``error`` set when refused)."""
    from assistant.commands.ground import ground_batch

    items = [instructions] if isinstance(instructions, str) else list(instructions)
    return [record for record, _ in ground_batch(str(scene_file(scene)), items, _config(config), perception)]
