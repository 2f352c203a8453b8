"""A long seeded fuzz run of the parser and grounding: counts, escaped exceptions and parse-time percentiles.

    python -m bench.fuzz_language --n 10000 [--seed 0]

Inputs mix arbitrary unicode, leniently decoded bytes, lexicon word salad, punctuation floods,
truncations and word swaps of the tuning corpus's commands, and deep nesting. Grounding uses
the fuzz test's hand-built percept (no simulator). Any exception other than a
RobotAssistantError is an escaped crash and is printed with its input.
"""
from __future__ import annotations

import argparse
import random
import sys
import time
import traceback
from pathlib import Path

import numpy as np
import yaml

from robot.config import load_config
from robot.errors import RobotAssistantError

CORPUS = Path(__file__).resolve().parents[1] / "tests" / "data" / "language" / "tune" / "expressions.yaml"


def inputs(n: int, seed: int, vocabulary: list[str]) -> list[str]:
    """``n`` seeded fuzz inputs of six kinds."""
    rng = random.Random(seed)
    commands = [e["say"] for e in yaml.safe_load(CORPUS.read_text(encoding="utf-8"))]
    out = []
    for k in range(n):
        kind = k % 6
        if kind == 0:
            out.append("".join(chr(rng.randrange(32, 0x2FFF)) for _ in range(rng.randrange(0, 80))))
        elif kind == 1:
            out.append(bytes(rng.randrange(256) for _ in range(rng.randrange(0, 80))).decode("utf-8", "replace"))
        elif kind == 2:
            out.append(" ".join(rng.choice(vocabulary) for _ in range(rng.randrange(1, 25))))
        elif kind == 3:
            out.append(rng.choice("!?.,;:'\"-") * rng.randrange(1, 3000))
        elif kind == 4:
            words = rng.choice(commands).split()
            if rng.random() < 0.5:
                words = words[: rng.randrange(0, len(words) + 1)]
            else:
                a, b = rng.randrange(len(words)), rng.randrange(len(words))
                words[a], words[b] = words[b], words[a]
            out.append(" ".join(words))
        else:
            out.append("pick up the block " + "to the left of the block " * rng.randrange(1, 12))
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m bench.fuzz_language", description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=10000, help="how many inputs")
    ap.add_argument("--seed", type=int, default=0, help="seed of the input generator")
    args = ap.parse_args(argv)
    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests" / "assistant" / "language"))
    from test_language_fuzz import _answer  # the fuzz test's parse-and-ground step and percept

    from assistant.language.lexicon import load_lexicon
    from assistant.language.parser import MAX_CHARS

    config = load_config()
    lexicon = load_lexicon(config)
    vocab = sorted(lexicon.vocabulary()) + [",", "?", "!"]
    _answer("pick up the red block", config, lexicon)          # load spaCy and wordfreq outside the timing
    times, crashes = [], []
    for text in inputs(args.n, args.seed, vocab):
        t0 = time.perf_counter()
        try:
            _answer(text, config, lexicon)
        except RobotAssistantError:
            pass
        except Exception:                                       # noqa: BLE001 - an escaped crash is the finding
            crashes.append((text, traceback.format_exc(limit=3)))
        if len(text) <= MAX_CHARS:
            times.append((time.perf_counter() - t0) * 1e3)
    t = np.array(times)
    print(f"inputs {args.n} (seed {args.seed}); escaped exceptions {len(crashes)}; "
          f"parse+ground ms within the {MAX_CHARS}-character limit: median {np.median(t):.1f}, "
          f"p99 {np.percentile(t, 99):.1f}, max {t.max():.1f}")
    for text, tb in crashes[:20]:
        print(repr(text[:200]), tb, sep="\n")
    return 1 if crashes else 0


if __name__ == "__main__":
    sys.exit(main())
