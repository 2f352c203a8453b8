"""Rendered training and held-out data for the attribute classifiers (paper §4.3, §5.2).

Every frame puts several catalogue objects (random name, shape, colour, material, size, yaw,
position) on the floor, renders them with the simulated Kinect (noise on) under a random
light, segments them with the SAME pipeline the robot uses and computes their features; a
segment's labels come from the object spec covering most of its pixels (the simulator's mask
is used for labelling only). Train and test differ like the paper's 30°/60° train, 45° test:

* viewpoint: training cameras are mounted 1.10-1.22 m or 1.38-1.50 m high, the held-out test
  camera at 1.30 m (the robot's own mount), each with jittered aim;
* instances: fresh sizes, yaws and positions, and a fixed fifth of the (name, colour)
  combinations is never rendered for training at all (unseen combinations).
"""
from __future__ import annotations

import dataclasses
import os
import zlib
from dataclasses import dataclass
from typing import Callable

import numpy as np

from perception.features import frame_features
from perception.objects import build_objects
from perception.records import ATTRIBUTE_KINDS
from perception.segmentation import segment
from robot.config import Config
from robot.jobs import EngineOptions, WorkerSetup, run_jobs
from robot.log import ProgressBar  # noqa: F401  (re-exported: a tqdm bar, drawn only on a terminal)

OBJECTS_PER_FRAME = 12
AREA_X = (-0.45, 0.45)         # m, training objects cover the workspace and its surroundings
AREA_Y = (0.42, 1.00)
MIN_GAP = 0.07                 # m between footprint circles
TRAIN_HEIGHTS = ((1.10, 1.22), (1.38, 1.50))
TEST_HEIGHT = 1.30
ATYPICAL_COLOR = 0.25          # chance of any catalogue colour instead of the name's typical ones
ATYPICAL_MATERIAL = 0.15
MIN_PURITY = 0.7               # segment pixels that must belong to its object to be labelled
STACK_CHANCE = 0.45            # a flat-topped block gets another block on top (seen from the side below)
FILL_CHANCE = 0.4              # an open container gets a block inside (partly hidden by its walls)
CONTAINER_FLOOR = 0.01         # m, height a block inside a container stands at


@dataclass(frozen=True)
class ObjectSpec:
    """One rendered training object: its labels and placement."""

    name: str
    shape: str
    color: str
    material: str
    size: tuple[float, float, float]
    x: float
    y: float
    yaw: float
    z: float = 0.0                 # bottom height: 0 on the floor, > 0 stacked or inside a container

    def label(self, kind: str) -> str:
        return getattr(self, kind)


@dataclass
class LabelledSet:
    """Feature rows with their labels per kind."""

    X: np.ndarray                          # (N, F)
    labels: dict[str, np.ndarray]          # kind -> (N,) str
    frames: int
    missed: int                            # rendered objects without a clean segment

    @classmethod
    def concat(cls, parts: list["LabelledSet"]) -> "LabelledSet":
        return cls(np.vstack([p.X for p in parts]),
                   {k: np.concatenate([p.labels[k] for p in parts]) for k in ATTRIBUTE_KINDS},
                   sum(p.frames for p in parts), sum(p.missed for p in parts))


def held_out_combos() -> set[tuple[str, str]]:
    """(name, colour) pairs reserved for the test set: for every name with at least three
    typical colours, one non-default one (by checksum), so each name and colour stays learnable."""
    from robot.catalogue import NAMES

    held = set()
    for n, entry in NAMES.items():
        cols = [c for c in entry.typical_colors[1:] if c != "transparent"]   # keep the default look
        if len(cols) >= 2:
            held.add((n, cols[zlib.crc32(n.encode()) % len(cols)]))
    return held


def sample_specs(rng: np.random.Generator, split: str, n: int = OBJECTS_PER_FRAME) -> list[ObjectSpec]:
    """Up to ``n`` random objects placed by rejection over the camera's view of the floor,
    footprints at least ``MIN_GAP`` apart (farther than the cluster tolerance)."""
    from robot.catalogue import NAMES, random_size
    from robot.materials import COLORS, MATERIALS

    held = held_out_combos()
    names = list(NAMES)
    placed: list[tuple[float, float, float]] = []        # x, y, radius
    specs = []
    for _ in range(n):
        for _ in range(50):
            name = names[int(rng.integers(len(names)))]
            entry = NAMES[name]
            shape = list(entry.shapes)[int(rng.integers(len(entry.shapes)))]
            colors = list(COLORS) if rng.random() < ATYPICAL_COLOR else list(entry.typical_colors)
            color = colors[int(rng.integers(len(colors)))]
            if ((name, color) in held) == (split == "test") or (split == "test" and rng.random() < 0.5):
                break
        mats = list(MATERIALS) if rng.random() < ATYPICAL_MATERIAL else list(entry.typical_materials)
        material = mats[int(rng.integers(len(mats)))]
        size = random_size(name, shape, rng)
        radius = 0.5 * float(np.hypot(size[0], size[1]))
        for _ in range(30):
            x, y = float(rng.uniform(*AREA_X)), float(rng.uniform(*AREA_Y))
            if all(np.hypot(x - px, y - py) >= radius + pr + MIN_GAP for px, py, pr in placed):
                placed.append((x, y, radius))
                specs.append(ObjectSpec(name, shape, color, material, tuple(size), x, y,
                                        float(rng.uniform(0, 2 * np.pi))))
                specs.extend(_resting_on(specs[-1], rng, held if split != "test" else set()))
                break
    return specs


def _resting_on(base: ObjectSpec, rng: np.random.Generator, held: set[tuple[str, str]]) -> list[ObjectSpec]:
    """Sometimes a block on top of a block, or inside an open container: the views the robot
    sees after stacking or putting away, which free-standing objects never show. ``held``:
    (name, colour) combinations training must not render."""
    from robot.catalogue import NAMES, random_size
    from robot.materials import COLORS

    container = NAMES[base.name].container
    if base.name == "block" and base.shape != "triangular" and rng.random() < STACK_CHANCE:   # nothing rests on a ridge
        z = base.size[2]
    elif container and min(base.size[:2]) >= 0.11 and rng.random() < FILL_CHANCE:
        z = CONTAINER_FLOOR
    else:
        return []
    entry = NAMES["block"]
    shape = list(entry.shapes)[int(rng.integers(len(entry.shapes)))]
    colors = [c for c in COLORS if c != base.color and ("block", c) not in held]   # same colour: one segment
    color = colors[int(rng.integers(len(colors)))]
    material = list(entry.typical_materials)[int(rng.integers(len(entry.typical_materials)))]
    size = random_size("block", shape, rng)
    if container:
        size = tuple(min(v, 0.45 * min(base.size[:2])) if i < 2 else v for i, v in enumerate(size))
    return [ObjectSpec("block", shape, color, material, tuple(size), base.x, base.y,
                       float(rng.uniform(0, 2 * np.pi)), z)]


def sample_camera(config: Config, rng: np.random.Generator, split: str):
    """A camera config for one frame: mount height by split, jittered aim and light."""
    cam = config.camera
    if split == "test":
        height = TEST_HEIGHT
    else:
        lo, hi = TRAIN_HEIGHTS[int(rng.integers(len(TRAIN_HEIGHTS)))]
        height = float(rng.uniform(lo, hi))
    mount = [float(rng.uniform(-0.04, 0.04)), float(cam.mount_xyz[1] + rng.uniform(-0.04, 0.04)), height]
    look = [float(rng.uniform(-0.03, 0.03)), float(cam.look_at[1] + rng.uniform(-0.03, 0.03)), 0.0]
    light = [float(rng.uniform(-0.8, 0.8)), float(rng.uniform(-0.8, 0.4)), float(rng.uniform(0.7, 1.3))]
    return dataclasses.replace(cam, mount_xyz=mount, look_at=look, light_direction=light)


def label_frame(frame, uids: dict, config: Config, rng: np.random.Generator) -> tuple[list[np.ndarray], list[ObjectSpec], int]:
    """Segment a rendered frame and pair each clean segment's features with its object."""
    seg_cfg = config.perception.segmentation
    res = segment(frame, seg_cfg, rng, mode="fast")
    _, views, _ = build_objects(without_truth(frame), res, seg_cfg.voxel_size)
    mask = frame.segmentation.reshape(-1)
    seen: dict[int, list] = {}
    for v in views:
        u, c = np.unique(mask[v.pixels], return_counts=True)
        k = int(np.argmax(c))
        if int(u[k]) in uids and c[k] >= MIN_PURITY * len(v.pixels):
            seen.setdefault(int(u[k]), []).append(v)
    clean = [(uid, vs[0]) for uid, vs in seen.items() if len(vs) == 1]   # split in two: not clean
    X = frame_features([v for _, v in clean], frame.depth.shape, seg_cfg.voxel_size)
    rows = list(X)
    specs = [uids[uid] for uid, _ in clean]
    return rows, specs, len(uids) - len(specs)


def without_truth(frame):
    """The frame without simulator truth (features never see it)."""
    return dataclasses.replace(frame, segmentation=None, body_ids={})


@dataclass(frozen=True)
class ViewJob:
    """One training or held-out view: its split and the seed parts of its random stream."""

    split: str
    seed: int
    index: int


def render_view(renderer, job: ViewJob) -> tuple[list[np.ndarray], list[ObjectSpec], int]:
    """Sample, render and label one view (its own random stream: the same whatever worker runs
    it); ``renderer``: robot.sim.render.FrameRenderer (one per worker)."""
    rng = np.random.default_rng([job.seed, zlib.crc32(job.split.encode()), job.index])
    specs = sample_specs(rng, job.split)
    frame, uids = renderer.render(specs, sample_camera(renderer.config, rng, job.split), rng)
    return label_frame(frame, uids, renderer.config, rng)


def generate(config: Config, frames: int, split: str, seed: int | None = None, workers: int | None = None,
             progress: Callable[[int, int], None] | None = None, engine: EngineOptions | None = None) -> LabelledSet:
    """Render and label ``frames`` frames of ``split`` ("train" or "test"); deterministic per seed
    whatever the number of worker processes."""
    return generate_splits(config, [(frames, split)], seed, workers, progress, engine)[0]


def generate_splits(config: Config, requests: list[tuple[int, str]], seed: int | None = None,
                    workers: int | None = None, progress: Callable[[int, int], None] | None = None,
                    engine: EngineOptions | None = None) -> list[LabelledSet]:
    """``generate`` for several (frames, split) requests as one run of jobs (robot.jobs: one
    renderer per worker, no idle core between the splits); one LabelledSet per request.
    ``engine`` says where the views are rendered (default: ``workers`` local processes, one per core)."""
    seed = config.seed if seed is None else seed
    jobs = [ViewJob(split, seed, i) for frames, split in requests for i in range(frames)]
    if engine is None:
        engine = EngineOptions(workers=max(1, min(workers or os.cpu_count() or 1, max(len(jobs), 1))))
    engine = dataclasses.replace(engine, progress=False)          # ``progress`` draws, if given
    from robot.sim.render import FrameRenderer     # the simulator renders the labelled views

    results = run_jobs(render_view, jobs, WorkerSetup(FrameRenderer, (config,)), engine, progress).results
    out, start = [], 0
    for n, _ in requests:
        part = results[start:start + n]
        start += n
        rows = [x for r in part for x in r[0]]
        specs = [s for r in part for s in r[1]]
        X = np.array(rows) if rows else np.zeros((0, 0))
        labels = {k: np.array([s.label(k) for s in specs]) for k in ATTRIBUTE_KINDS}
        out.append(LabelledSet(X, labels, n, sum(r[2] for r in part)))
    return out
