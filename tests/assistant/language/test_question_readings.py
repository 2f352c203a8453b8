"""Question readings: every answerer has a wording, two-landmark forms, trailing "right now",
the speaker's "my left of", question words winning a typo, stacks named as wholes."""
from __future__ import annotations

import pytest

from assistant.language.lexicon import load_lexicon
from assistant.language.questions import parse_question
from assistant.language.stack_phrase import StackPhrase, read_stack_phrase
from assistant.language.wordings import strip_prefixes


def test_every_answerer_has_a_wording(config):
    """An answerer no wording reaches is dead code (the between / same forms once were)."""
    from assistant.dialog.answers import ANSWERERS
    assert set(ANSWERERS) <= set(load_lexicon(config).table("questions"))


@pytest.mark.parametrize("text,form,x,y", [
    ("what sits between the banana and the bottle", "between", "bottle", "banana"),
    ("is there anything between the cup and the box?", "between", "box", "cup"),
    ("does the red block have the same color as the blue block?", "same", "red(block)", "blue(block)"),
    ("are the cup and the bowl the same colour", "same", "cup", "bowl"),
])
def test_two_landmark_forms(config, text, form, x, y):
    q = parse_question(text, config=config)
    assert q is not None and q.form == form
    assert (q.x.annotation, q.y.annotation) == (x, y)


def test_same_reads_the_attribute(config):
    assert parse_question("is the cup the same shape as the bowl", config=config).attribute == "shape"


def test_trailing_phrases_go_whole():
    ends = ("right now", "now", "please")
    assert strip_prefixes("what is in your gripper right now".split(), [], ends) == "what is in your gripper".split()
    assert strip_prefixes("what is on the right".split(), [], ends) == "what is on the right".split()
    assert strip_prefixes("now".split(), [], ends) == ["now"]


def test_right_now_question(config):
    q = parse_question("what object is in your gripper right now", config=config)
    assert q is not None and q.form == "holding"


@pytest.mark.parametrize("text,rel", [("what's on my left side of the blue block", "right"),
                                      ("what is to my right of the cup?", "left"),
                                      ("what is on the left side of the cup?", "left")])
def test_my_side_is_the_speakers(config, text, rel):
    q = parse_question(text, config=config)
    assert q is not None and q.form == "relation" and q.relation == rel


def test_a_typo_of_a_question_word_reads_as_it(config):
    q = parse_question("what colr is the tape", config=config)
    assert q is not None and q.form == "attribute" and "color" in q.wording
    assert [(c.said, c.read_as) for c in q.corrections] == [("colr", "color")]


@pytest.mark.parametrize("phrase,want", [
    ("the tower of three", StackPhrase(3)), ("towers", StackPhrase(plural=True)),
    ("the stack of two blocks", StackPhrase(2)), ("the left tower", StackPhrase(side="left")),
    ("the pile on my left", StackPhrase(side="right")), ("the tallest stack", StackPhrase(side="tall")),
    ("stacks of blocks", StackPhrase(plural=True)),
    ("the red block", None), ("the blocks in the stack", None), ("the tower of three and the tower", None)])
def test_stack_phrases(config, phrase, want):
    assert read_stack_phrase(phrase, load_lexicon(config)) == want


def test_stack_slots_in_questions(config):
    q = parse_question("how many towers are there?", config=config)
    assert q is not None and q.form == "count" and q.stacks == {"x": StackPhrase(plural=True)}
    q = parse_question("what is between the tower of three and the tower of two", config=config)
    assert q is not None and q.form == "between" and q.stacks == {"y": StackPhrase(3), "x": StackPhrase(2)}
    assert parse_question("what is on the green block?", config=config).stacks == {}


@pytest.mark.parametrize("text,form,rel", [
    ("what is in front of the can?", "relation", "in_front_of"),         # not "in | front of the can"
    ("what is on the left of the cup", "relation", "left"),
    ("what is in the box", "contents", None),
    ("which object is closest to the cup", "relation", "nearest"),
    ("what is the closest thing to the box", "relation", "nearest"),
    ("what is directly behind the bottle", "relation", "behind"),
])
def test_a_relation_is_not_split_into_a_description(config, text, form, rel):
    q = parse_question(text, config=config)
    assert q is not None and (q.form, q.relation) == (form, rel)


@pytest.mark.parametrize("text,form", [
    ("what objects are lying around", "see"), ("tell me what you see", "see"),
    ("what are all the objects", "see"), ("which things can you see", "see"),
    ("what holds the apple", "which_container"), ("the pear is in which container", "which_container"),
    ("which bowl has the apple in it", "which_container"), ("in what is the apple", "which_container"),
    ("what is at the top of the tower", "on_top"), ("what is the top of the stack", "on_top"),
    ("what material is the box made of", "attribute"),
])
def test_more_wordings(config, text, form):
    q = parse_question(text, config=config)
    assert q is not None and q.form == form


@pytest.mark.parametrize("text,rel", [("what is behind the tape from my side", "in_front_of"),
                                      ("what's in front of the bucket from where i'm standing", "behind"),
                                      ("is the cup to the left of the box from my point of view", "right"),
                                      ("what is to the left of the cup from where you are", "left"),
                                      ("what is behind the tape", "behind")])
def test_from_my_side_turns_the_relation(config, text, rel):
    q = parse_question(text, config=config)
    assert q is not None and q.relation == rel


@pytest.mark.parametrize("text,form", [
    ("what have you got in your hand", "holding"), ("is there something in your gripper", "holding"),
    ("what is the robot holding", "holding"), ("tell me what you are holding", "holding"),
    ("is your gripper empty", "holding"), ("do you have the apple", "holding_check"),
    ("how many blocks are there altogether", "count"), ("how many objects do you see in total", "count"),
    ("do you see a mug anywhere", "exists")])
def test_holding_count_exists_wordings(config, text, form):
    q = parse_question(text, config=config)
    assert q is not None and q.form == form


def test_abilities_wordings(config):
    from assistant.language.intents import parse_intent
    for text in ("what kinds of things can you do", "what can you help me with"):
        assert parse_intent(text, config=config).act == "abilities", text
