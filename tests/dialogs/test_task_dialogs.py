"""Whole conversations that teach tasks and replay them (sort, sort by size, tidy up, Fig. 12)."""
from __future__ import annotations

import pytest

from assistant.dialog.script import format_report, load_script, run_script

from dialog_scripts import ALL_SCRIPTS, TASK_SCRIPTS

SCRIPTS = [p for p in ALL_SCRIPTS if p.stem in TASK_SCRIPTS]


def test_every_task_script_exists():
    assert {p.stem for p in SCRIPTS} == TASK_SCRIPTS


@pytest.mark.slow
@pytest.mark.parametrize("path", SCRIPTS, ids=lambda p: p.stem)
def test_task_script(path, session):
    report = run_script(load_script(path), session)
    assert report.ok, format_report(report)
