"""The conversation's measured figures (docs/DIALOG.md), each held by a floor a little under it.

Questions: the held-out corpus (tests/data/questions/heldout, written by an author who had not
read the parser or the dialog, never tuned on) through the real dialog with oracle perception;
no question may move anything or open a teaching episode. Taught names: six new words, three
exemplars each, found in new random scenes (seeds never tuned on), a never-taught word refused.
Undo: a few random sequences, never a silent failure.
"""
from __future__ import annotations

from pathlib import Path

import pytest

from bench.questions import load_questions, score_questions

DATA = Path(__file__).resolve().parents[1] / "data" / "questions"
ORACLE_FLOOR = 0.89  # measured 208/227 = 91.6 % at 602c147 (docs/DIALOG.md)


@pytest.mark.parametrize("folder", ["heldout", "tune"])
def test_question_corpus_is_well_formed(folder):
    entries = load_questions(DATA / folder)
    assert len({e["id"] for e in entries}) == len(entries)
    assert all((DATA / folder / "scenes" / e["scene"]).is_file() for e in entries)
    if folder == "heldout":
        assert len(entries) >= 150 and len({e["scene"] for e in entries}) >= 10


@pytest.mark.slow
def test_heldout_questions_oracle(config):
    score = score_questions(DATA / "heldout", ["oracle"], config)["oracle"]
    right, total = score.table()["all"]
    assert score.moved == 0 and score.taught == 0
    assert right / total >= ORACLE_FLOOR, f"{right}/{total}"


@pytest.mark.slow
def test_taught_names_generalise(config):
    from bench.taught_words import run
    score = run(config, scenes=12, first_seed=9000)
    assert score.refused_untaught == score.total
    assert score.accuracy >= 0.9, score.failures


@pytest.mark.slow
def test_undo_never_fails_silently(config):
    from bench.undo import run
    score = run(config, sequences=2, seed=3)
    assert score.silent == 0, score.notes
    assert score.moves >= 2
