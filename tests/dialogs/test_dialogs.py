"""Whole conversations: every scripted dialog here and every demo scenario must pass."""
from __future__ import annotations

from pathlib import Path

import pytest

from assistant.dialog.script import format_report, load_script, run_script
from assistant.dialog.session import Session

HERE = Path(__file__).parent
DEMOS = HERE.parent.parent / "assistant" / "dialog" / "demos"
# Known to fail (issue 6 open): replaying sort in new setups through full perception, where
# blocks are misread (a third shape, p(block) too low) or lost against the container they are in.
KNOWN_FAILING = {"figure12_sort": "sort replay in new setups fails on perception misreadings (issue 6)"}
SCRIPTS = [pytest.param(p, marks=pytest.mark.xfail(reason=KNOWN_FAILING[p.stem], strict=False))
           if p.stem in KNOWN_FAILING else p
           for p in sorted(HERE.glob("*.yaml")) + sorted(DEMOS.glob("figure*.yaml"))]


@pytest.fixture(scope="module")
def session(config, tmp_path_factory):
    with Session(config, tasks_path=tmp_path_factory.mktemp("tasks") / "tasks.yaml") as s:
        yield s


@pytest.mark.slow
@pytest.mark.parametrize("path", SCRIPTS, ids=lambda p: p.stem)
def test_script(path, session):
    report = run_script(load_script(path), session)
    assert report.ok, format_report(report)
