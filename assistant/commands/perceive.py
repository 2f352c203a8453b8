"""`robot-assistant perceive`: segment one RGB-D frame and label its objects.

``--scene F`` builds the scene in a headless world and captures it with the simulated Kinect;
``--color C.png --depth D.png`` reads a real frame (depth in units of 1/--depth-scale m,
intrinsics from --fx --fy --cx --cy): no simulator mask, so ids are null, and no calibrated
camera pose, so results are in a frame aligned to the estimated gravity (x right, y ahead, z up,
origin under the camera). ``--json`` prints the contract JSON; ``--out DIR`` writes rgb.png,
depth.png (colourised), overlay.png (paper Fig. 2 style) and objects.ply.
"""
from __future__ import annotations

import json
import sys
import time
from pathlib import Path

from assistant.commands.output import SCHEMA
from perception.records import Percept
from perception.rgbd_input import read_rgbd      # header and range checks before decoding
from robot.config import Config
from perception.errors import PerceptionError


def scene_frame(scene: str, config: Config):
    """Build the scene headless and capture it with the robot's Kinect."""
    from robot.scene import load_scene
    from robot.sim.kinect import Kinect
    from robot.sim.scene import build_scene
    from robot.sim.world import World

    spec = load_scene(scene)                      # names the file if it is missing or bad
    with World(config, gui=False) as world:
        build_scene(world, spec)
        return Kinect(world, config.camera).capture(world.rng)


def percept_json(percept: Percept) -> dict:
    """The `perceive --json` contract (docs/CONTRACTS.md)."""
    objs = []
    for o in percept.objects:
        objs.append({"segment": o.segment, "id": o.id,
                     "centroid": [round(float(v), 4) for v in o.centroid],
                     "height": round(float(o.height), 4), "width": round(float(o.width), 4),
                     "volume": float(f"{o.volume:.4g}"),
                     "labels": {k: {lab: round(p, 4) for lab, p in d.items()} for k, d in o.labels.items()}})
    return {"schema": SCHEMA, "objects": objs,
            "timing_ms": {k: round(float(v), 2) for k, v in percept.timing_ms.items()}}


def write_outputs(frame, percept: Percept, out: str) -> Path:
    from perception.overlay import overlay_image, write_ply
    from robot.images import save_depth_colormap, save_rgb

    d = Path(out)
    d.mkdir(parents=True, exist_ok=True)
    save_rgb(frame, d / "rgb.png")
    save_depth_colormap(frame, d / "depth.png")
    overlay_image(frame.rgb, percept).save(d / "overlay.png")
    write_ply(percept, d / "objects.ply")
    return d


def run(args, config: Config) -> int:
    from perception.pipeline import Perceiver

    if bool(args.scene) == bool(args.color or args.depth):
        raise PerceptionError("give either --scene FILE or both --color C.png and --depth D.png")
    from assistant.commands.output import note_model_training

    note_model_training(config)
    t0 = time.perf_counter()
    if args.scene:
        from robot.paths import scene_file

        frame = scene_frame(str(scene_file(args.scene)), config)
        capture_ms = float(getattr(frame, "render_ms", 0.0))
    else:
        if not (args.color and args.depth):
            raise PerceptionError("a real frame needs both --color C.png and --depth D.png")
        frame = read_rgbd(args.color, args.depth, args.depth_scale, args.fx, args.fy, args.cx, args.cy)
        capture_ms = (time.perf_counter() - t0) * 1e3
    percept = Perceiver(config).perceive(frame)
    percept.timing_ms["capture"] = capture_ms
    if args.out:
        write_outputs(frame, percept, args.out)
    if args.json:
        print(json.dumps(percept_json(percept)))
    else:
        from perception.overlay import internal_name, top_label

        for o in percept.objects:
            x, y, z = o.centroid
            print(f"{internal_name(o.segment):7s} id={o.id}  {top_label(o.labels):30s} at ({x:+.3f}, {y:.3f}, {z:.3f}) "
                  f"h={o.height * 100:.1f} cm w={o.width * 100:.1f} cm V={o.volume * 1e6:.0f} cm3")
        t = percept.timing_ms
        print(f"{len(percept.objects)} objects; capture {t['capture']:.0f} ms, segmentation "
              f"{t['segmentation']:.0f} ms, attributes {t['attributes']:.0f} ms", file=sys.stderr)
    return 0
