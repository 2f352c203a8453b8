"""Towers of one colour, cut where the catalogue says no single object could be that size, or
where a lit ledge shows one block standing on a bigger one.

Two same-coloured blocks stacked are one segment (the colour split has nothing to go on) and the
classifiers, which never saw a 10 cm block, call it an orange or a bag. But the robot knows the
sizes its object kinds come in (``robot.catalogue``): when a segment is taller than any object
of the kind it is read as could be, ``split_towers`` tries cutting it at each height in turn
and keeps the cut whose lower and upper parts both read confidently as one kind of plausible size,
more confidently when the whole already read as that kind (the upper part is measured from its
own bottom, like any object resting on another). A tower of plausible height is cut only at a
lit ledge (``ledge_heights``): the lower block's top face peeking out between two front faces.
Parts are cut again, so a tower of three comes apart.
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
LEDGE_DL = 8.0           # L*: an image row this much lighter than the rows above and below it ...
LEDGE_RATIO = 1.25       # ... and this many times as light, below the top face, is a lit ledge
LEDGE_ROWS = 3           # rows either side the ledge row is compared with
LEDGE_TOP = 0.85         # ... as light as this share of the top face at least (lit as it is) ...
LEDGE_REACH = 0.006      # m: cuts are tried this far either side of a ledge's height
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


def _row_medians(rows: np.ndarray, values: np.ndarray, n: int) -> np.ndarray:
    """(n,) median of ``values`` per row index 0..n-1 (NaN for empty rows), as np.median."""
    order = np.lexsort((values, rows))
    v, r = values[order], rows[order]
    counts = np.bincount(r, minlength=n)
    start = np.concatenate([[0], np.cumsum(counts)[:-1]])
    out = np.full(n, np.nan)
    has = counts > 0
    lo = start[has] + (counts[has] - 1) // 2
    hi = start[has] + counts[has] // 2
    out[has] = 0.5 * (v[lo] + v[hi])
    return out


def window_nanmedians(x: np.ndarray, k: int) -> np.ndarray:
    """``np.nanmedian(sliding_window_view(x, k), axis=1)`` without its warnings (NaN for a window
    of NaNs) or its masked-array machinery (~50x slower for short windows): the same mean of the
    two middle values of each sorted window, NaNs sorted last."""
    from numpy.lib.stride_tricks import sliding_window_view

    w = np.sort(sliding_window_view(x, k), axis=1)
    count = k - np.isnan(w).sum(1)
    hi = count // 2
    lo = np.maximum(np.where(count % 2 == 1, hi, hi - 1), 0)
    rows = np.arange(len(w))
    return (w[rows, lo] + w[rows, hi]) / 2.0


def ledge_heights(view: SegmentView, width: int, z: np.ndarray, top: float) -> list[float]:
    """Heights (``z``: the pixels' heights above the plane; ``top``: the segment's) of lit ledges:
    image rows much lighter than the rows above and below them and about as light as the top
    face, below it. The top face of a block peeks out as a one- or two-pixel lit strip where a
    smaller block stands on it, in the middle of the dark front faces; a single block's front
    face has none."""
    from perception.cloud import rgb_to_lab

    if top < 2 * MIN_PART:
        return []
    rows = view.pixels // width
    r0 = int(rows.min())
    n = int(rows.max()) - r0 + 1
    k = LEDGE_ROWS
    if n < 2 * k + 1:
        return []
    light = rgb_to_lab(view.colors)[:, 0]
    row_l = _row_medians(rows - r0, light, n)
    row_z = _row_medians(rows - r0, np.asarray(z, np.float64), n)
    lit = float(np.median(light[z >= top - 0.01])) if np.any(z >= top - 0.01) else np.inf
    with np.errstate(all="ignore"):
        window = window_nanmedians(row_l, k)        # window[j]: rows j .. j+k-1 (NaN: rows with no pixels)
        mid = np.arange(k, n - k)
        around = np.maximum(window[mid - k], window[mid + 1])
        here, height = row_l[mid], row_z[mid]
        ok = ((here - around >= LEDGE_DL) & (here >= LEDGE_RATIO * around) & (here >= LEDGE_TOP * lit)
              & (height >= MIN_PART) & (height <= top - MIN_PART))
    return [float(h) for h in height[ok]]


def best_cut(obj: PerceivedObject, pixels: np.ndarray, geo: FrameGeometry, voxel: float, frame,
             label: Labeller, near: list[float] | None = None) -> Cut | None:
    """The best cut of one implausibly tall segment, or None if no cut reads well; with ``near``
    (ledge heights), only cuts within ``LEDGE_REACH`` of them, both parts read as one kind at
    ``MIN_P_SAME``."""
    z = transform(geo.points[pixels], geo.to_plane)[:, 2]
    heights = np.arange(MIN_PART, obj.height - MIN_PART + 1e-9, CUT_STEP)
    if near:
        heights = np.unique(np.concatenate([h + np.arange(-LEDGE_REACH, LEDGE_REACH + 1e-9, CUT_STEP / 2.5)
                                            for h in near]))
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
        need = MIN_P_SAME if near or na == _top(obj.labels)[0] else MIN_P
        if na != nb or min(pa, pb) < need or not (plausible(lv, na, True) and plausible(uv, nb, True)):
            continue
        score = float(np.log(pa) + np.log(pb))
        if best is None or score > best.score:
            best = Cut(h, score, ((lo, lv, la), (up, uv, lb)))
    return best


def _cut(obj: PerceivedObject, view: SegmentView, geo: FrameGeometry, voxel: float, frame,
         label: Labeller) -> Cut | None:
    """A too-tall segment's best cut anywhere; else (or for a plausible one) the best cut at a lit
    ledge, where a smaller block stands on a bigger one of its colour."""
    if obj.width > MAX_WIDTH:
        return None
    cut = None
    if not plausible(view, _top(obj.labels)[0]):
        cut = best_cut(obj, view.pixels, geo, voxel, frame, label)
    if cut is None:
        z = transform(geo.points[view.pixels], geo.to_plane)[:, 2]
        ledges = ledge_heights(view, frame.depth.shape[1], z, obj.height)
        cut = best_cut(obj, view.pixels, geo, voxel, frame, label, near=ledges) if ledges else None
    return cut


def split_towers(objects: list[PerceivedObject], views: list[SegmentView], geo: FrameGeometry,
                 voxel: float, frame, label: Labeller, depth: int = 3) -> tuple[list[PerceivedObject], list[SegmentView]]:
    """``objects`` (labelled) with each tower replaced by its cut, the parts cut again (up to
    ``depth`` levels: a tower of four)."""
    out_o: list[PerceivedObject] = []
    out_v: list[SegmentView] = []
    work = [(obj, view, depth) for obj, view in zip(objects, views)]
    while work:
        obj, view, left = work.pop(0)
        cut = _cut(obj, view, geo, voxel, frame, label) if left > 0 else None
        if cut is None:
            out_o.append(obj)
            out_v.append(view)
            continue
        for part, part_view, labels in cut.parts:
            part.labels = labels
            work.append((part, part_view, left - 1))
    return out_o, out_v
