"""Each construction of the command grammar parses to the expected annotation and action frame."""
from __future__ import annotations

import pytest

from assistant.language.command import Command
from assistant.language.parser import parse, parse_reference, parse_sequence, task_lemma
from assistant.language.errors import LanguageError


@pytest.fixture(scope="module")
def p(config):
    return lambda text: parse(text, config=config)


# (sentence, Command.summary()) — the summary lists kind, task, criterion, target, destination.
CASES = [
    # the paper's sentences (§4.4, Fig. 11)
    ("pick up the cup that is to the right of the leftmost block", "pick target=cup(right(leftmost(block)))"),
    ("Pick up the red object.", "pick target=red(object)"),
    ("Put it down to the rightmost green block.", "put target=it dest=on(rightmost(green(block)))"),
    ("Pick up the yellow block.", "pick target=yellow(block)"),
    ("Put it down to the ground that is in front of the blue block.",
     "put target=it dest=ground:in_front_of(blue(block))"),
    ("Put it down to the leftmost red block.", "put target=it dest=on(leftmost(red(block)))"),
    # group relations and their wordings
    ("pick up the red block on the right", "pick target=rightmost(red(block))"),
    ("grab the block at the back", "pick target=backmost(block)"),
    ("take the cup in the front", "pick target=foremost(cup)"),
    ("lift the block nearest to you", "pick target=foremost(block)"),
    ("get the farthest block", "pick target=backmost(block)"),
    ("pick up the biggest bowl", "pick target=largest(bowl)"),
    ("pick up the tallest bottle", "pick target=highest(bottle)"),
    ("pick up the shortest bottle", "pick target=lowest(bottle)"),
    ("pick up the thinnest can", "pick target=narrowest(can)"),
    ("pick up the widest box", "pick target=widest(box)"),
    ("pick up the tiniest apple", "pick target=smallest(apple)"),
    ("the leftmost and foremost object", "answer target=leftmost(foremost(object))"),
    ("pick up the leftmost one of the red blocks", "pick target=leftmost(red(block))"),
    # binary relations, relative clauses, chains of landmarks
    ("pick up the block on the left of the cup", "pick target=block(left(cup))"),
    ("pick up the block which is behind the bowl", "pick target=block(behind(bowl))"),
    ("pick up the mug that's in front of the jar", "pick target=mug(in_front_of(jar))"),
    ("grab the one behind the box", "pick target=object(behind(box))"),
    ("pick up the cup which is behind the red block that is to the right of the leftmost bowl",
     "pick target=cup(behind(red(block(right(leftmost(bowl))))))"),
    ("the block which is red", "answer target=red(block)"),
    ("pick up the block that is the furthest to the right", "pick target=rightmost(block)"),
    ("pick up the block right behind the cup", "pick target=block(behind(cup))"),
    ("pick up the block right of the cup", "pick target=block(right(cup))"),
    ("pick up the leftmost object that is behind the rightmost object",
     "pick target=leftmost(object(behind(rightmost(object))))"),
    ("the cup that is the leftmost one", "answer target=leftmost(cup)"),
    # attributes, synonyms, nameless heads
    ("pick up the wooden cube", "pick target=wood(block)"),
    ("pick up the grey metal can", "pick target=gray(metal(can))"),
    ("take the soda can", "pick target=can"),
    ("pick up the roll of tape", "pick target=tape"),
    ("pick up the dark green block", "pick target=dark green(block)"),
    ("pick up the cylinder", "pick target=cylinder(object)"),
    ("pick up the round thing", "pick target=round(object)"),
    ("pick up the circular thing", "pick target=circular(object)"),
    ("pick up the orange behind the orange closest to you", "pick target=orange(behind(foremost(orange)))"),
    ("get the bowl farthest right", "pick target=rightmost(bowl)"),
    ("would you pick up the thing nearest to the robot for me?", "pick target=foremost(object)"),
    ("robot, get the thing directly behind the largest thing", "pick target=object(behind(largest(object)))"),
    ("pick up the orange", "pick target=orange"),
    ("pick up the orange block", "pick target=orange(block)"),
    ("pick up a piece of fruit", "pick target=fruit"),
    ("pick up the container on the right", "pick target=rightmost(container)"),
    # plurals, quantifiers, anaphora
    ("Put the green blocks in the white box.", "put target=green(block)[pl] dest=in(white(box))"),
    ("pick up all the red blocks", "pick target=red(block)[pl]"),
    ("pick it up", "pick target=it"),
    ("pick up that one", "pick target=it"),
    ("put them in the bucket", "put target=them[pl] dest=in(bucket)"),
    ("pick up that block", "pick target=block"),
    # verbs and destinations
    ("put it down", "put target=it dest=ground"),
    ("put it on top of the red block", "put target=it dest=on(red(block))"),
    ("drop it into the bucket", "put target=it dest=in(bucket)"),
    ("place it to the left of the cup", "put target=it dest=ground:left(cup)"),
    ("set it down behind the bowl", "put target=it dest=ground:behind(bowl)"),
    ("put it on the floor in front of the cup", "put target=it dest=ground:in_front_of(cup)"),
    ("put it next to the bowl", "put target=it dest=ground(bowl)"),
    ("put it on the left", "put target=it dest=ground:leftmost"),
    ("put it on the left side of the table", "put target=it dest=ground:leftmost"),
    ("pick up the red block on the right side of the table", "pick target=rightmost(red(block))"),
    ("move the red block on the right to the brown box", "move target=rightmost(red(block)) dest=in(brown(box))"),
    ("move the apple onto the box on the left", "move target=apple dest=on(leftmost(box))"),
    ("move the block to the left of the cup", "move target=block dest=ground:left(cup)"),
    ("move the block on the left of the cup to the right of the box",
     "move target=block(left(cup)) dest=ground:right(box)"),
    ("take the block to the box", "move target=block dest=in(box)"),
    ("could you please pick the block up", "pick target=block"),
    ("find the red cup", "locate target=red(cup)"),
    ("where is the cup on the left?", "locate target=leftmost(cup)"),
    ("show me the object behind the box", "locate target=object(behind(box))"),
    # tasks, teaching, dialog forms
    ("sort the blocks", "task task=sort target=block[pl]"),
    ("Sort the blocks by shape.", "task task=sort by=shape target=block[pl]"),
    ("sort the blocks according to their colour", "task task=sort by=color target=block[pl]"),
    ("put away the fruit", "task task=put away target=fruit"),
    ("put the fruit away", "task task=put away target=fruit"),
    ("stack the blocks", "task task=stack target=block[pl]"),
    ("Now you achieve the sort action.", "teach_end task=sort"),
    ("that's how you sort", "teach_end task=sort"),
    ("that is how you put away the fruit", "teach_end task=put away"),
    ("done", "teach_end"),
    ("cancel", "cancel"),
    ("forget it", "cancel"),
    ("what does sort mean?", "query_task task=sort"),
    ("what is sorting", "query_task task=sort"),
    ("the one on the left", "answer target=leftmost(object)"),
    ("the left one", "answer target=leftmost(object)"),
    ("the red one", "answer target=red(object)"),
    ("left", "answer target=leftmost(object)"),
    ("the one more to the left", "answer target=leftmost(object)"),
    ("the one further back", "answer target=backmost(object)"),
    ("both", "answer target=object[pl]"),
    ("no, the red one", "answer target=red(object)"),
    ("on the left", "answer target=leftmost(object)"),
    ("take the blue cylinder that is made of metal", "pick target=blue(cylinder(metal(object)))"),
    ("sort the blocks by color into the boxes", "task task=sort by=color target=block[pl] dest=in(box)"),
    ("stack the red block on the blue block", "task task=stack target=red(block) dest=on(blue(block))"),
    ("put the cube on the ground on the right", "put target=block dest=ground:rightmost"),
    ("uh, robot, pick up the block", "pick target=block"),
    ("pick up the red block on the floor on the left", "pick target=leftmost(on_surface(red(block)))"),
    ("the object which is located at the leftmost position", "answer target=leftmost(object)"),
    ("the object in the far back", "answer target=backmost(object)"),
    ("the object nearest the robot", "answer target=foremost(object)"),
    ("the biggest of all", "answer target=largest(object)"),
    ("the object left to the cup", "answer target=object(left(cup))"),
    ("put the cup on the table to the left of the box", "put target=cup dest=ground:left(box)"),
    ("sort", "task task=sort"),
    ("tidy up the blocks", "task task=tidy up target=block[pl]"),
    ("", "unknown"),
    ("by colour", "answer by=color"),
    ("yes", "affirm"),
    ("no", "deny"),
]


@pytest.mark.parametrize("text,summary", CASES)
def test_construction(p, text, summary):
    assert p(text).summary() == summary


def test_frame_fields(p):
    cmd = p("move the red block on the right to the brown box")
    assert isinstance(cmd, Command) and cmd.verb == "move" and cmd.kind == "move"
    assert cmd.destination.relation == "in" and cmd.destination.landmark.annotation == "brown(box)"
    x1 = cmd.target.chain.target_node
    assert (x1.name, x1.color, x1.most) == ("block", "red", ["rightmost"])
    assert [r.annotation for r in cmd.references] == ["rightmost(red(block))", "brown(box)"]
    ground = p("put it down to the ground that is in front of the blue block").destination
    assert (ground.relation, ground.spatial, ground.landmark.annotation) == ("ground", "in_front_of", "blue(block)")
    it = p("put it down to the rightmost green block").target
    assert it.anaphora and it.chain is None and not it.plural
    assert p("pick up all the red blocks").target.quantifier == "all"
    assert p("pick up every cube").target.quantifier == "all"
    two = p("put the two green blocks in the box").target
    assert (two.quantifier, two.plural, two.annotation) == ("two", True, "green(block)")
    them = p("put them in the box").target
    assert them.anaphora and them.plural
    task = p("Sort the blocks by shape.")
    assert (task.task, task.criterion, task.target.plural) == ("sort", "shape", True)


def test_paper_chain_through_parser(p):
    chain = p("pick up the cup that is to the right of the leftmost block").target.chain
    x1, x2 = chain.nodes
    assert (x1.name, x1.most) == ("block", ["leftmost"])
    assert (x2.name, x2.relation, x2.landmark, chain.target) == ("cup", "right", "X1", "X2")


@pytest.mark.parametrize("text,word", [
    ("grab the purplish cube", "purplish"), ("purplish", "purplish"), ("pick up the spoon", "spoon"),
    ("put it in the wardrobe", "wardrobe"),
])
def test_unknown_word_named(p, text, word):
    with pytest.raises(LanguageError) as err:
        p(text)
    assert err.value.word == word and f"'{word}'" in str(err.value)


@pytest.mark.parametrize("text", ["pick up the red block and put it on the green block", "which one?",
                                  "pick up the"])
def test_not_understood_is_a_sentence(p, text):
    with pytest.raises(LanguageError, match="did not understand"):
        p(text)


def test_parse_reference_and_task_lemma(config):
    assert parse_reference("the red block on the right", config=config).annotation == "rightmost(red(block))"
    assert task_lemma("sorting") == "sort" and task_lemma("putting away") == "put away"
    assert task_lemma("stacks") == "stack"


def test_pick_next_to_is_a_reference(p):
    """"next to" is a distance relation of the reference now, not a destination of the pick."""
    assert p("pick up the blue block next to the cup").summary() == "pick target=blue(block(near(cup)))"


def test_module_entry_point(capsys):
    from assistant.language.__main__ import main

    assert main(["pick up the cup that is to the right of the leftmost block"]) == 0
    out = capsys.readouterr().out
    assert "cup(right(leftmost(block)))" in out and "X2: ['cup', 'right'] right(X1)  <- target" in out
    assert main(["--json", "grab the purplish cube"]) == 2


def test_parse_sequence(config):
    cmds = parse_sequence("Pick up the red block and then put it on the green block, then grab the cup", config=config)
    assert [c.summary() for c in cmds] == ["pick target=red(block)", "put target=it dest=on(green(block))",
                                           "pick target=cup"]
    assert [c.summary() for c in parse_sequence("the red and green block", config=config)] == [
        "answer target=red(green(block))"]


def test_random_word_salad_never_crashes(config):
    """Any sequence of known and unknown words yields a Command or a LanguageError, nothing else."""
    import random

    from assistant.language.lexicon import load_lexicon

    vocab = sorted(load_lexicon(config).vocabulary()) + ["xyzzy", "42", "it", "of", "and", "by"]
    rng = random.Random(7)
    kinds = set()
    for _ in range(150):
        text = " ".join(rng.choice(vocab) for _ in range(rng.randint(1, 9)))
        try:
            kinds.add(parse(text, config=config).kind)
        except LanguageError as err:
            assert str(err)
    assert kinds
