"""Vocal tract length normalisation by decoding at a few frequency warps and voting on the action frame.

The acoustic model was trained on real US-English voices; a speaker whose formants sit higher or
lower (espeak-ng's en+f3 / en+m3, or a child) is heard better through a front end whose mel filter
bank is stretched or compressed (pocketsphinx ``warp_type inverse_linear``, ``warp_params a``:
frequencies are divided by ``a``). The utterance is decoded at the first warp of the grid
(1.0, no warp); when that reading is already confident it is kept (most utterances, one decode).
Otherwise it is also decoded at the other warps and the readings vote: each reading that is a
grammar sentence and parses adds its calibrated confidence to its action frame's total; the frame
with the largest total wins, its most confident reading is the hypothesis, and the confidence is
the total divided by the number of warps decoded (a frame heard at only one warp counts a third).
Choosing the warp by the best path's acoustic likelihood per frame (the textbook recipe) was
measured on the tuning set too and helped less (docs/SPEECH.md).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

Key = Callable[[str], str | None]      # reading text -> action frame, None if not a parsing grammar sentence


@dataclass(frozen=True)
class Reading:
    """One decode of the utterance at frequency warp ``warp``."""

    warp: float
    text: str
    confidence: float
    details: dict[str, float | str] = field(default_factory=dict)


def accept_first(first: Reading, accept: float) -> bool:
    """Is the unwarped reading confident enough to skip the other warps?"""
    return bool(first.text) and first.confidence >= accept


def vote(readings: list[Reading], key: Key) -> tuple[Reading, float, int]:
    """(chosen reading, its vote confidence in [0, 1], readings that agree on its frame).

    Frames are summed over ``readings`` weighted by confidence; ties go to the earlier warp of the
    grid (the unwarped one first). When no reading parses, the first reading is returned with
    confidence 0 (it will be asked about, or is silence).
    """
    if not readings:
        raise ValueError("vote() needs at least one reading")
    totals: dict[str, float] = {}
    votes: dict[str, int] = {}
    best: dict[str, Reading] = {}
    for r in readings:
        f = key(r.text) if r.text else None
        if f is None:
            continue
        totals[f] = totals.get(f, 0.0) + max(0.0, r.confidence)
        votes[f] = votes.get(f, 0) + 1
        if f not in best or r.confidence > best[f].confidence:
            best[f] = r
    if not totals:
        return readings[0], 0.0, 0
    order = list(totals)                       # insertion order = grid order
    winner = max(order, key=lambda f: (totals[f], -order.index(f)))
    return best[winner], min(1.0, totals[winner] / len(readings)), votes[winner]
