"""The ``grounding`` section of config.yaml: solver and the thresholds of ambiguity and no-match.

Assembled into ``Config`` by robot/config.py through the ``robot_assistant.config`` entry point.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Literal


@dataclass(frozen=True)
class GroundingConfig:
    solver: Literal["exhaustive", "factorized"] = "factorized"
    ambiguity_ratio: float = 0.6         # runner-up / best above this: ambiguous
    min_probability: float = 1e-6        # best joint belief below this: nothing fits
    min_cue_probability: float = 0.1     # a name/colour word no object matches above this: nothing fits
    min_cue_weak: float = 0.01           # the same for shape/material words (weaker classifiers)
    posterior: Literal["marginal", "max_marginal"] = "marginal"   # target posterior reported
