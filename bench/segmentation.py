"""Segmentation by gap size: is every object one segment, however close its neighbours stand?

Scenes are drawn in groups laid out on rows a table's depth apart: a row of blocks (same or
different colours) with one gap between them, a pair of catalogue objects (a banana by a block, a
mug by a can), a stack of 2-3 blocks (often the same colour), a container holding two objects, a
mug (its handle must stay part of it) by another object. Gaps run from touching to 6 cm; a third
of the scenes stand on a table. Each scene is built in pybullet, rendered by the Kinect model and
segmented from its RGB-D pixels; the simulator's segmentation mask only scores.

An object is *exact* when exactly one segment is mostly it, and that segment holds at least half
of the object's visible pixels and is at least 80 % the object's. Otherwise it is *merged* (no
segment is mostly it, or its segment is less than 80 % pure), *split* (several segments are
mostly it) or *missed* (its segment holds under half of it). Objects with fewer visible pixels than
``min_cluster_points`` are not counted (hidden by their neighbours). This scores the segmenter's
output before classification, by purity; ``bench.failures.segmentation_report`` scores a classified
Percept's masks by coverage for the benchmark's failure classes.

``python -m bench.segmentation --scenes 200`` prints the table by gap and by group kind;
``--objects`` scores what the robot ends up with (after classification, with towers cut).
"""
from __future__ import annotations

import argparse
import logging
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from robot.catalogue import NAMES
from robot.config import Config, load_config
from robot.errors import RobotAssistantError
from robot.scene import ObjectSpec, SceneSpec, validate_layout

GAPS = (0.0, 0.005, 0.01, 0.02, 0.03, 0.04, 0.05, 0.06)   # m between neighbouring footprints
KINDS = ("row_same", "row_mixed", "pair", "stack", "contents", "handle")
BLOCK_COLOURS = ("red", "green", "blue", "yellow", "white", "black", "orange", "purple")
PAIR_NAMES = ("banana", "block", "can", "cup", "apple", "orange", "jar", "bottle", "pear", "tape")
ROWS_Y = (0.56, 0.72, 0.88)
log = logging.getLogger(__name__)
TOUCH = 0.003              # "touching": 3 mm, so the settled bodies do not start interpenetrating


@dataclass
class ObjectScore:
    """One object's outcome in one scene."""

    scene: int
    object_id: str
    kind: str                 # the group kind it belongs to
    gap: float                # nominal gap to its group neighbours (m); stacks and contents: 0
    outcome: str              # exact | merged | split | missed


@dataclass
class SegmentationReport:
    """Every counted object's outcome, and the scenes that could not be built."""

    scores: list[ObjectScore] = field(default_factory=list)
    skipped_scenes: int = 0
    hidden_objects: int = 0

    def rate(self, rows: list[ObjectScore] | None = None) -> float:
        rows = self.scores if rows is None else rows
        return sum(s.outcome == "exact" for s in rows) / max(1, len(rows))


def _block(oid: str, colour: str, rng: np.random.Generator) -> ObjectSpec:
    side = round(float(rng.uniform(0.04, 0.055)), 3)
    return ObjectSpec(oid, "block", colour, None, "cuboid", (side, side, round(float(rng.uniform(0.035, 0.05)), 3)))


def _row(specs: list[ObjectSpec], y: float, gap: float, rng: np.random.Generator) -> list[ObjectSpec]:
    """Lay ``specs`` left to right at ``gap`` between footprints, centred near x = 0."""
    widths = [s.size[0] if s.size else s.resolved()[2][0] for s in specs]
    total = sum(widths) + gap * (len(specs) - 1)
    x = float(rng.uniform(-0.28 + total / 2, 0.28 - total / 2)) - total / 2 if total < 0.56 else -total / 2
    out = []
    for s, w in zip(specs, widths):
        out.append(ObjectSpec(s.id, s.name, s.color, s.material, s.shape, s.size, (round(x + w / 2, 4), y), None, 0.0))
        x += w + gap
    return out


def _group(kind: str, prefix: str, y: float, gap: float, rng: np.random.Generator) -> list[ObjectSpec]:
    pick = lambda seq: seq[int(rng.integers(len(seq)))]          # noqa: E731
    if kind in ("row_same", "row_mixed"):
        n = int(rng.integers(3, 5))
        colours = [pick(BLOCK_COLOURS)] * n if kind == "row_same" else \
            list(rng.choice(BLOCK_COLOURS, n, replace=False))
        return _row([_block(f"{prefix}{k}", str(c), rng) for k, c in enumerate(colours)], y, gap, rng)
    if kind == "pair":
        a, b = rng.choice(PAIR_NAMES, 2, replace=False)
        specs = [ObjectSpec(f"{prefix}{k}", str(nm), pick(NAMES[str(nm)].typical_colors)) for k, nm in enumerate((a, b))]
        specs = [ObjectSpec(s.id, s.name, s.color, None, None, s.resolved()[2]) for s in specs]
        return _row(specs, y, gap, rng)
    if kind == "handle":
        other = pick(("block", "can", "cup", "jar"))
        specs = [ObjectSpec(f"{prefix}0", "mug", pick(NAMES["mug"].typical_colors)),
                 ObjectSpec(f"{prefix}1", other, pick(NAMES[other].typical_colors))]
        specs = [ObjectSpec(s.id, s.name, s.color, None, None, s.resolved()[2]) for s in specs]
        return _row(specs, y, gap, rng)
    if kind == "stack":
        n = int(rng.integers(2, 4))
        colour = pick(BLOCK_COLOURS)
        colours = [colour] * n if rng.random() < 0.7 else [pick(BLOCK_COLOURS) for _ in range(n)]
        base = _row([_block(f"{prefix}0", colours[0], rng)], y, 0.0, rng)[0]
        out = [base]
        for k in range(1, n):
            b = _block(f"{prefix}{k}", colours[k], rng)
            out.append(ObjectSpec(b.id, b.name, b.color, None, "cuboid", b.size, None, out[-1].id, 0.0))
        return out
    # contents: an open box or bowl holding two objects
    holder = pick(("box", "bowl"))
    size = (0.20, 0.16, 0.08) if holder == "box" else (0.18, 0.18, 0.07)
    c = _row([ObjectSpec(f"{prefix}0", holder, pick(NAMES[holder].typical_colors), None, None, size)], y, 0.0, rng)[0]
    inside = [ObjectSpec(f"{prefix}{k}", nm, pick(NAMES[nm].typical_colors), on=c.id)
              for k, nm in enumerate(rng.choice(("block", "apple", "orange", "can") + (("tape",) if holder == "box" else ()),
                                                    2, replace=False), 1)]
    return [c, *inside]


def gap_scene(index: int, seed: int = 0) -> tuple[SceneSpec, dict[str, tuple[str, float]]]:
    """Scene ``index`` of the gap set, and each object's (group kind, nominal gap)."""
    rng = np.random.default_rng([seed, index])
    objects: list[ObjectSpec] = []
    meta: dict[str, tuple[str, float]] = {}
    for r, y in enumerate(ROWS_Y):
        kind = KINDS[(index * 3 + r) % len(KINDS)]
        gap = GAPS[int(rng.integers(len(GAPS)))]
        group = _group(kind, f"g{r}_", y, max(gap, TOUCH), rng)
        objects.extend(group)
        for o in group:
            meta[o.id] = (kind, gap if kind in ("row_same", "row_mixed", "pair", "handle") else 0.0)
    surface = "table" if index % 3 == 2 else "ground"
    spec = SceneSpec(surface, 0.4, objects, f"<gap scene {index} seed {seed}>")
    validate_layout(spec)
    return spec, meta


def score_frame(frame, segments, ids: list[str], min_pixels: int) -> dict[str, str]:
    """Outcome of every visible object of ``ids`` given the segments' pixel sets."""
    h, w = frame.depth.shape
    owner = np.full(h * w, -1, np.int64)
    uid_to_k = {}
    for k, oid in enumerate(ids):
        for uid, sid in frame.body_ids.items():
            if sid == oid:
                uid_to_k[uid] = k
    seg = frame.segmentation.reshape(-1)
    for uid, k in uid_to_k.items():
        owner[seg == uid] = k
    visible = np.bincount(owner[owner >= 0], minlength=len(ids))
    mostly: dict[int, list[tuple[float, float]]] = {}
    for s in segments:
        o = owner[s.pixels]
        counts = np.bincount(o[o >= 0], minlength=len(ids))
        k = int(np.argmax(counts))
        if counts[k] * 2 <= len(s.pixels):
            continue                                 # mostly background or no one's
        mostly.setdefault(k, []).append((counts[k] / len(s.pixels), counts[k] / max(1, visible[k])))
    out = {}
    for k, oid in enumerate(ids):
        if visible[k] < min_pixels:
            continue
        segs = mostly.get(k, [])
        if len(segs) > 1:
            out[oid] = "split"
        elif not segs or segs[0][0] < 0.8:
            out[oid] = "merged"
        elif segs[0][1] < 0.5:
            out[oid] = "missed"
        else:
            out[oid] = "exact"
    return out


@dataclass
class _Pixels:
    """A perceived object's pixels, scored like a segment."""

    pixels: np.ndarray


def run(n_scenes: int, config: Config, seed: int = 0, mode: str | None = None, progress=None,
        keep_frames: int = 0, start: int = 0, objects: bool = False) -> tuple[SegmentationReport, list]:
    """Build, render and segment gap scenes ``start`` .. ``start + n_scenes - 1``; the worst
    ``keep_frames`` frames too. With ``objects``, score the perceived objects instead of the
    segmenter's output: after classification, with towers cut (``perception/towers.py``)."""
    from perception.segmentation import segment
    from robot.sim.kinect import Kinect
    from robot.sim.scene import build_scene
    from robot.sim.world import World

    report = SegmentationReport()
    worst: list = []
    cfg = config.perception.segmentation
    perceiver = None
    if objects:
        from perception.pipeline import Perceiver

        perceiver = Perceiver(config, mode=mode)
    with World(config, gui=False) as world:
        cam = Kinect(world, config.camera)
        for done, i in enumerate(range(start, start + n_scenes)):
            try:
                spec, meta = gap_scene(i, seed)
                build_scene(world, spec)
            except RobotAssistantError as e:        # a layout the scene checks or the physics reject
                log.warning("gap scene %d not built: %s", i, e)
                report.skipped_scenes += 1
                continue
            frame = cam.capture(world.rng)
            if perceiver is not None:
                result = None
                found = [_Pixels(np.flatnonzero(o.pixel_mask.reshape(-1))) for o in perceiver.perceive(frame).objects]
            else:
                result = segment(frame, cfg, np.random.default_rng([seed, i]), mode=mode)
                found = result.segments
            outcome = score_frame(frame, found, list(meta), cfg.min_cluster_points)
            report.hidden_objects += len(meta) - len(outcome)
            for oid, res in outcome.items():
                report.scores.append(ObjectScore(i, oid, *meta[oid], res))
            bad = sum(r != "exact" for r in outcome.values())
            if keep_frames and bad:
                worst.append((bad, i, frame, result))
                worst = sorted(worst, key=lambda t: -t[0])[:keep_frames]
            if progress:
                progress(done + 1, n_scenes)
    return report, worst


def table(report: SegmentationReport) -> str:
    """Markdown tables: by gap (side-by-side groups), by group kind."""
    lines = ["| gap | objects | exact | merged | split | missed | exact % |", "|---|---|---|---|---|---|---|"]
    side = [s for s in report.scores if s.kind in ("row_same", "row_mixed", "pair", "handle")]
    for g in GAPS:
        rows = [s for s in side if math.isclose(s.gap, g)]
        lines.append(_line("touching" if g == 0 else f"{g * 100:g} cm", rows, report))
    lines += ["", "| group | objects | exact | merged | split | missed | exact % |", "|---|---|---|---|---|---|---|"]
    for k in KINDS:
        lines.append(_line(k, [s for s in report.scores if s.kind == k], report))
    lines.append(_line("**all**", report.scores, report))
    return "\n".join(lines)


def _line(label: str, rows: list[ObjectScore], report: SegmentationReport) -> str:
    c = {o: sum(s.outcome == o for s in rows) for o in ("exact", "merged", "split", "missed")}
    return (f"| {label} | {len(rows)} | {c['exact']} | {c['merged']} | {c['split']} | {c['missed']} | "
            f"{100 * report.rate(rows):.1f} |")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m bench.segmentation", description=__doc__.splitlines()[0])
    ap.add_argument("--scenes", type=int, default=200)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--start", type=int, default=0, help="first scene index (the constants were tuned on 0-39)")
    ap.add_argument("--mode", default=None, help="segmentation mode (default: the config's)")
    ap.add_argument("--out", type=Path, default=None, help="write table.md and the worst cases' overlays here")
    ap.add_argument("--objects", action="store_true",
                    help="score the perceived objects (after classification and tower cuts), not the segments")
    args = ap.parse_args(argv)
    from robot.log import ProgressBar

    config = load_config()
    report, worst = run(args.scenes, config, args.seed, args.mode, progress=ProgressBar("gap scenes"),
                        keep_frames=3 if args.out else 0, start=args.start, objects=args.objects)
    text = table(report) + (f"\n\n{len(report.scores)} objects in {args.scenes - report.skipped_scenes} scenes "
                            f"({report.skipped_scenes} not built, {report.hidden_objects} hidden objects not counted)")
    print(text)
    if args.out:
        _write(args.out, text, report, worst, config)
    return 0


def _write(out: Path, text: str, report: SegmentationReport, worst: list, config: Config) -> None:
    from perception.overlay import overlay_image
    from perception.pipeline import Perceiver

    out.mkdir(parents=True, exist_ok=True)
    (out / "table.md").write_text(text + "\n")
    bad = [s for s in report.scores if s.outcome != "exact"]
    (out / "failures.txt").write_text("".join(f"scene {s.scene} {s.object_id} {s.kind} gap {s.gap * 100:g} cm: "
                                              f"{s.outcome}\n" for s in bad))
    perceiver = Perceiver(config)
    for _, i, frame, _result in worst:
        overlay_image(frame.rgb, perceiver.perceive(frame), margin=None).save(out / f"scene{i:03d}.png")


if __name__ == "__main__":
    raise SystemExit(main())
