"""A fresh dialog session per script (test_dialogs.py, test_task_dialogs.py)."""
from __future__ import annotations

import pytest

from assistant.dialog.session import Session


@pytest.fixture
def session(config, tmp_path):
    """A fresh session and empty task library per script (a script may teach what another expects to teach)."""
    with Session(config, tasks_path=tmp_path / "tasks.yaml") as s:
        yield s
