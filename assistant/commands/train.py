"""`robot-assistant train [--quick]`: render, segment and learn the attribute classifiers.

Progress goes to stderr; the models are cached under ``perception.attributes.cache_dir`` (keyed
by config + catalogue + code), and the held-out accuracy table is printed.
"""
from __future__ import annotations

import time

from perception.attributes import AttributeModels, train
from robot.config import Config


def format_report(models: AttributeModels) -> str:
    lines = ["| kind | held-out accuracy | log-loss | calibration error | test objects | top confusions |",
             "|---|---|---|---|---|---|"]
    for kind, r in models.report.items():
        conf = ", ".join(f"{t}->{p} ({n})" for t, p, n in r.confusions[:3]) or "-"
        lines.append(f"| {kind} | {100 * r.accuracy:.2f} % | {r.log_loss:.3f} | {r.ece:.3f} | {r.n_test} | {conf} |")
    return "\n".join(lines)


def run(args, config: Config) -> int:
    t0 = time.perf_counter()
    path = AttributeModels.cache_path(config, args.quick)
    from robot.jobs import EngineOptions

    engine = None
    if getattr(args, "workers", None) is not None or getattr(args, "scheduler", None):
        engine = EngineOptions(workers=max(1, args.workers or 1), scheduler=args.scheduler)
    models = train(config, quick=args.quick, progress=True, engine=engine)
    models.save(path)
    print(format_report(models))
    s = models.stats
    print(f"{int(s['train_objects'])} training / {int(s['test_objects'])} held-out objects from "
          f"{int(s['train_frames'])} / {int(s['test_frames'])} rendered views; "
          f"{time.perf_counter() - t0:.0f} s; saved {path}")
    return 0
