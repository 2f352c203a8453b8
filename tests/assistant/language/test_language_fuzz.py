"""Fuzzing the parser and grounding: every input is a Command or one RobotAssistantError sentence.

Property-based (hypothesis, derandomised so the suite is deterministic): arbitrary unicode,
leniently decoded bytes, punctuation floods, word salad from the lexicon, every truncation
and word swap of real commands, very long and deeply nested input. Grounding runs on a
hand-built percept (no simulator), so thousands of parses stay fast.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from assistant.grounding.ground import ground_chain, ground_plural
from assistant.language.lexicon import load_lexicon
from assistant.language.parser import MAX_CHARS, parse
from perception.oracle import smoothed, catalogue_labels
from perception.records import PerceivedObject, Percept
from robot.errors import RobotAssistantError

FUZZ = settings(max_examples=150, deadline=None, derandomize=True,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
DATA = Path(__file__).resolve().parents[2] / "data" / "language" / "tune" / "expressions.yaml"
COMMANDS = [e["say"] for e in yaml.safe_load(DATA.read_text(encoding="utf-8"))][:120]


def _percept() -> Percept:
    labels = catalogue_labels()
    rows = [("block", "red", -0.2, 0.6), ("block", "blue", 0.0, 0.6), ("cup", "white", 0.2, 0.6),
            ("box", "brown", -0.1, 0.82), ("apple", "red", 0.15, 0.8), ("block", "green", 0.0, 0.6)]
    objs = []
    for k, (name, color, x, y) in enumerate(rows):
        z0 = 0.05 if k == 5 else 0.0                    # the green block stands on the blue one
        size = 0.15 if name == "box" else 0.05
        objs.append(PerceivedObject(
            segment=k, centroid=np.array([x, y, z0 + 0.025]), height=z0 + 0.05, width=size, volume=size * size * 0.05,
            points=np.zeros((0, 3)), colors=np.zeros((0, 3), np.uint8), top=np.array([x, y, z0 + 0.05]),
            labels={"name": smoothed(name, labels["name"]), "color": smoothed(color, labels["color"]),
                    "shape": smoothed("cuboid", labels["shape"]), "material": smoothed("wood", labels["material"])},
            id=f"o{k + 1}"))
    return Percept(objs)


PERCEPT = _percept()


def _answer(text: str, config, lexicon) -> None:
    """Parse and ground like the dialog; only RobotAssistantError may escape."""
    try:
        cmd = parse(text, lexicon, config)
        for ref in cmd.references:
            if ref.chain is None:
                continue
            if ref.plural:
                ground_plural(ref, PERCEPT, lexicon, config, previous=0)
            else:
                ground_chain(ref.chain, PERCEPT, lexicon, config, previous=0, definite=ref.definite)
    except RobotAssistantError as e:
        assert str(e) and "\n" not in str(e) and len(str(e)) < 600


@pytest.fixture(scope="module")
def lex(config):
    return load_lexicon(config)


@FUZZ
@given(st.text(max_size=120))
def test_arbitrary_unicode(config, lex, text):
    _answer(text, config, lex)


@FUZZ
@given(st.binary(max_size=120))
def test_bytes_decoded_leniently(config, lex, raw):
    _answer(raw.decode("utf-8", errors="replace"), config, lex)


@FUZZ
@given(st.lists(st.sampled_from(sorted(load_lexicon().vocabulary()) + [",", "?", "!", "...", "'s"]),
                max_size=25))
def test_word_salad(config, lex, words):
    _answer(" ".join(words), config, lex)


@FUZZ
@given(st.sampled_from(COMMANDS), st.integers(0, 40), st.integers(0, 40))
def test_truncations_and_swaps(config, lex, text, i, j):
    words = text.split()
    _answer(" ".join(words[: i % (len(words) + 1)]), config, lex)
    if len(words) > 1:
        a, b = i % len(words), j % len(words)
        words[a], words[b] = words[b], words[a]
        _answer(" ".join(words), config, lex)


@pytest.mark.parametrize("text", [
    "pick up the block " + "to the left of the block " * 30,
    "the cup " + "between the cup and " * 10 + "the bowl",
    "!" * 5000, "a" * (MAX_CHARS + 1), "the " * 1000 + "block", "grab", "pick up", "move", "put",
    "not not not not the red block", "the second second block", "the non non block",
    "between", "the block between", "the block between the cup and", "all both every two three blocks",
    "all the blocks that are not in the box", "the two blocks between the cup and the box",
    "all the things next to the cup", "every block that is not on the floor",
])
def test_hostile_inputs_are_refused_in_one_sentence(config, lex, text):
    _answer(text, config, lex)
