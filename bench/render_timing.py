"""`python -m bench.render_timing`: the simulated Kinect's capture time on the benchmark's scenes,
a baseline and a candidate camera setting timed in the same run, with their ratio.

Why a harness of its own: the capture bounds how fast a dialog turn and every evaluation run go,
and its time depends on the machine's load, so two settings are only comparable when they are
timed side by side. It builds the first ``--scenes`` 10-object scenes of RBT-SCENE-sim (the
scenes bench/evaluate.py perceives), captures each scene once with each setting (alternating
which goes first, same world, same noise seed) and reports the median and p90 ms of
``Kinect.capture`` per setting, the candidate/baseline ratio of the medians, and how far the
candidate's frames are from the baseline's: the attribute classifiers are trained on rendered
views, so a faster renderer that changes pixels has to prove itself on the benchmark too.

A setting is the config's camera section with ``KEY=VALUE`` overrides (validated as config.yaml
is): ``--baseline render=full --candidate render=fast`` (the defaults). ``--stages`` adds where a
capture's time goes: TinyRenderer passes of parts of the scene and the NumPy steps after them.
"""
from __future__ import annotations

import argparse
import dataclasses
import sys
import time
from dataclasses import dataclass, field
from typing import Any, Callable

import numpy as np
import pybullet as p
import yaml

from bench.errors import BenchError
from robot.config import Config, load_config

DEFAULT_BASELINE = ("render=full",)          # one TinyRenderer pass with its shadow map (before)
DEFAULT_CANDIDATE = ("render=fast",)         # the memoised floor, no shadow-map pass (config default)


@dataclass
class SettingTimes:
    """Per-frame wall ms of one camera setting: the whole capture and its render call."""

    label: str
    capture_ms: list[float] = field(default_factory=list)
    render_ms: list[float] = field(default_factory=list)

    def summary(self) -> dict[str, float]:
        c, r = np.asarray(self.capture_ms), np.asarray(self.render_ms)
        return {"median": float(np.median(c)), "p90": float(np.percentile(c, 90)),
                "render_median": float(np.median(r)), "n": len(c)}


@dataclass
class FrameDiff:
    """How one candidate frame differs from the baseline frame of the same scene (pixel fractions)."""

    rgb: float
    rgb_max: int                     # largest colour-channel difference
    segmentation: float
    depth: float


def parse_overrides(items: tuple[str, ...] | list[str]) -> dict[str, Any]:
    """``KEY=VALUE`` strings (VALUE read as YAML) to a camera-section override mapping."""
    out: dict[str, Any] = {}
    for item in items:
        key, sep, value = item.partition("=")
        if not sep or not key.strip():
            raise BenchError(f"camera override '{item}': write KEY=VALUE (e.g. shadows=false)")
        out[key.strip()] = yaml.safe_load(value)
    return out


def setting_config(config_path: str | None, overrides: dict[str, Any]) -> Config:
    """The config with the camera overrides applied and validated."""
    return load_config(config_path, overrides={"camera": overrides} if overrides else None)


def compare_frames(a: Any, b: Any) -> FrameDiff:
    """Pixel fractions where frame ``b`` differs from frame ``a`` in colour, segmentation, depth."""
    d = np.abs(a.rgb.astype(np.int16) - b.rgb.astype(np.int16)).max(axis=-1)
    return FrameDiff(float((d > 0).mean()), int(d.max()),
                     float((a.segmentation != b.segmentation).mean()), float((a.depth != b.depth).mean()))


def time_settings(configs: dict[str, Config], n_scenes: int,
                  subset: int = 10) -> tuple[list[SettingTimes], list[FrameDiff]]:
    """Capture each of the first ``n_scenes`` scenes of ``subset`` objects once per setting."""
    from bench.dataset import load_dataset
    from robot.sim.kinect import Kinect
    from robot.sim.scene import build_scene
    from robot.sim.world import World

    first = next(iter(configs.values()))
    dataset = load_dataset(first)
    scenes = [e for e in dataset.scenes if e.subset == subset][:n_scenes]
    if not scenes:
        raise BenchError(f"no {subset}-object scenes in {dataset.root}")
    times = {label: SettingTimes(label) for label in configs}
    diffs: list[FrameDiff] = []
    labels = list(configs)
    for i, entry in enumerate(scenes):
        frames = {}
        with World(first, seed=entry.seed) as world:
            build_scene(world, dataset.load_spec(entry))
            for label in (labels if i % 2 == 0 else labels[::-1]):
                cam = Kinect(world, configs[label].camera)
                t0 = time.perf_counter()
                frames[label] = cam.capture(np.random.default_rng(entry.seed))
                times[label].capture_ms.append((time.perf_counter() - t0) * 1e3)
                times[label].render_ms.append(float(frames[label].render_ms))
        diffs.append(compare_frames(frames[labels[0]], frames[labels[-1]]))
    return [times[label] for label in labels], diffs


def _ms(fn: Callable[[], Any]) -> tuple[Any, float]:
    t0 = time.perf_counter()
    out = fn()
    return out, (time.perf_counter() - t0) * 1e3


def stage_times(config: Config, n_scenes: int, subset: int = 10) -> dict[str, list[float]]:
    """Where a capture's time goes, per scene: TinyRenderer passes of parts of the scene and the
    NumPy steps after them (``--stages``); one measurement of each per scene."""
    from bench.dataset import load_dataset
    from perception.training import sample_camera
    from robot.sim import background as bg
    from robot.sim.kinect import Kinect, apply_kinect_noise, depth_buffer_to_metres
    from robot.sim.scene import build_scene
    from robot.sim.world import PARKED, World

    dataset = load_dataset(config)
    out: dict[str, list[float]] = {}

    def add(name: str, ms: float) -> None:
        out.setdefault(name, []).append(ms)

    def moved(world: Any, bodies: dict[int, tuple], fn: Callable[[], Any]) -> tuple[Any, float]:
        """Time ``fn`` with ``bodies`` (uid -> position) moved there, then put them back."""
        c = world.client
        home = {u: p.getBasePositionAndOrientation(u, physicsClientId=c)[0] for u in bodies}
        for u, xyz in bodies.items():
            p.resetBasePositionAndOrientation(u, list(xyz), [0, 0, 0, 1], physicsClientId=c)
        try:
            return _ms(fn)
        finally:
            for u, xyz in home.items():
                p.resetBasePositionAndOrientation(u, list(xyz), [0, 0, 0, 1], physicsClientId=c)

    for entry in [e for e in dataset.scenes if e.subset == subset][:n_scenes]:
        with World(config, seed=entry.seed) as world:
            build_scene(world, dataset.load_spec(entry))
            kin, c, cam = Kinect(world, config.camera), world.client, config.camera
            v, floor, square = kin._pass, world.floor_visual, world.shadow_floor
            add("one pass of everything (render: full)", _ms(lambda: bg.render_pass(c, v))[1])
            add("one pass of everything without the shadow map",
                _ms(lambda: bg.render_pass(c, dataclasses.replace(v, shadows=False)))[1])
            client, ms = _ms(lambda: p.connect(p.DIRECT))
            add("a private pybullet client: connect", ms)
            add("an empty frame (nothing to draw: the fixed cost of a getCameraImage)",
                _ms(lambda: bg.render_pass(client, v))[1])
            p.disconnect(client)
            spec = bg.floor_spec(c, floor)
            add("the floor alone in a private client (a memo miss)",
                _ms(lambda: bg.floor_background.__wrapped__(v, spec))[1])
            back = bg.floor_background(v, spec)
            add("all but the floor, no floor in the shadow map",
                moved(world, {floor: PARKED}, lambda: bg.render_pass(c, v))[1])
            front, ms = moved(world, {floor: PARKED, square: (0, 0, 0)}, lambda: bg.render_pass(c, v))
            add("all but the floor, the square under the workspace in the shadow map (render: fast)", ms)
            raw, ms = _ms(lambda: bg.composite(front, back, floor))
            add("composite over the memoised floor", ms)
            depth, ms = _ms(lambda: depth_buffer_to_metres(raw.depth_buffer, cam.render_near, cam.render_far))
            add("depth buffer to metres", ms)
            noisy, ms = _ms(lambda: apply_kinect_noise(depth, cam, np.random.default_rng(entry.seed)))
            add("Kinect depth noise", ms)
            add("glass dropout", _ms(lambda: kin._glass_dropout(noisy, raw.seg, np.random.default_rng(0)))[1])
            view = sample_camera(config, np.random.default_rng(entry.seed), "train")   # a new camera: a memo miss
            for mode in ("full", "fast"):
                tk = Kinect(world, dataclasses.replace(view, render=mode))
                add(f"a training view's capture (new camera and light), render: {mode}",
                    _ms(lambda: tk.capture(np.random.default_rng(1)))[1])
    return out


def stages_report(stages: dict[str, list[float]]) -> str:
    """The ``--stages`` table (markdown): median and p90 ms of each stage over the scenes."""
    lines = ["| stage | median ms | p90 ms | scenes |", "| --- | ---: | ---: | ---: |"]
    for name, ms in stages.items():
        lines.append(f"| {name} | {np.median(ms):.1f} | {np.percentile(ms, 90):.1f} | {len(ms)} |")
    return "\n".join(lines)


def report(times: list[SettingTimes], diffs: list[FrameDiff], settings: dict[str, dict]) -> str:
    """The run's table (markdown) and the ratio line."""
    base, cand = (t.summary() for t in times)
    lines = ["| setting | camera overrides | capture median ms | capture p90 ms | render call median ms | frames |",
             "| --- | --- | ---: | ---: | ---: | ---: |"]
    for t, s in zip(times, (base, cand)):
        over = ", ".join(f"{k}={v}" for k, v in settings[t.label].items()) or "(config as is)"
        lines.append(f"| {t.label} | {over} | {s['median']:.1f} | {s['p90']:.1f} | {s['render_median']:.1f} "
                     f"| {s['n']} |")
    lines.append("")
    lines.append(f"candidate / baseline capture median: {cand['median'] / base['median']:.3f} "
                 f"(p90 {cand['p90'] / base['p90']:.3f})")
    lines.append(f"first candidate capture (nothing memoised yet in this process): {times[1].capture_ms[0]:.1f} ms")
    lines.append(f"pybullet returns NumPy arrays (isNumpyEnabled): {bool(p.isNumpyEnabled())}")
    lines.append(f"candidate frames vs baseline: colour differs on {100 * np.mean([d.rgb for d in diffs]):.3f} % "
                 f"of pixels (largest channel step {max(d.rgb_max for d in diffs)}), segmentation on "
                 f"{100 * np.mean([d.segmentation for d in diffs]):.3f} %, depth on "
                 f"{100 * np.mean([d.depth for d in diffs]):.3f} %")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m bench.render_timing", description=__doc__.splitlines()[0])
    ap.add_argument("--scenes", type=int, default=20, help="10-object benchmark scenes to capture (default 20)")
    ap.add_argument("--baseline", nargs="*", default=list(DEFAULT_BASELINE), metavar="KEY=VALUE",
                    help=f"camera overrides of the baseline (default: {' '.join(DEFAULT_BASELINE)})")
    ap.add_argument("--candidate", nargs="*", default=list(DEFAULT_CANDIDATE), metavar="KEY=VALUE",
                    help=f"camera overrides of the candidate (default: {' '.join(DEFAULT_CANDIDATE)})")
    ap.add_argument("--stages", action="store_true",
                    help="also time the parts of a capture (passes of parts of the scene, the NumPy steps)")
    ap.add_argument("--config", default=None)
    args = ap.parse_args(argv)
    if args.scenes < 1:
        raise SystemExit("--scenes must be at least 1")
    settings = {"baseline": parse_overrides(args.baseline), "candidate": parse_overrides(args.candidate)}
    configs = {label: setting_config(args.config, over) for label, over in settings.items()}
    times, diffs = time_settings(configs, args.scenes)
    print(report(times, diffs, settings))
    if args.stages:
        print()
        print(stages_report(stage_times(setting_config(args.config, {}), args.scenes)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
