"""The paraphrase set (paraphrases.yaml): every paraphrase maps to its canonical sentence's frame."""
from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from assistant.language.parser import parse

GROUPS = yaml.safe_load((Path(__file__).parent / "paraphrases.yaml").read_text(encoding="utf-8"))["groups"]
PAIRS = [(g["canonical"], g["expect"], p) for g in GROUPS for p in g["paraphrases"]]


def test_set_size():
    assert len(PAIRS) + len(GROUPS) >= 200


@pytest.mark.parametrize("canonical,expect", [(g["canonical"], g["expect"]) for g in GROUPS])
def test_canonical(config, canonical, expect):
    assert parse(canonical, config=config).summary() == expect


@pytest.mark.parametrize("canonical,expect,paraphrase", PAIRS)
def test_paraphrase(config, canonical, expect, paraphrase):
    assert parse(paraphrase, config=config).summary() == expect, canonical
