"""Cluttered random scenes: 1 cm gaps, stacks of 2-3 blocks, filled containers, deterministic, capped."""
from __future__ import annotations

import itertools

import pytest

from robot.catalogue import NAMES
from robot.errors import SceneError
from robot.scene import WORKSPACE_X, WORKSPACE_Y, footprint, placements, scene_to_dict
from robot.scene_clutter import ClutterOptions, clutter_scene, structure
from robot.scene_gen import footprint_gap


@pytest.mark.parametrize("n,seed", [(12, 0), (16, 3), (20, 1), (20, 7)])
def test_surface_objects_keep_one_centimetre_and_stay_in_the_workspace(n, seed):
    spec = clutter_scene(n, seed)
    assert len(spec.objects) == n and len({o.id for o in spec.objects}) == n
    ground = [o for o in spec.objects if o.at is not None]
    for o in ground:
        assert WORKSPACE_X[0] <= o.at[0] <= WORKSPACE_X[1] and WORKSPACE_Y[0] <= o.at[1] <= WORKSPACE_Y[1]
    gaps = [footprint_gap(footprint(a), footprint(b)) for a, b in itertools.combinations(ground, 2)]
    assert min(gaps) >= 0.01 - 1e-9
    assert min(gaps) < 0.03                       # cluttered: some objects are close


@pytest.mark.parametrize("seed", range(6))
def test_stacks_of_two_or_three_blocks_that_stand(seed):
    spec = clutter_scene(20, seed)
    ids = {o.id: o for o in spec.objects}
    stacks = structure(spec)["stacks"]
    assert 1 <= len(stacks) <= 2
    for chain in stacks:
        assert 2 <= len(chain) <= 3
        for below, above in zip(chain, chain[1:]):
            lo, hi = ids[below], ids[above]
            assert lo.name == hi.name == "block" and hi.on == lo.id
            assert hi.size[0] <= lo.size[0] and hi.size[1] <= lo.size[1] and hi.yaw_deg == lo.yaw_deg
    assert spec.warnings == []                    # robot.scene_checks: no tower that will fall


@pytest.mark.parametrize("seed", range(6))
def test_some_objects_are_inside_open_containers(seed):
    spec = clutter_scene(16, seed)
    ids = {o.id: o for o in spec.objects}
    filled = structure(spec)["filled"]
    assert 1 <= len(filled) <= 2
    poses = placements(spec)                      # the contents fit (raises otherwise)
    for box, *inside in filled:
        assert NAMES[ids[box].name].container and 1 <= len(inside) <= 2
        for oid in inside:
            assert ids[oid].on == box and poses[oid].position[2] > poses[box].position[2]
    # everything not stacked or contained stands on the surface, and no extra container is drawn
    on = {o.id for o in spec.objects if o.on is not None}
    assert sum(NAMES[o.name].container for o in spec.objects if o.id not in on) == len(filled)


def test_same_seed_same_scene_other_seed_other_scene():
    assert scene_to_dict(clutter_scene(20, 42)) == scene_to_dict(clutter_scene(20, 42))
    assert scene_to_dict(clutter_scene(20, 42)) != scene_to_dict(clutter_scene(20, 43))


def test_too_few_objects_for_the_structure_is_a_clear_error():
    with pytest.raises(SceneError, match=r"clutter_scene\(n=3, seed=0\).*too few"):
        clutter_scene(3, 0)


def test_no_room_within_the_capped_attempts_is_a_clear_error():
    tight = ClutterOptions(min_gap=0.12, max_tries=20, restarts=2)
    with pytest.raises(SceneError, match=r"clutter_scene\(n=20, seed=0\): no room for .* 12 cm"):
        clutter_scene(20, 0, tight)
