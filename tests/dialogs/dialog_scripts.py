"""The dialog scripts the two script tests share out (imported by name, like tests/skills/skill_helpers.py)."""
from __future__ import annotations

from pathlib import Path

HERE = Path(__file__).parent
DEMOS = HERE.parent.parent / "assistant" / "dialog" / "demos"
ALL_SCRIPTS = sorted(HERE.glob("*.yaml")) + sorted(DEMOS.glob("figure*.yaml"))
# Scripts that teach and replay tasks: run from their own test file, so that pytest-xdist's
# --dist loadfile gives them to another worker than the other conversations.
TASK_SCRIPTS = {"sort_by_size", "sort_variant", "tidy_up", "figure12_sort"}
