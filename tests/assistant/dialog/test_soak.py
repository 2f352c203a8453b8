"""A CI-sized soak (fixed seed) of the whole robot: random scenes, valid commands, questions,
refusals, scene reloads and injected faults, invariants checked after every turn
(assistant/dialog/soak.py; the long run is ``python -m assistant.dialog.soak --turns 1000``)."""
from __future__ import annotations

import pytest

from assistant.dialog.soak import run_soak

TURNS = 150


@pytest.mark.slow
def test_soak_keeps_every_invariant(config, tmp_path):
    report = run_soak(config, TURNS, seed=7, fault_rate=0.03, randoms=6, tasks_path=tmp_path / "tasks.yaml",
                      weights=(0.55, 0.08, 0.30, 0.07))      # few motions: about 2 min on a quiet machine
    print(report.summary())
    assert report.violations == []
    assert report.kinds["refusal"] >= 50 and report.kinds["valid"] >= 8 and report.kinds["reload"] >= 5
    assert report.refusals_moved == 0 and report.refusals_clean == report.kinds["refusal"]
