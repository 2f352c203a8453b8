"""Walk every phrase of the wider-language lexicon sections: each parses to the meaning it is filed under."""
from __future__ import annotations

import pytest

from assistant.language.lexicon import load_lexicon
from assistant.language.parser import parse

LEX = load_lexicon()
RELATIONS = [(key, p) for key, ps in LEX.table("relations").items() for p in ps]
ORDINALS = [(int(k), p) for k, ps in LEX.table("ordinals").items() for p in ps]
SUPPORT = [(key, p) for key, ps in LEX.table("support").items() for p in ps]
SPEAKER = [(key, p) for key, ps in LEX.table("speaker").items() for p in ps]


def _sentence(rel: str, phrase: str) -> str:
    if rel == "between":
        return f"the block {phrase} the cup and the bowl"
    if rel == "contains":
        return f"the box {phrase} the red block"
    return f"the block {phrase} the red cup"


@pytest.mark.parametrize("rel,phrase", RELATIONS)
def test_every_relation_phrase(config, rel, phrase):
    ann = parse(_sentence(rel, phrase), config=config).target.annotation
    expect = {"in": ("in(", "on("), "on": ("on(", "in("), "under": ("under(", "on(")}.get(rel, (f"{rel}(", f"{rel}["))
    assert any(e in ann for e in expect), ann


@pytest.mark.parametrize("rank,phrase", ORDINALS)
def test_every_ordinal(config, rank, phrase):
    ann = parse(f"the {phrase} block from the left", config=config).target.annotation
    assert ann.startswith(f"{rank}:leftmost("), ann


@pytest.mark.parametrize("key,phrase", SUPPORT)
def test_every_support_phrase(config, key, phrase):
    text = f"the {phrase} box" if " " not in phrase and key in ("empty", "full") else f"the box {phrase}"
    ann = parse(text, config=config).target.annotation
    assert key in ann, ann


@pytest.mark.parametrize("key,phrase", SPEAKER)
def test_every_speaker_phrase(config, key, phrase):
    ref = parse(f"the cup {phrase}", config=config).target
    assert ref.viewpoint == "speaker" and f"speaker_{key}" in ref.annotation, ref.annotation
