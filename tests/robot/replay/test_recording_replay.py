"""The replay body: the recording format round-trips, parts report the recorded state, errors
name the file and key, and a replay refuses to move."""
from __future__ import annotations

import json

import numpy as np
import pytest

from robot.body import Arm, Camera, Gripper, JointTarget
from robot.errors import BodyCannotMoveError, RecordingError
from robot.replay.body import ReplayBodyFactory, replay_body
from robot.replay.record import record
from robot.replay.recording import MANIFEST, RecordedFrame, write_recording
from robot.rgbd import Frame, Intrinsics


def _frame(value: int, k: Intrinsics) -> Frame:
    rgb = np.full((k.height, k.width, 3), value, np.uint8)
    depth = np.full((k.height, k.width), 1.0 + value / 100, np.float32)
    return Frame(rgb, depth, k, np.eye(4), np.full((k.height, k.width), -1, np.int32))


@pytest.fixture
def recording(tmp_path):
    k = Intrinsics(8, 6, 5.0, 5.0, 3.5, 2.5)
    frames = [RecordedFrame(_frame(i * 10, k), JointTarget(np.array([0.1 * i, 0.0]), np.full(7, 0.2 * i)),
                            0.01 * i, float(i)) for i in range(3)]
    return write_recording(tmp_path / "rec", frames)


def test_frames_and_arm_states_replay_in_order_then_hold(config, recording):
    body = replay_body(config, recording)
    assert isinstance(body.camera, Camera) and isinstance(body.arm, Arm) and isinstance(body.arm, Gripper)
    assert body.truth is None
    seen = []
    for _ in range(5):
        f = body.camera.capture()
        seen.append(int(f.rgb[0, 0, 0]))
        assert body.arm.current().base[0] == pytest.approx(seen[-1] / 100)
        assert body.workcell.sim_time == pytest.approx(seen[-1] / 10)
    assert seen == [0, 10, 20, 20, 20]
    assert body.arm.opening() == pytest.approx(0.02)
    assert np.allclose(f.depth, 1.2) and f.body_ids == {}
    small = body.camera.preview(Intrinsics(4, 3, 2.5, 2.5, 1.75, 1.25))
    assert small.shape == (3, 4, 3) and int(small[0, 0, 0]) == 20


def test_a_replay_cannot_move(config, recording):
    body = ReplayBodyFactory(config, recording)(None)
    for act in (lambda: body.arm.home(), lambda: body.arm.close_gripper(),
                lambda: body.arm.solve_top_down([0, 0.7, 0.1], 0.0)):
        with pytest.raises(BodyCannotMoveError, match="replays the recording"):
            act()
    assert body.workcell.settle([1, 2]) == 0 and body.arm.held_body is None


def test_bad_recordings_name_the_file_and_key(config, recording, tmp_path):
    with pytest.raises(RecordingError, match="no such recording manifest"):
        replay_body(config, tmp_path / "nowhere")
    manifest = recording / MANIFEST
    data = json.loads(manifest.read_text())
    data["frames"][1]["q"] = [0.0, 1.0]
    manifest.write_text(json.dumps(data))
    with pytest.raises(RecordingError, match=r"frames\[1\]\.q.*shape \(7,\)"):
        replay_body(config, recording)
    data["frames"][1]["q"] = [0.0] * 7
    data["frames"][0]["file"] = "../elsewhere.npz"
    manifest.write_text(json.dumps(data))
    with pytest.raises(RecordingError, match=r"frames\[0\]\.file"):
        replay_body(config, recording)
    data["version"] = 9
    manifest.write_text(json.dumps(data))
    with pytest.raises(RecordingError, match="'version' is 9"):
        replay_body(config, recording)


def test_a_recording_of_a_recording_is_the_same(config, recording, tmp_path):
    body = replay_body(config, recording)
    again = record(body, tmp_path / "again", frames=3)
    a, b = replay_body(config, recording), replay_body(config, again)
    for _ in range(3):
        fa, fb = a.camera.capture(), b.camera.capture()
        assert np.array_equal(fa.rgb, fb.rgb) and np.array_equal(fa.depth, fb.depth)
        assert np.allclose(a.arm.current().q, b.arm.current().q)
