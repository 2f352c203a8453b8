"""Audio in: WAV files of any rate/width/channels to 16 kHz mono int16, energy VAD, microphone.

Every recogniser consumes ``np.ndarray`` of int16 samples at 16 kHz mono; this module is the
one place that converts to that form (scipy ``resample_poly``) and decides what is silence.

What a WAV file may be (``read_wav``; checked on the header before the samples are read):
- at most ``MAX_AUDIO_SECONDS`` (30 s) long: one command is a few seconds, and a long file
  would block the decoder for minutes; longer files are refused (trim them);
- sampled at ``MIN_RATE`` (16 kHz) or more, resampled down to 16 kHz; lower rates (8 kHz
  telephone audio) are refused: the acoustic model needs the 4-8 kHz band that such a file
  does not have, and recognising it anyway silently loses words;
- 1 or 2 channels (stereo is averaged to mono); more are refused;
- 8/16/24/32-bit integer PCM, or float in [-1, 1]; float with NaN/inf or beyond +-1 is refused.
"""
from __future__ import annotations

import math
import warnings
from dataclasses import dataclass
from fractions import Fraction
from pathlib import Path

import numpy as np
from scipy.io import wavfile
from scipy.signal import resample_poly

from assistant.speech.errors import SpeechError

SAMPLE_RATE = 16000
FRAME = 160                      # 10 ms at 16 kHz: the VAD's frame
MAX_AUDIO_SECONDS = 30.0
MIN_RATE = 16000
MAX_RATE = 192000
MAX_CHANNELS = 2


def to_int16_mono(samples: np.ndarray, rate: int, target_rate: int = SAMPLE_RATE) -> np.ndarray:
    """Any PCM/float array (n,) or (n, channels) at ``rate`` -> int16 mono at ``target_rate``."""
    x = np.asarray(samples)
    if x.ndim == 2:
        x = x.astype(np.float64).mean(axis=1)
    elif x.ndim != 1:
        raise SpeechError(f"audio must be 1-D or (samples, channels); got shape {x.shape}")
    if x.dtype == np.uint8:                       # 8-bit WAV is unsigned
        x = (x.astype(np.float64) - 128.0) * 256.0
    elif x.dtype == np.int32:
        x = x.astype(np.float64) / 65536.0
    elif np.issubdtype(x.dtype, np.floating):
        x = x.astype(np.float64) * 32767.0 if np.abs(x).max(initial=0.0) <= 1.0 else x.astype(np.float64)
    else:
        x = x.astype(np.float64)
    if rate != target_rate and x.size:
        ratio = Fraction(target_rate, rate).limit_denominator(1000)
        x = resample_poly(x, ratio.numerator, ratio.denominator)
    return np.clip(np.round(x), -32768, 32767).astype(np.int16)


def read_wav(path: str | Path, target_rate: int = SAMPLE_RATE) -> np.ndarray:
    """Read a WAV file and return int16 mono samples at ``target_rate``; SpeechError if unreadable."""
    p = Path(path)
    if not p.is_file():
        raise SpeechError(f"{p}: no such audio file; give the path of a WAV file")
    fix = f"convert it, e.g. `sox {p.name[:60]} -r 16000 -c 1 -b 16 out.wav`"
    limit = int(MAX_AUDIO_SECONDS * MAX_RATE * MAX_CHANNELS * 8) + 4096
    if p.stat().st_size > limit:
        raise SpeechError(f"{p}: {p.stat().st_size:,} bytes is more than {MAX_AUDIO_SECONDS:g} s of any audio "
                          "I read; trim the file to the command")
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", wavfile.WavFileWarning)   # a short last chunk: keep what is there
            try:
                rate, data = wavfile.read(str(p), mmap=True)    # header parsed, samples not yet read
            except ValueError as e:
                if "mmap" not in str(e):                   # 24-bit PCM cannot be mapped: read it (size capped)
                    raise
                rate, data = wavfile.read(str(p))
    except Exception as e:      # noqa: BLE001 - scipy's parser raises several types (even UnboundLocalError) on junk
        raise SpeechError(f"{p}: not a readable WAV file ({type(e).__name__}: {str(e)[:80]}); {fix}") from None
    check_wav(p, int(rate), data, fix)
    samples = np.array(data)                                  # copy out of the mapping
    if np.issubdtype(samples.dtype, np.floating):
        if not np.isfinite(samples).all() or np.abs(samples).max(initial=0.0) > 1.0 + 1e-6:
            raise SpeechError(f"{p}: float samples must be finite and within [-1, 1]; {fix}")
    return to_int16_mono(samples, int(rate), target_rate)


def check_wav(p: Path, rate: int, data: np.ndarray, fix: str) -> None:
    """SpeechError unless rate, channels, sample type and length follow the module's rules."""
    if not MIN_RATE <= rate <= MAX_RATE:
        why = (" (8 kHz audio lacks the 4-8 kHz band the acoustic model needs; words would be lost)"
               if rate < MIN_RATE else "")
        raise SpeechError(f"{p}: sampled at {rate} Hz; I need {MIN_RATE}-{MAX_RATE} Hz{why}; record at 16 kHz")
    channels = 1 if data.ndim == 1 else data.shape[1]
    if data.ndim > 2 or channels < 1 or channels > MAX_CHANNELS:
        raise SpeechError(f"{p}: {channels} channels; I read mono or stereo; {fix}")
    if data.dtype.kind not in "iuf" or (data.dtype.kind == "u" and data.dtype.itemsize != 1):
        raise SpeechError(f"{p}: samples of type {data.dtype} are not PCM I can read; {fix}")
    seconds = data.shape[0] / rate
    if seconds > MAX_AUDIO_SECONDS:
        raise SpeechError(f"{p}: {seconds:.0f} s of audio; one command is at most {MAX_AUDIO_SECONDS:g} s, "
                          "so trim the file to the command")


def write_wav(path: str | Path, audio: np.ndarray, rate: int = SAMPLE_RATE) -> None:
    """Write int16 mono samples as a WAV file."""
    wavfile.write(str(path), rate, np.asarray(audio, dtype=np.int16))


@dataclass(frozen=True)
class SpeechSpan:
    """Where the energy VAD found speech: sample indices [start, end) and the level that decided."""

    start: int
    end: int
    threshold_db: float

    @property
    def empty(self) -> bool:
        return self.end <= self.start


def frame_energy_db(audio: np.ndarray) -> np.ndarray:
    """RMS level of each 10 ms frame in dB full scale (int16 full scale = 0 dB)."""
    n = len(audio) // FRAME
    if n == 0:
        return np.zeros(0)
    frames = audio[: n * FRAME].astype(np.float64).reshape(n, FRAME) / 32768.0
    rms = np.sqrt((frames ** 2).mean(axis=1))
    return 20.0 * np.log10(np.maximum(rms, 1e-10))


def find_speech(audio: np.ndarray, min_level_db: float = -50.0, margin_db: float = 15.0,
                min_speech_ms: int = 100, pad_ms: int = 200) -> SpeechSpan:
    """Simple energy VAD: frames louder than max(min_level, noise floor + margin) are speech.

    The noise floor is the 10th percentile frame level; fewer than ``min_speech_ms`` of loud
    frames is silence. The span is padded so the recogniser sees word onsets and codas.
    """
    db = frame_energy_db(np.asarray(audio, dtype=np.int16))
    if db.size == 0:
        return SpeechSpan(0, 0, min_level_db)
    threshold = max(min_level_db, float(np.percentile(db, 10)) + margin_db)
    loud = np.flatnonzero(db > threshold)
    if loud.size * 10 < min_speech_ms:
        return SpeechSpan(0, 0, threshold)
    pad = pad_ms // 10
    first = max(0, int(loud[0]) - pad)
    last = min(db.size, int(loud[-1]) + 1 + pad)
    return SpeechSpan(first * FRAME, min(len(audio), last * FRAME), threshold)


def condition(audio: np.ndarray, pad_ms: int = 300, noise_db: float = -60.0, seed: int = 0) -> np.ndarray:
    """Pad ``pad_ms`` of silence at both ends and add a seeded Gaussian noise floor at ``noise_db`` dBFS.

    Why: synthetic voices (espeak-ng) start speaking at sample 0 and put digital zeros between
    and after words. Exactly-zero frames have no counterpart in the acoustic model's training
    audio (a microphone always has a noise floor); their log energies are extreme and pull the
    utterance's cepstral mean and noise estimate off, so pocketsphinx drops the first word and
    invents a last one (docs/SPEECH.md). A -60 dBFS floor is below any real microphone's, so
    recorded speech is unchanged in practice. The same input always gives the same output.
    """
    x = np.asarray(audio, dtype=np.int16).astype(np.float64)
    pad = np.zeros(max(0, int(pad_ms)) * SAMPLE_RATE // 1000)
    x = np.concatenate([pad, x, pad])
    if x.size:
        sigma = 32768.0 * 10.0 ** (noise_db / 20.0)
        x = x + np.random.default_rng(seed).normal(0.0, sigma, x.size)
    return np.clip(np.round(x), -32768, 32767).astype(np.int16)


def decodable(audio: np.ndarray, silence_db: float, pad_ms: int, noise_db: float, seed: int) -> np.ndarray | None:
    """The speech span the VAD finds, padded and with the noise floor (``condition``): what every
    decoder and the acoustic adaptation see; None when the audio is silence."""
    span = find_speech(audio, min_level_db=silence_db)
    return None if span.empty else condition(audio[span.start:span.end], pad_ms, noise_db, seed)


def is_silence(audio: np.ndarray, min_level_db: float = -50.0) -> bool:
    """True when the VAD finds no speech in ``audio``."""
    return find_speech(audio, min_level_db=min_level_db).empty


def _sounddevice():
    """Import sounddevice, turning a missing PortAudio into a sentence."""
    try:
        import sounddevice  # noqa: PLC0415 (optional at run time: needs the PortAudio library)
    except OSError as e:
        raise SpeechError(f"microphone input needs the PortAudio library ({e}); install it "
                          "(apt-get install libportaudio2) or pass a WAV file: --speech FILE.wav") from None
    return sounddevice


def input_device(sd=None) -> int:
    """Index of the default input device; SpeechError naming the fix when there is none."""
    sd = sd or _sounddevice()
    try:
        devices = sd.query_devices()
    except Exception as e:  # PortAudioError has no stable import path
        raise SpeechError(f"cannot list audio devices ({e}); pass a WAV file: --speech FILE.wav") from None
    inputs = [i for i, d in enumerate(devices) if d.get("max_input_channels", 0) > 0]
    if not inputs:
        raise SpeechError("no microphone: no audio input device found; connect one or pass a "
                          "WAV file: --speech FILE.wav")
    default = sd.default.device[0] if sd.default.device is not None else None
    return int(default) if default is not None and default in inputs else inputs[0]


def listen(seconds: float = 5.0, rate: int = SAMPLE_RATE, min_level_db: float = -50.0) -> np.ndarray:
    """Record up to ``seconds`` from the microphone and return the speech span (int16, 16 kHz).

    Recording is a fixed-length blocking capture (bounded by ``seconds``); the energy VAD then
    trims it. An all-silent recording returns an empty array, which recognisers treat as silence.
    """
    if not (0.0 < seconds <= MAX_AUDIO_SECONDS):
        raise SpeechError(f"listen: seconds must be in (0, {MAX_AUDIO_SECONDS:g}], got {seconds}")
    sd = _sounddevice()
    device = input_device(sd)
    frames = int(math.ceil(seconds * rate))
    try:
        rec = sd.rec(frames, samplerate=rate, channels=1, dtype="int16", device=device)
        sd.wait()
    except Exception as e:
        raise SpeechError(f"recording from input device {device} failed ({e}); check the microphone "
                          "or pass a WAV file: --speech FILE.wav") from None
    audio = to_int16_mono(rec, rate)
    span = find_speech(audio, min_level_db=min_level_db)
    return audio[span.start:span.end]
