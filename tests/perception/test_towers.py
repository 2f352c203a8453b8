"""Same-coloured towers are cut where no single catalogue object could be that tall (perception/towers.py)."""
from __future__ import annotations

import numpy as np
import pytest

from perception.objects import build_objects
from perception.segmentation import segment
from perception.towers import plausible, split_towers

STACK = {"surface": "ground", "objects": [
    {"id": "base", "name": "block", "color": "yellow", "shape": "cuboid", "size": [0.05, 0.05, 0.05], "at": [0.05, 0.6]},
    {"id": "top", "name": "block", "color": "yellow", "shape": "triangular", "size": [0.05, 0.05, 0.045], "on": "base"},
    {"id": "lone", "name": "block", "color": "red", "shape": "cuboid", "size": [0.05, 0.05, 0.05], "at": [-0.15, 0.6]}]}


def _by_size(views):
    """A stand-in classifier with known answers: an object up to 8 cm tall is a block, taller an orange."""
    return [{"name": ({"block": 0.9, "orange": 0.1} if v.height <= 0.08 else {"orange": 0.9, "block": 0.1}),
             "color": {"yellow": 1.0}, "shape": {"cuboid": 1.0}, "material": {"wood": 1.0}} for v in views]


def _perceived(config, scene: dict, name: str):
    """Render ``scene``, segment it and label its objects with ``_by_size``."""
    from robot.kinect import Kinect
    from robot.scene import parse_scene
    from robot.sim.scene import build_scene
    from robot.world import World

    with World(config) as world:
        build_scene(world, parse_scene(scene, name))
        frame = Kinect(world, config.camera).capture(np.random.default_rng(3))
    cfg = config.perception.segmentation
    objects, views, geo = build_objects(frame, segment(frame, cfg, np.random.default_rng(0)), cfg.voxel_size)
    for o, labels in zip(objects, _by_size(views)):
        o.labels = labels
    return frame, objects, views, geo, cfg.voxel_size


@pytest.fixture(scope="module")
def tower_frame(config):
    return _perceived(config, STACK, "<tower test>")


@pytest.mark.slow
def test_a_same_coloured_tower_is_one_segment_cut_into_its_two_blocks(tower_frame):
    frame, objects, views, geo, voxel = tower_frame
    assert len(objects) == 2                                          # the colour split cannot see it
    tower = next(v for o, v in zip(objects, views) if o.id != "lone")
    assert not plausible(tower, "block") and plausible(tower, "pear")  # 9.5 cm: no block is that tall
    out, out_views = split_towers(objects, views, geo, voxel, frame, _by_size)
    assert sorted(o.id for o in out) == ["base", "lone", "top"]
    top = next(v for o, v in zip(out, out_views) if o.id == "top")
    assert 0.03 < top.height < 0.07                                   # measured from its own bottom
    assert all(o.labels["name"]["block"] == 0.9 for o in out)


@pytest.mark.slow
def test_objects_of_plausible_size_are_left_alone(tower_frame):
    frame, objects, views, geo, voxel = tower_frame
    lone = [(o, v) for o, v in zip(objects, views) if o.id == "lone"]
    out, _ = split_towers([lone[0][0]], [lone[0][1]], geo, voxel, frame, _by_size)
    assert [o.id for o in out] == ["lone"]


LEDGE = {"surface": "ground", "objects": [
    {"id": "base", "name": "block", "color": "orange", "shape": "cuboid", "size": [0.055, 0.055, 0.035], "at": [0.05, 0.6]},
    {"id": "top", "name": "block", "color": "orange", "shape": "cuboid", "size": [0.04, 0.04, 0.035], "on": "base"}]}


@pytest.mark.slow
def test_a_plausible_one_colour_tower_is_cut_at_the_lit_ledge_of_its_lower_block(config):
    """7 cm of orange reads as one plausible block; the bigger block's top face peeking out
    between the two front faces is where it is cut."""
    frame, objects, views, geo, voxel = _perceived(config, LEDGE, "<ledge test>")
    assert len(objects) == 1 and plausible(views[0], "block")
    out, _ = split_towers(objects, views, geo, voxel, frame, _by_size)
    assert sorted(o.id for o in out) == ["base", "top"]


def test_window_medians_match_nanmedian():
    import warnings

    from numpy.lib.stride_tricks import sliding_window_view

    from perception.towers import window_nanmedians

    rng = np.random.default_rng(2)
    for k in (1, 2, 3, 5):
        x = np.round(rng.normal(50, 20, 40), 1)
        x[rng.random(40) < 0.4] = np.nan
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)
            want = np.nanmedian(sliding_window_view(x, k), axis=1)
        assert np.array_equal(window_nanmedians(x, k), want, equal_nan=True)
