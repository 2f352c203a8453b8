"""The writer registry and the writers' vocabulary."""
from __future__ import annotations

import random

import pytest

from bench import words
from bench.describe import describe
from bench.truth import TrueObject, TruthMargins
from bench.writers import LEVEL_KINDS, WRITERS, Style, render

SCENE = [TrueObject("o1", "can", "silver", "cylinder", "metal", -0.22, 0.62, 0.12, 0.05, 2.4e-4),
         TrueObject("o2", "box", "brown", "cuboid", "paper", 0.02, 0.80, 0.07, 0.16, 1.3e-3),
         TrueObject("o3", "apple", "red", "ellipsoid", "natural", 0.21, 0.58, 0.06, 0.06, 2.0e-4)]


def test_twelve_writers_with_distinct_habits():
    assert len(WRITERS) == 12
    habits = {(s.order1, s.order2, s.order3, s.head, s.group_form, s.frames, s.name_roles) for s in WRITERS.values()}
    assert len(habits) == 12


@pytest.mark.parametrize("key", list(WRITERS))
def test_every_writer_renders_all_three_types(key):
    style = WRITERS[key]
    texts = set()
    for level in (1, 2, 3):
        assert set(style.order(level)) <= set(LEVEL_KINDS[level])
        for target in SCENE:
            rng = random.Random(f"{key}{level}{target.id}")
            ref = describe(target, SCENE, style, level, TruthMargins(), rng)
            assert ref is not None
            text = render(ref, style, rng)
            assert any(text.startswith(f.split("{np}")[0]) for f in style.frames)
            toks = set(text.replace("-", " ").replace("?", "").replace(",", "").replace(".", "").split())
            frame_toks = {t for f in style.frames for t in f.replace("{np}", " ").replace("?", "").split()}
            if level == 1:
                assert not (toks - frame_toks) & (words.all_attribute_tokens() | words.all_name_tokens()), text
            texts.add(text)
    assert len(texts) >= 6


def test_a_writer_cannot_prefer_a_forbidden_cue():
    bad = Style("bad", "uses names in type 1", order1=("name",), order2=(), order3=())
    with pytest.raises(ValueError, match="not allowed in type-1"):
        bad.order(1)


def test_hypernym_and_synonym_writers_go_beyond_the_catalogue_names():
    rng = random.Random(0)
    hyper = describe(SCENE[2], SCENE, WRITERS["hypernym"], 3, TruthMargins(), rng)
    assert hyper.head == "fruit"
    brand = describe(SCENE[0], SCENE, WRITERS["brand"], 3, TruthMargins(), random.Random(1))
    assert brand.head in ("soda can", "tin can", "tin")
    box = describe(SCENE[1], SCENE, WRITERS["brand"], 3, TruthMargins(), random.Random(1))
    assert box.head in ("cardboard box", "food box")


def test_vocabulary_covers_the_catalogue():
    from robot import catalogue, materials

    assert set(words.NAMES) == set(catalogue.NAMES)
    assert set(words.COLORS) == set(materials.COLORS)
    assert set(words.SHAPES) == set(materials.SHAPES)
    assert set(words.MATERIALS) == set(materials.MATERIALS)
    for table, labels in ((words.COLOR_WORDS, words.COLORS), (words.SHAPE_WORDS, words.SHAPES),
                          (words.MATERIAL_WORDS, words.MATERIALS)):
        assert set(table) == set(labels)
        for label, options in table.items():
            assert all(label in w.covers for w in options), label
    for name in words.NAMES:
        entry = catalogue.NAMES[name]
        basic = words.name_words(name, entry.typical_colors[0], entry.default_shape, entry.default_material)
        assert basic and basic[0].text == name and name in basic[0].covers
