"""Speech synthesis for the spoken-command test set: espeak-ng and festival voices to 16 kHz WAV.

Evaluation only (tests and ``python -m assistant.speech.evaluate``): a voice renders a text
to a WAV file, sox converts it to 16 kHz mono 16-bit, the recogniser reads it back.
"""
from __future__ import annotations

import hashlib
import shutil
import subprocess
import tempfile
from dataclasses import dataclass
from pathlib import Path

from assistant.speech.errors import SpeechError
from robot.files import atomic_write


@dataclass(frozen=True)
class Voice:
    """A synthetic speaker: engine (espeak | festival), its voice name and rate (words/minute)."""

    name: str
    engine: str
    voice: str
    rate: int = 170

    def command(self, text: str, out: Path) -> list[str]:
        if self.engine == "espeak":
            return ["espeak-ng", "-v", self.voice, "-s", str(self.rate), "-w", str(out), text]
        if self.engine == "festival":
            stretch = 170.0 / self.rate                 # festival speaks ~170 wpm at stretch 1
            return ["text2wave", "-eval", f"(voice_{self.voice})", "-eval",
                    f"(Parameter.set 'Duration_Stretch {stretch:.3f})", "-o", str(out)]
        raise SpeechError(f"unknown synthesis engine '{self.engine}' for voice {self.name}")


# Every voice of the evaluation table (docs/SPEECH.md); tests walk each entry.
VOICES: dict[str, Voice] = {v.name: v for v in (
    Voice("en-us-170", "espeak", "en-us", 170),
    Voice("en-us-140", "espeak", "en-us", 140),
    Voice("en+m3-170", "espeak", "en+m3", 170),
    Voice("en+f3-140", "espeak", "en+f3", 140),
    Voice("en-gb-170", "espeak", "en-gb", 170),
    Voice("kal-170", "festival", "kal_diphone", 170),
)}
_PACKAGES = {"espeak": ("espeak-ng", "espeak-ng"), "festival": ("text2wave", "festival festvox-kallpc16k")}


def available(voice: Voice) -> bool:
    """Is the voice's synthesiser (and sox) installed?"""
    return shutil.which(_PACKAGES[voice.engine][0]) is not None and shutil.which("sox") is not None


def synthesize(text: str, voice: Voice, out: Path, timeout: float = 30.0) -> Path:
    """Render ``text`` with ``voice`` into ``out`` as a 16 kHz mono 16-bit WAV."""
    if not available(voice):
        binary, pkg = _PACKAGES[voice.engine]
        raise SpeechError(f"voice {voice.name} needs {binary} and sox: apt-get install {pkg} sox")
    out.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        raw = Path(tmp) / "raw.wav"
        cmd = voice.command(text, raw)
        try:
            subprocess.run(cmd, input=text if voice.engine == "festival" else None, text=True,
                           check=True, capture_output=True, timeout=timeout)
            done = Path(tmp) / "done.wav"
            subprocess.run(["sox", str(raw), "-r", "16000", "-c", "1", "-b", "16", str(done)],
                           check=True, capture_output=True, timeout=timeout)
        except (subprocess.CalledProcessError, subprocess.TimeoutExpired) as e:
            raise SpeechError(f"synthesising '{text}' with {voice.name} failed: {e}") from None
        atomic_write(out, done.read_bytes())     # a reader never sees a half-written file
    return out


def cached_wav(text: str, voice: Voice, cache_dir: Path) -> Path:
    """The synthesised WAV of ``text`` in ``cache_dir`` (rendered on first use)."""
    key = hashlib.sha1(f"{voice}|{text}".encode()).hexdigest()[:16]
    path = cache_dir / voice.name / f"{key}.wav"
    return path if path.is_file() else synthesize(text, voice, path)
