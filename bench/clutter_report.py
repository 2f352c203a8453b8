"""The RBT-SCENE-sim-20 rows of a benchmark run: its own accuracy table and its per-frame timing.

Kept apart from the RBT-SCENE-sim figures (``results["summary"]``): the cluttered scenes are
``results["clutter"]`` with their own summary (bench.report.summarise over them only), the
in-run per-frame time per object count, and the sequential per-frame pass over the 20-object
scenes (bench.timing, one frame at a time in the runner's process after the workers finished).
Its Markdown rows are ``bench.report.clutter_lines`` (report does not import this module).
"""
from __future__ import annotations

from typing import Any, Callable

import numpy as np

from bench.clutter import NAME
from bench.evaluate import HEADLINE
from bench.report import _stats, summarise

TIMED_SUBSET = 20                     # objects per scene of the sequential timing pass


def per_frame_ms(scene: dict[str, Any]) -> float:
    """One scene's in-run per-frame time: perception + mean parse + mean grounding (as bench.report)."""
    t = scene["timing_ms"]
    parse = [i["parse_ms"] for i in scene["instructions"]]
    ground = [i["outcomes"][HEADLINE]["ground_ms"] for i in scene["instructions"]]
    return t["segmentation"] + t["attributes"] + (float(np.mean(parse)) if parse else 0.0) + \
        (float(np.mean(ground)) if ground else 0.0)


def section(scenes: list[dict[str, Any]], sequential: Any) -> dict[str, Any]:
    """``results["clutter"]``: the subset's scene results, their summary and timing."""
    ok = [s for s in scenes if not s.get("error")]
    by_subset = {str(n): _stats([per_frame_ms(s) for s in ok if s["subset"] == n])
                 for n in sorted({s["subset"] for s in scenes})}
    return {"name": NAME, "scenes": scenes, "instructions": sum(len(s["instructions"]) for s in scenes),
            "summary": summarise({"scenes": scenes}), "per_frame_by_subset": by_subset,
            "timing_sequential": sequential}


def sequential(config: Any, dataset: Any, models: Any, quick: bool, writers: list[str]) -> dict[str, Any]:
    """The sequential per-frame pass over the subset's 20-object scenes (2 for --quick)."""
    from bench.timing import sequential_timing

    scenes = [e for e in dataset.scenes if e.subset == TIMED_SUBSET][:2 if quick else None]
    pick: Callable = lambda e: [i for i in dataset.for_scene(e.id) if i.writer in writers]  # noqa: E731
    out = sequential_timing(config, dataset, scenes, models, pick)
    out["subset"] = TIMED_SUBSET
    return out
