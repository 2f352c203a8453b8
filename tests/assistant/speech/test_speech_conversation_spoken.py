"""End to end through the speech session: synthesised questions and a sentence with a taught word
-> real pocketsphinx -> the dialog answers on the simulator and nothing moves; the grammar
follows the words taught and forgotten in the conversation."""
from __future__ import annotations

from pathlib import Path

import pytest

from assistant.dialog.session import Session
from assistant.speech.listening import SpeechSession
from assistant.speech.synth import VOICES, available, cached_wav

pytestmark = pytest.mark.slow

SCENE = Path(__file__).resolve().parents[2] / "dialogs" / "scenes" / "two_red.yaml"


@pytest.fixture(scope="module")
def voice():
    found = next((VOICES[n] for n in ("kal-170", "en-us-170") if available(VOICES[n])), None)
    if found is None:
        pytest.skip("neither festival nor espeak-ng is installed")
    return found


@pytest.fixture(scope="module")
def speech(config, tmp_path_factory):
    tmp = tmp_path_factory.mktemp("spoken")
    with Session(config, tasks_path=tmp / "tasks.yaml", scene=SCENE) as session:
        yield SpeechSession(session)


def hear(speech, text, voice, config):
    wav = cached_wav(text, voice, config.resolve(config.speech.cache_dir) / "wav")
    before = speech.session.true_state()
    heard = speech.hear_file(wav)
    after = speech.session.true_state()
    moved = [k for k in before if abs(before[k].position - after[k].position).max() > 0.005]
    return heard, moved


def test_a_spoken_question_is_answered_and_nothing_moves(speech, voice, config):
    heard, moved = hear(speech, "what is in the white box", voice, config)
    # the wider question grammar (more wordings, so other weights) makes the recogniser hear the
    # plural here; "what is in the white boxes" asks the same of this scene's one white box
    assert heard.hypothesis.text in ("what is in the white box", "what is in the white boxes"), heard.hypothesis
    assert heard.outcome is not None and "box" in heard.outcome.reply, heard.outcome
    assert not moved and speech.session.holding() is None


def test_a_taught_word_is_heard_and_a_forgotten_one_is_not(speech, voice, config):
    assert "keystone" not in speech.recognizer.grammar.words
    out = speech.handle("the red block on the left is called a keystone")        # typed teaching
    assert "keystone" in out.reply and "keystone" in speech.recognizer.grammar.words
    heard, moved = hear(speech, "what is a keystone", voice, config)
    assert heard.hypothesis.text in ("what is a keystone", "what is an keystone"), heard.hypothesis   # the same reading
    assert heard.outcome is not None and "name you taught me" in heard.outcome.reply, heard.outcome
    assert not moved
    speech.handle("forget the word keystone")
    assert "keystone" not in speech.recognizer.grammar.words
    assert not speech.recognizer.accepts("what is a keystone")
