"""`robot-assistant bench [--quick] [--out DIR] [--workers N] [--scheduler ADDRESS] [--scale S|L]`: the
RBT-SCENE-sim / NL-INST-sim benchmark, one job per scene on the engine (robot.jobs).

Accuracy per subset and instruction type against the paper, cue frequencies, attribute accuracy,
timing tables and solver scaling, written to ``--out`` (results.json, results.md, PNG plots).
"""
from __future__ import annotations

import sys
from pathlib import Path

from robot.config import Config


def run(args, config: Config) -> int:
    from bench.evaluate import HEADLINE
    from bench.runner import run_bench

    out = Path(args.out)
    results = run_bench(config, out, quick=bool(args.quick), workers=args.workers, scheduler=args.scheduler,
                        scale=args.scale, per_subset=args.per_subset, extra_timing=not args.no_extra_timing)
    acc = results["summary"]["accuracy"][HEADLINE]
    t = results["summary"]["timing"]["per_frame"]
    e = results["meta"]["engine"]
    print(f"{results['meta']['instructions']} instructions over {results['meta']['scenes']} scenes in "
          f"{results['meta']['wall_s']} s ({e['workers']} worker(s), {e['engine']}); accuracy ({HEADLINE}) type 1/2/3: "
          f"{acc['1']['all']} / {acc['2']['all']} / {acc['3']['all']} % (paper 92.17 / 89.42 / 87.33); "
          f"per frame median {t['median']} ms; report: {out / 'results.md'}")
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit("run through `robot-assistant bench`")
