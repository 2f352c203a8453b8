"""The trigram of grammar samples: deterministic corpus, every grammar word a unigram, cache key."""
from __future__ import annotations

from assistant.speech.grammar import CommandGrammar
from assistant.speech.jsgf import JsgfGrammar
from assistant.speech.lm import cached_lm, corpus, lm_key

TOY = """#JSGF V1.0;
grammar toy;
public <s> = /5/ <verb> the [<adj>] (block | cup) | /1/ cancel;
<verb> = pick up | grab;
<adj> = red | leftmost;
"""


def _toy() -> CommandGrammar:
    return CommandGrammar(TOY, frozenset(JsgfGrammar.parse(TOY).words()), ())


def test_corpus_is_seeded_and_in_grammar():
    g = _toy()
    a, b = corpus(g, 50, seed=1), corpus(g, 50, seed=1)
    assert a == b and a != corpus(g, 50, seed=2)
    assert all(g.accepts(s) for s in a)


def test_lm_file_has_every_word_and_is_cached(tmp_path):
    g = _toy()
    path = cached_lm(g, tmp_path, 200, seed=0)
    text = path.read_text()
    assert "\\data\\" in text and "\\end\\" in text and "ngram 3=" in text
    unigrams = text.split("\\1-grams:")[1].split("\\2-grams:")[0].split()
    for word in g.words | {"<s>", "</s>"}:
        assert word in unigrams, word
    mtime = path.stat().st_mtime_ns
    assert cached_lm(g, tmp_path, 200, seed=0) == path and path.stat().st_mtime_ns == mtime
    assert lm_key(g, 200, 0, 0.5) != lm_key(g, 201, 0, 0.5)
