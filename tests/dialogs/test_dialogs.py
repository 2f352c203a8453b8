"""Whole conversations: every scripted dialog here and every demo scenario must pass (the task
scripts run from test_task_dialogs.py; dialog_scripts.py holds the list, conftest.py the session)."""
from __future__ import annotations

import pytest

from assistant.dialog.script import format_report, load_script, run_script

from dialog_scripts import ALL_SCRIPTS, TASK_SCRIPTS

SCRIPTS = [p for p in ALL_SCRIPTS if p.stem not in TASK_SCRIPTS]


@pytest.mark.slow
@pytest.mark.parametrize("path", SCRIPTS, ids=lambda p: p.stem)
def test_script(path, session):
    report = run_script(load_script(path), session)
    assert report.ok, format_report(report)
