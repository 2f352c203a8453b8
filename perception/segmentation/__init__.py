"""Support-plane segmentation (paper §4.1): one registry entry per mode.

``segment(frame, config, rng)`` runs the mode named by ``perception.segmentation.mode``; every
mode returns a SegmentationResult from the frame's RGB-D pixels only.
"""
from __future__ import annotations

from typing import Callable

import numpy as np

from perception.segmentation.common import Segment, SegmentationResult
from perception.segmentation.edges import segment_edges
from perception.segmentation.fast import segment_fast
from perception.segmentation.paper import segment_paper
from perception.settings import SegmentationConfig
from robot.errors import ConfigError

Segmenter = Callable[[np.ndarray, np.ndarray, object, SegmentationConfig, np.random.Generator],
                     SegmentationResult]

SEGMENTERS: dict[str, Segmenter] = {"paper": segment_paper, "fast": segment_fast, "edges": segment_edges}


def segment(frame, cfg: SegmentationConfig, rng: np.random.Generator, mode: str | None = None) -> SegmentationResult:
    """Segment one frame (anything with ``rgb``, ``depth``, ``intrinsics``)."""
    name = mode or cfg.mode
    if name not in SEGMENTERS:
        raise ConfigError(f"perception.segmentation.mode '{name}' is unknown; use one of {', '.join(SEGMENTERS)}")
    return SEGMENTERS[name](frame.rgb, frame.depth, frame.intrinsics, cfg, rng)


__all__ = ["SEGMENTERS", "Segment", "SegmentationResult", "segment"]
