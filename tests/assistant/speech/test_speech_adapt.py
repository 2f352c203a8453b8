"""Speech profiles: checked on load, built with sphinxtrain from recordings, loaded by pocketsphinx."""
from __future__ import annotations

import dataclasses
import shutil

import pytest

from assistant.cli import main as cli
from assistant.speech.adapt import adapt, load_profile, read_recordings, require_tools, wheel_model, with_profile
from assistant.speech.base import make_recognizer
from assistant.speech.enrol import synthetic_recordings, voices_named
from assistant.speech.synth import VOICES, available
from assistant.speech.tuneset import adaptation_sentences
from assistant.speech.errors import SpeechError


def _profile(tmp_path, method="map", write=True):
    (tmp_path / "profile.yaml").write_text(f"method: {method}\nutterances: 3\nspeakers: [a]\n")
    if write:
        (tmp_path / ("means" if method == "map" else "mllr_matrix")).write_bytes(b"x")
    return tmp_path


def test_profile_loads_and_names_its_decoder_option(tmp_path):
    p = load_profile(_profile(tmp_path))
    assert (p.method, p.utterances, p.speakers) == ("map", 3, ("a",))
    assert p.decoder_options() == {"mean": str(tmp_path / "means")}
    assert load_profile(_profile(tmp_path, "mllr")).decoder_options() == {"mllr": str(tmp_path / "mllr_matrix")}


@pytest.mark.parametrize("setup, words", [
    (lambda d: d, "no profile.yaml"),
    (lambda d: _profile(d, "lda"), "method is 'lda'"),
    (lambda d: _profile(d, "map", write=False), "needs"),
])
def test_bad_profiles_say_how_to_fix(tmp_path, setup, words):
    with pytest.raises(SpeechError, match=words) as e:
        load_profile(setup(tmp_path))
    assert "robot-assistant adapt" in str(e.value) or "use one of" in str(e.value)


def test_recordings_file_is_checked(tmp_path):
    (tmp_path / "a.wav").write_bytes(b"")
    (tmp_path / "ok.yaml").write_text("recordings:\n  - {wav: a.wav, text: Pick up  the block}\n")
    (r,) = read_recordings(tmp_path / "ok.yaml")
    assert r.wav == (tmp_path / "a.wav").resolve() and r.text == "pick up the block"
    (tmp_path / "bad.yaml").write_text("- {wav: b.wav, text: hello}\n")
    with pytest.raises(SpeechError, match="does not exist"):
        read_recordings(tmp_path / "bad.yaml")
    (tmp_path / "empty.yaml").write_text("- {wav: a.wav}\n")
    with pytest.raises(SpeechError, match="needs `wav` and `text`"):
        read_recordings(tmp_path / "empty.yaml")
    with pytest.raises(SpeechError, match="unknown voice 'nobody'"):
        voices_named("kal-170,nobody")


def test_cli_reports_a_bad_recordings_file_without_a_traceback(tmp_path, capsys):
    assert cli(["adapt", "--out", str(tmp_path / "p"), "--recordings", str(tmp_path / "none.yaml")]) != 0
    assert "no such recordings file" in capsys.readouterr().err


def test_a_missing_profile_stops_the_recogniser(config, tmp_path):
    with pytest.raises(SpeechError, match="speech.adaptation"):
        make_recognizer(with_profile(config, tmp_path))


def _tools_or_skip():
    try:
        require_tools()
    except SpeechError as e:
        pytest.skip(str(e))


@pytest.mark.slow
@pytest.mark.parametrize("method", ["map", "mllr"])
def test_adapted_profile_is_built_and_decodes(config, tmp_path, method):
    _tools_or_skip()
    voice = VOICES["kal-170"] if available(VOICES["kal-170"]) else VOICES["en-us-170"]
    if not available(voice):
        pytest.skip("no synthesiser installed")
    recordings = synthetic_recordings(config, [voice], adaptation_sentences(config, 12))
    # a transcript far longer than its audio cannot be aligned: bw leaves it out, and we say so
    wrong = dataclasses.replace(recordings[1], text=" ".join(["put the red block on the green block"] * 4))
    profile = adapt([*recordings, wrong], tmp_path / "profile", config, method)
    assert profile.utterances == 12 and profile.speakers == (voice.name,)
    if method == "map":      # same Gaussians, moved means
        wheel = (wheel_model() / "means").read_bytes()
        ours = profile.parameters.read_bytes()
        assert len(ours) == len(wheel) and ours != wheel
    else:                    # one class, three feature streams of 13 dimensions
        assert profile.parameters.read_text().split()[:3] == ["1", "3", "13"]
    heard = make_recognizer(with_profile(config, profile.path)).recognize_file(recordings[0].wav)
    assert heard.text == recordings[0].text
    shutil.rmtree(tmp_path / "profile")


def test_prompts_file_is_a_recordings_template(config, tmp_path, capsys):
    path = tmp_path / "prompts.yaml"
    assert cli(["adapt", "--write-prompts", str(path), "-n", "4"]) == 0
    with pytest.raises(SpeechError, match="rec/001.wav does not exist"):
        read_recordings(path)                      # nothing recorded yet
    (tmp_path / "rec").mkdir()
    for k in range(1, 5):
        (tmp_path / "rec" / f"{k:03d}.wav").write_bytes(b"")
    assert [r.wav.name for r in read_recordings(path)] == ["001.wav", "002.wav", "003.wav", "004.wav"]
    assert cli(["adapt", "--write-prompts", str(path)]) != 0 and "exists" in capsys.readouterr().err
    assert cli(["adapt"]) != 0 and "needs --out" in capsys.readouterr().err
