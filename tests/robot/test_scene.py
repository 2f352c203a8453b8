"""Scene files: the contract, its errors (nothing half-loaded), stacking, containers, rendering."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pybullet as p
import pytest

from robot.errors import SceneError
from robot.kinect import Kinect
from robot.scene import load_scene, parse_scene, save_scene, yaml_load
from robot.sim.scene import build_scene
from robot.sim.truth import true_state
from robot.state import inside, on_ground, on_top_of

SCENES = Path(__file__).resolve().parents[2] / "scenes"


def _scene(*objects, **top):
    return {"surface": "ground", **top, "objects": list(objects)}


def _block(oid, at=None, on=None, **kw):
    d = {"id": oid, "name": "block", "color": "red", **kw}
    if at is not None:
        d["at"] = list(at)
    if on is not None:
        d["on"] = on
    return d


def test_contract_yaml_keeps_on_as_a_key_and_booleans_as_booleans():
    data = yaml_load("objects:\n  - {id: o2, on: o1, flag: true, word: yes}\n")
    assert data["objects"][0] == {"id": "o2", "on": "o1", "flag": True, "word": "yes"}


@pytest.mark.parametrize("path", sorted(SCENES.glob("*.yaml")), ids=lambda q: q.name)
def test_example_scenes_parse(path):
    spec = load_scene(path)
    assert spec.objects and len({o.id for o in spec.objects}) == len(spec.objects)


def test_figure10b_builds_stacked_and_every_object_is_visible(world):
    ids = build_scene(world, load_scene(SCENES / "figure10b.yaml"))
    assert world.objects == ids and world.scene.source.endswith("figure10b.yaml")
    st = true_state(world)
    assert on_top_of(st["o1"], st["o4"]) and not on_ground(st["o1"])
    assert all(on_ground(st[i]) for i in ("o2", "o3", "o4", "o5", "o6"))
    assert st["o3"].position[1] < st["o5"].position[1]                 # yellow in front of blue
    assert max(st, key=lambda i: st[i].position[0] if st[i].color == "green" else -9) == "o2"
    frame = Kinect(world).capture()
    for oid in ids:
        assert frame.mask_of(oid).sum() >= 30, oid


def test_object_on_a_container_goes_inside_it(world):
    spec = parse_scene(_scene({"id": "b", "name": "box", "color": "brown", "at": [0.0, 0.75]},
                              _block("o1", on="b"), _block("o2", on="b", color="green"),
                              {"id": "w", "name": "bowl", "color": "white", "at": [-0.2, 0.6]},
                              {"id": "a", "name": "apple", "color": "red", "on": "w"}))
    build_scene(world, spec)
    st = true_state(world)
    assert inside(st["o1"], st["b"]) and inside(st["o2"], st["b"]) and inside(st["a"], st["w"])
    assert not on_top_of(st["o1"], st["b"]) and not inside(st["b"], st["o1"])
    assert abs(st["o1"].position[0] - st["o2"].position[0]) > 0.045   # laid out side by side


def test_table_surface(world):
    spec = parse_scene({"surface": "table", "table_height": 0.3, "objects": [_block("o1", at=(0.1, 0.7))]})
    build_scene(world, spec)
    st = true_state(world)["o1"]
    assert st.bottom == pytest.approx(0.3, abs=0.005) and on_ground(st)
    frame = Kinect(world).capture()
    assert frame.mask_of("o1").sum() > 100


def test_labels_are_normalised_and_unlisted_shapes_still_build(world):
    spec = parse_scene(_scene(_block("o1", at=(-0.1, 0.7), color="Grey"), _block("o2", at=(0.1, 0.7), color="dark_green"),
                              {"id": "o3", "name": "apple", "color": "red", "shape": "cuboid", "at": [0.0, 0.85]}))
    assert [o.color for o in spec.objects] == ["gray", "dark green", "red"]
    build_scene(world, spec)
    st = true_state(world)["o3"]
    assert st.shape == "cuboid" and np.allclose(st.aabb_max - st.aabb_min, st.size, atol=0.006)


def test_round_footprints_may_sit_closer_than_their_bounding_squares():
    cans = [{"id": f"c{i}", "name": "can", "color": "red", "at": [0.038 * i, 0.7 + 0.038 * i]} for i in range(2)]
    parse_scene(_scene(*cans))                              # diagonal: circles 0.054 apart > 0.052
    with pytest.raises(SceneError, match="overlaps"):
        parse_scene(_scene(*[_block(f"b{i}", at=(0.038 * i, 0.7 + 0.038 * i)) for i in range(2)]))


def test_rebuilding_replaces_the_previous_scene(world):
    build_scene(world, parse_scene(_scene(_block("o1", at=(0, 0.7)), _block("o2", at=(0.1, 0.7)))))
    before = p.getNumBodies(physicsClientId=world.client)
    build_scene(world, parse_scene(_scene(_block("x1", at=(0, 0.6)))))
    assert set(world.objects) == {"x1"}
    assert p.getNumBodies(physicsClientId=world.client) == before - 1


@pytest.mark.parametrize("data,pattern", [
    (_scene(_block("o3", at=(0, 0.7), color="purplish")),
     r"scene.yaml: object o3: unknown color 'purplish' \(known: red, orange"),
    (_scene(_block("o1", at=(0, 0.7), colour="red")), r"object o1: unknown key 'colour'"),
    (_scene(_block("o1", at=(0, 0.7)), objs=[]), r"unknown key 'objs'"),
    (_scene(_block("o1", at=(0, 0.7)), _block("o1", at=(0.2, 0.7))), r"object o1: duplicate id"),
    (_scene(_block("o2", on="o9")), r"object o2: 'on: o9' names no object"),
    (_scene(_block("o1", at=(0, 0.7)), _block("o2", at=(0.03, 0.71))), r"object o1: 'at' footprint overlaps object o2"),
    (_scene(_block("o1", at=(0.5, 0.7))), r"object o1: 'at: \[0.5, 0.7\]' is outside the workspace"),
    (_scene(_block("o1", at=(0, 0.7), shape="roundish")), r"object o1: unknown shape 'roundish'"),
    (_scene(_block("o1", at=(0, 0.7), material="steel")), r"object o1: unknown material 'steel'"),
    (_scene(_block("o1")), r"object o1: give exactly one of 'at"),
    (_scene(_block("o1", at=(0, 0.7), size=[0.05, 0.05])), r"object o1: 'size' must be a list of 3 numbers"),
    (_scene({"name": "block", "color": "red", "at": [0, 0.7]}), r"objects\[0\] has no 'id'"),
    ({"surface": "lava", "objects": []}, r"unknown surface 'lava'"),
    (_scene(_block("o1", at=(0, 0.7)), _block("o2", on="o1"), _block("o3", on="o1")), r"object o3: 'on: o1' but o2"),
    (_scene({"id": "b", "name": "box", "color": "brown", "at": [0, 0.75]},
            *[_block(f"o{i}", on="b") for i in range(9)]), r"does not fit in box b"),
])
def test_bad_scenes_are_rejected_with_the_id_key_and_value(world, data, pattern):
    before = p.getNumBodies(physicsClientId=world.client)
    with pytest.raises(SceneError, match=pattern) as err:
        spec = parse_scene(data, "scenes/scene.yaml")
        build_scene(world, spec)
    assert err.value.exit_code == 2 and "\n" not in str(err.value)
    assert p.getNumBodies(physicsClientId=world.client) == before          # nothing spawned


def test_load_errors_name_the_file(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("objects: [\n")
    with pytest.raises(SceneError, match="bad.yaml: not valid YAML"):
        load_scene(bad)
    with pytest.raises(SceneError, match="missing.yaml: no such scene file"):
        load_scene(tmp_path / "missing.yaml")


def test_save_and_load_round_trip(tmp_path):
    spec = load_scene(SCENES / "ten_objects.yaml")
    save_scene(spec, tmp_path / "copy.yaml")
    again = load_scene(tmp_path / "copy.yaml")
    assert [(o.id, o.name, o.color, o.material, o.shape, o.at, o.on, o.yaw_deg) for o in again.objects] == \
           [(o.id, o.name, o.color, o.material, o.shape, o.at, o.on, o.yaw_deg) for o in spec.objects]


def test_true_state_positions_match_the_file(world):
    spec = load_scene(SCENES / "figure12a.yaml")
    build_scene(world, spec)
    st = true_state(world)
    for o in spec.objects:
        assert np.allclose(st[o.id].position[:2], o.at, atol=0.01), o.id
        assert st[o.id].material == (o.material or {"block": "wood", "box": "paper"}[o.name])
