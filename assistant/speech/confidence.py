"""Confidence from the n-best list: the posterior share of the chosen action frame.

A grammar-rescored decoder always returns some sentence, and neither pocketsphinx's own
utterance probability nor a phone-loop comparison separates right from wrong hypotheses well
(on half of the command set, 6 voices, at a similar number of right commands the phone loop
executed 61 wrong ones and this measure 36, without a second decode). Here the n-best hypotheses that
are sentences of the grammar are weighted by their score raised to ``scale`` (a sharpened
softmax over the log scores) and the confidence is the weight share of those whose parse has
the chosen hypothesis' action frame: near 1 when every competing reading means the same
command, low when the decoder hesitates between different commands.
"""
from __future__ import annotations

import math
from typing import Callable, Iterable

Key = Callable[[str], str | None]


def frame_posterior(nbest: Iterable[tuple[str, float]], chosen: str, key: Key,
                    accepts: Callable[[str], bool], scale: float) -> float:
    """Share in [0, 1] of the grammar n-best weight whose ``key`` (action frame) equals ``chosen``'s.

    ``nbest`` yields (words, score) with pocketsphinx's positive scores (larger is better);
    entries outside the grammar or without a key are ignored. The caller includes the first-best
    hypothesis; 1.0 when no entry is a grammar sentence, 0.0 when ``chosen`` does not parse.
    """
    if scale <= 0:
        raise ValueError(f"posterior scale must be positive, got {scale}")
    cache: dict[str, str | None] = {}

    def frame(text: str) -> str | None:
        if text not in cache:
            cache[text] = key(text) if accepts(text) else None
        return cache[text]

    target = frame(chosen)
    if target is None:
        return 0.0
    logs: list[tuple[float, bool]] = []
    for words, score in nbest:
        f = frame(words)
        if f is not None:
            logs.append((scale * math.log(max(score, 1e-300)), f == target))
    if not logs:
        return 1.0
    top = max(x for x, _ in logs)
    total = sum(math.exp(x - top) for x, _ in logs)
    same = sum(math.exp(x - top) for x, hit in logs if hit)
    return float(same / total)
