"""Size classes: "small" / "large" from perceived extents, so a sort can group by size.

The classifiers give no size, but every perceived object has its footprint's long side
(``ObjectFacts.width``, from the points, rotation-free). Size is relative: a 5 cm block is large
beside 3 cm ones and small beside 6.5 cm ones. So, per name (blocks are compared with blocks),
the non-container objects of a frame are split at the widest ratio between neighbouring widths;
a split counts only when the larger side is at least ``SPLIT_RATIO`` times the smaller, else
every object of that name is "medium" (nothing to split on). The class goes into the object's
labels and distributions under the kind ``size`` like a classifier's label, so the task layer's
memory (``tasks.memory``: a block read in a box keeps the size it had when picked) and tracking
(``tasks.tracking``) treat it like colour or shape.

The width is the camera's view of the top: it holds for a block in a box or on a tower (their
sides may be hidden, their tops are not); two same-coloured blocks side by side are one wider
segment, which the memory of the put corrects.
"""
from __future__ import annotations

import math
from dataclasses import replace
from typing import Any

SIZE_KIND = "size"
SIZE_LABELS = ("small", "large")
NO_SPLIT = "medium"
SPLIT_RATIO = 1.25        # the larger class is at least 25 % wider than the smaller
SOFTNESS = 0.06           # log-width scale of the class probabilities about the split


def split_width(widths: list[float], ratio: float = SPLIT_RATIO) -> float | None:
    """The width between the two size classes (geometric mean across the widest gap), or None
    when no neighbouring widths differ by ``ratio`` (they are all about one size)."""
    ws = sorted(w for w in widths if w > 0)
    if len(ws) < 2:
        return None
    gaps = [(b / a, a, b) for a, b in zip(ws, ws[1:])]
    best, a, b = max(gaps)
    return math.sqrt(a * b) if best >= ratio else None


def size_distribution(width: float, split: float | None) -> dict[str, float]:
    """p(small), p(large) of an object ``width`` wide given the class boundary ``split``."""
    if split is None or width <= 0:
        return {NO_SPLIT: 1.0}
    z = math.log(width / split) / SOFTNESS
    large = 1.0 / (1.0 + math.exp(-max(-50.0, min(50.0, z))))
    return {"small": 1.0 - large, "large": large}


def with_sizes(objects: dict[str, Any]) -> dict[str, Any]:
    """``objects`` (``tasks.facts.ObjectFacts`` by key) with a ``size`` label on every non-container
    object (classes per name)."""
    by_name: dict[str | None, list[str]] = {}
    for k, o in objects.items():
        if not o.container:
            by_name.setdefault(o.labels.get("name"), []).append(k)
    out = dict(objects)
    for keys in by_name.values():
        split = split_width([objects[k].width for k in keys])
        for k in keys:
            o = objects[k]
            dist = size_distribution(o.width, split)
            label = max(dist, key=lambda v: (dist[v], v))
            out[k] = replace(o, labels={**o.labels, SIZE_KIND: label},
                             confidence={**o.confidence, SIZE_KIND: dist[label]},
                             probs={**o.probs, SIZE_KIND: dist})
    return out


def width_range(objects: list[Any]) -> str:
    """'4.9-5.2 cm wide' (for a refusal that says why there is nothing to split on)."""
    ws = sorted(o.width for o in objects)
    if not ws:
        return ""
    lo, hi = 100 * ws[0], 100 * ws[-1]
    return f"{lo:.1f} cm wide" if abs(hi - lo) < 0.05 else f"{lo:.1f}-{hi:.1f} cm wide"
