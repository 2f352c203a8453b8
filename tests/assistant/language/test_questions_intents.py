"""Questions and conversation acts read from whole utterances (lexicon wordings + the command grammar for slots)."""
from __future__ import annotations

import pytest

from assistant.language.intents import parse_intent
from assistant.language.lexicon import load_lexicon
from assistant.language.questions import looks_like_question, parse_question
from assistant.language.wordings import bindings, compile_wordings

QUESTIONS = [
    ("what is in the brown box?", "contents", None, "brown(box)", None),
    ("is there anything in the bowl?", "exists_in", None, "bowl", None),
    ("how many red blocks are there?", "count", "red(block)", None, None),
    ("how many things are in the white box?", "count", "object", "white(box)", "in"),
    ("where is the cup?", "where", "cup", None, None),
    ("where's the apple", "where", "apple", None, None),
    ("what are you holding?", "holding", None, None, None),
    ("what is on the green block?", "on_top", None, "green(block)", None),
    ("what is to the left of the bowl?", "relation", None, "bowl", "left"),
    ("which box is the apple in?", "which_container", "apple", None, None),
    ("what colour is the cup?", "attribute", "cup", None, None),
    ("is the red block bigger than the blue one?", "compare", "red(block)", "blue(object)", None),
    ("what can you see?", "see", None, None, None),
    ("could you tell me what's in the box", "contents", None, "box", None),
    ("is the block on the left to the right of the cup", "check", "leftmost(block)", "cup", "right"),
    ("what colour's the tape", "attribute", "tape", None, None),                  # 's after a wh-phrase is "is"
    ("which container's the yellow block in", "which_container", "yellow(block)", None, None),
    ("could you list everything you see", "see", None, None, None),
    ("what's on the counter?", "see", None, None, None),
    ("how many containers are there on the floor", "count", "container", None, None),
    ("how many bits of fruit are there?", "count", "fruit", None, None),
    ("what's that in your hand?", "holding", None, None, None),
    ("would you call the black mug big or small", "attribute", "black(mug)", None, None),
    ("the blue triangle, what's it made out of?", "attribute", "blue(triangular(object))", None, None),
    ("where's the purple block gone", "where", "purple(block)", None, None),
    ("which block is on top of the dark green block", "on_top", None, "dark green(block)", None),
]


@pytest.mark.parametrize("text,form,x,y,rel", QUESTIONS, ids=[q[0] for q in QUESTIONS])
def test_questions(config, text, form, x, y, rel):
    q = parse_question(text, config=config)
    assert q is not None and q.form == form
    assert (q.x.annotation if q.x else None) == x
    assert (q.y.annotation if q.y else None) == y
    assert q.relation == rel


@pytest.mark.parametrize("text", ["pick up the red block", "sort the blocks", "what does sort mean?", "what is sort",
                                  "hello", "put it in the box"])
def test_not_questions(config, text):
    assert parse_question(text, config=config) is None


INTENTS = [("hello", "greet", None, None), ("hi!", "greet", None, None), ("thanks", "thanks", None, None),
           ("thank you so much", "thanks", None, None), ("help", "help", None, None),
           ("what can you do?", "abilities", None, None), ("what do you know how to do?", "abilities", None, None),
           ("undo", "undo", None, None), ("undo that", "undo", None, None), ("undo the last two moves", "undo", 2, None),
           ("undo everything", "undo", -1, None), ("no, the other one", "other", None, None),
           ("no, the left one", "other", None, "leftmost(object)"), ("put it back", "put_back", None, None),
           ("do it again", "again", None, None), ("again with the blue block", "again", None, "blue(block)"),
           ("what did you do?", "history", None, None)]


@pytest.mark.parametrize("text,act,count,ref", INTENTS, ids=[i[0] for i in INTENTS])
def test_intents(config, text, act, count, ref):
    it = parse_intent(text, config=config)
    assert it is not None and it.act == act and it.count == count
    assert (it.reference.annotation if it.reference else None) == ref


@pytest.mark.parametrize("text", ["pick up the red block", "sort the blocks", "no", "where is the cup"])
def test_not_intents(config, text):
    assert parse_intent(text, config=config) is None


def test_every_question_form_has_an_answerer(config):
    """The registry walk: each lexicon question form is answerable (a missing one is a lexicon bug)."""
    from assistant.dialog.answers import ANSWERERS
    lex = load_lexicon(config)
    assert set(lex.table("questions")) <= set(ANSWERERS)
    from assistant.language.intents import ACTS
    assert set(lex.table("conversation")) == set(ACTS)


def test_bindings_prefer_the_longest_first_description():
    tables = {"<rel>": {"on": "on", "to the right of": "right"}}
    words = "is the block on the left to the right of the cup".split()
    got = list(bindings(("is", "<x>", "<rel>", "<y>"), words, tables))
    assert got[0] == {"<x>": "the block on the left", "<rel>": "to the right of", "<y>": "the cup"}
    assert {"<x>": "the block", "<rel>": "on", "<y>": "the left to the right of the cup"} in got


def test_wordings_order_most_literal_first():
    ws = compile_wordings({"a": ["what is <x>"], "b": ["what is in your hand", "what is in <y>"]}, set())
    assert [w.text for w in ws] == ["what is in your hand", "what is in <y>", "what is <x>"]


def test_looks_like_question():
    assert looks_like_question("can you juggle?") and looks_like_question("is there a cup")
    assert not looks_like_question("sort the blocks")
