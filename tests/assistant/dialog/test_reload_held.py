"""After a scene reload the hand is empty and the dialog forgets the old scene's held object
(it used to keep its name); through pybullet with full perception."""
from __future__ import annotations

from pathlib import Path

import pytest

from assistant.dialog.session import Session

ROOT = Path(__file__).resolve().parents[3]


@pytest.mark.slow
def test_a_reload_empties_the_hand_and_forgets_its_name(config, tmp_path):
    with Session(config, tasks_path=tmp_path / "tasks.yaml") as s:
        s.load_scene(ROOT / "tests" / "dialogs" / "scenes" / "two_red.yaml")
        assert s.handle("pick up the red block on the left").reply.startswith("OK")
        assert s.holding() == "r1" and s.body.held is not None
        s.load_scene(ROOT / "scenes" / "ten_objects.yaml")
        assert s.holding() is None and s.body.held is None and s.manager.held_label is None
        assert s.handle("put it down").reply == "I'm not holding anything; my hand is empty."
        assert s.handle("pick up the red block").reply == "OK, I picked up the red block."
        assert "holding the red block" in s.handle("pick up the can").reply
