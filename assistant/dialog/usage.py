"""What answering a command cost: wall and simulated time, perception time, skill calls.

``RobotBody`` keeps running totals; a dialog script takes a snapshot before and after each
turn (``Usage.since``) and reports per-command figures and the pick / put success rate.
"""
from __future__ import annotations

import statistics
from dataclasses import dataclass, replace


@dataclass(frozen=True)
class Usage:
    """Totals (or, from ``since``, one turn's share)."""

    wall_s: float = 0.0            # whole turn: perception + parse + grounding + motion + replies
    sim_s: float = 0.0             # simulated seconds the arm and base moved
    perception_ms: float = 0.0     # segmentation + attributes, summed over the turn's frames
    frames: int = 0
    picks: int = 0
    picks_ok: int = 0
    puts: int = 0
    puts_ok: int = 0

    def add(self, **delta: float) -> "Usage":
        return replace(self, **{k: getattr(self, k) + v for k, v in delta.items()})

    def since(self, start: "Usage", wall_s: float) -> "Usage":
        """This total minus ``start``, with the turn's wall time."""
        return Usage(wall_s, self.sim_s - start.sim_s, self.perception_ms - start.perception_ms,
                     self.frames - start.frames, self.picks - start.picks, self.picks_ok - start.picks_ok,
                     self.puts - start.puts, self.puts_ok - start.puts_ok)

    @staticmethod
    def summary(turns: list["Usage"]) -> str:
        """One line: skill success and median per-command cost over the turns that moved."""
        picks, puts = sum(u.picks for u in turns), sum(u.puts for u in turns)
        ok_p, ok_d = sum(u.picks_ok for u in turns), sum(u.puts_ok for u in turns)
        acting = [u for u in turns if u.picks or u.puts]
        which = f"median of {len(acting)} that moved" if acting else f"median of {len(turns)}, none moved"
        acting = acting or turns
        med = statistics.median
        return (f"skills: {ok_p}/{picks} picks and {ok_d}/{puts} puts succeeded; per command "
                f"({which}): wall {med(u.wall_s for u in acting):.1f} s, "
                f"simulated {med(u.sim_s for u in acting):.1f} s, perception "
                f"{med(u.perception_ms / max(u.frames, 1) for u in acting):.0f} ms per frame")
