"""The ``speech`` section of config.yaml: back end, search, rescoring, confidence, VTLN.

Assembled into ``Config`` by robot/config.py through the ``robot_assistant.config`` entry point;
its range checks raise ``ConfigError`` (robot/errors.py), which the loader prefixes with the file.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

from robot.errors import ConfigError

@dataclass(frozen=True)
class SpeechConfig:
    backend: Literal["pocketsphinx", "vosk"] = "pocketsphinx"
    vosk_model: str | None = None
    sample_rate: int = 16000
    task_words: list[str] = field(default_factory=lambda: ["sort", "stack", "arrange", "tidy up", "clean up", "organize", "put away"])
    min_confidence: float = 0.3          # confidence below this: repeated back and confirmed (0.5 with vtln off)
    silence_db: float = -50.0            # dBFS: quieter 10 ms frames never count as speech
    search: Literal["lm", "fsg", "jsgf"] = "lm"   # pocketsphinx: trigram + n-best rescoring | minimal automaton | raw JSGF
    vocabulary: Literal["core", "full"] = "core"   # core: the lexicon's usual words; full: every synonym
    lm_sentences: int = 20000            # grammar samples the trigram is counted from
    nbest: int = 50                      # n-best hypotheses: grammar rescoring (lm) and the confidence
    lm_weight: float = 10.0              # lm search: language weight (pocketsphinx -lw; en-us default 6.5)
    lm_discount: float = 0.1             # back-off mass of the grammar trigram (ArpaBoLM discount_mass)
    rescore: Literal["lattice", "nbest"] = "lattice"   # lm search: best grammar path in the word lattice | first grammar sentence of the n-best
    lattice_lw: float = 15.0             # lattice rescoring: weight of the grammar DFA's log-probabilities
    lattice_wip: float = -0.4            # lattice rescoring: log word insertion penalty
    lattice_filler: float = -30.0        # lattice rescoring: log penalty per silence / noise segment
    lattice_paths: int = 10              # k-best grammar paths kept (the lattice posterior)
    max_free_gap: float = 0.0            # lattice: asked when the grammar-free lattice path beats the hypothesis by more (log-lik per frame)
    confidence: Literal["calibrated", "posterior"] = "calibrated"   # logistic model of assistant/speech/calibration.yaml | n-best frame posterior
    posterior_scale: float = 100.0       # n-best scores are raised to this power for the frame posterior
    vtln: Literal["off", "grid"] = "grid"   # off: one unwarped decode | grid: unconfident utterances also decoded at the other warps, frame vote
    vtln_warps: list[float] = field(default_factory=lambda: [1.0, 0.88, 1.12])   # frequency warps (inverse_linear); the first is the first pass
    vtln_accept: float = 0.9             # vtln grid: a first-pass confidence at or above this skips the other warps
    cmn: Literal["utterance", "session"] = "session"   # cepstral mean: each utterance's own (batch) | carried over the session, per warp (live)
    pad_ms: int = 300                    # silence padded at both ends of the speech span before decoding
    noise_db: float = -60.0              # dBFS of the seeded noise floor added before decoding
    cache_dir: str = ".cache/speech"
    adaptation: str | None = None        # speech profile directory (`robot-assistant adapt`); None: the wheel model as is

    def __post_init__(self) -> None:
        if not 0.0 <= self.min_confidence <= 1.0:
            raise ConfigError(f"speech.min_confidence is {self.min_confidence}; use a share in [0, 1]")
        if self.adaptation and self.backend != "pocketsphinx":
            raise ConfigError(f"speech.adaptation is a pocketsphinx speech profile; the {self.backend} back end "
                              "cannot use it: set speech.adaptation: null or speech.backend: pocketsphinx")
        if self.posterior_scale <= 0.0:
            raise ConfigError(f"speech.posterior_scale is {self.posterior_scale}; use a positive number")
        if not 0 <= self.pad_ms <= 2000:
            raise ConfigError(f"speech.pad_ms is {self.pad_ms}; use 0..2000 ms")
        if not 0.0 < self.lm_discount < 1.0:
            raise ConfigError(f"speech.lm_discount is {self.lm_discount}; use a share in (0, 1)")
        if self.lattice_paths < 1:
            raise ConfigError(f"speech.lattice_paths is {self.lattice_paths}; use 1 or more")
        if not self.vtln_warps or any(not 0.7 <= w <= 1.4 for w in self.vtln_warps):
            raise ConfigError(f"speech.vtln_warps is {self.vtln_warps}; give one or more warp factors in "
                              "0.7..1.4, the first (usually 1.0) decoded first")
        if not 0.0 <= self.vtln_accept <= 1.0:
            raise ConfigError(f"speech.vtln_accept is {self.vtln_accept}; use a confidence in [0, 1]")
        if not -120.0 <= self.noise_db <= -20.0:
            raise ConfigError(f"speech.noise_db is {self.noise_db}; use -120..-20 dBFS (-60 is a quiet room)")
