"""Lexicon: synonyms, hypernyms, colour neighbours, vocabulary, validation errors."""
from __future__ import annotations

import pytest

from assistant.language.lexicon import GROUP_ORDER, load_lexicon, parse_lexicon
from assistant.language.errors import LanguageError
from robot.errors import ConfigError


@pytest.fixture(scope="module")
def lex(config):
    return load_lexicon(config)


@pytest.mark.parametrize("kind,word,canon", [
    ("name", "soda", "can"), ("name", "coke", "can"), ("name", "tin can", "can"), ("name", "soda can", "can"),
    ("name", "cube", "block"), ("name", "roll of tape", "tape"), ("name", "tape roll", "tape"),
    ("name", "cardboard box", "box"), ("name", "food box", "box"), ("name", "blocks", "block"),
    ("name", "boxes", "box"), ("color", "grey", "gray"), ("group", "biggest", "largest"),
    ("group", "tallest", "highest"), ("group", "thinnest", "narrowest"), ("shape", "cylindrical", "cylinder"),
    ("shape", "triangle", "triangular"), ("shape", "rectangular", "rectangular"), ("shape", "round", "round"), ("shape", "circle", "circular"),
    ("material", "wooden", "wood"), ("color", "light blue", "light blue"), ("binary", "in front of", "in_front_of"),
])
def test_canonical(lex, kind, word, canon):
    assert lex.canonical(kind, word) == canon


def test_kinds(lex):
    assert lex.kind_of("soda") == "name"
    assert lex.kind_of("grey") == "color"
    assert lex.kind_of("leftmost") == "group"
    assert lex.kind_of("left") == "binary"           # the canonical binary label wins
    assert set(lex.kinds_of("orange")) == {"name", "color"}
    assert lex.kind_of("purplish") is None


def test_label_weights(lex):
    assert lex.label_weights("name", "fruit") == {"apple": 1.0, "banana": 1.0, "orange": 1.0, "pear": 1.0}
    container = lex.label_weights("name", "container")
    assert set(container) == {"box", "bowl", "bucket", "cup", "mug", "jar", "bottle"}
    assert lex.label_weights("shape", "round") == {"circular": 1.0, "ellipsoid": 1.0, "cylinder": 1.0}
    assert lex.label_weights("shape", "rectangular") == {"rectangle": 1.0, "cuboid": 1.0}
    gray = lex.label_weights("color", "grey")
    assert gray["gray"] == 1.0 and 0 < gray["silver"] < 1
    assert lex.label_weights("color", "brown")["orange"] < 1.0
    assert lex.label_weights("name", "block") == {"block": 1.0}
    assert lex.is_container("box") and not lex.is_container("block") and not lex.is_container("bottle") and lex.is_container("container")


def test_every_label_maps_to_itself(lex):
    for kind, labels in lex.labels.items():
        for label in labels:
            assert lex.canonical(kind, label) == label
            assert lex.label_weights(kind, label)[label] == 1.0
    for g in GROUP_ORDER:
        assert lex.canonical("group", g) == g


def test_vocabulary_covers_domain_words(lex):
    vocab = lex.vocabulary()
    for w in ("pick", "up", "leftmost", "backmost", "cup", "soda", "grey", "sort", "cancel", "front", "of"):
        assert w in vocab, w
    assert "purplish" not in vocab and not any("{" in w or " " in w for w in vocab)


def test_unknown_word_named(lex):
    with pytest.raises(LanguageError) as err:
        lex.canonical("color", "purplish")
    assert err.value.word == "purplish" and "purplish" in str(err.value)


def test_validation_names_the_key():
    with pytest.raises(ConfigError, match="colour"):
        parse_lexicon({"colour": {}}, "x.yaml")


def test_labels_match_robot_catalogue(lex):
    from assistant.language.lexicon import catalogue_labels

    for kind, labels in catalogue_labels().items():
        assert set(lex.labels[kind]) == set(labels), kind


def test_catalogue_mismatch_is_reported():
    import yaml

    data = yaml.safe_load(open(load_lexicon().source, encoding="utf-8"))
    data["labels"]["color"] = [c for c in data["labels"]["color"] if c != "silver"]
    with pytest.raises(ConfigError, match="labels.color.*silver"):
        parse_lexicon(data, "x.yaml", {"color": tuple(data["labels"]["color"]) + ("silver",)})
