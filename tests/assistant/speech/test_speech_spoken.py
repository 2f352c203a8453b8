"""End to end: synthesised commands -> pocketsphinx -> parse gives the typed text's action frame.

Synthesis (festival / espeak-ng, then sox) is cached under speech.cache_dir/wav. The full set runs
with festival's kal voice (espeak-ng en-us if festival is missing); espeak-ng runs a subset. The full per-voice table is docs/SPEECH.md
(``python -m assistant.speech.evaluate``).
"""
from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from assistant.speech.base import make_recognizer
from assistant.speech.evaluate import load_commands, run_voice
from assistant.speech.synth import VOICES, available
from assistant.speech.errors import SpeechError

pytestmark = pytest.mark.slow

# Floors under the speaker-independent accuracy measured on this machine (docs/SPEECH.md "Before
# enrolment", vtln grid + session CMN: kal-170 92.6 %, en-us-170 88.5 %, right and executed; 94.3 / 85.2 %
# with the per-utterance mean, 91.8 / 81.1 % before VTLN). Enrolled voices reach the 95 % goal (below).
FULL_SET_FLOOR = {"kal-170": 0.88, "en-us-170": 0.77}
# At most this share of the full set may be executed as a different action (measured with session
# CMN: 4 and 5 of 122; 5 and 8 with the per-utterance mean; 3 and 5 before VTLN, when the ceiling was 0.06).
WRONG_EXECUTION_CEILING = 0.07
# espeak-ng en-us on every 4th command (31): the padding + noise floor fix lifted the right action
# frames from 11 to 27; 21 of them (0.68) were also confident enough to be executed (n-best gate).
SUBSET_FLOOR = 0.65
# Enrolled (docs/SPEECH.md, 150 adaptation sentences, MAP): en+f3-140 97.5 % right, 2 of 122 executed
# wrongly, out-of-grammar 8/8 rejected; 41.8 % and 18 wrong without enrolment.
ENROLLED_VOICE = "en+f3-140"
ENROLLED_FLOOR = 0.93
ENROLLED_WRONG_CEILING = 0.04


@pytest.fixture(scope="module")
def recognizer(config):
    return make_recognizer(config)


@pytest.fixture(scope="module")
def wav_cache(config):
    # Synthesis is deterministic; the evaluator and later runs reuse the same files.
    return config.resolve(config.speech.cache_dir) / "wav"


def _needs(voice):
    if not available(voice):
        pytest.skip(f"{voice.name}: synthesiser not installed")


def test_full_command_set_with_one_voice(recognizer, wav_cache):
    voice = next((VOICES[n] for n in FULL_SET_FLOOR if available(VOICES[n])), None)
    if voice is None:
        pytest.skip("neither festival nor espeak-ng is installed")
    commands = load_commands()
    assert len(commands.commands) >= 100
    result = run_voice(recognizer, voice, commands, wav_cache)
    assert result.accuracy >= FULL_SET_FLOOR[voice.name], [(t.typed, t.heard.text) for t in result.trials if not t.correct]
    assert result.wrong_executions <= WRONG_EXECUTION_CEILING * len(result.trials), \
        [(t.typed, t.heard.text) for t in result.trials if t.executed_wrongly]
    # out-of-grammar speech is never executed as a command
    assert result.oog_rejected == len(commands.out_of_grammar)
    # every executed hypothesis was in the grammar and parsed
    for t in result.trials:
        if t.heard.text and not t.heard.needs_confirmation:
            assert t.heard.in_grammar and t.heard.parses


def test_an_enrolled_voice_on_the_full_set(config, wav_cache):
    # The voice the wheel model hears worst, enrolled as the evaluation enrols it (docs/SPEECH.md).
    from assistant.speech.adapt import require_tools  # noqa: PLC0415
    from assistant.speech.evaluate import ENROL, enrolled  # noqa: PLC0415

    voice = VOICES[ENROLLED_VOICE]
    _needs(voice)
    try:
        require_tools()
    except SpeechError as e:
        pytest.skip(str(e))
    commands = load_commands()
    result = run_voice(make_recognizer(enrolled(config, voice, ENROL)), voice, commands, wav_cache)
    assert result.accuracy >= ENROLLED_FLOOR, [(t.typed, t.heard.text) for t in result.trials if not t.correct]
    assert result.wrong_executions <= ENROLLED_WRONG_CEILING * len(result.trials)
    assert result.oog_rejected == len(commands.out_of_grammar)


def test_an_espeak_voice_on_a_subset(recognizer, wav_cache):
    voice = VOICES["en-us-170"]
    _needs(voice)
    commands = load_commands()
    every_fourth = dataclasses.replace(commands, commands=commands.commands[::4], out_of_grammar=())
    result = run_voice(recognizer, voice, every_fourth, wav_cache)
    assert len(result.trials) >= 30
    assert result.accuracy >= SUBSET_FLOOR, [(t.typed, t.heard.text) for t in result.trials if not t.correct]


def test_silence_and_noise_yield_no_action(recognizer):
    rng = np.random.default_rng(5)
    for audio in (np.zeros(48000, dtype=np.int16), np.round(rng.normal(0, 30, 48000)).astype(np.int16)):
        h = recognizer.recognize(audio)
        assert h.silent and not h.needs_confirmation


def test_a_word_onset_at_sample_zero_is_kept(recognizer, wav_cache):
    # espeak-ng starts speaking at sample 0; without the padding and noise floor the first word was lost.
    voice = VOICES["en-us-170"]
    _needs(voice)
    from assistant.speech.synth import cached_wav  # noqa: PLC0415

    h = recognizer.recognize_file(cached_wav("grab the apple", voice, wav_cache))
    assert h.text.split()[0] == "grab", h.text


def test_every_voice_is_registered_with_its_engine():
    for voice in VOICES.values():
        assert voice.engine in ("espeak", "festival") and 100 <= voice.rate <= 220
        assert voice.command("pick up the block", __import__("pathlib").Path("/tmp/x.wav"))[0] in ("espeak-ng", "text2wave")
