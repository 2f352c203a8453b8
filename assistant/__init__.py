"""robot-assistant: talk to a simulated LWA3 mobile manipulator, or ground sentences in a scene.

    from assistant import Session, ground

    with Session(scene="figure2") as robot:        # a shipped scene's name, or a path to a scene YAML
        print(robot.say("Pick up the cup that is to the right of the leftmost block."))
        print(robot.holding())                      # the scene id it holds now, e.g. "o2"

    for r in ground("figure2", ["the leftmost block", "the purple bowl"], perception="oracle"):
        print(r["instruction"], r["target"], r.get("error"))

Names are imported on first use, so ``import assistant`` stays cheap.
"""
from __future__ import annotations

from typing import Any

__all__ = ["Session", "ground", "load_config", "Config", "RobotAssistantError", "__version__"]


def __getattr__(name: str) -> Any:
    if name in ("Session", "ground"):
        from assistant import api

        return getattr(api, name)
    if name in ("load_config", "Config"):
        from robot import config

        return getattr(config, name)
    if name == "RobotAssistantError":
        from robot.errors import RobotAssistantError

        return RobotAssistantError
    if name == "__version__":
        from assistant.cli import version

        return version()
    raise AttributeError(f"module 'assistant' has no attribute {name!r}")
