"""`robot-assistant chat --speech FILE.wav [--profile DIR]`: a spoken command through pybullet."""
from __future__ import annotations

import pytest

from assistant.cli import main
from assistant.speech.synth import VOICES, available, cached_wav
from robot.config import REPO_ROOT

SCENE = str(REPO_ROOT / "scenes" / "figure10b.yaml")
pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def spoken(config):
    voice = next((v for v in (VOICES["kal-170"], VOICES["en-us-170"]) if available(v)), None)
    if voice is None:
        pytest.skip("no synthesiser installed")
    return cached_wav("pick up the yellow block", voice, config.resolve(config.speech.cache_dir) / "wav")


def test_a_spoken_command_is_heard_and_done(spoken, capsys):
    assert main(["chat", "--scene", SCENE, "--speech", str(spoken)]) == 0
    out = capsys.readouterr().out
    assert "you (heard)> pick up the yellow block" in out and "I picked up the yellow block" in out


def test_a_missing_profile_is_a_sentence_not_a_traceback(spoken, capsys, tmp_path):
    assert main(["chat", "--scene", SCENE, "--speech", str(spoken), "--profile", str(tmp_path)]) != 0
    err = capsys.readouterr().err
    assert "speech.adaptation" in err and "robot-assistant adapt" in err and "Traceback" not in err


def test_the_microphone_loop_records_at_the_configured_rate(spoken, capsys, monkeypatch, config):
    # No microphone on the test machine: the capture is replaced by the synthesised command, then Ctrl-C.
    import assistant.speech.audio as audio  # noqa: PLC0415

    calls = []

    def capture(seconds: float = 5.0, rate: int = 16000, min_level_db: float = -50.0):
        calls.append((seconds, rate, min_level_db))
        if len(calls) > 1:
            raise KeyboardInterrupt
        return audio.read_wav(spoken)

    monkeypatch.setattr(audio, "listen", capture)
    assert main(["chat", "--scene", SCENE, "--speech", "mic"]) == 130
    assert calls[0] == (5.0, config.speech.sample_rate, config.speech.silence_db)
    assert "you (heard)> pick up the yellow block" in capsys.readouterr().out
