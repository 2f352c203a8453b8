"""Per-turn cost accounting from running totals (known answers)."""
from __future__ import annotations

from assistant.dialog.usage import Usage


def test_since_subtracts_totals_and_keeps_the_turn_wall_time():
    start = Usage(sim_s=2.0, perception_ms=100.0, frames=1, picks=1, picks_ok=1)
    end = start.add(sim_s=7.5, perception_ms=80.0, frames=2, puts=1, puts_ok=0)
    turn = end.since(start, 3.25)
    assert turn == Usage(3.25, 7.5, 80.0, 2, 0, 0, 1, 0)


def test_summary_counts_skills_and_takes_medians_over_moving_turns():
    turns = [Usage(1.0, 7.0, 100.0, 1, 1, 1, 0, 0), Usage(3.0, 13.0, 300.0, 2, 1, 1, 1, 1),
             Usage(0.1, 0.0, 50.0, 1)]                      # a refusal: moved nothing
    line = Usage.summary(turns)
    assert "2/2 picks and 1/1 puts" in line
    assert "median of 2 that moved" in line and "wall 2.0 s" in line and "simulated 10.0 s" in line
    assert "perception 125 ms per frame" in line


def test_summary_of_turns_that_moved_nothing_says_so():
    line = Usage.summary([Usage(0.2, 0.0, 40.0, 1), Usage(0.4, 0.0, 60.0, 1)])
    assert "0/0 picks" in line and "median of 2, none moved" in line and "wall 0.3 s" in line
