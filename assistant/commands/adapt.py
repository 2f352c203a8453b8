"""`robot-assistant adapt --out DIR`: build a speech profile (an adapted acoustic model).

From the user's own transcribed recordings (``--recordings FILE.yaml``: a list of ``{wav, text}``)
or, for the synthetic evaluation voices, from the seeded adaptation sentences synthesised with
``--voices`` (disjoint from the tuning and test command sets). Set ``speech.adaptation: DIR`` to
use the profile. assistant/speech/adapt.py says how.
"""
from __future__ import annotations

import time
from pathlib import Path

import yaml

from assistant.speech.adapt import adapt, read_recordings
from assistant.speech.enrol import synthetic_recordings, voices_named
from assistant.speech.tuneset import ADAPT_SEED, adaptation_sentences
from robot.config import Config
from assistant.speech.errors import SpeechError


def write_prompts(config: Config, path: Path, n: int) -> None:
    """A --recordings template: ``n`` adaptation sentences, each with the WAV file to record it to."""
    if path.exists():
        raise SpeechError(f"{path} exists; choose another --write-prompts file")
    items = [{"wav": f"rec/{k + 1:03d}.wav", "text": t} for k, t in enumerate(adaptation_sentences(config, n))]
    path.write_text("# Record each sentence to its file (16 kHz mono, e.g. `arecord -r 16000 -c 1 -f S16_LE "
                    "rec/001.wav`),\n# then: robot-assistant adapt --recordings " + path.name + " --out PROFILE\n"
                    + yaml.safe_dump({"recordings": items}, sort_keys=False, width=120), encoding="utf-8")


def run(args, config: Config) -> int:
    t0 = time.perf_counter()
    if args.write_prompts:
        write_prompts(config, Path(args.write_prompts), args.n)
        print(f"wrote {args.n} prompts to {args.write_prompts}; record them, then run "
              f"robot-assistant adapt --recordings {args.write_prompts} --out PROFILE")
        return 0
    if not args.out:
        raise SpeechError("robot-assistant adapt needs --out DIR (the profile to write), or --write-prompts FILE")
    if args.recordings:
        recordings = read_recordings(args.recordings)
        note = f"recordings from {args.recordings}"
    else:
        recordings = synthetic_recordings(config, voices_named(args.voices), adaptation_sentences(config, args.n))
        note = f"{args.n} adaptation sentences (seed {ADAPT_SEED}) per synthetic voice"
    out = Path(args.out).resolve()          # a user's path: relative to where they run the command
    profile = adapt(recordings, out, config, args.method, note=note,
                    keep=Path(args.keep).resolve() if args.keep else None)
    print(f"wrote {profile.method} profile {profile.path} from {profile.utterances} utterances of "
          f"{len(profile.speakers)} speaker(s) in {time.perf_counter() - t0:.0f} s; "
          f"use it with speech.adaptation: {out}")
    return 0
