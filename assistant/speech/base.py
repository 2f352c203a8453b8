"""The recogniser interface, its result record, and the one back-end registry.

A recogniser turns 16 kHz mono int16 audio into a ``Hypothesis``. The dialog manager never
executes a hypothesis whose ``needs_confirmation`` is true: it repeats what it heard and asks.
"""
from __future__ import annotations

import abc
import importlib
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

import numpy as np

from assistant.speech.audio import SAMPLE_RATE, decodable, read_wav
from robot.config import Config
from assistant.speech.errors import SpeechError

Validator = Callable[[str], bool]
Framer = Callable[[str], str | None]     # text -> action-frame summary, None if it does not parse


@dataclass(frozen=True)
class Hypothesis:
    """What a recogniser heard.

    ``text`` is lower-case words ("" for silence: no action). ``confidence`` in [0, 1] is the
    back end's confidence (pocketsphinx: the n-best posterior share of the heard action frame;
    vosk: its mean word confidence); ``in_grammar`` says the words are a sentence of the command
    grammar; ``parses`` is the re-parse check (None when no parser was given).
    """

    text: str
    confidence: float
    in_grammar: bool
    backend: str
    min_confidence: float = 0.0
    parses: bool | None = None
    speech_detected: bool = False
    decode_ms: float = 0.0
    details: dict[str, float | str] = field(default_factory=dict)

    @property
    def silent(self) -> bool:
        """Nothing was said (or nothing could be decoded): the dialog does nothing."""
        return not self.text

    @property
    def unrecognised(self) -> bool:
        """Speech was heard but no command fits it: the dialog says it did not understand."""
        return self.silent and self.speech_detected

    @property
    def needs_confirmation(self) -> bool:
        """True when the dialog must repeat the text and ask instead of executing it."""
        if self.silent:
            return False
        return (not self.in_grammar) or self.confidence < self.min_confidence or self.parses is False


class Recognizer(abc.ABC):
    """A speech recogniser over the command grammar; build one with ``make_recognizer``."""

    name: str = "abstract"

    def __init__(self, config: Config, validator: Validator | None = None,
                 framer: Framer | None = None) -> None:
        self.config = config
        self.validator = validator
        self.framer = framer
        self.min_confidence = config.speech.min_confidence
        self.silence_db = config.speech.silence_db

    def recognize(self, audio: np.ndarray) -> Hypothesis:
        """Decode int16 16 kHz mono samples; silence gives ``Hypothesis(text="")``."""
        audio = np.asarray(audio)
        if audio.dtype != np.int16 or audio.ndim != 1:
            raise SpeechError(f"recognize() needs 1-D int16 samples at {SAMPLE_RATE} Hz; got "
                              f"{audio.dtype} with shape {audio.shape}; use recognize_file() or "
                              "assistant.speech.audio.to_int16_mono() to convert")
        t0 = time.perf_counter()
        s = self.config.speech
        speech = decodable(audio, self.silence_db, s.pad_ms, s.noise_db, self.config.seed)
        if speech is None:
            return Hypothesis("", 0.0, False, self.name, self.min_confidence, None, False,
                              1000.0 * (time.perf_counter() - t0), {"reason": "silence"})
        text, confidence, details = self._decode(speech)
        text = " ".join(text.lower().split())
        in_grammar = bool(text) and self.accepts(text)
        parses = self.validator(text) if (self.validator is not None and text) else None
        return Hypothesis(text, float(confidence), in_grammar, self.name, self.min_confidence, parses,
                          True, 1000.0 * (time.perf_counter() - t0), details)

    def reset_session(self) -> None:
        """A new speaker or session begins; back ends that adapt over a session forget it here."""

    def set_grammar(self, grammar) -> None:
        """Decode over ``grammar`` (a ``CommandGrammar`` with words taught or forgotten) from the next utterance."""
        raise SpeechError(f"the {self.name} back end cannot change its grammar while it runs; restart it")

    def recognize_file(self, path: str | Path) -> Hypothesis:
        """Decode any WAV file (resampled to 16 kHz mono)."""
        return self.recognize(read_wav(path, SAMPLE_RATE))

    @abc.abstractmethod
    def _decode(self, audio: np.ndarray) -> tuple[str, float, dict[str, float | str]]:
        """Back-end decode of a speech span: (text, confidence in [0, 1], details)."""

    @abc.abstractmethod
    def accepts(self, text: str) -> bool:
        """Is ``text`` a sentence of this recogniser's grammar?"""


# name -> "module:Class"; every entry is built by tests/assistant/speech/test_base.py.
BACKENDS: dict[str, str] = {
    "pocketsphinx": "assistant.speech.pocketsphinx_backend:PocketsphinxRecognizer",
    "vosk": "assistant.speech.vosk_backend:VoskRecognizer",
}


def backend_class(name: str) -> type[Recognizer]:
    """The Recognizer subclass registered under ``name``."""
    if name not in BACKENDS:
        raise SpeechError(f"unknown speech back end '{name}' (config speech.backend); use one of "
                          f"{', '.join(sorted(BACKENDS))}")
    module, cls = BACKENDS[name].split(":")
    return getattr(importlib.import_module(module), cls)


def parse_framer(config: Config, lexicon=None, taught: frozenset[str] = frozenset()) -> Framer | None:
    """``text -> summary of the dialog's reading`` (assistant/speech/turns.py: a command's action
    frame, a question, a conversation act, a teaching form; None when nothing reads it), with
    ``lexicon`` (default: the configured one) and the user's ``taught`` words; None if no parser
    is installed."""
    try:
        from assistant.language.lexicon import load_lexicon  # noqa: PLC0415 (written by the language layer)
        from assistant.speech.turns import turn_frame  # noqa: PLC0415
    except ImportError:
        return None
    lex = lexicon if lexicon is not None else load_lexicon(config)
    return lambda text: turn_frame(text, lex, config, taught)


def parse_validator(config: Config) -> Validator | None:
    """``text -> bool``: does the language parser accept the text? None if no parser is installed."""
    framer = parse_framer(config)
    return None if framer is None else (lambda text: framer(text) is not None)


def make_recognizer(config: Config, backend: str | None = None, validate: bool = True) -> Recognizer:
    """Build the configured back end (``speech.backend``), re-parsing hypotheses when ``validate``."""
    cls = backend_class(backend or config.speech.backend)
    framer = parse_framer(config) if validate else None
    validator = None if framer is None else (lambda text: framer(text) is not None)
    return cls(config, validator, framer=framer)
