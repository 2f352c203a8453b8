"""Sequential per-frame timing pass of a benchmark run (Table 5 beside the in-run figures).

The in-run timings come from worker processes perceiving concurrently on a shared machine, so
they include waiting for a core. This pass re-times the same per-frame work in the runner's
own process after the workers have finished, one frame at a time: capture (reported, not part
of "per frame"), perception (segmentation + attributes), then parsing and grounding
(``full/improved``) of that scene's instructions. Every stage is timed in wall-clock and
process-CPU milliseconds; "per frame" = perception + mean parse + mean grounding per
instruction, the same definition as the in-run figure.
"""
from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any, Callable, Iterable

import numpy as np

from bench.dataset import Dataset, Instruction, SceneEntry
from bench.evaluate import HEADLINE, _with_relations
from robot.config import Config

STAGES = ("capture", "segmentation", "attributes", "perception", "parse", "grounding", "per_frame")


@dataclass
class Clock:
    """Wall and process-CPU milliseconds of one call."""

    wall: float
    cpu: float


def timed(fn: Callable[[], Any]) -> tuple[Any, Clock]:
    """Run ``fn`` and return its result with its wall and CPU time in ms."""
    c0, w0 = time.process_time(), time.perf_counter()
    out = fn()
    return out, Clock((time.perf_counter() - w0) * 1e3, (time.process_time() - c0) * 1e3)


def summarise_stages(frames: list[dict[str, Clock]]) -> dict[str, dict[str, float]]:
    """Per stage: median and p90 of wall ms, median CPU ms, number of frames."""
    out = {}
    for stage in STAGES:
        walls = [f[stage].wall for f in frames if stage in f]
        cpus = [f[stage].cpu for f in frames if stage in f]
        if walls:
            out[stage] = {"median": float(np.median(walls)), "p90": float(np.percentile(walls, 90)),
                          "cpu_median": float(np.median(cpus)), "n": len(walls)}
    return out


def frame_stages(perceive: Clock, seg_ms: float, att_ms: float, capture: Clock,
                 parses: list[Clock], grounds: list[Clock]) -> dict[str, Clock]:
    """One frame's stage clocks. Perception's wall split follows the Perceiver's own stage
    timings; its CPU split is proportional to them (one process_time pair per perceive call)."""
    total = max(seg_ms + att_ms, 1e-9)
    parse = Clock(float(np.mean([p.wall for p in parses])), float(np.mean([p.cpu for p in parses]))) \
        if parses else Clock(0.0, 0.0)
    ground = Clock(float(np.mean([g.wall for g in grounds])), float(np.mean([g.cpu for g in grounds]))) \
        if grounds else Clock(0.0, 0.0)
    return {"capture": capture,
            "segmentation": Clock(seg_ms, perceive.cpu * seg_ms / total),
            "attributes": Clock(att_ms, perceive.cpu * att_ms / total),
            "perception": Clock(seg_ms + att_ms, perceive.cpu),
            "parse": parse, "grounding": ground,
            "per_frame": Clock(seg_ms + att_ms + parse.wall + ground.wall, perceive.cpu + parse.cpu + ground.cpu)}


def sequential_timing(config: Config, dataset: Dataset, scenes: Iterable[SceneEntry], models: Any,
                      instructions: Callable[[SceneEntry], list[Instruction]]) -> dict[str, Any]:
    """Time the per-frame work of ``scenes`` one frame at a time in this process."""
    from assistant.grounding.ground import ground_chain
    from assistant.language.lexicon import load_lexicon
    from assistant.language.parser import parse
    from perception.pipeline import Perceiver
    from robot.sim.kinect import Kinect
    from robot.sim.scene import build_scene
    from robot.sim.world import World

    lexicon = load_lexicon(config)
    perceiver = Perceiver(config, models=models)
    relations = _with_relations(config, HEADLINE.split("/")[1])
    frames: list[dict[str, Clock]] = []
    warm = False
    for entry in scenes:
        with World(config, seed=entry.seed) as world:
            build_scene(world, dataset.load_spec(entry))
            cam = Kinect(world, config.camera)
            frame, capture = timed(lambda: cam.capture(np.random.default_rng(entry.seed)))
        texts = [i.text for i in instructions(entry)]
        if not warm:                                   # imports, tables, the spaCy model
            perceiver.perceive(frame)
            if texts:
                parse(texts[0], lexicon)
            warm = True
        percept, clock = timed(lambda: perceiver.perceive(frame))
        parses, grounds = [], []
        for text in texts:
            command, c = timed(lambda: _try_parse(parse, text, lexicon))    # failures are timed too
            parses.append(c)
            chain = command.target.chain if command is not None and command.target is not None else None
            if chain is not None:
                try:
                    grounds.append(timed(lambda: ground_chain(chain, percept, lexicon, relations))[1])
                except Exception:  # noqa: BLE001
                    pass
        frames.append(frame_stages(clock, percept.timing_ms["segmentation"], percept.timing_ms["attributes"],
                                   capture, parses, grounds))
    return {"frames": len(frames), "stages": summarise_stages(frames)}


def _try_parse(parse: Callable, text: str, lexicon: Any) -> Any:
    try:
        return parse(text, lexicon)
    except Exception:  # noqa: BLE001 - the run counts an unparsable text as a result too
        return None


def timing_scenes(scenes: list[SceneEntry], per_subset: int) -> list[SceneEntry]:
    """The first ``per_subset`` scenes of every subset (all scene sizes, like the in-run set)."""
    out: list[SceneEntry] = []
    for subset in sorted({e.subset for e in scenes}):
        out.extend([e for e in scenes if e.subset == subset][:per_subset])
    return out
