"""True-state relation helpers on hand-built states (known answers)."""
from __future__ import annotations

import numpy as np

from robot.state import ObjectState, inside, moved, on_ground, on_top_of


def _obj(oid, name, lo, hi, surface_z=0.0):
    lo, hi = np.array(lo, float), np.array(hi, float)
    return ObjectState(oid, name, "red", "cuboid", "wood", (lo + hi) / 2, 0.0, lo, hi,
                       tuple(hi - lo), surface_z)


def test_stacked_block_is_on_top_not_on_ground():
    base = _obj("a", "block", [0, 0.7, 0], [0.05, 0.75, 0.05])
    top = _obj("b", "block", [0.005, 0.705, 0.0502], [0.055, 0.755, 0.1002])
    assert on_top_of(top, base) and not on_top_of(base, top) and not on_top_of(base, base)
    assert on_ground(base) and not on_ground(top)
    beside = _obj("c", "block", [0.1, 0.7, 0.05], [0.15, 0.75, 0.1])
    assert not on_top_of(beside, base)                 # right height, wrong place


def test_inside_a_container_but_not_on_its_rim():
    box = _obj("box", "box", [-0.08, 0.64, 0], [0.08, 0.76, 0.07])
    block = _obj("b", "block", [-0.025, 0.675, 0.008], [0.025, 0.725, 0.058])
    assert inside(block, box) and not on_top_of(block, box)
    over = _obj("o", "block", [-0.025, 0.675, 0.07], [0.025, 0.725, 0.12])
    assert on_top_of(over, box) and not inside(over, box)
    not_a_container = _obj("k", "block", [-0.08, 0.64, 0], [0.08, 0.76, 0.07])
    assert not inside(block, not_a_container)
    tilted = _obj("t", "block", [-0.03, 0.67, -0.016], [0.03, 0.73, 0.056])   # its loose box reaches below
    assert inside(tilted, box)
    beside = _obj("s", "block", [0.09, 0.675, -0.016], [0.14, 0.725, 0.056])
    assert not inside(beside, box)


def test_on_ground_uses_the_scene_surface_and_moved_uses_a_tolerance():
    on_table = _obj("t", "block", [0, 0.7, 0.401], [0.05, 0.75, 0.451], surface_z=0.4)
    assert on_ground(on_table)
    shifted = _obj("t", "block", [0.02, 0.7, 0.401], [0.07, 0.75, 0.451], surface_z=0.4)
    assert moved(on_table, shifted) and not moved(on_table, on_table)


def test_a_block_on_a_block_in_a_bowl_is_in_the_bowl_but_not_one_beside_it():
    from robot.state import container_of, in_container

    bowl = _obj("bowl", "bowl", [-0.06, 0.64, 0], [0.06, 0.76, 0.037])
    low = _obj("l", "block", [-0.025, 0.675, 0.007], [0.025, 0.725, 0.057])
    high = _obj("h", "block", [-0.02, 0.68, 0.057], [0.03, 0.73, 0.107])
    out = _obj("o", "block", [0.2, 0.675, 0.0], [0.25, 0.725, 0.05])
    on_out = _obj("p", "block", [0.2, 0.675, 0.05], [0.25, 0.725, 0.10])
    state = {s.id: s for s in (bowl, low, high, out, on_out)}
    assert container_of(low, state) == "bowl" and in_container(high, bowl, state)
    assert container_of(out, state) is None and container_of(on_out, state) is None


def test_a_bucket_in_pybullet_is_as_tall_and_wide_as_its_size(config):
    from robot.scene import parse_scene
    from robot.sim.scene import build_scene
    from robot.sim.truth import true_state
    from robot.world import World

    scene = {"surface": "ground", "objects": [
        {"id": "c", "name": "bucket", "color": "yellow", "size": [0.17, 0.17, 0.11], "at": [0.0, 0.8], "yaw_deg": 30}]}
    with World(config) as world:
        build_scene(world, parse_scene(scene, "<bucket>"))
        s = true_state(world)["c"]
    assert abs(s.top - s.bottom - 0.11) < 0.003                       # pybullet's own AABB said 0.06
    assert 0.17 <= s.aabb_max[0] - s.aabb_min[0] < 0.24          # its footprint, turned 30 degrees


def test_a_tilted_supporter_bears_by_contact_and_a_rim_is_no_pile():
    from robot.state import container_of

    base = _obj("a", "block", [0, 0.7, 0], [0.05, 0.75, 0.07])             # tilted: its box is tall
    top = _obj("b", "block", [0.005, 0.705, 0.05], [0.055, 0.755, 0.10])
    assert not on_top_of(top, base)                                         # 2 cm into the box
    top.supported_by = ("a",)
    assert on_top_of(top, base)
    bowl = _obj("bowl", "bowl", [-0.06, 0.64, 0], [0.06, 0.76, 0.06])
    on_rim = _obj("r", "block", [-0.025, 0.675, 0.065], [0.025, 0.725, 0.115])
    on_rim.supported_by = ("bowl",)
    assert container_of(on_rim, {s.id: s for s in (bowl, on_rim)}) is None   # nothing in the bowl bears it


def test_a_block_bridging_two_blocks_in_a_bowl_is_in_the_bowl(config):
    """Two blocks settle on a bowl's curved floor and a third on both, its bottom above the rim:
    the generalisation test had called it loose, having taken the rim for its support."""
    import pybullet as p

    from robot.scene import parse_scene
    from robot.sim.scene import build_scene
    from robot.sim.truth import true_state
    from robot.state import container_of
    from robot.world import World

    cube = [0.05, 0.05, 0.05]
    scene = {"surface": "ground", "objects": [
        {"id": "c", "name": "bowl", "color": "white", "size": [0.17, 0.17, 0.06], "at": [0.0, 0.8]},
        {"id": "a", "name": "block", "color": "red", "size": cube, "at": [0.2, 0.6]},
        {"id": "b", "name": "block", "color": "green", "size": cube, "at": [0.25, 0.7]},
        {"id": "t", "name": "block", "color": "blue", "size": cube, "at": [-0.2, 0.6]}]}
    with World(config) as world:
        build_scene(world, parse_scene(scene, "<bridge>"))
        uid = world.objects
        for oid, y, z in (("a", 0.775, 0.04), ("b", 0.825, 0.04)):
            p.resetBasePositionAndOrientation(uid[oid], [0, y, z], [0, 0, 0, 1], physicsClientId=world.client)
        world.settle(uid.values())
        p.resetBasePositionAndOrientation(uid["t"], [0, 0.8, 0.13], [0, 0, 0, 1], physicsClientId=world.client)
        world.settle(uid.values())
        state = true_state(world)
    t = state["t"]
    assert t.bottom > state["c"].top and set(t.supported_by) == {"a", "b"}
    assert container_of(state["a"], state) == "c" and container_of(t, state) == "c"
