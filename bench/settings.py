"""The ``bench`` section of config.yaml: RBT-SCENE-sim / NL-INST-sim seed, data and truth margins.

Assembled into ``Config`` by robot/config.py through the ``robot_assistant.config`` entry point.
"""
from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class BenchConfig:
    seed: int = 2016                     # RBT-SCENE-sim scenes and NL-INST writers
    data_dir: str = "bench/data"
    group_margin: float = 0.05           # m a superlative's winner must lead every other object by
    pair_slack: float = 0.02             # m "leftmost and foremost": nobody further out than this
    size_ratio: float = 1.4              # "biggest"/"tallest": at least this times every other one
    size_margin: float = 0.02            # m, and at least this much taller/wider
    binary_margin: float = 0.04          # m "left of": at least this far in that direction
    cone_ratio: float = 0.8              # lateral offset <= ratio x offset along the direction
    nearest_gap: float = 0.05            # m the nearest object in that direction leads the next one by
    quick_scenes: int = 10               # `bench --quick`: scenes (2 per subset)
    quick_writers: int = 3               # `bench --quick`: writers per scene
    workers: int = 0                     # processes for `bench` (0: one per core)
