"""RBT-SCENE-sim / NL-INST-sim data: layout, uniqueness under the truth semantics, determinism."""
from __future__ import annotations

from collections import Counter

import pytest

from bench import dataset as ds
from bench.truth import margins_from_config, objects_from_spec, picks_out
from bench.words import all_attribute_tokens, all_name_tokens
from bench.writers import WRITERS


@pytest.fixture(scope="module")
def data(config):
    return ds.load_dataset(config)


def test_table1_layout(data):
    assert len(data.scenes) == 100
    assert Counter(e.subset for e in data.scenes) == {2: 20, 4: 20, 6: 20, 8: 20, 10: 20}
    assert len({e.id for e in data.scenes}) == 100
    total = 0
    for e in data.scenes:
        spec = data.load_spec(e)
        assert len(spec.objects) == e.subset
        assert e.target in {o.id for o in spec.objects}
        assert spec.surface == "ground" and all(o.at is not None for o in spec.objects)
        total += len(spec.objects)
    assert total == 600


def test_table2_instructions(data):
    assert len(data.instructions) == 3600
    assert len({i.id for i in data.instructions}) == 3600
    per = Counter((i.scene, i.level) for i in data.instructions)
    assert set(per.values()) == {12} and len(per) == 300
    assert {i.writer for i in data.instructions} == set(WRITERS)
    assert len({i.text for i in data.instructions}) > 1000          # writers differ


def test_every_instruction_picks_out_its_target_uniquely(data, config):
    m = margins_from_config(config)
    for e in data.scenes:
        objects = objects_from_spec(data.load_spec(e))
        target = next(o for o in objects if o.id == e.target)
        for ins in data.for_scene(e.id):
            assert ins.target == e.target
            assert picks_out(ins.ref, target, objects, m), ins.text
            # and no other object of the scene is picked out instead
            for other in objects:
                if other.id != target.id:
                    assert not picks_out(ins.ref, other, objects, m)


def test_types_keep_their_cue_restrictions(data):
    attr, names = all_attribute_tokens(), all_name_tokens()
    for ins in data.instructions:
        assert ds.cue_violations(ins) == [], ins.text
        words = set(ds._noun_phrase(ins).replace("-", " ").replace(",", " ").split())
        c = ins.cues()
        if ins.level == 1:
            assert not words & (attr | names), ins.text
            assert c["group"] + c["binary"] >= 1
        elif ins.level == 2:
            colour_words = {w for n in ins.ref.nodes() for q in n.cues if q.kind == "color" for w in q.word.split()}
            assert not (words - colour_words) & names, ins.text
            assert c["name"] == 0
        else:
            assert c["name"] >= 1
    levels = Counter(i.level for i in data.instructions)
    assert levels == {1: 1200, 2: 1200, 3: 1200}
    # NL-INST-3 goes beyond the catalogue names (synonyms and hypernyms)
    heads = {i.ref.head for i in data.instructions if i.level == 3}
    assert len(heads - set(ds.SUBSETS and __import__("bench.words", fromlist=["NAMES"]).NAMES)) >= 5


def test_regeneration_is_deterministic(data, config, tmp_path):
    ids = ["rbt02_01", "rbt04_07", "rbt06_13", "rbt08_20", "rbt10_04"]
    scenes, instructions = ds.generate(config, only=ids)
    ds.write(scenes, instructions, tmp_path)
    for e, _ in scenes:
        stored = next(s for s in data.scenes if s.id == e.id)
        assert e == stored
        assert (tmp_path / e.file).read_bytes() == (data.root / e.file).read_bytes()
    fresh = (tmp_path / "instructions.jsonl").read_text().splitlines()
    stored_lines = [line for line in (data.root / "instructions.jsonl").read_text().splitlines()
                    if any(f'"scene": "{i}"' in line for i in ids)]
    assert fresh == stored_lines
