"""Objects standing in an open container are split off by geometry (perception/segmentation/contents.py)."""
from __future__ import annotations

import numpy as np

from perception.segmentation.contents import split_contents
from synthetic import STEP, block as _block, box as _box

def _split(points: np.ndarray) -> list[np.ndarray]:
    return split_contents(np.arange(len(points)), points, np.eye(4))


def test_a_block_in_a_box_of_its_colour_becomes_its_own_segment():
    box, block = _box(), _block(0.03, -0.02)
    floor_under = np.linalg.norm(box[:, :2] - [0.03, -0.02], ord=np.inf, axis=1) < 0.025
    box = box[~(floor_under & (box[:, 2] < 0.01))]           # the block hides the floor under it
    parts = _split(np.vstack([box, block]))
    assert len(parts) == 2
    assert set(parts[1].tolist()) == set(range(len(box), len(box) + len(block)))


def test_two_blocks_apart_in_a_box_are_two_segments():
    parts = _split(np.vstack([_box(0.20, 0.16), _block(-0.05, 0.0), _block(0.05, 0.0)]))
    assert len(parts) == 3


def test_an_empty_box_a_small_object_and_a_bowl_stay_whole():
    assert len(_split(_box())) == 1
    assert len(_split(_block(0.0, 0.0))) == 1
    xs, ys = np.meshgrid(np.arange(-0.08, 0.08, STEP), np.arange(-0.08, 0.08, STEP))
    r = np.hypot(xs, ys).ravel()
    keep = r < 0.08
    bowl = np.column_stack([xs.ravel()[keep], ys.ravel()[keep], 0.005 + 0.06 * (r[keep] / 0.08) ** 2])
    assert len(_split(bowl)) == 1                              # its curved inside is no content
