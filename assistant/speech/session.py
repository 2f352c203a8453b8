"""Cepstral means carried over a listening session (``speech.cmn: session``).

pocketsphinx's en-us model normalises each utterance by its own cepstral mean (batch CMN). A short
command gives a noisy mean that depends on its words; over a session with one speaker and one
channel the mean of the utterances heard so far is a steadier estimate of the channel. With
``speech.cmn: session`` the first utterance at a frequency warp is still normalised by its own
mean; every later one starts from the mean left by the previous utterance at that warp and
pocketsphinx's live CMN updates it as it goes. Each warp keeps its own mean because a warped
mel filter bank gives different cepstra. The state lives in the recogniser and is reset when a new
speaker or session begins (``Recognizer.reset_session``).
"""
from __future__ import annotations

from dataclasses import dataclass, field


def parse_mean(text: str) -> tuple[float, ...]:
    """pocketsphinx's comma-separated cepstral mean as numbers (ValueError when it is not one)."""
    values = tuple(float(v) for v in text.split(",") if v.strip())
    if not values:
        raise ValueError(f"not a cepstral mean: {text!r}")
    return values


@dataclass
class CepstralSession:
    """The cepstral mean left by the last utterance heard at each warp (pocketsphinx's text form)."""

    means: dict[float, str] = field(default_factory=dict)

    def mean(self, warp: float) -> str | None:
        """The mean to start an utterance at ``warp`` from; None: use the utterance's own (batch)."""
        return self.means.get(warp)

    def update(self, warp: float, mean: str) -> None:
        """Remember the mean after an utterance decoded at ``warp``."""
        parse_mean(mean)
        self.means[warp] = mean

    def reset(self) -> None:
        """Forget every mean: the next utterance is normalised by its own mean again."""
        self.means.clear()
