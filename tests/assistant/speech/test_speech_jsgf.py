"""JSGF reader: acceptance, sampling and errors on hand-written grammars with known answers."""
from __future__ import annotations

import random

import pytest

from assistant.speech.jsgf import JsgfGrammar
from assistant.speech.errors import SpeechError

TOY = """#JSGF V1.0;
grammar toy;
public <s> = /3/ <verb> <np> [<pp>] | /1/ cancel;
<verb> = pick up | grab;
<np> = the [<adj> ([and] <adj>)*] (block | cup);
<adj> = red | leftmost;
<pp> = on <np>;
"""


def test_accepts_exactly_the_sentences_of_the_grammar():
    g = JsgfGrammar.parse(TOY)
    for ok in ["pick up the block", "grab the red cup", "grab the red and leftmost block on the cup",
               "  Pick   UP the leftmost red block ", "cancel"]:
        assert g.accepts(ok), ok
    for bad in ["", "pick up", "the block", "grab the red", "grab the block on", "cancel cancel",
                "pick up the green block"]:
        assert not g.accepts(bad), bad


def test_words_and_samples_are_in_the_grammar():
    g = JsgfGrammar.parse(TOY)
    assert g.words() == {"pick", "up", "grab", "the", "red", "leftmost", "and", "block", "cup", "on", "cancel"}
    rng = random.Random(3)
    samples = [" ".join(g.sample(rng)) for _ in range(300)]
    assert all(g.accepts(s) for s in samples)
    # weights: /3/ commands vs /1/ cancel
    share = sum(s == "cancel" for s in samples) / len(samples)
    assert 0.15 < share < 0.35
    # odds keyed by an optional's last symbol: never a prepositional phrase
    assert not any(" on " in " ".join(g.sample(rng, odds={"pp": 0.0})) for _ in range(100))


def test_sampling_is_seeded():
    g = JsgfGrammar.parse(TOY)
    a = [g.sample(random.Random(7)) for _ in range(5)]
    b = [g.sample(random.Random(7)) for _ in range(5)]
    assert a == b


@pytest.mark.parametrize("text, fragment", [
    ("#JSGF V1.0;\ngrammar g;\n<a> = x;\n", "no public rule"),
    ("#JSGF V1.0;\ngrammar g;\npublic <a> = x <b>;\n", "<b> is used but not defined"),
    ("#JSGF V1.0;\ngrammar g;\npublic <a> = x [<a>];\n", "recursive"),
    ("#JSGF V1.0;\ngrammar g;\npublic <a> = (x | y;\n", "missing ')'"),
])
def test_bad_grammars_are_named(text, fragment):
    with pytest.raises(SpeechError, match=None) as err:
        JsgfGrammar.parse(text)
    assert fragment in str(err.value)
