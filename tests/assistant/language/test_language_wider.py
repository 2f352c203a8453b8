"""The wider referring language: each construction parses to its chain parts (modifiers.py, spelling.py)."""
from __future__ import annotations

import pytest

from assistant.language.parser import parse
from assistant.language.spelling import Speller, distance
from assistant.language.errors import LanguageError


@pytest.mark.parametrize("text,expect", [
    ("pick up the second block from the left", "pick target=2:leftmost(block)"),
    ("the third nearest block", "answer target=3:foremost(block)"),
    ("the 2nd largest box", "answer target=2:largest(box)"),
    ("the block third from the right", "answer target=3:rightmost(block)"),
    ("the last block", "answer target=-1:(block)"),
    ("the second block in the back row", "answer target=2:(back_row(block))"),
    ("the middle block", "answer target=middle(block)"),
    ("the block between the cup and the bowl", "answer target=block(between[bowl](cup))"),
    ("the block that is not red", "answer target=not_red(block)"),
    ("the non red block", "answer target=not_red(block)"),
    ("the one that is not in the box", "answer target=object(not_in(box))"),
    ("the other block", "answer target=other(block)"),
    ("the leftmost block in the back row", "answer target=leftmost(back_row(block))"),
    ("the block on my left", "answer target=speaker_leftmost(block)"),
    ("the block next to the mug", "answer target=block(near(mug))"),
    ("the block farthest from the cup", "answer target=block(farthest(cup))"),
    ("the block on top of the green block", "answer target=block(on(green(block)))"),
    ("the red block in the box", "answer target=red(block(in(box)))"),
    ("the empty box", "answer target=empty(box)"),
    ("the box with the red block in it", "answer target=box(contains(red(block)))"),
    ("the box without a red block in it", "answer target=box(not_contains(red(block)))"),
    ("the box that doesn't have a red block in it", "answer target=box(not_contains(red(block)))"),
    ("the bowl with no apple in it", "answer target=bowl(not_contains(apple))"),
    ("the box without anything in it", "answer target=empty(box)"),
    ("get the silver can off the table", "pick target=on_surface(silver(can))"),
    ("the green block that is on the floor", "answer target=on_surface(green(block))"),
    ("the flat block", "answer target=flat(block)"),
    ("the block taller than the blue block", "answer target=block(taller(blue(block)))"),
    ("both cups", "answer target=cup[pl]"),
    ("would you mind handing me the mug on the right", "pick target=rightmost(mug)"),
    ("i'd like the yellow block", "pick target=yellow(block)"),
    ("bring me the mug", "pick target=mug"),
    ("next, take the rightmost mug", "pick target=rightmost(mug)"),
    ("go get the small blue block", "pick target=smallest(blue(block))"),
    ("would you be so kind as to fetch the purple block", "pick target=purple(block)"),
    ("the mugs that aren't red", "answer target=not_red(mug)[pl]"),
    ("what's between the cup and the bottle", "answer target=object(between[bottle](cup))[pl]"),   # what: all that fit
    ("the middle one of the three white cups", "answer target=middle(white(cup))"),
    ("the block in the centre of the three at the back", "answer target=middle(first3_backmost(block))"),
    ("not the blue cup, the other cup", "answer target=not_blue(other(cup))"),
    ("not that green block, the other one", "answer target=other(green(block))"),
    ("the group on my left", "answer target=my_left_group(object)[pl]"),
    ("the second thing from my right in the front row", "answer target=2:speaker_rightmost(front_row(object))"),
    ("the cup halfway down the left column", "answer target=middle(left_column(cup))"),
    ("the loose block closest to the short stack", "answer target=loose(block(closest(short_stack(object))))"),
    ("the two stacked blocks", "answer target=in_stack(block)[pl]"),
    ("the third thing on the diagonal counting from the front", "answer target=3:foremost(diagonal(object))"),
    ("the object in the back left corner", "answer target=leftmost(backmost(object))"),
    ("the block at the far end of the column", "answer target=backmost(column(block))"),
    ("the second block from the left at the front", "answer target=2:leftmost(front_row(block))"),
    ("from my side, the leftmost block", "answer target=speaker_leftmost(block)"),
    ("the last block of the back row, the one on your right", "answer target=1:rightmost(back_row(block))"),
    ("whichever block is farthest from the mug", "answer target=block(farthest(mug))"),
])
def test_wider_constructions(config, text, expect):
    assert parse(text, config=config).summary() == expect


def test_counts_and_definiteness(config):
    ref = parse("the two red blocks on the left", config=config).target
    assert ref.count == 2 and ref.plural and ref.definite
    ref = parse("three blocks", config=config).target
    assert ref.count == 3 and not ref.definite
    assert not parse("a big red block", config=config).target.definite


def test_speaker_viewpoint_is_marked(config):
    assert parse("the cup on my left", config=config).target.viewpoint == "speaker"
    assert parse("the cup on your left", config=config).target.viewpoint is None
    assert parse("the group on my left", config=config).target.viewpoint == "speaker"
    assert parse("from my side, the leftmost cup", config=config).target.viewpoint == "speaker"


def test_a_leading_speaker_frame_leaves_what_is_said_of_the_robot():
    ref = parse("from my side, the second block from the right in the row nearest you", config=config_()).target
    assert ref.annotation == "2:speaker_rightmost(front_row(block))"


def config_():
    from robot.config import load_config
    return load_config()


def test_typos_prefer_a_doubled_letter_and_reference_words(config):
    assert parse("the aple in the bowl", config=config).summary() == "answer target=apple(in(bowl))"
    assert parse("the blcok on tpo of the red one", config=config).summary() == "answer target=block(on(red(object)))"


def test_typos_are_read_and_reported(config):
    cmd = parse("pick up the blok", config=config)
    assert cmd.summary() == "pick target=block"
    assert [c.sentence() for c in cmd.corrections] == ["I read 'blok' as 'block'."]
    with pytest.raises(LanguageError, match="fox"):
        parse("pick up the fox", config=config)            # an English word is not a typo
    assert parse("what is sorting", config=config).kind == "query_task"


def test_speller_rules():
    assert distance("blcok", "block") == 1 and distance("blok", "block") == 1 and distance("abc", "xyz") == 3
    sp = Speller({"block", "box", "red", "cup", "cups", "mug", "bug"})
    assert sp.correct(["rd"])[0] == ["red"]
    assert sp.correct(["cupp"])[0] == ["cup"]                # cup / cups: one word, no question
    assert sp.correct(["the"])[0] == ["the"]


def test_rare_english_words_one_edit_from_a_much_commoner_word_are_typos():
    sp = Speller({"block", "box", "blue", "bowl", "cup", "apple", "pink"})
    fixed, fixes = sp.correct(["blu", "bowel", "cpu", "apel"])
    assert fixed == ["blue", "bowl", "cup", "apple"]
    assert [f.sentence() for f in fixes][0] == "I read 'blu' as 'blue'."
    assert sp.correct(["ping"])[0] == ["ping"]             # pink is not commoner enough
    assert sp.correct(["fox"])[0] == ["fox"]               # an ordinary word stays itself
    assert sp.correct(["apes"])[0] == ["apes"]             # two edits from "apple": no
    assert Speller({"floor"}).correct(["florp"])[0] == ["florp"]   # two edits, no doubled letter dropped


def test_middle_of_a_side_and_the_very_middle(config):
    assert parse("the thing in the middle of the front", config=config).summary() == "answer target=middle(front_row(object))"
    assert parse("the block in the middle of the left", config=config).summary() == "answer target=middle(left_group(block))"
    assert parse("grab the block in the very middle of the grid", config=config).summary() == "pick target=middle(group(block))"
    assert parse("the very last block", config=config).summary() == "answer target=-1:(block)"


def test_a_distance_superlative_before_the_noun(config):
    assert parse("get me the nearest thing to the tape", config=config).summary() == "pick target=object(closest(tape))"
    assert parse("the closest red block to the bowl", config=config).summary() == "answer target=red(block(closest(bowl)))"
    assert parse("the farthest block from the cup", config=config).summary() == "answer target=block(farthest(cup))"
    assert parse("the closest to the cup", config=config).summary() == "answer target=object(closest(cup))"
    assert parse("the nearest block to you", config=config).summary() == "answer target=foremost(block)"


def test_a_pair_is_two(config):
    from assistant.language.openers import pairs
    assert pairs("the red pair".split()) == "the two red ones".split()
    assert pairs("a pair of cups".split()) == "two cups".split()
    assert pairs("the white pair of mugs".split()) == "the two white mugs".split()
    assert parse("pick up the red pair", config=config).summary() == "pick target=red(object)[pl]"


def test_a_cue_that_cannot_attach_is_refused(config):
    with pytest.raises(LanguageError):
        parse("pick up the green block that is glorp", config=config)
