"""Spoken-command accuracy: synthesise the test set per voice, recognise, compare action frames.

``python -m assistant.speech.evaluate [--voices a,b] [--limit N] [--out docs/SPEECH.md]``
A command counts as right when ``parse(recognised).summary() == parse(typed).summary()`` (kind,
verb class, annotations, plural, destination) and the hypothesis would be executed without
asking (``needs_confirmation`` false). Out-of-grammar utterances count as rejected when they
are not executed (no text, or needs_confirmation).
"""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from assistant.speech.adapt import with_profile
from assistant.speech.base import Recognizer, make_recognizer
from assistant.speech.enrol import voice_profile
from assistant.speech.report import report
from assistant.speech.synth import VOICES, Voice, available, cached_wav
from assistant.speech.trials import COMMANDS, CommandSet, Trial, VoiceResult, frame, load_commands
from robot.config import Config, load_config
from assistant.speech.errors import SpeechError
from robot.errors import RobotAssistantError

__all__ = ["COMMANDS", "ENROL", "CommandSet", "Trial", "VoiceResult", "enrolled", "frame", "load_commands", "main",
           "run_voice"]   # the test set and its records live in assistant/speech/trials.py

ENROL = 150          # adaptation sentences per voice before its test commands (docs/SPEECH.md)


def enrolled(config: Config, voice: Voice, n: int) -> Config:
    """``config`` with ``voice``'s speech profile, enrolled with ``n`` adaptation sentences."""
    return with_profile(config, voice_profile(config, voice, n))


def run_voice(recognizer: Recognizer, voice: Voice, commands: CommandSet, cache: Path,
              limit: int | None = None) -> VoiceResult:
    """Synthesise (cached), recognise and score every command (or the first ``limit``), then the
    out-of-grammar utterances, with one voice as one session (the typed text is never decoded from)."""
    result = VoiceResult(voice)
    recognizer.reset_session()        # each voice is one session, heard in file order
    for text in commands.commands[:limit]:
        heard = recognizer.recognize_file(cached_wav(text, voice, cache))
        result.trials.append(Trial(text, heard, frame(text), frame(heard.text) if heard.text else None))
    for text in commands.out_of_grammar:
        heard = recognizer.recognize_file(cached_wav(text, voice, cache))
        result.rejected.append(Trial(text, heard, None, frame(heard.text) if heard.text else None))
    return result


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m assistant.speech.evaluate", description=__doc__.splitlines()[0])
    ap.add_argument("--voices", default=",".join(VOICES), help=f"comma-separated, from {', '.join(VOICES)}")
    ap.add_argument("--limit", type=int, default=None, help="first N commands only")
    ap.add_argument("--out", default="docs/SPEECH.md")
    ap.add_argument("--config", default=None)
    ap.add_argument("--commands", default=str(COMMANDS),
                    help="command set YAML (tests/assistant/speech/tuning.yaml: the tuning set)")
    ap.add_argument("--enrol", type=int, default=ENROL, metavar="N",
                    help=f"enrol each voice with N adaptation sentences first (default {ENROL}); "
                         "0: no enrolment, the configured speech.adaptation")
    args = ap.parse_args(argv)
    config = load_config(args.config)
    if args.enrol and config.speech.backend != "pocketsphinx":
        raise SpeechError(f"--enrol builds pocketsphinx profiles; the {config.speech.backend} back end cannot "
                          "use them: pass --enrol 0")
    shared = None if args.enrol else make_recognizer(config)
    commands = load_commands(Path(args.commands))
    cache = config.resolve(config.speech.cache_dir) / "wav"
    t0 = time.perf_counter()
    results = []
    for name in args.voices.split(","):
        voice = VOICES[name]
        if not available(voice):
            print(f"skipping {name}: synthesiser not installed", file=sys.stderr)
            continue
        recognizer = shared or make_recognizer(enrolled(config, voice, args.enrol))
        r = run_voice(recognizer, voice, commands, cache, args.limit)
        print(f"{name}: {100 * r.accuracy:.1f} % ({sum(t.correct for t in r.trials)}/{len(r.trials)}), "
              f"wrong executions {r.wrong_executions}, OOG rejected {r.oog_rejected}/{len(r.rejected)}, "
              f"median {r.median_ms:.0f} ms", flush=True)
        results.append(r)
    out = config.resolve(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(report(results, config, time.perf_counter() - t0, args.enrol), encoding="utf-8")
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except RobotAssistantError as e:        # a missing tool or synthesiser: one sentence, no traceback
        print(f"error: {e}", file=sys.stderr)
        sys.exit(e.exit_code)
