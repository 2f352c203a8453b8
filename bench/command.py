"""`robot-assistant bench [--quick] [--out DIR] [--workers N] [--scheduler ADDRESS] [--scale S|L]
[--subsets NAMES]`: the RBT-SCENE-sim / NL-INST-sim benchmark and its cluttered RBT-SCENE-sim-20
subset, one job per scene on the engine (robot.jobs).

Accuracy per subset and instruction type against the paper, cue frequencies, attribute accuracy,
timing tables and solver scaling, written to ``--out`` (results.json, results.md, PNG plots).

A CLI command declared from above the assistant: the ``robot_assistant.commands`` entry point
``bench = "bench.command"`` in pyproject.toml, which assistant/cli.py reads (it never imports
``bench``). Cheap to import; the benchmark itself is imported when the command runs.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from robot.config import Config

HELP = "accuracy and timing tables and plots"


def add_arguments(s: argparse.ArgumentParser) -> None:
    """The options of `robot-assistant bench`."""
    s.add_argument("--quick", action="store_true", help="a few scenes and writers only (a smoke run)")
    s.add_argument("--out", default="out/bench", metavar="DIR", help="where results.json, results.md and plots go")
    s.add_argument("--workers", type=int, default=None,
                   help="local worker processes (default: bench.workers, 0 = one per core; 1: this process)")
    s.add_argument("--scheduler", default=None, metavar="ADDRESS",
                   help="run the scenes on the running Dask cluster at ADDRESS (e.g. tcp://host:8786)")
    s.add_argument("--scale", choices=["S", "L"], default="S",
                   help="S: the 100 stored scenes (default); L: 1,000 generated scenes of 2-20 objects")
    s.add_argument("--per-subset", type=int, default=None, metavar="N",
                   help="only the first N scenes of every subset (a sample of a scale)")
    s.add_argument("--subsets", default=None, metavar="NAMES",
                   help="comma-separated sets to run: RBT-SCENE-sim (the 100 stored, or --scale L), "
                        "RBT-SCENE-sim-20 (60 cluttered scenes); default both")
    s.add_argument("--no-extra-timing", action="store_true",
                   help="skip the timing-only sections (sequential re-timing, perception modes, solvers)")


def run(args: argparse.Namespace, config: Config) -> int:
    from bench.evaluate import HEADLINE
    from bench.runner import SETS, run_bench

    out = Path(args.out)
    subsets = tuple(x.strip() for x in args.subsets.split(",") if x.strip()) if args.subsets else SETS
    results = run_bench(config, out, quick=bool(args.quick), workers=args.workers, scheduler=args.scheduler,
                        scale=args.scale, per_subset=args.per_subset, extra_timing=not args.no_extra_timing,
                        subsets=subsets)
    e = results["meta"]["engine"]
    print(f"{results['meta']['wall_s']} s ({e['workers']} worker(s), {e['engine']}); report: {out / 'results.md'}")
    if results["scenes"]:
        acc = results["summary"]["accuracy"][HEADLINE]
        t = results["summary"]["timing"]["per_frame"]
        print(f"{results['meta']['instructions']} instructions over {results['meta']['scenes']} scenes; "
              f"accuracy ({HEADLINE}) type 1/2/3: {acc['1']['all']} / {acc['2']['all']} / {acc['3']['all']} % "
              f"(paper 92.17 / 89.42 / 87.33); per frame median {t['median']} ms")
    clutter = results.get("clutter")
    if clutter:
        acc = clutter["summary"]["accuracy"][HEADLINE]
        per = ", ".join(f"{n}: {v['median']}" for n, v in clutter["per_frame_by_subset"].items())
        print(f"{clutter['name']}: {clutter['instructions']} instructions over {len(clutter['scenes'])} scenes; "
              f"accuracy ({HEADLINE}) type 1/2/3: {acc['1']['all']} / {acc['2']['all']} / {acc['3']['all']} %, "
              f"all {acc['all']} %; in-run per frame median ms by objects {per}")
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit("run through `robot-assistant bench`")
