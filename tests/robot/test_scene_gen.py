"""Random scenes: deterministic per seed, inside the workspace, footprints 6 cm apart."""
from __future__ import annotations

import itertools

import pytest

from robot.catalogue import NAMES
from robot.errors import SceneError
from robot.kinect import Kinect
from robot.scene import WORKSPACE_X, WORKSPACE_Y, footprint, scene_to_dict
from robot.sim.scene import build_scene
from robot.scene_gen import footprint_gap, random_scene


def test_same_seed_same_scene_other_seed_other_scene():
    assert scene_to_dict(random_scene(8, seed=5)) == scene_to_dict(random_scene(8, seed=5))
    assert scene_to_dict(random_scene(8, seed=5)) != scene_to_dict(random_scene(8, seed=6))


@pytest.mark.parametrize("seed", range(4))
def test_footprints_apart_and_inside_the_workspace(seed):
    spec = random_scene(10, seed=seed)
    assert len(spec.objects) == 10 and sum(NAMES[o.name].container for o in spec.objects) <= 2
    for o in spec.objects:
        assert WORKSPACE_X[0] <= o.at[0] <= WORKSPACE_X[1] and WORKSPACE_Y[0] <= o.at[1] <= WORKSPACE_Y[1]
    for a, b in itertools.combinations(spec.objects, 2):
        assert footprint_gap(footprint(a), footprint(b)) >= 0.06 - 1e-9, (a.id, b.id)


def test_filters_restrict_the_draws():
    spec = random_scene(6, seed=1, names=["block"], colors=["red", "green"], shapes=["cuboid", "triangular"])
    assert {o.name for o in spec.objects} == {"block"}
    assert {o.color for o in spec.objects} <= {"red", "green"}
    assert {o.shape for o in spec.objects} <= {"cuboid", "triangular"}
    with pytest.raises(SceneError, match="unknown color 'teal'"):
        random_scene(3, seed=0, colors=["teal"])
    with pytest.raises(SceneError, match="no room"):
        random_scene(40, seed=0, max_tries=20, restarts=2)


def test_footprint_gap_known_answers():
    import numpy as np

    sq = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], float)
    assert footprint_gap(sq, sq + [3, 0]) == pytest.approx(2.0)
    assert footprint_gap(sq, sq + [2, 2]) == pytest.approx(np.sqrt(2))
    assert footprint_gap(sq, sq + 0.5) == 0.0


def test_a_random_scene_builds_and_every_object_is_visible(world):
    ids = build_scene(world, random_scene(8, seed=11))
    frame = Kinect(world).capture()
    for oid in ids:
        assert frame.mask_of(oid).sum() >= 30, oid
