"""RBT-SCENE-sim-20: the stored cluttered subset validates, regenerates from its seeds, and runs on its own."""
from __future__ import annotations

import json

import pytest

from bench.clutter import NAME, SCENES_PER_SUBSET, SUBSETS, check, instructions_for, load, true_objects, writers
from bench.dataset import load_dataset
from bench.errors import BenchError
from bench.runner import run_bench
from robot.scene import scene_to_dict
from robot.scene_clutter import clutter_scene


@pytest.fixture(scope="module")
def clutter(config):
    return load(config)


def test_the_stored_subset_validates(clutter, config):
    assert len(clutter.scenes) == len(SUBSETS) * SCENES_PER_SUBSET == 60
    assert len(clutter.instructions) == 60 * 36
    assert check(clutter, config) == []


def test_it_is_stored_beside_rbt_scene_sim_not_in_it(clutter, config):
    main = load_dataset(config)
    assert {e.id for e in main.scenes}.isdisjoint({e.id for e in clutter.scenes})
    assert {e.subset for e in main.scenes} == {2, 4, 6, 8, 10} and len(main.scenes) == 100
    assert clutter.root == main.root / "clutter"


def test_scenes_regenerate_from_their_stored_seeds(clutter):
    for entry in (clutter.scenes[0], clutter.scenes[-1]):
        assert scene_to_dict(clutter_scene(entry.subset, entry.seed)) == scene_to_dict(clutter.load_spec(entry))


def test_instructions_regenerate_from_the_stored_scene_and_seed(clutter, config):
    for entry in (clutter.scenes[0], clutter.scenes[45]):
        made = instructions_for(config, entry.id, entry.subset, entry.seed, clutter.load_spec(entry))
        assert made is not None and made[0].target == entry.target
        assert [i.to_dict() for i in made] == [i.to_dict() for i in clutter.for_scene(entry.id)]


def test_writers_never_use_height_superlatives():
    assert all("highest" not in w.sizes and "lowest" not in w.sizes for w in writers())


def test_stacked_and_contained_objects_have_their_spawn_positions(clutter):
    spec = clutter.load_spec(clutter.scenes[0])
    objects = {o.id: o for o in true_objects(spec)}
    for o in spec.objects:
        if o.on is not None:
            assert abs(objects[o.id].x - objects[o.on].x) < 0.12 and abs(objects[o.id].y - objects[o.on].y) < 0.12


def test_an_unknown_set_is_refused_before_anything_runs(config, tmp_path):
    with pytest.raises(BenchError, match="unknown or no set"):
        run_bench(config, tmp_path, subsets=("RBT-SCENE-sim-30",))


@pytest.mark.slow
def test_bench_runs_only_the_cluttered_subset(tmp_path, capsys):
    from assistant.cli import main

    out = tmp_path / "bench"
    assert main(["bench", "--quick", "--subsets", NAME, "--workers", "1", "--out", str(out)]) == 0
    results = json.loads((out / "results.json").read_text())
    assert results["scenes"] == [] and results["meta"]["subsets"] == [NAME]
    c = results["clutter"]
    assert c["name"] == NAME and len(c["scenes"]) == 6 and c["instructions"] == 6 * 9
    assert set(c["per_frame_by_subset"]) == {"12", "16", "20"}
    acc = c["summary"]["accuracy"]["oracle/improved"]["all"]
    assert acc is not None and acc >= 60.0
    seq = c["timing_sequential"]
    assert seq["subset"] == 20 and seq["frames"] == 2 and seq["stages"]["per_frame"]["median"] > 0
    md = (out / "results.md").read_text()
    assert f"## {NAME}" in md and "20-object scenes" in md and "Table 4" not in md
    assert NAME in capsys.readouterr().out
