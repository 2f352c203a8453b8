"""How each cost grows with the work (docs/SCALING.md): measured, written to JSON, plotted.

    python -m bench.scaling [--only perception,images,grounding,dialog,engine,throughput] [--out docs/scaling]

* ``perception``: per-frame perception (fast mode, segmentation + attributes) against the number
  of objects (2-20; bench.dataset's generated scenes), one frame at a time in this process;
* ``images``: the same at 320x240, 640x480 and 1280x960 (intrinsics scaled with the image);
* ``grounding``: ``ground_chain`` end to end (tables + solve) against M (2-200) and N (1-6) for
  both solvers, as assistant/grounding/timing.py measures it (median over seeded synthetic scenes);
* ``dialog``: the wall time of one typed dialog turn ("Pick up the leftmost object.") against
  the number of objects, through a real Session (perceive, ground, pick in pybullet);
* ``engine``: the engine's cost per job (no-op jobs) in this process and on a local cluster;
* ``throughput``: benchmark instructions per second with 1 and 2 local workers and on a 2-worker
  cluster started here with ``dask scheduler`` / ``dask worker``, on a sample of ``--scale L``.

Each section merges its rows into ``scaling.json`` under ``--out``; ``--plots`` redraws the PNGs.
"""
from __future__ import annotations

import argparse
import dataclasses
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np

from robot.config import REPO_ROOT, Config, load_config
from robot.jobs import EngineOptions, WorkerSetup, run_jobs

OBJECT_COUNTS = (2, 4, 6, 8, 10, 12, 14, 16, 18, 20)
IMAGE_SIZES = ((320, 240), (640, 480), (1280, 960))
GROUND_M = (2, 5, 10, 20, 50, 100, 200)
GROUND_N = (1, 2, 3, 4, 5, 6)
EXHAUSTIVE_BUDGET = 2e7          # M^N the exhaustive solver is timed up to (assistant/grounding/solver.py EXHAUSTIVE_LIMIT)
DIALOG_COUNTS = (2, 6, 10, 14, 20)
SECTIONS = ("perception", "images", "grounding", "dialog", "engine", "throughput")


def _frames(config: Config, n: int, scenes: int, camera=None) -> list:
    """Kinect frames of ``scenes`` generated scenes of ``n`` objects (bench.dataset's layout gaps)."""
    from bench.dataset import scene_gap
    from robot.sim.kinect import Kinect
    from robot.sim.scene import build_scene
    from robot.scene_gen import random_scene
    from robot.sim.world import World

    out = []
    for k in range(scenes):
        seed = 7000 + 100 * n + k
        with World(config, seed=seed) as world:
            build_scene(world, random_scene(n, seed, min_gap=scene_gap(n)))
            out.append(Kinect(world, camera or config.camera).capture(np.random.default_rng(seed)))
    return out


def _perceive_ms(config: Config, frames: list, models) -> dict[str, float]:
    from perception.pipeline import Perceiver

    perceiver = Perceiver(config, models)
    perceiver.perceive(frames[0])                 # warm-up
    wall, cpu, objects = [], [], []
    for frame in frames:
        t0, c0 = time.perf_counter(), time.process_time()
        pc = perceiver.perceive(frame)
        wall.append((time.perf_counter() - t0) * 1e3)
        cpu.append((time.process_time() - c0) * 1e3)
        objects.append(len(pc.objects))
    return {"frames": len(frames), "median_ms": float(np.median(wall)), "cpu_median_ms": float(np.median(cpu)),
            "max_ms": float(np.max(wall)), "segments": float(np.mean(objects))}


def perception_rows(config: Config, models, scenes: int = 5) -> list[dict]:
    """Per-frame perception against the number of objects (640x480)."""
    return [{"objects": n, **_perceive_ms(config, _frames(config, n, scenes), models)} for n in OBJECT_COUNTS]


def image_rows(config: Config, models, scenes: int = 5, objects: int = 10) -> list[dict]:
    """Per-frame perception of the same scenes at three image sizes."""
    rows = []
    for w, h in IMAGE_SIZES:
        s = w / config.camera.width
        cam = dataclasses.replace(config.camera, width=w, height=h, fx=config.camera.fx * s, fy=config.camera.fy * s,
                                  cx=(w - 1) / 2, cy=(h - 1) / 2)
        cfg = dataclasses.replace(config, camera=cam)
        rows.append({"width": w, "height": h, "objects": objects,
                     **_perceive_ms(cfg, _frames(cfg, objects, scenes, cam), models)})
    return rows


def grounding_rows(config: Config, repeats: int = 5) -> list[dict]:
    """``ground_chain`` median ms per (M, N) and solver; exhaustive only up to EXHAUSTIVE_BUDGET."""
    from assistant.grounding.timing import _Words, synthetic_chain, synthetic_scene
    from assistant.grounding.ground import ground_chain

    rows = []
    for m in GROUND_M:
        for n in GROUND_N:
            rng = np.random.default_rng([0, m, n])
            cases = [(synthetic_scene(m, rng), synthetic_chain(n, rng)) for _ in range(repeats)]
            for solver in ("exhaustive", "factorized"):
                if solver == "exhaustive" and float(m) ** n > EXHAUSTIVE_BUDGET:
                    rows.append({"M": m, "N": n, "solver": solver, "median_ms": None, "assignments": float(m) ** n})
                    continue
                cfg = dataclasses.replace(config, grounding=dataclasses.replace(config.grounding, solver=solver))
                times = []
                for percept, chain in cases:
                    t0 = time.perf_counter()
                    ground_chain(chain, percept, _Words(), cfg)
                    times.append((time.perf_counter() - t0) * 1e3)
                rows.append({"M": m, "N": n, "solver": solver, "median_ms": float(np.median(times)),
                             "assignments": float(m) ** n})
    return rows


def _pick_sentence(spec) -> str:
    """A pick a 6.9 cm gripper can do, by a colour and name only one object has (or the leftmost)."""
    from collections import Counter

    counts = Counter((o.color, o.name) for o in spec.objects)
    for o in sorted(spec.objects, key=lambda o: o.id):
        if counts[(o.color, o.name)] == 1 and min(o.size[0], o.size[1]) < 0.06 and o.name != "box":
            return f"Pick up the {o.color} {o.name}."
    return "Pick up the leftmost object."


def dialog_rows(config: Config, seeds: tuple[int, ...] = (9000, 9100)) -> list[dict]:
    """Wall time of one pick turn in a real Session (perceive, parse, ground, drive and pick in
    pybullet) against the number of objects; after one warm-up session (spaCy, models)."""
    from assistant.api import Session
    from bench.dataset import scene_gap
    from robot.scene import save_scene
    from robot.scene_gen import random_scene

    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for i, (n, seed) in enumerate([(DIALOG_COUNTS[0], seeds[0])] + [(n, s) for n in DIALOG_COUNTS for s in seeds]):
            path = Path(tmp) / f"scene{n}-{seed}.yaml"
            spec = random_scene(n, seed + n, min_gap=scene_gap(n))
            save_scene(spec, path)
            text = _pick_sentence(spec)
            t0 = time.perf_counter()
            with Session(scene=str(path), config=config, tasks=str(Path(tmp) / "tasks.yaml")) as robot:
                load_s = time.perf_counter() - t0
                t1 = time.perf_counter()
                reply = robot.say(text)
                turn_s = time.perf_counter() - t1
                used = robot.usage()
            if i:                                           # the first session only warms up
                rows.append({"objects": n, "seed": seed + n, "said": text, "turn_s": turn_s, "load_s": load_s,
                             "reply": reply, "executed": reply.startswith("OK"), "sim_s": used.sim_s,
                             "perception_ms": used.perception_ms, "frames": used.frames})
    return rows


def _noop(state: None, job: int) -> int:
    return job


def _none() -> None:
    return None


def noop_row(label: str, options: EngineOptions, jobs: int) -> dict:
    """The engine's cost for ``jobs`` no-op jobs on ``options``."""
    t0 = time.perf_counter()
    run = run_jobs(_noop, list(range(jobs)), WorkerSetup(_none), options)
    return {"engine": label, "jobs": jobs, "startup_s": run.stats.startup_s, "wall_s": run.stats.wall_s,
            "per_job_ms": 1e3 * run.stats.wall_s / jobs, "total_s": time.perf_counter() - t0,
            "worker_rss_mb": run.stats.worker_rss_mb}


def engine_rows(jobs: int = 400) -> list[dict]:
    """Cost per job of the engine: no-op jobs in this process and on a 2-worker local cluster."""
    return [noop_row("in-process", EngineOptions(workers=1, progress=False), jobs),
            noop_row("local cluster, 2 workers", EngineOptions(workers=2, progress=False), jobs)]


def start_cluster(workers: int = 2) -> tuple[str, list[subprocess.Popen]]:
    """A scheduler and ``workers`` single-threaded worker processes, started on this machine as
    one would on others (``dask scheduler``, ``dask worker``); returns its address and the processes."""
    bindir = Path(sys.executable).parent
    tmp = Path(tempfile.mkdtemp())
    sfile = tmp / "scheduler.json"
    env = {**os.environ, "OMP_NUM_THREADS": "1", "DASK_LOGGING__DISTRIBUTED": "error"}
    logf = open(tmp / "cluster.log", "w")
    procs = [subprocess.Popen([str(bindir / "dask"), "scheduler", "--scheduler-file", str(sfile), "--port", "0",
                               "--no-dashboard"], env=env, stdout=logf, stderr=logf)]
    for _ in range(50):
        if sfile.exists() and sfile.stat().st_size:
            break
        time.sleep(0.2)
    address = json.loads(sfile.read_text())["address"]
    procs.append(subprocess.Popen([str(bindir / "dask"), "worker", address, "--nworkers", str(workers),
                                   "--nthreads", "1", "--memory-limit", "0", "--no-dashboard"],
                                  env=env, stdout=logf, stderr=logf))
    return address, procs


def stop_cluster(procs: list[subprocess.Popen]) -> None:
    for p in reversed(procs):
        p.terminate()
        try:
            p.wait(timeout=20)
        except subprocess.TimeoutExpired:
            p.kill()


def throughput_rows(config: Config, per_subset: int = 2, rounds: int = 2, out: Path | None = None) -> list[dict]:
    """Benchmark instructions per second on a ``--scale L`` sample (``per_subset`` scenes of each
    of the 10 subsets): 1 and 2 local workers and a 2-worker cluster started here, ``rounds``
    times in alternating order (the machine is shared: its load changes during the runs)."""
    from bench.runner import reproducible, run_bench

    rows, first = [], None
    out = out or Path(tempfile.mkdtemp())
    address, procs = start_cluster(2)
    engines = [("1 worker (in-process)", {"workers": 1}), ("2 local workers", {"workers": 2}),
               ("2-worker cluster (dask scheduler + dask worker)", {"scheduler": address})]
    try:
        for k in range(rounds):
            for label, kw in (engines if k % 2 == 0 else engines[::-1]):
                load, t0 = os.getloadavg()[0], time.perf_counter()
                r = run_bench(config, out / f"{k}-{label.split(' ')[0]}", scale="L", per_subset=per_subset,
                              progress=False, extra_timing=False, **kw)
                e, meta = r["meta"]["engine"], r["meta"]
                rows.append({"engine": label, "round": k, "load_before": load, "workers": e["workers"],
                             "scenes": meta["scenes"], "instructions": meta["instructions"],
                             "startup_s": e["startup_s"], "jobs_wall_s": e["wall_s"], "run_s": time.perf_counter() - t0,
                             "instructions_per_s": meta["instructions"] / e["wall_s"],
                             "worker_rss_mb": e["worker_rss_mb"],
                             "same_as_1_worker": first is None or reproducible(r) == first,
                             "headline": r["summary"]["accuracy"]})
                first = first if first is not None else reproducible(r)
        rows.append(noop_row("running cluster: no-op jobs", EngineOptions(scheduler=address, progress=False), 400))
    finally:
        stop_cluster(procs)
    return rows


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m bench.scaling", description=__doc__.splitlines()[0])
    ap.add_argument("--only", default=",".join(SECTIONS), help=f"sections ({', '.join(SECTIONS)})")
    ap.add_argument("--out", default=str(REPO_ROOT / "docs" / "scaling"), help="scaling.json and PNGs go here")
    ap.add_argument("--per-subset", type=int, default=2, help="throughput: --scale L scenes per subset")
    ap.add_argument("--rounds", type=int, default=2, help="throughput: runs of each engine, in alternating order")
    ap.add_argument("--plots", action="store_true", help="only redraw the plots from scaling.json")
    ap.add_argument("--as", dest="as_name", default=None, metavar="KEY",
                    help="store a single --only section under KEY (e.g. throughput_loaded: a second run kept beside the first)")
    args = ap.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    path = out / "scaling.json"
    data: dict[str, Any] = json.loads(path.read_text()) if path.exists() else {}
    if not args.plots:
        from bench.runner import machine
        from perception.attributes import AttributeModels

        config = load_config()
        models = AttributeModels.load_or_train(config)
        commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True,
                                cwd=REPO_ROOT).stdout.strip()
        steps = {"perception": lambda: perception_rows(config, models), "images": lambda: image_rows(config, models),
                 "grounding": lambda: grounding_rows(config), "dialog": lambda: dialog_rows(config),
                 "engine": lambda: engine_rows(), "throughput": lambda: throughput_rows(config, args.per_subset, args.rounds)}
        for name in [s for s in args.only.split(",") if s]:
            t0 = time.perf_counter()
            rows = steps[name]()
            data[args.as_name or name] = {"rows": rows, "commit": commit, "seconds": round(time.perf_counter() - t0, 1),
                          "date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()), "machine": machine(),
                          "load_before": os.getloadavg()[0]}
            path.write_text(json.dumps(data, indent=1))
            print(f"{name}: {len(rows)} rows in {data[args.as_name or name]['seconds']} s", flush=True)
    from bench.scaling_plots import write_plots

    for p in write_plots(data, out):
        print(f"wrote {p}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
