"""Speaker enrolment of the synthetic evaluation voices: a speech profile per voice, built once.

A real user enrols by recording prompts (``robot-assistant adapt --recordings``). The evaluation
enrols each synthetic voice the same way: it speaks the seeded adaptation sentences
(``tuneset.adaptation_sentences``, disjoint from the tuning and the test sets), a MAP profile is
adapted from them (assistant/speech/adapt.py), and the voice's test commands are decoded with it.
Profiles are cached under ``speech.cache_dir/profiles``, keyed by voice, sentences, method and the
audio conditioning.
"""
from __future__ import annotations

import hashlib
import logging
from pathlib import Path

from assistant.speech.adapt import PROFILE, Method, Recording, adapt
from assistant.speech.synth import VOICES, Voice, available, cached_wav
from assistant.speech.tuneset import adaptation_sentences
from robot.config import Config
from assistant.speech.errors import SpeechError

logger = logging.getLogger(__name__)


def synthetic_recordings(config: Config, voices: list[Voice], sentences: list[str]) -> list[Recording]:
    """``sentences`` (usually ``adaptation_sentences``) spoken by each of ``voices`` (synthesised once, cached)."""
    missing = [v.name for v in voices if not available(v)]
    if missing:
        raise SpeechError(f"the synthesiser of {', '.join(missing)} is not installed (make venv installs it)")
    cache = config.resolve(config.speech.cache_dir) / "wav"
    out: list[Recording] = []
    for k, voice in enumerate(voices):
        logger.info(f"enrol: {len(sentences)} sentences spoken by {voice.name} ({k + 1}/{len(voices)})")
        out += [Recording(cached_wav(text, voice, cache), text, voice.name) for text in sentences]
    return out


def voices_named(names: str) -> list[Voice]:
    """``all`` or comma-separated names of VOICES (SpeechError naming an unknown one)."""
    picked = list(VOICES) if names == "all" else [n.strip() for n in names.split(",") if n.strip()]
    unknown = [n for n in picked if n not in VOICES]
    if unknown or not picked:
        raise SpeechError(f"unknown voice {unknown[0] if unknown else names!r}; use 'all' or some of {', '.join(VOICES)}")
    return [VOICES[n] for n in picked]


def voice_profile(config: Config, voice: Voice, n: int, method: Method = "map") -> Path:
    """The profile of ``voice`` enrolled with ``n`` adaptation sentences (built on first use)."""
    sentences = adaptation_sentences(config, n)
    s = config.speech                 # the conditioning the features are computed after
    conditioning = f"{s.silence_db}|{s.pad_ms}|{s.noise_db}|{config.seed}"
    key = hashlib.sha1(f"{voice}|{method}|{conditioning}|{'|'.join(sentences)}".encode()).hexdigest()[:12]
    path = config.resolve(config.speech.cache_dir) / "profiles" / f"{voice.name}-{key}"
    if not (path / PROFILE).is_file():
        adapt(synthetic_recordings(config, [voice], sentences), path, config, method,
              note=f"{voice.name} enrolled with {n} adaptation sentences")
    return path
