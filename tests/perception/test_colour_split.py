"""Colour split of one cluster into objects (perception/segmentation/common.py split_by_colour)."""
from __future__ import annotations

import numpy as np
from synthetic import STEP, block, box

from perception.segmentation.common import Segment, split_by_colour

RED, YELLOW, WHITE, BLUE, BLACK = (200, 30, 30), (230, 210, 40), (235, 235, 235), (30, 60, 200), (20, 20, 20)


def _solid(cx: float, cy: float, side: float = 0.05, top: float = 0.05) -> np.ndarray:
    """A block's top face and its front face (towards -y), as an oblique camera sees it."""
    xs = np.arange(cx - side / 2, cx + side / 2, STEP)
    front = [np.column_stack([xs, np.full(len(xs), cy - side / 2), np.full(len(xs), z)])
             for z in np.arange(0.007, top, STEP)]
    return np.vstack([block(cx, cy, side, top), *front])


def _split(parts: list[tuple[np.ndarray, tuple[int, int, int]]]) -> list[set[int]]:
    """Run the split on the union of ``parts`` (points, colour); the support frame is the world."""
    points = np.vstack([p for p, _ in parts])
    rgb = np.vstack([np.tile(np.array(c, np.uint8), (len(p), 1)) for p, c in parts])
    segs = split_by_colour(Segment(np.arange(len(points))), rgb, points, np.eye(4), delta=20.0, tolerance=0.05)
    return [set(s.pixels.tolist()) for s in segs]


def _ranges(parts: list[np.ndarray]) -> list[set[int]]:
    out, start = [], 0
    for p in parts:
        out.append(set(range(start, start + len(p))))
        start += len(p)
    return out


def test_a_block_in_a_box_and_another_beside_it_are_each_split_off():
    # 2-means puts yellow and white in one group, which as a whole is neither inside nor apart
    b, inner, beside = box(), _solid(0.02, 0.0, top=0.055), _solid(0.0, -0.105)
    segs = _split([(b, RED), (inner, YELLOW), (beside, WHITE)])
    want = _ranges([b, inner, beside])
    assert len(segs) == 3
    assert want[2] in segs and want[1] in segs


def test_a_few_pixels_of_a_block_beside_a_box_split_off():
    b, face = box(), _solid(0.0, -0.105)
    assert len(face) / (len(b) + len(face)) < 0.12        # fewer than the stacked split trusts
    segs = _split([(b, BLUE), (face, BLACK)])
    assert _ranges([b, face])[1] in segs


def test_a_flat_patch_on_a_box_floor_stays_with_the_box():
    b = box()
    patch = np.abs(b[:, :2] - [0.02, 0.01]).max(1) < 0.02
    patch &= b[:, 2] < 0.01                                 # floor points only
    parts = [(b[~patch], RED), (b[patch], WHITE)]
    assert len(_split(parts)) == 1


def test_a_stack_splits_at_a_closer_colour_than_a_side_by_side_pair():
    ORANGE, YELLOW = (240, 130, 35), (228, 205, 45)      # colour separation 18.8 (< 20, > 15)
    base, top = _solid(0.0, 0.0), _solid(0.0, 0.0, top=0.095)
    base = base[base[:, 2] < 0.049]                       # the base's top face is under the upper block
    top = top[top[:, 2] > 0.052]                          # the upper block's faces, above the base
    segs = _split([(base, YELLOW), (top, ORANGE)])
    assert len(segs) == 2
    beside = _split([(_solid(0.0, 0.0), YELLOW), (_solid(0.052, 0.0), ORANGE)])
    assert len(beside) == 1                               # side by side that close: no split


def test_shading_never_splits_one_block():
    b = _solid(0.0, 0.0)
    lit = b[:, 2] >= 0.049                               # the top face is lit, the front face shaded
    assert len(_split([(b[lit], (200, 40, 40)), (b[~lit], (140, 28, 28))])) == 1
