"""Task programming by dialog: teaching episodes, goal-state inference, the task library, replay.

Public API (the dialog manager calls these; nothing here imports ``assistant``):
``facts_from_percept``, ``TeachingEpisode``, ``ObjectFilter``, ``TaskDefinition``, ``describe``,
``TaskLibrary``, ``plan``, ``execute``, and ``verify`` from ``tasks.verify`` (a package attribute of that
name is the submodule). Names are imported on first use (PEP 562), so importing ``tasks.settings``
(the config section, read by every ``load_config``) stays cheap.
"""
from __future__ import annotations

import importlib
from typing import Any

_WHERE = {"ContainerRef": "definition", "MappingEntry": "definition", "ObjectFilter": "definition",
          "TaskDefinition": "definition", "TaughtStep": "episode", "TeachingEpisode": "episode",
          "Location": "facts", "ObjectFacts": "facts", "Relation": "facts", "WorldFacts": "facts",
          "facts_from_percept": "facts", "object_key": "facts", "GOAL_KINDS": "goals", "GoalCheck": "goals",
          "Inference": "goals", "describe": "goals", "TaskLibrary": "library", "Move": "planner", "Plan": "planner",
          "plan": "planner", "ReplayResult": "replay", "StepOutcome": "replay", "execute": "replay"}

__all__ = sorted(_WHERE)


def __getattr__(name: str) -> Any:
    if name in _WHERE:
        return getattr(importlib.import_module(f"tasks.{_WHERE[name]}"), name)
    raise AttributeError(f"module 'tasks' has no attribute {name!r}")
