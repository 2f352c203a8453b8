"""The body recording format: what a camera saw and where the arm was, frame by frame.

A recording is a directory::

    recording.json     {"format": "robot-assistant body recording", "version": 1,
                        "frames": [{"file": "frame-0000.npz", "time": 0.0,
                                    "camera_to_base": [[4 x 4]], "intrinsics": {"width": ..,
                                    "height": .., "fx": .., "fy": .., "cx": .., "cy": ..},
                                    "base": [x, y], "q": [7 angles], "opening": m}, ...]}
    frame-0000.npz     rgb (H, W, 3) uint8, depth (H, W) float32 metres (0 = no reading)

Times are seconds of the body's clock; poses are in the world (= base at home) frame, optical
frame x right, y down, z forward. A real camera's frames are written the same way
(``write_recording``), so they can be perceived and talked about like the simulator's.
"""
from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from robot.body import JointTarget
from robot.errors import RecordingError
from robot.files import atomic_write
from robot.rgbd import Frame, Intrinsics

FORMAT = "robot-assistant body recording"
VERSION = 1
MANIFEST = "recording.json"
MAX_FRAMES = 100_000          # a manifest listing more is refused (a corrupt or hostile file)


@dataclass(frozen=True)
class RecordedFrame:
    """One recorded instant: the RGB-D frame, the arm's joint state and jaw opening, the time."""

    frame: Frame
    joints: JointTarget
    opening: float
    time: float


def _fail(path: Path, key: str, why: str) -> RecordingError:
    return RecordingError(f"{path}: '{key}' {why}; re-record it with `python -m robot.replay.record` "
                          "or see docs/ROBOTS.md for the format")


def write_recording(path: str | Path, frames: list[RecordedFrame]) -> Path:
    """Write ``frames`` as a recording directory at ``path`` (created; an old manifest is replaced)."""
    out = Path(path)
    out.mkdir(parents=True, exist_ok=True)
    items = []
    for i, r in enumerate(frames):
        name = f"frame-{i:04d}.npz"
        np.savez_compressed(out / name, rgb=np.asarray(r.frame.rgb, np.uint8),
                            depth=np.asarray(r.frame.depth, np.float32))
        k = r.frame.intrinsics
        items.append({"file": name, "time": float(r.time),
                      "camera_to_base": np.asarray(r.frame.camera_to_base, float).tolist(),
                      "intrinsics": {"width": k.width, "height": k.height, "fx": k.fx, "fy": k.fy,
                                     "cx": k.cx, "cy": k.cy},
                      "base": np.asarray(r.joints.base, float).tolist(), "q": np.asarray(r.joints.q, float).tolist(),
                      "opening": float(r.opening)})
    atomic_write(out / MANIFEST, json.dumps({"format": FORMAT, "version": VERSION, "frames": items}, indent=1))
    return out


def _numbers(path: Path, key: str, value, shape: tuple[int, ...]) -> np.ndarray:
    try:
        arr = np.asarray(value, float)
    except (TypeError, ValueError):
        raise _fail(path, key, f"must be numbers of shape {shape}") from None
    if arr.shape != shape or not np.all(np.isfinite(arr)):
        raise _fail(path, key, f"must be finite numbers of shape {shape}, got shape {arr.shape}")
    return arr


def _intrinsics(path: Path, key: str, value) -> Intrinsics:
    if not isinstance(value, dict) or set(value) != {"width", "height", "fx", "fy", "cx", "cy"}:
        raise _fail(path, key, "must be a mapping of width, height, fx, fy, cx, cy")
    try:
        k = Intrinsics(int(value["width"]), int(value["height"]), float(value["fx"]), float(value["fy"]),
                       float(value["cx"]), float(value["cy"]))
    except (TypeError, ValueError):
        raise _fail(path, key, "must hold numbers") from None
    if k.width <= 0 or k.height <= 0 or k.fx <= 0 or k.fy <= 0:
        raise _fail(path, key, "needs positive width, height, fx and fy")
    return k


def read_manifest(path: str | Path) -> list[dict]:
    """The checked frame entries of the recording at ``path`` (pixels are read by ``load_frame``)."""
    root = Path(path)
    manifest = root / MANIFEST
    if not manifest.is_file():
        raise RecordingError(f"{manifest}: no such recording manifest; record one with "
                             "`python -m robot.replay.record --scene FILE --out DIR` (docs/ROBOTS.md)")
    try:
        data = json.loads(manifest.read_text())
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as e:
        raise RecordingError(f"{manifest}: not readable JSON ({e}); re-record it") from None
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise _fail(manifest, "format", f"must be {FORMAT!r}")
    if data.get("version") != VERSION:
        raise _fail(manifest, "version", f"is {data.get('version')!r}; this reader knows version {VERSION}")
    frames = data.get("frames")
    if not isinstance(frames, list) or not frames or len(frames) > MAX_FRAMES:
        raise _fail(manifest, "frames", f"must list 1 to {MAX_FRAMES} frames")
    out = []
    for i, f in enumerate(frames):
        key = f"frames[{i}]"
        if not isinstance(f, dict):
            raise _fail(manifest, key, "must be a mapping")
        name = f.get("file")
        if not isinstance(name, str) or Path(name).name != name or not name.endswith(".npz"):
            raise _fail(manifest, f"{key}.file", "must name an .npz file inside the recording directory")
        if not (root / name).is_file():
            raise _fail(manifest, f"{key}.file", f"names {name}, which is missing")
        try:
            t = float(f.get("time", 0.0))
            opening = float(f.get("opening", 0.0))
        except (TypeError, ValueError):
            raise _fail(manifest, f"{key}.time/opening", "must be numbers") from None
        out.append({"file": root / name, "time": t, "opening": opening,
                    "camera_to_base": _numbers(manifest, f"{key}.camera_to_base", f.get("camera_to_base"), (4, 4)),
                    "intrinsics": _intrinsics(manifest, f"{key}.intrinsics", f.get("intrinsics")),
                    "joints": JointTarget(_numbers(manifest, f"{key}.base", f.get("base"), (2,)),
                                          _numbers(manifest, f"{key}.q", f.get("q"), (7,)))})
    return out


def load_frame(entry: dict) -> RecordedFrame:
    """Read one manifest entry's pixels; the arrays must match its intrinsics."""
    path: Path = entry["file"]
    k: Intrinsics = entry["intrinsics"]
    try:
        with np.load(path, allow_pickle=False) as z:
            rgb, depth = np.asarray(z["rgb"]), np.asarray(z["depth"])
    except (OSError, ValueError, KeyError) as e:
        raise RecordingError(f"{path}: not a frame with 'rgb' and 'depth' arrays ({e}); re-record it") from None
    if rgb.shape != (k.height, k.width, 3) or rgb.dtype != np.uint8:
        raise _fail(path, "rgb", f"must be uint8 of shape ({k.height}, {k.width}, 3), got {rgb.dtype} {rgb.shape}")
    if depth.shape != (k.height, k.width):
        raise _fail(path, "depth", f"must have shape ({k.height}, {k.width}), got {depth.shape}")
    depth = np.nan_to_num(depth.astype(np.float32), nan=0.0, posinf=0.0, neginf=0.0)
    depth[depth < 0] = 0.0
    frame = Frame(rgb, depth, k, entry["camera_to_base"].copy(), np.full((k.height, k.width), -1, np.int32), {})
    return RecordedFrame(frame, entry["joints"], entry["opening"], entry["time"])
