"""Audio conversion and the energy VAD on hand-made signals."""
from __future__ import annotations

import numpy as np
import pytest
from scipy.io import wavfile

from assistant.speech.audio import find_speech, input_device, is_silence, read_wav, to_int16_mono
from assistant.speech.errors import SpeechError


def _tone(seconds: float, rate: int, amp: float = 8000.0) -> np.ndarray:
    t = np.arange(int(seconds * rate)) / rate
    return (amp * np.sin(2 * np.pi * 440.0 * t)).astype(np.int16)


def test_read_wav_resamples_stereo_44k_to_16k_mono(tmp_path):
    tone = _tone(0.5, 44100)
    wavfile.write(tmp_path / "s.wav", 44100, np.stack([tone, tone], axis=1))
    audio = read_wav(tmp_path / "s.wav")
    assert audio.dtype == np.int16 and audio.ndim == 1
    assert abs(len(audio) - 8000) <= 2
    spectrum = np.abs(np.fft.rfft(audio.astype(float)))
    assert abs(np.argmax(spectrum) * 16000 / len(audio) - 440.0) < 5.0


def test_float_and_8bit_inputs():
    f = np.array([0.0, 0.5, -1.0])
    assert list(to_int16_mono(f, 16000)) == [0, 16384, -32767]
    u8 = np.array([128, 255, 0], dtype=np.uint8)
    assert list(to_int16_mono(u8, 16000)) == [0, 32512, -32768]


def test_bad_files_are_named(tmp_path):
    with pytest.raises(SpeechError, match="no such audio file"):
        read_wav(tmp_path / "missing.wav")
    (tmp_path / "bad.wav").write_bytes(b"not a wav")
    with pytest.raises(SpeechError, match="bad.wav: not a readable WAV"):
        read_wav(tmp_path / "bad.wav")


def test_vad_finds_the_tone_and_calls_silence_silence():
    rng = np.random.default_rng(0)
    quiet = np.round(rng.normal(0, 20, 16000)).astype(np.int16)       # about -64 dBFS
    audio = np.concatenate([quiet, _tone(0.5, 16000), quiet])
    span = find_speech(audio)
    assert abs(span.start - (16000 - 3200)) <= 160 and abs(span.end - (24000 + 3200)) <= 160
    assert is_silence(np.zeros(16000, dtype=np.int16))
    assert is_silence(quiet)
    assert is_silence(np.zeros(0, dtype=np.int16))
    assert not is_silence(audio)


def test_no_input_device_is_a_sentence():
    class NoDevices:
        class default:
            device = (None, None)

        @staticmethod
        def query_devices():
            return [{"name": "hdmi", "max_input_channels": 0}]

    with pytest.raises(SpeechError, match="no microphone"):
        input_device(NoDevices)


def test_listen_without_portaudio_or_device_says_so():
    from assistant.speech.audio import listen

    with pytest.raises(SpeechError, match="PortAudio|no microphone|input device"):
        listen(0.1)


def test_condition_pads_and_adds_a_seeded_noise_floor():
    from assistant.speech.audio import condition, frame_energy_db

    speech = _tone(0.5, 16000)
    out = condition(speech, pad_ms=300, noise_db=-60.0, seed=3)
    assert out.dtype == np.int16 and len(out) == len(speech) + 2 * 4800
    assert np.array_equal(out, condition(speech, pad_ms=300, noise_db=-60.0, seed=3))   # deterministic
    pad = frame_energy_db(out[:4800])
    assert np.all(np.abs(pad - (-60.0)) < 3.0)              # no digital-zero frames left
    assert np.abs(out[4800:-4800].astype(float) - speech).max() < 200     # speech itself unchanged
    assert not is_silence(out) and is_silence(condition(np.zeros(8000, np.int16)))   # noise alone is silence
