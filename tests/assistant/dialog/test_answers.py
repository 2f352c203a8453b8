"""Answers to questions on hand-built percepts with known answers (real parser and grounding; nothing moves)."""
from __future__ import annotations

import numpy as np
import pytest

from assistant.dialog.answers import AnswerContext, answer_question
from assistant.dialog.history import MoveRecord, find_moved
from assistant.dialog.naming import Layout
from assistant.dialog.resolve import Resolver
from assistant.language.lexicon import load_lexicon
from assistant.language.questions import parse_question
from perception.records import PerceivedObject, Percept


def obj(seg, x, y, color, name="block", w=0.05, h=0.05, z0=0.0, p=0.95):
    labels = {"name": {name: p, "box" if name != "box" else "block": (1 - p) / 2, "can": (1 - p) / 2},
              "color": {color: 0.95, "gray": 0.05}, "shape": {"cuboid": 0.9, "triangular": 0.1},
              "material": {"wood": 0.9, "plastic": 0.1}}
    return PerceivedObject(segment=seg, centroid=np.array([x, y, z0 + h / 2]), height=z0 + h, width=w,
                           volume=w * w * h, points=np.zeros((0, 3)), colors=np.zeros((0, 3), np.uint8),
                           top=np.array([x, y, z0 + h]), labels=labels, id=f"o{seg}")


@pytest.fixture(scope="module")
def scene():
    """Two red blocks (left, right), a green block in front, a white box at the back holding a blue block."""
    return Percept([obj(0, -0.20, 0.70, "red"), obj(1, 0.20, 0.70, "red"), obj(2, 0.0, 0.58, "green"),
                    obj(3, 0.0, 0.84, "white", "box", w=0.16, h=0.07),
                    obj(4, 0.0, 0.84, "blue", w=0.04, h=0.04, z0=0.01)])


@pytest.fixture(scope="module")
def ask(config, scene):
    resolver = Resolver(config, load_lexicon(config))

    def run(text, held=None):
        q = parse_question(text, config=config)
        assert q is not None, text
        return answer_question(q, AnswerContext(scene, resolver, held=held))
    return run


def ids(a):
    return sorted(o.id for o in a.objects)


def test_contents_count_and_exists(ask):
    assert ids(ask("what is in the white box?")) == ["o4"]
    assert ask("how many red blocks are there?").count == 2
    assert ask("how many things are in the white box?").count == 1
    assert ask("is there anything in the box?").yes is True
    assert ask("is the box empty?").yes is False
    assert ask("is there a yellow block?").yes is False


def test_where_names_a_landmark_not_metres(ask):
    a = ask("where is the blue block?")
    assert a.about.id == "o4" and "in the white box" in a.sentence and " m " not in a.sentence


def test_which_container_and_attribute(ask):
    assert ask("which box is the blue block in?").about.id == "o3"
    assert ask("what colour is the block in the front?").value == "green"
    assert ask("what is the white thing?").value == "box"


def test_relation_compare_and_holding(ask, scene):
    assert ids(ask("what is to the left of the green block?")) == ["o0"]
    assert ask("is the box bigger than the green block?").yes is True
    assert ask("is the red block on the left closer to me than the box?").yes is False
    assert ask("what are you holding?").yes is False
    assert ids(ask("what are you holding?", held=scene.objects[2])) == ["o2"]


def test_ambiguous_asks_and_missing_refuses(ask):
    a = ask("what colour is the block?")
    assert a.question and len(a.candidates) >= 2
    assert ask("where is the banana?").refused


def test_refer_tells_look_alikes_apart(scene):
    lay = Layout(scene)
    assert lay.refer(scene.objects[0]) == "the red block on the left"
    assert lay.refer(scene.objects[2]) == "the green block"
    unsure = obj(5, 0.1, 0.6, "white", "mug", p=0.4)
    assert "probably a mug" in Layout(Percept([unsure])).refer(unsure)


def test_find_moved_takes_the_top_of_what_stands_there(scene):
    rec = MoveRecord("the blue block", 0.04, 0.04, np.array([0.1, 0.6, 0.0]), np.array([0.0, 0.84, 0.01]))
    assert find_moved(scene, rec).id == "o4"
    far = MoveRecord("x", 0.05, 0.05, np.zeros(3), np.array([0.3, 0.9, 0.0]))
    assert find_moved(scene, far) is None
