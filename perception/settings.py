"""The ``perception`` section of config.yaml: segmentation, relations and attribute models.

Declared here, next to the code that reads it; robot/config.py assembles it into ``Config``
through the ``robot_assistant.config`` entry point in pyproject.toml.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal


@dataclass(frozen=True)
class SegmentationConfig:
    mode: Literal["paper", "fast", "edges"] = "edges"
    voxel_size: float = 0.003
    cluster_tolerance: float = 0.05
    normal_radius: float = 0.02
    plane_distance: float = 0.006
    min_cluster_points: int = 30
    max_range: float = 2.5
    gravity_angle_deg: float = 15.0      # normals within this of up count as support candidates
    max_object_height: float = 0.6       # m above the plane; taller clusters are not objects
    edge_jump: float = 0.02              # m, fast mode: neighbour pixels farther apart are not joined
    split_color_delta: float = 20.0      # colour distance (a*, b*, 0.3 L*) that splits a cluster
    split_contents: bool = True          # split objects standing in an open container off by geometry
    edge_base: float = 0.004             # m, edges mode: a depth step this big plus edge_noise·z² cuts
    edge_noise: float = 0.008            # 1/m, edges mode: grows the step with range (disparity steps)
    edge_color: float = 12.0             # edges mode: a colour-code step this big between pixels cuts
    support: Literal["dominant", "highest"] = "highest"   # fast/edges: the plane most points lie on
    #                                        (paper) or the highest large one (a table over the floor)


@dataclass(frozen=True)
class RelationsConfig:
    mode: Literal["paper", "improved"] = "improved"
    delta_x: float = 0.02
    delta_y: float = 0.02
    delta_height: float = 0.01
    delta_width: float = 0.01
    delta_volume: float = 0.00002
    cone_deg: float = 42.0               # improved: half-angle of the direction cone of left/right/front/behind
    cone_width_deg: float = 5.0          # improved: softness of the cone edge (sigmoid scale)
    distance_scale: float = 0.15         # improved: m, nearer landmarks preferred as exp(-d / scale)
    size_ratio: float = 1.2              # improved: sizes within this ratio are (soft) ties for superlatives


ClassifierType = Literal["logistic", "mlp"]


@dataclass(frozen=True)
class ClassifierChoice:
    """The model of each attribute kind: the paper's L2 logistic regression, or a small MLP with
    temperature-scaled probabilities (perception/mlp.py), where it measured better on held-out views."""

    name: ClassifierType = "logistic"
    color: ClassifierType = "logistic"
    shape: ClassifierType = "logistic"
    material: ClassifierType = "mlp"


@dataclass(frozen=True)
class AttributesConfig:
    regularization_c: float = 1.0
    classifier: ClassifierChoice = field(default_factory=ClassifierChoice)
    mlp_hidden: int = 128                # units of the MLP's hidden layer
    mlp_alpha: float = 1.0               # the MLP's L2 penalty
    train_views: int = 360               # rendered training frames (full train)
    quick_views: int = 40                # rendered frames for `train --quick`
    cache_dir: str = ".cache/models"
    default_models: Literal["full", "quick"] = "full"   # what Perceiver(config) loads (tests: quick)
    split_towers: bool = True            # cut a segment too tall for the kind it reads as (perception/towers.py)


@dataclass(frozen=True)
class PerceptionConfig:
    segmentation: SegmentationConfig = field(default_factory=SegmentationConfig)
    relations: RelationsConfig = field(default_factory=RelationsConfig)
    attributes: AttributesConfig = field(default_factory=AttributesConfig)
