"""Skills: PickUp(src) and PutDown(dest), the paper's two primitives, and where a put may go (DESTINATIONS).

Names are imported on first use (PEP 562), so importing ``skills.settings`` (the config section,
read by every ``load_config``) does not load pybullet, the arm and IK.
"""
from __future__ import annotations

import importlib
from typing import Any

_WHERE = {"Skill": "base", "SkillContext": "base", "SkillResult": "base", "Status": "base", "PickUp": "pick", "PutDown": "place", "OnObject": "place",
          "InContainer": "place", "OnGround": "place", "AtSpot": "place", "Spot": "place", "DESTINATIONS": "place",
          "FaultPlan": "faults", "preflight_move": "preflight"}

__all__ = list(_WHERE)


def __getattr__(name: str) -> Any:
    if name in _WHERE:
        return getattr(importlib.import_module(f"skills.{_WHERE[name]}"), name)
    raise AttributeError(f"module 'skills' has no attribute {name!r}")
