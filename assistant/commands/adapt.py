"""`robot-assistant adapt --out DIR`: build a speech profile (an adapted acoustic model).

From the user's own transcribed recordings (``--recordings FILE.yaml``: a list of ``{wav, text}``)
or, for the synthetic evaluation voices, from the seeded adaptation sentences synthesised with
``--voices`` (disjoint from the tuning and test command sets). Set ``speech.adaptation: DIR`` to
use the profile. assistant/speech/adapt.py says how.
"""
from __future__ import annotations

import time
from pathlib import Path

from assistant.speech.adapt import adapt, read_recordings
from assistant.speech.enrol import synthetic_recordings, voices_named
from assistant.speech.tuneset import ADAPT_SEED
from robot.config import Config


def run(args, config: Config) -> int:
    t0 = time.perf_counter()
    if args.recordings:
        recordings = read_recordings(args.recordings)
        note = f"recordings from {args.recordings}"
    else:
        recordings = synthetic_recordings(config, voices_named(args.voices), args.n)
        note = f"{args.n} adaptation sentences (seed {ADAPT_SEED}) per synthetic voice"
    out = Path(args.out).resolve()          # a user's path: relative to where they run the command
    profile = adapt(recordings, out, config, args.method, note=note,
                    keep=Path(args.keep).resolve() if args.keep else None)
    print(f"wrote {profile.method} profile {profile.path} from {profile.utterances} utterances of "
          f"{len(profile.speakers)} speaker(s) in {time.perf_counter() - t0:.0f} s; "
          f"use it with speech.adaptation: {out}")
    return 0
