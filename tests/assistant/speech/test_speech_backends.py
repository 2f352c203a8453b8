"""The back-end registry, silence, the Hypothesis contract and Vosk without a model."""
from __future__ import annotations

import dataclasses
import json

import numpy as np
import pytest

from assistant.speech.base import BACKENDS, Hypothesis, backend_class, make_recognizer
from assistant.speech.grammar import command_grammar
from assistant.speech.vosk_backend import NO_MODEL, VoskRecognizer, vosk_word_list
from assistant.speech.errors import SpeechError


@pytest.fixture(scope="module")
def sphinx(config):
    return make_recognizer(config, "pocketsphinx")


def test_every_registered_backend_builds_or_says_why(config, sphinx):
    for name in BACKENDS:
        cls = backend_class(name)
        if name == "vosk":
            with pytest.raises(SpeechError, match="Vosk needs a model: set speech.vosk_model"):
                cls(config)
        else:
            assert sphinx.name == name and isinstance(sphinx, cls)
    with pytest.raises(SpeechError, match="unknown speech back end 'julius'"):
        backend_class("julius")


def test_vosk_model_path_must_be_a_model(config, tmp_path):
    cfg = dataclasses.replace(config, speech=dataclasses.replace(config.speech, vosk_model=str(tmp_path)))
    with pytest.raises(SpeechError, match="not an unpacked Vosk model directory"):
        VoskRecognizer(cfg)


def test_vosk_word_list_is_the_grammar_vocabulary(config):
    words = vosk_word_list(command_grammar(config))
    assert words[-1] == "[unk]" and "leftmost" in words and words[:-1] == sorted(words[:-1])
    json.dumps(words)


def test_silence_gives_no_text_and_no_action(sphinx):
    for audio in (np.zeros(32000, dtype=np.int16),
                  np.round(np.random.default_rng(1).normal(0, 15, 32000)).astype(np.int16)):
        h = sphinx.recognize(audio)
        assert h.text == "" and h.silent and not h.needs_confirmation and not h.speech_detected


def test_recognize_rejects_wrong_sample_types(sphinx):
    with pytest.raises(SpeechError, match="int16"):
        sphinx.recognize(np.zeros(100, dtype=np.float32))


def test_needs_confirmation_rules():
    h = Hypothesis("pick up the red block", 0.9, True, "x", min_confidence=0.5, parses=True, speech_detected=True)
    assert not h.needs_confirmation
    assert dataclasses.replace(h, confidence=0.3).needs_confirmation
    assert dataclasses.replace(h, in_grammar=False).needs_confirmation
    assert dataclasses.replace(h, parses=False).needs_confirmation
    assert not dataclasses.replace(h, text="").needs_confirmation
    assert dataclasses.replace(h, text="").unrecognised
    assert NO_MODEL.startswith("Vosk needs a model")


def test_vtln_warps_rebuild_the_front_end_and_unconfident_audio_is_decoded_at_every_warp(sphinx):
    sphinx._prepare(1.12)
    assert sphinx.decoder.config["warp_params"] == "1.12" and sphinx.decoder.config["warp_type"] == "inverse_linear"
    # a loud rising chirp is speech to the VAD but no command: the first pass is not confident
    t = np.arange(24000) / 16000.0
    chirp = 8000 * np.sin(2 * np.pi * (200 + 400 * t) * t)
    quiet = np.zeros(8000)
    h = sphinx.recognize(np.round(np.concatenate([quiet, chirp, quiet])).astype(np.int16))
    assert h.speech_detected and h.confidence < sphinx.config.speech.vtln_accept
    assert h.details["vtln_decodes"] == len(sphinx.config.speech.vtln_warps)
    assert h.details["vtln_warp"] in sphinx.config.speech.vtln_warps
