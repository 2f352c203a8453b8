"""Evaluate one benchmark scene: build it, see it once, ground its instructions in every condition.

A condition is (perception, relations): perception ``full`` (Kinect frame -> Perceiver) or
``oracle`` (simulator truth, isolates language + grounding), relations ``paper`` (Alg. 1, 2) or
``improved``. The scene is rendered and perceived once; each instruction is parsed once and
grounded in the four conditions. Failures are classified (bench.failures).
"""
from __future__ import annotations

import dataclasses
import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from bench.dataset import Instruction, SceneEntry
from bench.failures import classify, segmentation_report
from bench.truth import margins_from_config, objects_from_states, picks_out, referents
from robot.config import Config

PERCEPTIONS = ("full", "oracle")
RELATION_MODES = ("paper", "improved")
CONDITIONS = tuple(f"{p}/{r}" for p in PERCEPTIONS for r in RELATION_MODES)
HEADLINE = "full/improved"


@dataclass
class Outcome:
    """One instruction grounded under one condition."""

    predicted: str | None
    correct: bool
    probability: float
    ambiguous: bool
    ground_ms: float
    reason: str | None = None
    failure: str | None = None          # failure class (None when correct)
    detail: str | None = None


@dataclass
class InstructionResult:
    """One instruction: its parse and its outcome in every condition."""

    id: str
    scene: str
    subset: int
    level: int
    writer: str
    text: str
    target: str
    cues: dict[str, int]
    annotation: str | None
    parse_ms: float
    parse_error: str | None
    truth_ok: bool                      # still unique under the settled simulator state
    outcomes: dict[str, Outcome] = field(default_factory=dict)


@dataclass
class SceneResult:
    """One scene: timings of its single frame, segmentation quality and its instructions."""

    id: str
    subset: int
    target: str
    timing_ms: dict[str, float]
    segments: int
    objects: int
    missed: list[str]
    merged: list[list[str]]
    split: list[str]
    instructions: list[InstructionResult]
    error: str | None = None            # the scene could not be built or seen (all its instructions fail)


class SceneEvaluator:
    """Per-process state: config, lexicon, the attribute models (loaded once per worker)."""

    def __init__(self, config: Config, models: Any) -> None:
        from assistant.language.lexicon import load_lexicon
        from perception.pipeline import Perceiver

        self.config = config
        self.margins = margins_from_config(config)
        self.lexicon = load_lexicon(config)
        self.perceiver = Perceiver(config, models=models)
        self.configs = {mode: _with_relations(config, mode) for mode in RELATION_MODES}

    def run(self, entry: SceneEntry, spec: Any, instructions: list[Instruction]) -> SceneResult:
        """Evaluate the scene; a failure to build or perceive it fails its instructions, not the run."""
        try:
            return self._run(entry, spec, instructions)
        except Exception as exc:  # noqa: BLE001 - reported per scene in the results
            error = f"{type(exc).__name__}: {exc}"
            results = []
            for ins in instructions:
                res = InstructionResult(ins.id, ins.scene, ins.subset, ins.level, ins.writer, ins.text, ins.target,
                                        ins.cues(), None, 0.0, None, False)
                res.outcomes = {c: Outcome(None, False, 0.0, False, 0.0, error, "benchmark: scene error", error)
                                for c in CONDITIONS}
                results.append(res)
            zero = {"capture": 0.0, "segmentation": 0.0, "attributes": 0.0}
            return SceneResult(entry.id, entry.subset, entry.target, zero, 0, entry.subset, [], [], [], results, error)

    def _run(self, entry: SceneEntry, spec: Any, instructions: list[Instruction]) -> SceneResult:
        from perception.oracle import oracle_from_states
        from robot.sim.kinect import Kinect
        from robot.sim.scene import build_scene
        from robot.sim.truth import true_state
        from robot.sim.world import World

        with World(self.config, seed=entry.seed) as world:
            build_scene(world, spec)
            states = true_state(world)
            t0 = time.perf_counter()
            frame = Kinect(world, self.config.camera).capture(np.random.default_rng(entry.seed))
            capture_ms = (time.perf_counter() - t0) * 1e3
            full = self.perceiver.perceive(frame)
            oracle = oracle_from_states(states)
        timing = {"capture": capture_ms, "segmentation": float(full.timing_ms.get("segmentation", 0.0)),
                  "attributes": float(full.timing_ms.get("attributes", 0.0))}
        seg = segmentation_report(frame, full)
        truth = objects_from_states(states)
        target = next(o for o in truth if o.id == entry.target)
        percepts = {"full": full, "oracle": oracle}
        results = [self._instruction(ins, truth, target, percepts, seg) for ins in instructions]
        return SceneResult(entry.id, entry.subset, entry.target, timing, len(full.objects), len(truth),
                           seg.missed, seg.merged, seg.split, results)

    def _instruction(self, ins: Instruction, truth, target, percepts, seg) -> InstructionResult:
        from assistant.language.parser import parse
        from assistant.grounding.ground import ground_chain

        truth_ok = picks_out(ins.ref, target, truth, self.margins)
        t0 = time.perf_counter()
        chain, error = None, None
        try:
            command = parse(ins.text, self.lexicon)
            if command.target is None or command.target.chain is None:
                error = f"no object reference (parsed as {command.kind})"
            else:
                chain = command.target.chain
        except Exception as exc:  # noqa: BLE001 - every parser failure is a benchmark result
            word = getattr(exc, "word", None)
            error = f"unknown word '{word}'" if word else f"{type(exc).__name__}: {exc}"
        parse_ms = (time.perf_counter() - t0) * 1e3
        res = InstructionResult(ins.id, ins.scene, ins.subset, ins.level, ins.writer, ins.text, ins.target,
                                ins.cues(), chain.annotation if chain else None, parse_ms, error, truth_ok)
        refs = referents(ins.ref, truth, self.margins)
        for cond in CONDITIONS:
            perception, mode = cond.split("/")
            percept = percepts[perception]
            if chain is None:
                res.outcomes[cond] = Outcome(None, False, 0.0, False, 0.0, error)
                continue
            try:
                g = ground_chain(chain, percept, self.lexicon, self.configs[mode])
                res.outcomes[cond] = Outcome(g.target_id, g.target_id == ins.target, float(g.probability),
                                             bool(g.ambiguous), float(g.timing_ms), g.reason)
            except Exception as exc:  # noqa: BLE001
                res.outcomes[cond] = Outcome(None, False, 0.0, False, 0.0, f"{type(exc).__name__}: {exc}")
        for cond, out in res.outcomes.items():
            if not out.correct:
                perception, mode = cond.split("/")
                oracle_ok = res.outcomes[f"oracle/{mode}"].correct
                out.failure, out.detail = classify(ins, res, chain, out, percepts[perception], perception,
                                                   oracle_ok, refs, seg, self.lexicon)
        return res


def _with_relations(config: Config, mode: str) -> Config:
    rel = dataclasses.replace(config.perception.relations, mode=mode)
    return dataclasses.replace(config, perception=dataclasses.replace(config.perception, relations=rel))

