"""Records perception produces and grounding, skills and tasks consume."""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

ATTRIBUTE_KINDS = ("name", "color", "shape", "material")


@dataclass
class PerceivedObject:
    """One segmented object of interest, in the world frame (metres).

    ``labels[kind][label]`` is p(label | object) for each attribute kind; ``id`` is the true
    scene object covering most of the segment's pixels (scoring only; None on real frames).
    """

    segment: int
    centroid: np.ndarray                      # (3,) world frame
    height: float                             # top above the support plane
    width: float                              # largest horizontal extent
    volume: float                             # voxel count x voxel volume, m^3
    points: np.ndarray = field(repr=False)    # (P, 3) world frame
    colors: np.ndarray = field(repr=False)    # (P, 3) uint8
    bbox: tuple[int, int, int, int] = (0, 0, 0, 0)   # image x0, y0, x1, y1 (exclusive)
    pixel_mask: np.ndarray | None = field(default=None, repr=False)  # (H, W) bool
    top: np.ndarray | None = None             # (3,) highest graspable point (top centre)
    labels: dict[str, dict[str, float]] = field(default_factory=dict)
    id: str | None = None


@dataclass
class Percept:
    """What the robot sees in one frame: objects plus per-stage timings in milliseconds."""

    objects: list[PerceivedObject]
    timing_ms: dict[str, float] = field(default_factory=dict)
    plane: np.ndarray | None = None           # (4,) a, b, c, d of the support plane (world)

    def by_id(self, scene_id: str) -> PerceivedObject | None:
        return next((o for o in self.objects if o.id == scene_id), None)
