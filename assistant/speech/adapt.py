"""Acoustic model adaptation (speaker enrolment): MAP or MLLR from transcribed recordings.

pocketsphinx's wheel model was trained on real US-English speech; a speaker far from it (a
British accent, or espeak-ng's formant voices) loses the short words that decide the action
frame. Adapting the model to a few hundred transcribed utterances of the speakers who will use
the robot is the textbook remedy (CMU Sphinx: "Adapting the default acoustic model"). A profile
is a directory with ``profile.yaml`` and either the MAP-adapted Gaussian ``means`` or an
``mllr_matrix``; ``speech.adaptation`` points the recogniser at it.

Building a profile runs sphinxtrain's tools (Debian: ``sphinxtrain sphinxbase-utils
pocketsphinx``): ``sphinx_fe`` computes the model's features from the audio exactly as the
recogniser conditions it, ``bw`` collects Baum-Welch statistics against the transcripts, then
``map_adapt`` (MAP: each Gaussian mean moves towards its data, more where it has more) or
``mllr_solve`` (one global affine transform of all means) writes the adapted parameters. Using a
profile needs pocketsphinx only.
"""
from __future__ import annotations

import dataclasses
import logging
import shutil
import subprocess
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Iterable, Literal

import yaml

from assistant.speech.audio import decodable, read_wav, write_wav
from assistant.speech.pronounce import Pronouncer
from assistant.speech.s3files import read_sendump, write_s3
from robot.config import Config
from robot.files import atomic_write
from assistant.speech.errors import SpeechError

logger = logging.getLogger(__name__)

Method = Literal["map", "mllr"]
PROFILE = "profile.yaml"
OUTPUT = {"map": "means", "mllr": "mllr_matrix"}          # the file each method writes into a profile
DECODER_KEY = {"map": "mean", "mllr": "mllr"}             # the pocketsphinx option that loads it
TOOLS = {"sphinx_fe": "sphinxbase-utils", "pocketsphinx_mdef_convert": "pocketsphinx",
         "bw": "sphinxtrain", "map_adapt": "sphinxtrain", "mllr_solve": "sphinxtrain"}
SPHINXTRAIN = Path("/usr/lib/sphinxtrain")                # where Debian installs bw, map_adapt, ...
STREAMS = ["-feat", "1s_c_d_dd", "-svspec", "0-12/13-25/26-38", "-agc", "none"]   # the wheel model's features
TIMEOUT = 3600.0


@dataclass(frozen=True)
class Recording:
    """One transcribed enrolment utterance: a WAV file and the words spoken in it."""

    wav: Path
    text: str
    speaker: str = "speaker"


@dataclass(frozen=True)
class Profile:
    """An adapted acoustic model: the file that replaces or transforms the wheel model's means."""

    path: Path
    method: Method
    utterances: int
    speakers: tuple[str, ...]

    @property
    def parameters(self) -> Path:
        return self.path / OUTPUT[self.method]

    def decoder_options(self) -> dict[str, str]:
        """pocketsphinx Config options that load this profile over the wheel model."""
        return {DECODER_KEY[self.method]: str(self.parameters)}


def load_profile(path: str | Path) -> Profile:
    """Read and check a profile directory (SpeechError naming what is missing and how to fix it)."""
    p = Path(path)
    meta_path = p / PROFILE
    hint = "build one with `robot-assistant adapt --out DIR` or set speech.adaptation: null"
    if not meta_path.is_file():
        raise SpeechError(f"speech.adaptation: {p} has no {PROFILE}; {hint}")
    try:
        meta = yaml.safe_load(meta_path.read_text(encoding="utf-8")) or {}
    except yaml.YAMLError as e:
        raise SpeechError(f"{meta_path}: not valid YAML ({e}); {hint}") from None
    method = meta.get("method")
    if method not in OUTPUT:
        raise SpeechError(f"{meta_path}: method is {method!r}; use one of {', '.join(OUTPUT)}")
    profile = Profile(p, method, int(meta.get("utterances", 0)), tuple(meta.get("speakers", ())))
    if not profile.parameters.is_file():
        raise SpeechError(f"{meta_path}: method {method} needs {profile.parameters}, which is missing; {hint}")
    return profile


def _tool(name: str) -> str:
    found = shutil.which(name) or (str(SPHINXTRAIN / name) if (SPHINXTRAIN / name).is_file() else None)
    if found is None:
        raise SpeechError(f"building a speech profile needs `{name}`: apt-get install {TOOLS[name]}")
    return found


def require_tools() -> None:
    """SpeechError naming the Debian package when a tool that builds profiles is missing."""
    for name in TOOLS:
        _tool(name)


def with_profile(config: Config, path: str | Path) -> Config:
    """``config`` whose recogniser loads the speech profile at ``path``."""
    return dataclasses.replace(config, speech=dataclasses.replace(config.speech, adaptation=str(path)))


def _run(name: str, args: list[str], log: Path) -> None:
    """Run one sphinx tool; its output goes to ``log``, whose tail is the error when it fails."""
    with open(log, "w", encoding="utf-8") as out:
        try:
            done = subprocess.run([_tool(name), *args], stdout=out, stderr=subprocess.STDOUT, timeout=TIMEOUT)
        except subprocess.TimeoutExpired:
            raise SpeechError(f"{name} ran longer than {TIMEOUT:.0f} s; see {log}") from None
    if done.returncode != 0:
        tail = "\n".join(log.read_text(encoding="utf-8", errors="replace").splitlines()[-5:])
        raise SpeechError(f"{name} failed (exit {done.returncode}); last lines of {log}:\n{tail}")


def wheel_model() -> Path:
    """pocketsphinx's US-English acoustic model directory (the one every profile adapts)."""
    import pocketsphinx  # noqa: PLC0415

    return Path(pocketsphinx.get_model_path()) / "en-us" / "en-us"


def base_model(work: Path) -> Path:
    """A copy of the wheel model in the form sphinxtrain reads: text mdef, float mixture weights."""
    src, dst = wheel_model(), work / "base"
    shutil.copytree(src, dst, dirs_exist_ok=True)     # --keep may name a directory used before
    _run("pocketsphinx_mdef_convert", ["-text", str(src / "mdef"), str(dst / "mdef.txt")], work / "mdef.log")
    write_s3(dst / "mixture_weights", read_sendump(src / "sendump"))
    return dst


def _dictionary(recordings: Iterable[Recording], path: Path) -> None:
    """cmudict plus pronunciations for the transcripts' words it lacks (as the recogniser adds them)."""
    words = sorted({w for r in recordings for w in r.text.split()})
    lines = (wheel_model().parent / "cmudict-en-us.dict").read_text(encoding="utf-8").splitlines()
    for word, prons in Pronouncer().missing(words).items():
        lines += [f"{word if k == 0 else f'{word}({k + 1})'} {phones}" for k, phones in enumerate(prons)]
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")


def _features(recordings: list[Recording], config: Config, work: Path, model: Path) -> list[Recording]:
    """Condition each recording as the recogniser does and compute its features (sphinx_fe)."""
    s = config.speech
    audio_dir = work / "audio"
    audio_dir.mkdir(exist_ok=True)
    kept: list[Recording] = []
    ids: list[str] = []
    for r in recordings:
        speech = decodable(read_wav(r.wav), s.silence_db, s.pad_ms, s.noise_db, config.seed)
        if speech is None:
            logger.info(f"  skipping {r.wav}: silence")
            continue
        uid = f"u{len(kept):05d}"
        write_wav(audio_dir / f"{uid}.wav", speech)
        kept.append(r)
        ids.append(uid)
    if not kept:
        raise SpeechError("no enrolment recording holds speech; record the prompts again")
    (work / "adapt.fileids").write_text("\n".join(ids) + "\n", encoding="utf-8")
    (work / "adapt.transcription").write_text(
        "".join(f"<s> {r.text} </s> ({uid})\n" for uid, r in zip(ids, kept)), encoding="utf-8")
    _run("sphinx_fe", ["-argfile", str(model / "feat.params"), "-samprate", "16000", "-c", str(work / "adapt.fileids"),
                       "-di", str(audio_dir), "-do", str(audio_dir), "-ei", "wav", "-eo", "mfc", "-mswav", "yes"],
         work / "sphinx_fe.log")
    return kept


def _accumulate(work: Path, model: Path, total: int) -> tuple[Path, int]:
    """Baum-Welch statistics of the recordings against their transcripts (bw); the number aligned.
    bw skips ("ignored") a recording whose audio cannot be aligned to its text."""
    acc = work / "accum"
    acc.mkdir(exist_ok=True)
    log = work / "bw.log"
    _run("bw", ["-hmmdir", str(model), "-moddeffn", str(model / "mdef.txt"), "-ts2cbfn", ".ptm.", *STREAMS,
                "-cmn", "batch", "-dictfn", str(work / "adapt.dict"), "-fdictfn", str(model / "noisedict"),
                "-ctlfn", str(work / "adapt.fileids"), "-lsnfn", str(work / "adapt.transcription"),
                "-cepdir", str(work / "audio"), "-cepext", "mfc", "-accumdir", str(acc)], log)
    ignored = sum(line.rstrip().endswith(" ignored") for line in log.read_text(errors="replace").splitlines())
    if ignored >= total:
        raise SpeechError("no recording could be aligned to its text; check that each `text` is what its WAV says")
    if ignored:
        logger.warning(f"  warning: {ignored} of {total} recordings could not be aligned to their text and were "
                       f"left out (see {log} with --keep)")
    return acc, total - ignored


def _solve(method: Method, work: Path, model: Path, acc: Path) -> Path:
    """The adapted parameters, written in the work directory (the profile gets them only when done)."""
    target = work / OUTPUT[method]
    if method == "mllr":
        _run("mllr_solve", ["-meanfn", str(model / "means"), "-varfn", str(model / "variances"),
                            "-outmllrfn", str(target), "-accumdir", str(acc)], work / "mllr_solve.log")
        return target
    scratch = work / "map"                   # map_adapt writes every parameter; the profile keeps the means
    scratch.mkdir(exist_ok=True)
    _run("map_adapt", ["-moddeffn", str(model / "mdef.txt"), "-ts2cbfn", ".ptm.",
                       "-meanfn", str(model / "means"), "-varfn", str(model / "variances"),
                       "-mixwfn", str(model / "mixture_weights"), "-tmatfn", str(model / "transition_matrices"),
                       "-accumdir", str(acc), "-mapmeanfn", str(target), "-mapvarfn", str(scratch / "variances"),
                       "-mapmixwfn", str(scratch / "mixture_weights"),
                       "-maptmatfn", str(scratch / "transition_matrices")], work / "map_adapt.log")
    return target


def adapt(recordings: list[Recording], out: str | Path, config: Config, method: Method = "map",
          keep: Path | None = None, note: str = "") -> Profile:
    """Build a profile in ``out`` from ``recordings``; ``keep`` keeps the work directory there."""
    if method not in OUTPUT:
        raise SpeechError(f"adaptation method {method!r}; use one of {', '.join(OUTPUT)}")
    if not recordings:
        raise SpeechError("adaptation needs transcribed recordings; none were given")
    require_tools()
    out = Path(out)
    with tempfile.TemporaryDirectory(prefix="ps-adapt-") as tmp:
        work = keep or Path(tmp)
        work.mkdir(parents=True, exist_ok=True)
        logger.info(f"adapt: preparing the wheel model in {work}")
        model = base_model(work)
        logger.info(f"adapt: features of {len(recordings)} recordings (sphinx_fe)")
        kept = _features(recordings, config, work, model)
        _dictionary(kept, work / "adapt.dict")
        logger.info("adapt: Baum-Welch statistics (bw)")
        acc, aligned = _accumulate(work, model, len(kept))
        logger.info(f"adapt: solving ({'map_adapt' if method == 'map' else 'mllr_solve'})")
        result = _solve(method, work, model, acc)
        out.mkdir(parents=True, exist_ok=True)
        atomic_write(out / OUTPUT[method], Path(result).read_bytes())   # never left half overwritten
    speakers = sorted({r.speaker for r in kept})
    meta = {"method": method, "utterances": aligned, "speakers": speakers,
            "model": "pocketsphinx wheel en-us", "note": note}
    atomic_write(out / PROFILE, "# Written by `robot-assistant adapt` (assistant/speech/adapt.py).\n"
                 + yaml.safe_dump(meta, sort_keys=False))   # written last: a profile.yaml means a finished profile
    return load_profile(out)


def read_recordings(path: str | Path) -> list[Recording]:
    """Enrolment recordings from a YAML list of ``{wav: FILE, text: WORDS}`` (paths relative to it)."""
    p = Path(path)
    if not p.is_file():
        raise SpeechError(f"{p}: no such recordings file; write a YAML list of {{wav: FILE.wav, text: words}}")
    data = yaml.safe_load(p.read_text(encoding="utf-8"))
    items = data.get("recordings") if isinstance(data, dict) else data
    if not isinstance(items, list) or not items:
        raise SpeechError(f"{p}: expected a list of {{wav: FILE.wav, text: words}} (or a `recordings:` key)")
    out = []
    for k, item in enumerate(items):
        if not isinstance(item, dict) or not item.get("wav") or not str(item.get("text", "")).strip():
            raise SpeechError(f"{p}: entry {k + 1} needs `wav` and `text`; got {item!r}")
        wav = (p.parent / str(item["wav"])).resolve()
        if not wav.is_file():
            raise SpeechError(f"{p}: entry {k + 1}: {wav} does not exist")
        out.append(Recording(wav, " ".join(str(item["text"]).lower().split()), str(item.get("speaker", "speaker"))))
    return out
