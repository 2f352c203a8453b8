"""The benchmark run: scenes as jobs on the engine (robot.jobs), then the timing rows and the report.

``run_bench(config, out, quick, engine, scale)`` evaluates every stored instruction (bench.dataset)
in the four conditions (bench.evaluate), one job per scene on ``engine`` (local worker processes,
or a running Dask cluster; each worker gets the config and the trained models with its setup and
builds its own evaluator), re-times the per-frame work one frame at a time in this process
once the jobs are done (bench.timing, reported beside the in-run times), adds the
perception-mode timing (paper vs fast), the solver scaling rows and the attribute models'
held-out accuracy, and writes ``results.json``, ``results.md`` and the PNG plots to ``out``.
``scale="L"``: 1,000 generated scenes (100 each of 2, 4, ..., 20 objects; the first 20 of each
subset up to 10 objects are the stored scenes), generated inside the jobs from their seeds.
``subsets``: which sets run, RBT-SCENE-sim (the stored 100, or the 1,000 of ``--scale L``) and
RBT-SCENE-sim-20 (bench.clutter: 60 cluttered stored scenes, reported on their own under
``results["clutter"]``, bench.clutter_report); both by default.
"""
from __future__ import annotations

import dataclasses
import json
import os
import platform
import time
from dataclasses import dataclass
from datetime import datetime, timezone
from pathlib import Path
from typing import Any

from bench.errors import BenchError
from bench.dataset import Dataset, Instruction, SceneEntry, generate_scene, load_dataset
from bench.evaluate import SceneEvaluator, SceneResult
from bench.writers import WRITERS
from robot.config import Config
from robot.jobs import EngineOptions, RunStats, WorkerSetup, check_scheduler, run_jobs

SCALES = ("S", "L")
MAIN_SET = "RBT-SCENE-sim"
CLUTTER_SET = "RBT-SCENE-sim-20"
SETS = (MAIN_SET, CLUTTER_SET)
L_SUBSETS = tuple(range(2, 21, 2))      # objects per scene at --scale L
L_PER_SUBSET = 100                      # scenes per subset: 1,000 scenes, 36,000 instructions


@dataclass
class BenchSelection:
    """Which scenes and writers a run covers."""

    scenes: list[SceneEntry]
    writers: list[str]


def select(dataset: Dataset, config: Config, quick: bool) -> BenchSelection:
    """All scenes and writers, or for ``--quick`` the first scenes of each subset and a few writers."""
    if not quick:
        return BenchSelection(list(dataset.scenes), list(WRITERS))
    per_subset = max(1, config.bench.quick_scenes // 5)
    scenes: list[SceneEntry] = []
    for subset in sorted({e.subset for e in dataset.scenes}):
        scenes.extend([e for e in dataset.scenes if e.subset == subset][:per_subset])
    keys = list(WRITERS)
    k = max(1, min(config.bench.quick_writers, len(keys)))
    step = len(keys) // k
    return BenchSelection(scenes, [keys[i * step] for i in range(k)])


@dataclass(frozen=True)
class SceneJob:
    """One scene to evaluate: stored (``entry``, ``spec``, its instructions), or, without an entry,
    scene ``k`` of ``subset`` objects generated in the worker (bench.dataset.generate_scene)."""

    subset: int
    k: int
    writers: tuple[str, ...]
    entry: SceneEntry | None = None
    spec: Any = None
    instructions: tuple[Instruction, ...] = ()


def stored_jobs(dataset: Dataset, selection: BenchSelection) -> list[SceneJob]:
    """Jobs for the selected stored scenes; the specs travel with them (workers read no files)."""
    return [SceneJob(e.subset, 0, tuple(selection.writers), e, dataset.load_spec(e),
                     tuple(i for i in dataset.for_scene(e.id) if i.writer in selection.writers))
            for e in selection.scenes]


def generated_jobs(per_subset: int | None = None, subsets: tuple[int, ...] = L_SUBSETS) -> list[SceneJob]:
    """Jobs for the ``--scale L`` scenes (``per_subset``: the first scenes of every subset only)."""
    n = L_PER_SUBSET if per_subset is None else min(per_subset, L_PER_SUBSET)
    return [SceneJob(subset, k, tuple(WRITERS)) for subset in subsets for k in range(1, n + 1)]


def build_evaluator(config: Config, models: Any) -> SceneEvaluator:
    """A worker's state: its evaluator (lexicon, perceiver) with the shipped models."""
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    return SceneEvaluator(config, models)


def run_scene(evaluator: SceneEvaluator, job: SceneJob) -> SceneResult:
    """Evaluate one scene job (generating the scene first when it is not stored)."""
    entry, spec, instructions = job.entry, job.spec, list(job.instructions)
    if entry is None:
        entry, spec, made = generate_scene(evaluator.config, job.subset, job.k)
        instructions = [i for i in made if i.writer in job.writers]
    return evaluator.run(entry, spec, instructions)


def evaluate_scenes(config: Config, jobs: list[SceneJob], models: Any,
                    engine: EngineOptions) -> tuple[list[SceneResult], RunStats]:
    """Evaluate the scene jobs on ``engine``; results in job order, with what the run cost."""
    engine = dataclasses.replace(engine, label="bench scenes")
    run = run_jobs(run_scene, jobs, WorkerSetup(build_evaluator, (config, models)), engine,
                   cost=lambda job: job.subset)            # the most objects first (no long tail)
    return run.results, run.stats


def ensure_models(config: Config, quick: bool) -> tuple[Any, Path]:
    """Train (or load) the attribute models once, before the jobs start; the workers get exactly
    these models with their setup (so code edited during a run cannot make them retrain)."""
    from perception.attributes import AttributeModels

    path = AttributeModels.cache_path(config, quick)
    models = AttributeModels.load_or_train(config, quick=quick, progress=True)
    if not path.exists():
        models.save(path)
    return models, path


def perception_timing(config: Config, dataset: Dataset, scenes: list[SceneEntry], frames_per_mode: int,
                      models: Any) -> list[dict]:
    """Perception per frame in the paper (Open3D), fast (the paper's clustering on the image) and
    edges segmentation modes, same frames."""
    from perception.pipeline import benchmark_frames
    from robot.sim.kinect import Kinect
    from robot.sim.scene import build_scene
    from robot.sim.world import World
    import numpy as np

    frames = []
    for entry in scenes[:frames_per_mode]:
        with World(config, seed=entry.seed) as world:
            build_scene(world, dataset.load_spec(entry))
            frames.append(Kinect(world, config.camera).capture(np.random.default_rng(entry.seed)))
    rows = benchmark_frames(frames, modes=("paper", "fast", "edges"), config=config, models=models)
    return [_plain(r) for r in rows]


def sequential_pass(config: Config, dataset: Dataset, selection: BenchSelection, models: Any,
                    quick: bool) -> dict:
    """Per-frame timing re-measured one frame at a time in this process (no worker running):
    the first scenes of every subset (all of them for --quick), their selected instructions."""
    from bench.timing import sequential_timing, timing_scenes

    scenes = timing_scenes(selection.scenes, 2 if quick else 4)
    return sequential_timing(config, dataset, scenes, models,
                             lambda e: [i for i in dataset.for_scene(e.id) if i.writer in selection.writers])


def solver_timing(config: Config, quick: bool) -> list[dict]:
    """Grounding time vs M objects and N references, exhaustive (paper) vs factorized."""
    from assistant.grounding.timing import benchmark_solvers

    rows = ((10, 3), (100, 5)) if quick else ((2, 2), (10, 3), (10, 4), (20, 4), (50, 5), (100, 3), (100, 5))
    repeats = 5 if quick else 21
    rows3 = ((10, 3), (100, 5)) if quick else ((10, 3), (10, 4), (100, 3), (100, 5))
    return [_plain(r) for r in benchmark_solvers(rows=rows, repeats=repeats, config=config)
            + benchmark_solvers(rows=rows3, repeats=repeats, config=config, between=True)]


def attribute_accuracy(models: Any) -> dict[str, Any]:
    """Table 4: held-out accuracy per attribute kind, from the models' own evaluation."""
    report = getattr(models, "evaluation", None) or getattr(models, "report", None)
    if callable(report):
        report = report()
    return _plain(report) if report is not None else {}


def _plain(obj: Any) -> Any:
    """Dataclasses / numpy values -> JSON-able Python values."""
    import numpy as np

    if dataclasses.is_dataclass(obj) and not isinstance(obj, type):
        return {k: _plain(v) for k, v in dataclasses.asdict(obj).items()}
    if isinstance(obj, dict):
        return {str(k): _plain(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_plain(v) for v in obj]
    if isinstance(obj, np.generic):
        return obj.item()
    if isinstance(obj, np.ndarray):
        return obj.tolist()
    return obj


def machine() -> dict[str, Any]:
    cpu = platform.processor() or ""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return {"cpu": cpu, "cores": os.cpu_count(), "python": platform.python_version(),
            "platform": platform.platform()}


def engine_for(config: Config, workers: int | None, scheduler: str | None, jobs: int,
               progress: bool = True) -> EngineOptions:
    """``--workers`` (default ``bench.workers``, 0: one per core) local processes, at most one per
    job, or the cluster at ``--scheduler``."""
    n = workers if workers is not None else (config.bench.workers or os.cpu_count() or 1)
    n = max(1, min(n or os.cpu_count() or 1, max(jobs, 1)))
    return EngineOptions(workers=n, scheduler=scheduler, progress=progress)


def run_bench(config: Config, out: Path, quick: bool = False, workers: int | None = None,
              progress: bool = True, scheduler: str | None = None, scale: str = "S",
              per_subset: int | None = None, extra_timing: bool = True,
              subsets: tuple[str, ...] = SETS) -> dict[str, Any]:
    """The whole benchmark; returns the results dictionary also written to ``out/results.json``.
    ``per_subset``: only the first scenes of every subset; ``extra_timing=False`` skips the
    timing-only sections (sequential re-timing, perception modes, solvers); ``subsets``: the
    sets of SETS to run."""
    from bench.plots import write_plots
    from bench.report import summarise, write_markdown

    if scale not in SCALES:
        raise BenchError(f"bench --scale {scale}: unknown scale; use one of {', '.join(SCALES)}")
    if quick and scale != "S":
        raise BenchError("bench --quick runs the stored scenes only; drop --quick or --scale")
    unknown = [name for name in subsets if name not in SETS]
    if unknown or not subsets:
        raise BenchError(f"bench --subsets {','.join(subsets)}: unknown or no set; use one or more of {', '.join(SETS)}")
    t0 = time.perf_counter()
    out.mkdir(parents=True, exist_ok=True)
    main_set = MAIN_SET in subsets
    dataset = load_dataset(config)
    selection = select(dataset, config, quick)
    if not main_set:
        selection, jobs = BenchSelection([], selection.writers), []
    elif scale == "L":
        jobs = generated_jobs(per_subset)
    else:
        if per_subset is not None:
            selection = BenchSelection(timing_scenes_of(selection.scenes, per_subset), selection.writers)
        jobs = stored_jobs(dataset, selection)
    clutter_data, clutter_jobs = _clutter_jobs(config, quick, per_subset) if CLUTTER_SET in subsets else (None, [])
    engine = engine_for(config, workers, scheduler, len(jobs) + len(clutter_jobs), progress)
    check_scheduler(engine)                 # before the models are trained or loaded
    models, models_path = ensure_models(config, quick)
    models_s = time.perf_counter() - t0
    scenes, stats = evaluate_scenes(config, jobs + clutter_jobs, models, engine)
    scenes, clutter_scenes = scenes[:len(jobs)], scenes[len(jobs):]
    eval_s = time.perf_counter() - t0 - models_s
    extra_t0 = time.perf_counter()
    sequential = perception_rows = solver_rows = clutter_seq = None
    if extra_timing and clutter_data is not None:
        from bench.clutter_report import sequential as clutter_sequential

        clutter_seq = _guard(lambda: clutter_sequential(config, clutter_data, models, quick, selection.writers))
    if extra_timing and main_set:
        sequential = _guard(lambda: sequential_pass(config, dataset, selection, models, quick))
        perception_rows = _guard(lambda: perception_timing(config, dataset, selection.scenes[-3:] if quick else
                                                           [e for e in selection.scenes if e.subset == 10][:10],
                                                           2 if quick else 10, models))
        solver_rows = _guard(lambda: solver_timing(config, quick))
    results: dict[str, Any] = {
        "schema": 1,                     # results.json format version (assistant/commands/output.py SCHEMA)
        "meta": {"date": datetime.now(timezone.utc).strftime("%Y-%m-%d %H:%M UTC"), "machine": machine(),
                 "quick": quick, "scale": scale, "subsets": list(subsets), "workers": stats.workers,
                 "engine": _plain(stats),
                 "scenes": len(scenes),
                 "instructions": sum(len(s.instructions) for s in scenes), "writers": selection.writers,
                 "models_s": round(models_s, 1), "evaluation_s": round(eval_s, 1), "extra_timing_s": None, "wall_s": None,
                 "segmentation_mode": config.perception.segmentation.mode, "solver": config.grounding.solver},
        "scenes": [_plain(s) for s in scenes],
        "attributes": _guard(lambda: attribute_accuracy(models)),
        "perception_modes": perception_rows,
        "timing_sequential": sequential,
        "solvers": solver_rows,
        "clutter": _clutter_section(clutter_scenes, clutter_seq) if clutter_data is not None else None,
    }
    results["meta"]["extra_timing_s"] = round(time.perf_counter() - extra_t0, 1)
    results["summary"] = summarise(results)
    results["meta"]["wall_s"] = round(time.perf_counter() - t0, 1)
    (out / "results.json").write_text(json.dumps(results, indent=1))
    if main_set:
        write_plots(results, out)
    write_markdown(results, out / "results.md")
    return results


def _clutter_jobs(config: Config, quick: bool, per_subset: int | None) -> tuple[Dataset, list[SceneJob]]:
    """The stored RBT-SCENE-sim-20 scenes as jobs (the same --quick / --per-subset sample rules)."""
    from bench.clutter import load as load_clutter

    data = load_clutter(config)
    selection = select(data, config, quick)
    if per_subset is not None:
        selection = BenchSelection(timing_scenes_of(selection.scenes, per_subset), selection.writers)
    return data, stored_jobs(data, selection)


def _clutter_section(scenes: list[SceneResult], sequential: Any) -> dict[str, Any]:
    from bench.clutter_report import section

    return section([_plain(s) for s in scenes], sequential)


def timing_scenes_of(scenes: list[SceneEntry], per_subset: int) -> list[SceneEntry]:
    """The first ``per_subset`` scenes of every subset."""
    from bench.timing import timing_scenes

    return timing_scenes(scenes, per_subset)


def _guard(fn):
    """Run an optional timing/accuracy section; a failure there is reported, not fatal."""
    try:
        return fn()
    except Exception as exc:  # noqa: BLE001
        return {"error": f"{type(exc).__name__}: {exc}"}


TIMING_SECTIONS = ("meta", "timing_sequential", "perception_modes", "solvers")
TIMING_KEYS = ("timing_ms", "parse_ms", "ground_ms", "timing", "timing_sequential", "per_frame_by_subset")


def reproducible(results: dict[str, Any]) -> dict[str, Any]:
    """The results without what depends on the machine's speed (meta, timing sections and
    fields): what must be equal bit for bit whatever the number of workers."""
    def strip(obj: Any) -> Any:
        if isinstance(obj, dict):
            return {k: strip(v) for k, v in obj.items() if k not in TIMING_KEYS}
        if isinstance(obj, list):
            return [strip(v) for v in obj]
        return obj

    return strip({k: v for k, v in results.items() if k not in TIMING_SECTIONS})
