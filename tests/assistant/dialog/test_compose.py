"""Reading a task defined in words as steps of known tasks (no simulator: the reader and the parser)."""
from __future__ import annotations

import pytest

from assistant.dialog.compose import read_definition
from assistant.language.lexicon import load_lexicon
from tasks.definition import ObjectFilter, TaskStep

TIDY = (TaskStep("put away", ObjectFilter("block")), TaskStep("stack", ObjectFilter("cup")))


@pytest.fixture(scope="module")
def lexicon(config):
    return load_lexicon(config)


@pytest.mark.parametrize("text", [
    "tidy up means put away the blocks and then stack the cups",
    "To tidy up, first put away the blocks, then stack the cups.",
    "to tidy up first put away the blocks then stack the cups",
    "tidy up means put away the blocks, and then stack the cups",
])
def test_wordings_of_one_definition(text, lexicon, config):
    said = read_definition(text, lexicon, config)
    assert said is not None and said.refusal is None
    assert said.word == "tidy up" and said.steps == TIDY


def test_steps_keep_their_own_arguments(lexicon, config):
    said = read_definition("clean up means sort the red blocks by size and then tidy up", lexicon, config)
    assert said.word == "clean up"
    assert said.steps == (TaskStep("sort", ObjectFilter("block", {"color": "red"}), "size"), TaskStep("tidy up"))


def test_a_step_that_is_no_task_is_refused_and_not_a_definition_is_left_alone(lexicon, config):
    said = read_definition("tidy up means put away the blocks and then pick up the cup", lexicon, config)
    assert said.refusal is not None and "Step 2 of tidy up (\"pick up the cup\") is not a task" in said.refusal
    for text in ("ruby means red", "what is in the box?", "sort the blocks", "tidy up"):
        assert read_definition(text, lexicon, config) is None, text
