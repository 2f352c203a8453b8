"""The ``tasks`` section of config.yaml: the task library file and the teaching / replay tolerances.

Assembled into ``Config`` by robot/config.py through the ``robot_assistant.config`` entry point.
"""
from __future__ import annotations

from dataclasses import dataclass, field


@dataclass(frozen=True)
class TasksConfig:
    library: str = "tasks.yaml"
    in_margin: float = 0.01              # m a centroid may stick out of a container footprint
    on_tolerance: float = 0.02           # m slack on heights for in / on relations
    on_overlap: float = 0.5              # xy centroid distance / larger width below which a rests on b
    min_explained: float = 0.75          # share of taught objects a grouping rule must explain
    preference: list[str] = field(default_factory=lambda: ["color", "shape", "material", "name"])
    size_step: float = 0.1               # relative size change per level for a stack order rule
    keep_within: float = 0.08            # m: a container re-found in a new frame by position
    max_replans: int = 3                 # failed or unconfirmed moves tolerated during replay
    member_probability: float = 0.25     # an object is one of "the blocks" if p(block) >= this (or top label)
    group_probability: float = 0.02      # a sort may read an object's value as any label it gives >= this
    merge_probability: float = 0.15      # a value only one object has joins another it gives >= this
    merge_overlap: float = 0.9           # value groups whose mean distributions (on the two values) overlap this much are one
    track_within: float = 0.015          # m: an object still standing here in the next frame averages its labels (0: off)
