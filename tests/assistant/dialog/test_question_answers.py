"""Answers on hand-built percepts: stacks as wholes, the two-landmark forms, an attribute word
winning over "kind", a description its object is not, and what "containers" are."""
from __future__ import annotations

import numpy as np
import pytest

from assistant.dialog.answers import AnswerContext, answer_question, attribute_kind
from assistant.dialog.naming import Layout
from assistant.dialog.resolve import Resolver, misfit
from assistant.dialog.stacks import find_stacks, select
from assistant.language.lexicon import load_lexicon
from assistant.language.questions import parse_question
from assistant.language.stack_phrase import StackPhrase
from perception.records import PerceivedObject, Percept


def obj(seg, x, y, color, name="block", w=0.05, h=0.05, z0=0.0, shape="cuboid", pc=0.95):
    labels = {"name": {name: 0.95, "can": 0.05}, "color": {color: pc, "gray": 1 - pc},
              "shape": {shape: 0.9, "cuboid" if shape != "cuboid" else "cylinder": 0.1},
              "material": {"wood": 0.9, "plastic": 0.1}}
    return PerceivedObject(segment=seg, centroid=np.array([x, y, z0 + h / 2]), height=z0 + h, width=w,
                           volume=w * w * h, points=np.zeros((0, 3)), colors=np.zeros((0, 3), np.uint8),
                           top=np.array([x, y, z0 + h]), labels=labels, id=f"o{seg}")


@pytest.fixture(scope="module")
def towers():
    """A tower of three on the left (green, red, yellow), a tower of two in the middle (blue, white),
    a black triangular block on the right, an orange block and a bowl at the back."""
    return Percept([obj(0, -0.18, 0.62, "green"), obj(1, -0.18, 0.62, "red", z0=0.05),
                    obj(2, -0.18, 0.62, "yellow", z0=0.10), obj(3, 0.04, 0.62, "blue"),
                    obj(4, 0.04, 0.62, "white", z0=0.05, shape="cylinder"),
                    obj(5, 0.24, 0.60, "black", shape="triangular"), obj(6, -0.12, 0.85, "orange"),
                    obj(7, 0.10, 0.85, "green", "bowl", w=0.16, h=0.06), obj(8, 0.24, 0.85, "white", "cup", w=0.07, h=0.09)])


@pytest.fixture(scope="module")
def ask(config, towers):
    resolver = Resolver(config, load_lexicon(config))

    def run(text):
        q = parse_question(text, config=config)
        assert q is not None, text
        return answer_question(q, AnswerContext(towers, resolver))
    return run


def ids(a):
    return sorted(o.id for o in a.objects)


def test_find_stacks_bottom_first(towers):
    stacks = find_stacks(Layout(towers))
    assert [[m.id for m in s.members] for s in stacks] == [["o0", "o1", "o2"], ["o3", "o4"]]
    assert [s.base.id for s in select(stacks, StackPhrase(2))] == ["o3"]
    assert [s.base.id for s in select(stacks, StackPhrase(side="right"))] == ["o3"]
    assert [s.base.id for s in select(stacks, StackPhrase(side="tall"))] == ["o0"]
    assert select(stacks, StackPhrase(4)) == []


def test_stacks_counted_and_asked_about(ask):
    assert ask("how many towers are there?").count == 2
    assert ask("how many stacks of three are there?").count == 1
    assert ask("is there a tower of four?").yes is False
    assert ids(ask("what's on top of the stack of two")) == ["o4"]
    assert ids(ask("what is on top of the tower of three?")) == ["o2"]
    assert ask("how many blocks are in the tower of three?").count == 3
    assert ask("what is on top of the tower of five?").refused
    a = ask("what is on top of the tower?")
    assert a.question and {o.id for o in a.candidates} == {"o0", "o3"} and a.asked_slot == "y"


def test_between_two_stacks_and_two_objects(ask):
    assert ids(ask("what is between the tower of three and the tower of two")) == []
    assert ids(ask("what is between the orange block and the cup")) == ["o7"]


def test_between_one_plural_landmark_of_two(config):
    """"What's between the two boxes?" takes the boxes as the two landmarks; three boxes is no pair."""
    resolver = Resolver(config, load_lexicon(config))
    two = Percept([obj(0, -0.2, 0.7, "brown", "box", w=0.16, h=0.07), obj(1, 0.2, 0.7, "white", "box", w=0.16, h=0.07),
                   obj(2, 0.0, 0.7, "green", "pear"), obj(3, 0.0, 0.55, "red")])

    def ask(percept, text):
        return answer_question(parse_question(text, config=config), AnswerContext(percept, resolver))
    assert ids(ask(two, "what's between the two boxes?")) == ["o2"]
    three = Percept(list(two.objects) + [obj(4, 0.0, 0.9, "blue", "box", w=0.16, h=0.07)])
    a = ask(three, "what's between the two boxes?")
    assert a.refused and "3 boxes" in a.sentence, a.sentence


def test_same_attribute(ask):
    assert ask("does the black block have the same colour as the orange block?").yes is False
    assert ask("is the blue block the same shape as the orange block?").yes is True


def test_an_attribute_word_wins_over_kind(ask):
    assert attribute_kind("what kind of shape does <x> have") == "shape"
    assert attribute_kind("what kind of material is <x>") == "material"
    assert attribute_kind("what kind of object is <x>") == "name"
    assert ask("what kind of shape does the black block have").value == "triangular"


def test_a_description_its_object_is_not(config, ask, towers):
    lex = load_lexicon(config)
    q = parse_question("what is on the brown block", config=config)
    assert misfit(q.y, towers.objects[6], lex) == "brown"            # orange: a neighbour, not brown
    assert ask("what is on the brown block").refused
    unsure = obj(9, 0.0, 0.7, "brown", pc=0.45)                        # brown, but not sure of it
    assert misfit(q.y, unsure, lex) is None
    assert ids(ask("what is on the green block")) == ["o1"]


def test_containers_are_the_open_ones(ask):
    """A cup is a container only loosely: "how many containers" counts the bowl, not the cup."""
    assert ids(ask("how many containers can you see?")) == ["o7"]


def test_nearest_is_one_object(ask):
    assert ids(ask("which object is closest to the black block")) == ["o3"]
    assert ids(ask("what is nearest to the orange block?")) == ["o7"]       # edge to edge: the wide bowl


def test_is_your_hand_empty_asks_the_opposite(config, towers):
    resolver = Resolver(config, load_lexicon(config))

    def run(text, held=None):
        return answer_question(parse_question(text, config=config), AnswerContext(towers, resolver, held=held))
    assert run("is your hand empty?").yes is True
    assert run("is your hand empty?", held=towers.objects[5]).yes is False
    assert run("are you holding anything?").yes is False
    assert run("are you holding anything?", held=towers.objects[5]).yes is True


def test_taller_compares_the_objects_own_heights(ask):
    """The yellow block tops the tower of three (15 cm up) but is 5 cm tall itself: the 9 cm cup is taller."""
    assert ask("is the yellow block taller than the cup?").yes is False
    assert ask("is the cup taller than the yellow block?").yes is True
