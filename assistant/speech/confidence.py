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
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Iterable

import numpy as np
import yaml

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


# Calibrated confidence: a logistic model over decoder-side evidence, fitted on the tuning set
# (tests/assistant/speech/tuning.yaml) by `python -m assistant.speech.calibrate`, never on the test set.
FEATURES = ("lattice_posterior", "lattice_posterior_sharp", "lattice_posterior_flat", "frame_margin",
            "free_gap", "nbest_posterior", "nbest_agrees", "first_best", "length")
CALIBRATION = Path(__file__).with_name("calibration.yaml")
# each speech.cmn setting keeps the calibration fitted under it (the features' scale differs)
CALIBRATIONS = {"utterance": CALIBRATION, "session": Path(__file__).with_name("calibration_session.yaml")}


def calibration_path(cmn: str) -> Path:
    """The calibration file fitted under cepstral mean normalisation ``cmn`` (speech.cmn)."""
    if cmn not in CALIBRATIONS:
        raise ValueError(f"no calibration for speech.cmn {cmn!r}; use one of {', '.join(CALIBRATIONS)}")
    return CALIBRATIONS[cmn]


@dataclass(frozen=True)
class Calibration:
    """Logistic-regression weights per feature name and an intercept."""

    weights: dict[str, float]
    intercept: float

    def __call__(self, features: dict[str, float]) -> float:
        z = self.intercept + sum(w * features.get(name, 0.0) for name, w in self.weights.items())
        return 1.0 / (1.0 + math.exp(-max(-60.0, min(60.0, z))))


def load_calibration(path: Path = CALIBRATION) -> Calibration | None:
    """The fitted model, None when the file does not exist (the n-best posterior is used then)."""
    if not path.is_file():
        return None
    data = yaml.safe_load(path.read_text(encoding="utf-8"))
    return Calibration({str(k): float(v) for k, v in data["weights"].items()}, float(data["intercept"]))


def lattice_posterior(paths: list[tuple[str, float]], chosen: str, key: Key, gamma: float) -> float:
    """Share of the k-best grammar lattice paths (words, log score) with ``chosen``'s key, softmax(gamma x score)."""
    target = key(chosen)
    if target is None or not paths:
        return 0.0
    top = max(s for _, s in paths)
    weights = [(math.exp(gamma * (s - top)), key(w) == target) for w, s in paths]
    return sum(w for w, hit in weights if hit) / sum(w for w, _ in weights)


def fit_logistic(x: np.ndarray, y: np.ndarray, l2: float = 1.0, steps: int = 50) -> tuple[np.ndarray, float]:
    """L2-regularised logistic regression by Newton steps (intercept not penalised): (weights, intercept)."""
    a = np.hstack([x, np.ones((len(x), 1))])
    w = np.zeros(a.shape[1])
    reg = np.full(a.shape[1], l2)
    reg[-1] = 0.0
    for _ in range(steps):
        p = 1.0 / (1.0 + np.exp(-np.clip(a @ w, -60, 60)))
        grad = a.T @ (p - y) + reg * w
        hess = (a * (p * (1 - p))[:, None]).T @ a + np.diag(reg) + 1e-9 * np.eye(a.shape[1])
        step = np.linalg.solve(hess, grad)
        w -= step
        if np.abs(step).max() < 1e-8:
            break
    return w[:-1], float(w[-1])
