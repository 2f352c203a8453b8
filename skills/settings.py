"""The ``skills`` section of config.yaml: heights, depths and margins of pick-up and put-down.

Assembled into ``Config`` by robot/config.py through the ``robot_assistant.config`` entry point.
"""
from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class SkillsConfig:
    approach_height: float = 0.15
    lift_height: float = 0.15
    max_motion_steps: int = 4000
    transit_height: float = 0.40             # m, TCP height for moves between the park pose and a target
    grasp_depth: float = 0.03                # m, at most this far below the perceived top the pads close
    place_gap: float = 0.03                  # m, free margin around a spot chosen on the ground
    place_drop: float = 0.005                # m, the held object's bottom is this high when released
    spot_search_radius: float = 0.25         # m, how far from the landmark a ground spot may be
