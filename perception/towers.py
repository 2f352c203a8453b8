"""Towers of one colour, split where the catalogue says no single object could be that size.

Two same-coloured blocks stacked are one segment (the colour split has nothing to go on) and the
classifiers, which never saw a 10 cm block, call it an orange or a bag. But the robot knows the
sizes its object kinds come in (``robot.catalogue``): when a segment is taller than any object
of the kind it is read as could be, ``split_towers`` tries cutting it at each height in turn
and keeps the cut whose lower and upper parts both read confidently as one kind of plausible size,
more confidently when the whole already read as that kind (the upper part is measured from its
own bottom, like any object resting on another).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np

from perception.cloud import transform
from perception.objects import FrameGeometry, SegmentView, measure
from perception.records import PerceivedObject
from perception.segmentation.common import Segment

HEIGHT_SLACK = 1.08      # measured height may exceed the kind's tallest catalogue size by this factor
LONG_SLACK = 0.7         # ... and its footprint's long side may fall this far below the kind's smallest
MIN_PART = 0.025         # m: the lowest object a cut may leave below or above it
CUT_STEP = 0.005         # m between tried cut heights
MIN_P = 0.6              # both parts read as that kind at least this surely ...
MIN_P_SAME = 0.9         # ... or this, when the whole already reads as that kind (a jar misread as a tall block)
MAX_WIDTH = 0.09         # m: wider segments are not towers of small objects
Labeller = Callable[[list[SegmentView]], list[dict[str, dict[str, float]]]]


def plausible(view: SegmentView, name: str, low: bool = False) -> bool:
    """Could a ``name`` in some catalogue shape be as tall as ``view`` (measured from its own
    bottom) and have a footprint as short (and, with ``low``, be as low)?"""
    from robot.catalogue import NAMES

    return any((not low or s.min_size[2] / HEIGHT_SLACK <= view.height) and view.height <= HEIGHT_SLACK * s.max_size[2]
               and view.footprint[0] >= LONG_SLACK * max(s.min_size[:2]) for s in NAMES[name].shapes.values())


@dataclass(frozen=True)
class Cut:
    """A tower split at ``height`` above the plane into two read objects."""

    height: float
    score: float                 # log p(lower's name) + log p(upper's name)
    parts: tuple[tuple[PerceivedObject, SegmentView, dict], tuple[PerceivedObject, SegmentView, dict]]


def _top(labels: dict[str, dict[str, float]]) -> tuple[str, float]:
    name = max(labels["name"], key=labels["name"].get)
    return name, labels["name"][name]


def best_cut(obj: PerceivedObject, pixels: np.ndarray, geo: FrameGeometry, voxel: float, frame,
             label: Labeller) -> Cut | None:
    """The best cut of one implausibly tall segment, or None if no cut reads well."""
    z = transform(geo.points[pixels], geo.to_plane)[:, 2]
    heights = np.arange(MIN_PART, obj.height - MIN_PART + 1e-9, CUT_STEP)
    tried = []
    for h in heights:
        lower, upper = pixels[z < h], pixels[z >= h]
        if min(len(lower), len(upper)) < 30:
            continue
        lo, lv = measure(Segment(lower), geo, voxel, obj.segment, frame)
        up, uv = measure(Segment(upper), geo, voxel, obj.segment, frame)
        tried.append((float(h), (lo, lv), (up, uv)))
    if not tried:
        return None
    labels = label([v for _, a, b in tried for v in (a[1], b[1])])
    best = None
    for i, (h, (lo, lv), (up, uv)) in enumerate(tried):
        la, lb = labels[2 * i], labels[2 * i + 1]
        (na, pa), (nb, pb) = _top(la), _top(lb)
        need = MIN_P_SAME if na == _top(obj.labels)[0] else MIN_P
        if na != nb or min(pa, pb) < need or not (plausible(lv, na, True) and plausible(uv, nb, True)):
            continue
        score = float(np.log(pa) + np.log(pb))
        if best is None or score > best.score:
            best = Cut(h, score, ((lo, lv, la), (up, uv, lb)))
    return best


def split_towers(objects: list[PerceivedObject], views: list[SegmentView], geo: FrameGeometry,
                 voxel: float, frame, label: Labeller) -> tuple[list[PerceivedObject], list[SegmentView]]:
    """``objects`` (labelled) with each implausibly tall narrow one replaced by its best cut."""
    out_o: list[PerceivedObject] = []
    out_v: list[SegmentView] = []
    for obj, view in zip(objects, views):
        name, _ = _top(obj.labels)
        cut = None
        if obj.width <= MAX_WIDTH and not plausible(view, name):
            cut = best_cut(obj, view.pixels, geo, voxel, frame, label)
        if cut is None:
            out_o.append(obj)
            out_v.append(view)
            continue
        for part, part_view, labels in cut.parts:
            part.labels = labels
            out_o.append(part)
            out_v.append(part_view)
    return out_o, out_v
