"""Referring-expression corpora (tests/data/language): well-formed, and the held-out one scored per construction.

The held-out corpus (heldout/) was written by an author who had not read the parser and was
never tuned on; the floors below sit a little under the figures measured at the commit that
wrote docs/LANGUAGE.md (see there). The tuning corpora (tune/, tune2/) are only checked for form.
"""
from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest

from bench.language import score_corpus

DATA = Path(__file__).resolve().parents[1] / "data" / "language"
# oracle perception: measured per construction on heldout/ at 7f1a6fe (docs/LANGUAGE.md), floors 3 points under
ORACLE_FLOORS = {'between': 0.86, 'counting': 0.94, 'distance': 0.89, 'groups': 0.65, 'middle': 0.80, 'negation': 0.83,
                 'ordinal': 0.92, 'polite': 0.95, 'size': 0.88, 'support': 0.82, 'typos': 0.86, 'viewpoint': 0.86,
                 'all': 0.86}
FULL_FLOOR = 0.88             # measured 644/706 = 91.2 % at 602c147 (docs/LANGUAGE.md)


def _checker():
    spec = importlib.util.spec_from_file_location("check_corpus", DATA / "check_corpus.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod.check


@pytest.mark.parametrize("folder", ["heldout", "tune", "tune2"])
def test_corpus_is_well_formed(folder):
    problems = [p for p in _checker()(DATA / folder) if "gap" not in p and "objects" not in p]
    assert problems == []


@pytest.fixture(scope="module")
def heldout(config):
    """Both perception modes from one world per scene (builds 17 scenes once)."""
    return score_corpus(DATA / "heldout", ("oracle", "full"), config)


@pytest.mark.slow
def test_heldout_oracle_per_construction(heldout):
    table = heldout["oracle"].table()
    assert table["all"][1] >= 500
    for construction, floor in ORACLE_FLOORS.items():
        right, total = table[construction]
        assert total >= 25 and right / total >= floor, (construction, right, total)


@pytest.mark.slow
def test_heldout_full_perception(heldout):
    right, total = heldout["full"].table()["all"]
    assert right / total >= FULL_FLOOR, (right, total)
