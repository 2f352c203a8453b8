"""The user lexicon's property words (hand-built labels): likelihood, file, lexicon and parsing."""
from __future__ import annotations

import numpy as np
import pytest

from assistant.language.lexicon import extended_lexicon
from assistant.language.parser import parse
from assistant.language.user_words import PROPERTY, TaughtLabel, UserWords, UserWordsError
from perception.records import PerceivedObject


def labels(name: str, color: str, shape: str = "cuboid", material: str = "wood") -> dict:
    other = {"name": "box", "color": "gray", "shape": "triangular", "material": "plastic"}
    out = {}
    for kind, lab in (("name", name), ("color", color), ("shape", shape), ("material", material)):
        out[kind] = {lab: 0.9, other[kind] if other[kind] != lab else "bag": 0.1}
    return out


def obj(seg: int, **kw) -> PerceivedObject:
    return PerceivedObject(segment=seg, centroid=np.array([0.1 * seg, 0.7, 0.025]), height=0.05, width=0.05,
                           volume=1e-4, points=np.zeros((0, 3)), colors=np.zeros((0, 3), np.uint8),
                           labels=labels(**kw), id=f"o{seg}")


RED_CAN = dict(name="can", color="red", shape="cylinder", material="metal")
RED_BLOCK = dict(name="block", color="red")
GREEN_BLOCK = dict(name="block", color="green")


def wobbly(*exemplars: dict) -> TaughtLabel:
    return TaughtLabel("wobbly", PROPERTY, [labels(**e) for e in exemplars])


def test_a_property_is_what_its_exemplars_share():
    word = wobbly(RED_CAN, RED_BLOCK)                 # they share only their colour
    assert word.likelihood(labels(**RED_BLOCK)) > 0.8
    assert word.likelihood(labels(name="bowl", color="red", shape="bowl", material="ceramic")) > 0.8
    assert word.likelihood(labels(**GREEN_BLOCK)) < 0.1
    one = wobbly(RED_CAN)                              # one example: everything about it counts
    assert one.likelihood(labels(**RED_CAN)) > 0.6
    assert one.likelihood(labels(**RED_BLOCK)) < 0.1


def test_a_property_counts_colour_fully_where_a_name_counts_it_half():
    seen = [labels(**RED_BLOCK)]
    prop = TaughtLabel("wobbly", PROPERTY, seen).likelihood(labels(**GREEN_BLOCK))
    name = TaughtLabel("keystone", "name", seen).likelihood(labels(**GREEN_BLOCK))
    assert prop < name


def test_teaching_records_perception_labels_and_recognise_adds_the_property_kind():
    words = UserWords(None)
    a, b, c = obj(0, **RED_CAN), obj(1, **RED_BLOCK), obj(2, **GREEN_BLOCK)
    words.teach("wobbly", PROPERTY, a)
    words.teach("wobbly", PROPERTY, b)
    words.recognise([a, b, c])
    assert set(words.labels["wobbly"].exemplars[0]) == {"name", "color", "shape", "material"}
    assert b.labels[PROPERTY]["wobbly"] > 0.8 > 0.1 > c.labels[PROPERTY]["wobbly"]
    words.teach("wobbly", PROPERTY, c)                 # the recognised likelihood is not an exemplar label
    assert all(PROPERTY not in e for e in words.labels["wobbly"].exemplars)


def test_a_word_keeps_its_kind_and_kinds_are_checked():
    words = UserWords(None)
    words.teach("gizmo", "name", obj(0, **RED_CAN))
    with pytest.raises(UserWordsError, match="already a taught name word; forget it first"):
        words.teach("gizmo", PROPERTY, obj(1, **RED_BLOCK))
    with pytest.raises(UserWordsError, match="kinds are"):
        words.teach("heavy", "weight", obj(1, **RED_BLOCK))
    assert words.kind_of("gizmo") == "name" and words.kind_of("heavy") is None


def test_round_trip_keeps_properties_and_count(tmp_path):
    path = tmp_path / "words.yaml"
    words = UserWords(path)
    words.teach("wobbly", PROPERTY, obj(0, **RED_CAN))
    words.teach("gizmo", "name", obj(1, **RED_BLOCK))
    words.alias("ruby", "color", "red")
    words.save()
    text = path.read_text()
    assert "properties:" in text and "count: 3" in text
    back = UserWords.load(path)
    assert back.kind_of("wobbly") == PROPERTY and back.kind_of("gizmo") == "name"
    assert back.labels["wobbly"].exemplars == words.labels["wobbly"].to_dict()["exemplars"]
    assert back.synonyms == {"ruby": ("color", "red")}


def test_a_file_from_before_properties_still_loads(tmp_path):
    path = tmp_path / "words.yaml"
    path.write_text("version: 1\nnames:\n  widget:\n    exemplars:\n    - name: {tape: 0.9}\n"
                    "colors: {}\nsynonyms:\n  ruby: {kind: color, label: red}\ncount: 2\n")
    words = UserWords.load(path)
    assert words.kind_of("widget") == "name" and words.known("ruby")
    assert not [t for t in words.labels.values() if t.kind == PROPERTY]


def test_a_property_missing_from_the_count_is_reported(tmp_path):
    path = tmp_path / "words.yaml"
    path.write_text("version: 1\nproperties:\n  wobbly:\n    exemplars:\n    - color: {red: 0.9}\ncount: 0\n")
    with pytest.raises(UserWordsError, match="count is 0 but the file holds 1 words"):
        UserWords.load(path)


def test_a_property_word_is_a_modifier_before_and_after_the_head(config):
    words = UserWords(None)
    words.teach("wobbly", PROPERTY, obj(0, **RED_CAN))
    lex = extended_lexicon(config, words)
    assert "wobbly" in lex.table("properties") and "wobbly" not in lex.surface["name"]
    for text in ("pick up the wobbly block", "pick up the block that is wobbly"):
        node = parse(text, lex, config).target.chain.target_node
        assert node.props == ["wobbly"] and node.name == "block", text
    assert parse("pick up the wobbly one", lex, config).target.chain.target_node.props == ["wobbly"]
    words.forget("wobbly")
    assert "wobbly" not in extended_lexicon(config, words).table("properties")


def test_a_relative_clause_keeps_a_form_property(config):
    node = parse("pick up the block that is flat", config=config).target.chain.target_node
    assert node.props == ["flat"]
