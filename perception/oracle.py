"""Oracle perception: a Percept built from the simulator's true state, not from pixels.

**This reads the simulator** (true poses, dimensions and catalogue labels via
``robot.sim.truth.true_state``). It exists only to isolate language and grounding from perception
errors (``robot-assistant ground --perception oracle``, the benchmark's oracle rows); the
robot's own perception (perception.pipeline) never uses it.

Per object: centroid = centre of its axis-aligned bounding box in x, y (z: halfway between its
bottom and its top = bottom + catalogue height, since the simulator's AABB of a mesh body can be
loose or cover only the base part), height = top above the support surface (the state's
``surface_z``, else the lowest object bottom), width = largest horizontal extent, volume =
product of its extents; labels are one-hot smoothed, ``p(true) = 0.98`` and the rest shared by the other
catalogue labels of that kind, so Eq. 3 products never hit exact zeros.
"""
from __future__ import annotations

from typing import Mapping

import numpy as np

from perception.records import ATTRIBUTE_KINDS, PerceivedObject, Percept

TRUE_PROBABILITY = 0.98


def catalogue_labels() -> dict[str, tuple[str, ...]]:
    """All labels of each attribute kind (the object catalogue, paper Table 3)."""
    from robot.catalogue import NAMES
    from robot.materials import COLORS, MATERIALS, SHAPES

    return {"name": tuple(NAMES), "color": tuple(COLORS), "shape": tuple(SHAPES), "material": tuple(MATERIALS)}


def smoothed(true_label: str, labels: tuple[str, ...], p: float = TRUE_PROBABILITY) -> dict[str, float]:
    """``{true: p, every other label: (1 - p) / (K - 1)}``."""
    others = [label for label in labels if label != true_label]
    rest = (1.0 - p) / len(others) if others else 0.0
    out = {label: rest for label in others}
    out[true_label] = p if others else 1.0
    return out


def oracle_from_states(states: Mapping[str, object], p: float = TRUE_PROBABILITY) -> Percept:
    """Percept of true object states (robot.state.ObjectState records), in id order."""
    labels = catalogue_labels()
    items = sorted(states.items())
    lowest = min((float(np.asarray(s.aabb_min)[2]) for _, s in items), default=0.0)
    objects = []
    for segment, (sid, s) in enumerate(items):
        lo, hi = np.asarray(s.aabb_min, float), np.asarray(s.aabb_max, float)
        size = np.asarray(s.size, float)
        top_z = float(lo[2] + size[2])          # upright objects: bottom + catalogue height
        centre = np.array([(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + top_z) / 2])
        objects.append(PerceivedObject(
            segment=segment, centroid=centre, height=float(top_z - getattr(s, "surface_z", lowest)),
            width=float(max(size[0], size[1])), volume=float(np.prod(size)),
            points=np.zeros((0, 3)), colors=np.zeros((0, 3), np.uint8),
            top=np.array([centre[0], centre[1], top_z]),
            labels={k: smoothed(str(getattr(s, k)), labels[k], p) for k in ATTRIBUTE_KINDS},
            id=str(sid)))
    return Percept(objects=objects, timing_ms={"capture": 0.0, "segmentation": 0.0, "attributes": 0.0})


def oracle_percept(truth, exclude: str | None = None) -> Percept:
    """The oracle Percept read from a ``robot.body.WorldTruth`` (the simulator's ``SimTruth``),
    without the object ``exclude`` (the one in the hand); see the module doc."""
    percept = oracle_from_states(truth.true_state())
    if exclude is not None:
        percept.objects = [o for o in percept.objects if o.id != exclude]
    return percept
