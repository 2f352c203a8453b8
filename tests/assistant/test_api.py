"""The Python API: `from assistant import Session, ground` (assistant/api.py)."""
from __future__ import annotations

import subprocess
import sys

import pytest

from robot.config import REPO_ROOT


@pytest.mark.slow
def test_import_assistant_is_cheap_and_names_resolve():
    code = ("import sys, assistant; assert 'pybullet' not in sys.modules; "
            "from assistant import Session, ground, load_config; "
            "from assistant.dialog.session import Session as S; assert issubclass(Session, S); "
            "print(assistant.__version__)")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=REPO_ROOT, timeout=120)
    assert r.returncode == 0, r.stderr
    with pytest.raises(AttributeError):
        import assistant

        assistant.no_such_name  # noqa: B018


@pytest.mark.slow
def test_ground_returns_one_record_per_instruction():
    from assistant import ground

    records = ground("figure2", ["the leftmost block", "the purple bowl", "the glorpy cup"], perception="oracle")
    assert [r["target"] for r in records] == ["o1", None, None]
    assert [r.get("error", {}).get("kind") for r in records] == [None, "no_match", "unknown_word"]
