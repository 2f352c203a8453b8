"""Whole conversations: every scripted dialog here and every demo scenario must pass."""
from __future__ import annotations

from pathlib import Path

import pytest

from assistant.dialog.script import format_report, load_script, run_script
from assistant.dialog.session import Session

HERE = Path(__file__).parent
DEMOS = HERE.parent.parent / "assistant" / "dialog" / "demos"
SCRIPTS = sorted(HERE.glob("*.yaml")) + sorted(DEMOS.glob("figure*.yaml"))


@pytest.fixture
def session(config, tmp_path):
    """A fresh session and empty task library per script (a script may teach what another expects to teach)."""
    with Session(config, tasks_path=tmp_path / "tasks.yaml") as s:
        yield s


@pytest.mark.slow
@pytest.mark.parametrize("path", SCRIPTS, ids=lambda p: p.stem)
def test_script(path, session):
    report = run_script(load_script(path), session)
    assert report.ok, format_report(report)
