"""The perception pipeline: RGB-D frame → segments → objects with metrics and attribute labels.

``Perceiver(config).perceive(frame)`` is what the robot calls after every action.
``benchmark_frames`` times it per mode on the same frames (paper vs fast);
``python -m perception.pipeline --bench`` renders random 10-object scenes and prints the rows.
"""
from __future__ import annotations

import argparse
import dataclasses
import sys
import time
from dataclasses import dataclass

import numpy as np

from perception.attributes import AttributeModels
from perception.features import frame_features
from perception.towers import split_towers
from perception.objects import build_objects
from perception.records import Percept
from perception.segmentation import SEGMENTERS, segment
from robot.config import Config


class Perceiver:
    """Segments a frame and labels its objects. ``models=None`` loads (or first trains) the
    cached attribute models named by ``perception.attributes.default_models`` on first use;
    pass ``AttributeModels`` to share them."""

    def __init__(self, config: Config, models: AttributeModels | None = None, mode: str | None = None) -> None:
        self.config = config
        self._models = models
        self.mode = mode or config.perception.segmentation.mode
        self.rng = np.random.default_rng(config.seed)

    @property
    def models(self) -> AttributeModels:
        if self._models is None:
            quick = self.config.perception.attributes.default_models == "quick"
            self._models = AttributeModels.load_or_train(self.config, quick=quick)
        return self._models

    def perceive(self, frame, attributes: bool = True) -> Percept:
        """Objects of ``frame`` numbered left to right, with metrics, labels and timings (ms)."""
        seg_cfg = self.config.perception.segmentation
        t0 = time.perf_counter()
        result = segment(frame, seg_cfg, self.rng, mode=self.mode)
        objects, views, geo = build_objects(frame, result, seg_cfg.voxel_size)
        t1 = time.perf_counter()
        if attributes and objects:
            models = self.models
            X = frame_features(views, frame.depth.shape, seg_cfg.voxel_size)
            for obj, labels in zip(objects, models.label_dicts(X)):
                obj.labels = labels
            if self.config.perception.attributes.split_towers:
                voxel, shape = seg_cfg.voxel_size, frame.depth.shape
                objects, views = split_towers(objects, views, geo, voxel, frame,
                                              lambda vs: models.label_dicts(frame_features(vs, shape, voxel)))
        t2 = time.perf_counter()
        objects.sort(key=lambda o: (float(o.centroid[0]), float(o.centroid[1])))
        for i, o in enumerate(objects):
            o.segment = i
        timing = {"capture": float(getattr(frame, "render_ms", 0.0) or 0.0),
                  "segmentation": (t1 - t0) * 1e3, "attributes": (t2 - t1) * 1e3}
        return Percept(objects=objects, timing_ms=timing, plane=geo.plane_world)


@dataclass
class BenchRow:
    """Per-frame perception time of one mode over a set of frames (milliseconds)."""

    mode: str
    frames: int
    median_ms: float
    p90_ms: float
    segmentation_ms: float          # median of the segmentation + metrics stage
    attributes_ms: float            # median of features + classifiers
    objects: float                  # mean number of objects found
    found_exactly_once: float       # fraction of true objects matched by exactly one segment
    cpu_ms: float = float("nan")    # median process CPU time per frame (robust to a busy machine)


def benchmark_frames(frames: list, modes=("paper", "fast"), config: Config | None = None,
                     models: AttributeModels | None = None, repeats: int = 1, warmup: bool = True) -> list[BenchRow]:
    """Time cloud → objects with attributes for each mode on the same frames (same run)."""
    from robot.config import load_config

    config = config or load_config()
    models = models or AttributeModels.load_or_train(config)
    rows = []
    for mode in modes:
        perceiver = Perceiver(config, models, mode=mode)
        if warmup:
            perceiver.perceive(frames[0])               # warm-up (imports, caches)
        totals, segs, atts, counts, once, cpu = [], [], [], [], [], []
        for frame in frames:
            for _ in range(repeats):
                c0 = time.process_time()
                pc = perceiver.perceive(frame)
                cpu.append((time.process_time() - c0) * 1e3)
                segs.append(pc.timing_ms["segmentation"])
                atts.append(pc.timing_ms["attributes"])
                totals.append(segs[-1] + atts[-1])
            counts.append(len(pc.objects))
            truth = set(getattr(frame, "body_ids", {}).values())
            if truth:
                ids = [o.id for o in pc.objects]
                once.append(sum(ids.count(t) == 1 for t in truth) / len(truth))
        rows.append(BenchRow(mode, len(frames), float(np.median(totals)), float(np.percentile(totals, 90)),
                             float(np.median(segs)), float(np.median(atts)), float(np.mean(counts)),
                             float(np.mean(once)) if once else float("nan"), float(np.median(cpu))))
    return rows


def render_random_frames(config: Config, n_frames: int, n_objects: int = 10, seed: int = 0) -> list:
    """Frames of random scenes (robot.scene_gen) captured by the simulated Kinect (robot/sim/render.py)."""
    from robot.sim.render import render_random_frames as render

    return render(config, n_frames, n_objects, seed)


def format_rows(rows: list[BenchRow]) -> str:
    head = ("| mode | frames | median ms | p90 ms | segmentation ms | attributes ms | CPU ms | objects "
            "| found once |")
    lines = [head, "|" + "---|" * 9]
    for r in rows:
        lines.append(f"| {r.mode} | {r.frames} | {r.median_ms:.1f} | {r.p90_ms:.1f} | {r.segmentation_ms:.1f} | "
                     f"{r.attributes_ms:.1f} | {r.cpu_ms:.1f} | {r.objects:.1f} | {r.found_exactly_once:.3f} |")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    from robot.config import load_config

    ap = argparse.ArgumentParser(prog="python -m perception.pipeline", description=__doc__.splitlines()[0])
    ap.add_argument("--bench", action="store_true", help="time paper vs fast on random 10-object scenes")
    ap.add_argument("--frames", type=int, default=20)
    ap.add_argument("--objects", type=int, default=10)
    ap.add_argument("--modes", default=",".join(SEGMENTERS))
    ap.add_argument("--quick-models", action="store_true", help="use the quick attribute models")
    args = ap.parse_args(argv)
    if not args.bench:
        ap.print_help()
        return 0
    config = load_config()
    models = AttributeModels.load_or_train(config, quick=args.quick_models)
    frames = render_random_frames(config, args.frames, args.objects, seed=config.seed + 1000)
    rows = benchmark_frames(frames, tuple(args.modes.split(",")), config, models)
    print(format_rows(rows))
    for r in rows:
        print(dataclasses.asdict(r), file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
