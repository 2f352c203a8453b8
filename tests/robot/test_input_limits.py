"""Scene layout checks at scale, tower warnings, and the accepted side of the RGB-D / WAV / yes-no rules."""
from __future__ import annotations

import time

import numpy as np
import pytest
from PIL import Image

from assistant.speech.confirm import ask_yes_no
from perception.rgbd_input import read_rgbd
from perception.errors import PerceptionError
from robot.errors import SceneError
from robot.scene import parse_scene


def _tower(n: int) -> dict:
    objs = [{"id": "o0", "name": "block", "color": "red", "at": [0.0, 0.7]}]
    objs += [{"id": f"o{i}", "name": "block", "color": "red", "on": f"o{i - 1}"} for i in range(1, n)]
    return {"objects": objs}


def test_an_on_chain_to_a_missing_id_on_its_second_hop_is_a_scene_error():
    data = {"objects": [{"id": "o1", "name": "block", "color": "red", "on": "o2"},
                        {"id": "o2", "name": "block", "color": "red", "on": "ghost"}]}
    with pytest.raises(SceneError, match="ghost"):
        parse_scene(data, "s.yaml")


def test_towers_that_will_fall_are_warned_about_not_refused():
    assert parse_scene(_tower(11), "t.yaml").warnings == []          # 11 blocks stood in pybullet
    warned = parse_scene(_tower(40), "t.yaml").warnings
    assert len(warned) == 1 and "o0" in warned[0] and "fall" in warned[0]
    on_apple = {"objects": [{"id": "a", "name": "apple", "color": "red", "at": [0.0, 0.7]},
                            {"id": "b", "name": "block", "color": "red", "on": "a"}]}
    assert "not flat" in parse_scene(on_apple, "t.yaml").warnings[0]


def test_a_1632_object_scene_validates_quickly():
    objs, k = [], 0
    for gx in range(17):
        for gy in range(12):
            objs.append({"id": f"o{k}", "name": "block", "color": "red", "size": [0.03, 0.03, 0.03],
                         "at": [-0.28 + gx * 0.035, 0.51 + gy * 0.035]})
            k += 1
            for _ in range(7):
                objs.append({"id": f"o{k}", "name": "block", "color": "red", "size": [0.03, 0.03, 0.03],
                             "on": objs[-1]["id"]})
                k += 1
    t0 = time.perf_counter()
    spec = parse_scene({"objects": objs}, "big.yaml")
    assert len(spec.objects) == 1632 and time.perf_counter() - t0 < 10     # was 62 s (all pairs)


def test_error_messages_quote_at_most_a_bounded_value():
    with pytest.raises(SceneError) as err:
        parse_scene({"objects": [{"id": "o1", "name": "block", "color": "x" * 10**6, "at": [0, 0.7]}]}, "s.yaml")
    assert len(str(err.value)) < 300


def test_a_plausible_rgbd_frame_is_read(tmp_path):
    h, w = 96, 128
    Image.fromarray(np.full((h, w, 3), 90, np.uint8)).save(tmp_path / "c.png")
    depth = (900 + 300 * np.linspace(0, 1, h)[:, None] * np.ones((1, w))).astype(np.uint16)
    Image.fromarray(depth).save(tmp_path / "d.png")
    frame = read_rgbd(str(tmp_path / "c.png"), str(tmp_path / "d.png"), 1000.0, 525.0, 525.0, w / 2, h / 2)
    assert frame.depth.shape == (h, w) and abs(float(frame.depth.max()) - 1.2) < 1e-3
    with pytest.raises(PerceptionError, match="--fx"):
        read_rgbd(str(tmp_path / "c.png"), str(tmp_path / "d.png"), 1000.0, float("nan"), 525.0, w / 2, h / 2)


def test_a_wav_at_8_khz_is_refused_and_48_khz_stereo_float_is_resampled(tmp_path):
    from scipy.io import wavfile

    from assistant.speech.audio import read_wav
    from assistant.speech.errors import SpeechError

    t = np.arange(48000) / 48000
    wavfile.write(str(tmp_path / "f.wav"), 48000, np.column_stack([np.sin(2 * np.pi * 300 * t)] * 2).astype(np.float32) * 0.5)
    assert abs(len(read_wav(tmp_path / "f.wav")) - 16000) <= 2
    wavfile.write(str(tmp_path / "low.wav"), 8000, np.zeros(8000, np.int16))
    with pytest.raises(SpeechError, match="8000 Hz"):
        read_wav(tmp_path / "low.wav")


def test_a_question_nobody_can_answer_is_a_no():
    said = []

    def closed(prompt):
        raise EOFError

    assert ask_yes_no("Is that right?", read=closed, say=said.append) is False and said[0] == "Is that right?"
    assert ask_yes_no("?", read=lambda p: "Yes.", say=said.append) is True
    assert ask_yes_no("?", read=lambda p: "", say=said.append) is False
