"""The benchmark run: scenes in parallel worker processes, then the timing rows and the report.

``run_bench(config, out, quick, workers)`` evaluates every stored instruction (bench.dataset)
in the four conditions (bench.evaluate), one process per worker with its own World and models,
shows a progress bar on stderr, re-times the per-frame work one frame at a time in this process
once the workers are done (bench.timing, reported beside the in-run times), adds the
perception-mode timing (paper vs fast), the solver scaling rows and the attribute models'
held-out accuracy, and writes ``results.json``, ``results.md`` and the PNG plots to ``out``.
"""
from __future__ import annotations

import dataclasses
import json
import multiprocessing as mp
import os
import platform
import time
from dataclasses import dataclass
from datetime import datetime, timezone
from pathlib import Path
from typing import Any

from bench.dataset import Dataset, Instruction, SceneEntry, load_dataset
from bench.evaluate import SceneEvaluator, SceneResult
from bench.writers import WRITERS
from robot.config import Config

_EVALUATOR: SceneEvaluator | None = None
_DATASET: Dataset | None = None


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


class Progress:
    """A bench progress bar (tqdm on stderr; drawn only on a terminal, robot/log.py)."""

    def __init__(self, total: int, label: str, stream=None) -> None:
        from robot.log import progress_bar

        self._bar = progress_bar(total, label, stream=stream)

    def update(self, n: int = 1, note: str = "") -> None:
        self._bar.set_postfix_str(note[:30], refresh=False)
        self._bar.update(n)

    def close(self) -> None:
        self._bar.close()


def _init_worker(config: Config, root: str, models_path: str) -> None:
    global _EVALUATOR, _DATASET
    from perception.attributes import AttributeModels

    os.environ.setdefault("OMP_NUM_THREADS", "1")
    _DATASET = load_dataset(config, Path(root))
    _EVALUATOR = SceneEvaluator(config, AttributeModels.load(Path(models_path)))


def _run_scene(job: tuple[SceneEntry, list[Instruction]]) -> SceneResult:
    entry, instructions = job
    assert _EVALUATOR is not None and _DATASET is not None
    return _EVALUATOR.run(entry, _DATASET.load_spec(entry), instructions)


def evaluate_scenes(config: Config, dataset: Dataset, selection: BenchSelection, models_path: Path,
                    workers: int, progress: bool = True) -> list[SceneResult]:
    """Evaluate the selected scenes, in ``workers`` processes (1: in this process)."""
    jobs = [(e, [i for i in dataset.for_scene(e.id) if i.writer in selection.writers]) for e in selection.scenes]
    bar = Progress(len(jobs), "bench scenes") if progress else None
    results: list[SceneResult] = []
    if workers <= 1:
        _init_worker(config, str(dataset.root), str(models_path))
        for job in jobs:
            results.append(_run_scene(job))
            if bar:
                bar.update(note=job[0].id)
    else:
        ctx = mp.get_context("spawn")
        with ctx.Pool(workers, initializer=_init_worker, initargs=(config, str(dataset.root), str(models_path))) as pool:
            for res in pool.imap_unordered(_run_scene, jobs):
                results.append(res)
                if bar:
                    bar.update(note=res.id)
    if bar:
        bar.close()
    order = {e.id: i for i, e in enumerate(selection.scenes)}
    return sorted(results, key=lambda r: order[r.id])


def ensure_models(config: Config, quick: bool) -> tuple[Any, Path]:
    """Train (or load) the attribute models once, before the workers start; the workers load
    exactly this file (so code edited during a run cannot make them retrain)."""
    from perception.attributes import AttributeModels

    path = AttributeModels.cache_path(config, quick)
    models = AttributeModels.load_or_train(config, quick=quick, progress=True)
    if not path.exists():
        models.save(path)
    return models, path


def perception_timing(config: Config, dataset: Dataset, scenes: list[SceneEntry], frames_per_mode: int,
                      models: Any) -> list[dict]:
    """Perception per frame in the paper (Open3D) and fast segmentation modes, same frames."""
    from perception.pipeline import benchmark_frames
    from robot.kinect import Kinect
    from robot.scene import build_scene
    from robot.world import World
    import numpy as np

    frames = []
    for entry in scenes[:frames_per_mode]:
        with World(config, seed=entry.seed) as world:
            build_scene(world, dataset.load_spec(entry))
            frames.append(Kinect(world, config.camera).capture(np.random.default_rng(entry.seed)))
    rows = benchmark_frames(frames, modes=("paper", "fast"), config=config, models=models)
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


def run_bench(config: Config, out: Path, quick: bool = False, workers: int | None = None,
              progress: bool = True) -> dict[str, Any]:
    """The whole benchmark; returns the results dictionary also written to ``out/results.json``."""
    from bench.plots import write_plots
    from bench.report import summarise, write_markdown

    t0 = time.perf_counter()
    out.mkdir(parents=True, exist_ok=True)
    dataset = load_dataset(config)
    selection = select(dataset, config, quick)
    workers = workers if workers is not None else (config.bench.workers or os.cpu_count() or 1)
    workers = max(1, min(workers, len(selection.scenes)))
    models, models_path = ensure_models(config, quick)
    models_s = time.perf_counter() - t0
    scenes = evaluate_scenes(config, dataset, selection, models_path, workers, progress)
    eval_s = time.perf_counter() - t0 - models_s
    extra_t0 = time.perf_counter()
    sequential = _guard(lambda: sequential_pass(config, dataset, selection, models, quick))
    perception_rows = _guard(lambda: perception_timing(config, dataset, selection.scenes[-3:] if quick else
                                                       [e for e in selection.scenes if e.subset == 10][:10],
                                                       2 if quick else 10, models))
    solver_rows = _guard(lambda: solver_timing(config, quick))
    results: dict[str, Any] = {
        "schema": 1,                     # results.json format version (assistant/commands/output.py SCHEMA)
        "meta": {"date": datetime.now(timezone.utc).strftime("%Y-%m-%d %H:%M UTC"), "machine": machine(),
                 "quick": quick, "workers": workers, "scenes": len(scenes),
                 "instructions": sum(len(s.instructions) for s in scenes), "writers": selection.writers,
                 "models_s": round(models_s, 1), "evaluation_s": round(eval_s, 1), "extra_timing_s": None, "wall_s": None,
                 "segmentation_mode": config.perception.segmentation.mode, "solver": config.grounding.solver},
        "scenes": [_plain(s) for s in scenes],
        "attributes": _guard(lambda: attribute_accuracy(models)),
        "perception_modes": perception_rows,
        "timing_sequential": sequential,
        "solvers": solver_rows,
    }
    results["meta"]["extra_timing_s"] = round(time.perf_counter() - extra_t0, 1)
    results["summary"] = summarise(results)
    results["meta"]["wall_s"] = round(time.perf_counter() - t0, 1)
    (out / "results.json").write_text(json.dumps(results, indent=1))
    write_plots(results, out)
    write_markdown(results, out / "results.md")
    return results


def _guard(fn):
    """Run an optional timing/accuracy section; a failure there is reported, not fatal."""
    try:
        return fn()
    except Exception as exc:  # noqa: BLE001
        return {"error": f"{type(exc).__name__}: {exc}"}
