"""Record a body's frames and arm states into a recording (robot/replay/recording.py).

    python -m robot.replay.record --scene scenes/figure2.yaml --out DIR [--frames N]

Uses only robot.body's protocols (``record``), so any body can be recorded; the command line
records the simulator's.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from robot.body import Body
from robot.replay.recording import RecordedFrame, write_recording

MAX_RECORD_FRAMES = 1000


def record(body: Body, out: str | Path, frames: int = 1) -> Path:
    """Capture ``frames`` frames (with the arm's state at each) from ``body`` into ``out``."""
    if not 1 <= frames <= MAX_RECORD_FRAMES:
        raise ValueError(f"frames must be 1 to {MAX_RECORD_FRAMES}, got {frames}")
    got = []
    for _ in range(frames):
        frame = body.camera.capture()
        got.append(RecordedFrame(frame, body.arm.current(), body.arm.opening(), body.workcell.sim_time))
    return write_recording(out, got)


def main(argv: list[str] | None = None) -> int:
    from robot.config import load_config
    from robot.errors import RobotAssistantError
    from robot.scene import load_scene
    from robot.sim.body import sim_body

    ap = argparse.ArgumentParser(prog="python -m robot.replay.record", description=__doc__.split("\n")[0])
    ap.add_argument("--scene", required=True, help="scene file to build in the simulator")
    ap.add_argument("--out", required=True, help="recording directory to write")
    ap.add_argument("--frames", type=int, default=1, help=f"frames to record (1-{MAX_RECORD_FRAMES}, default 1)")
    args = ap.parse_args(argv)
    try:
        config = load_config()
        body = sim_body(config, load_scene(args.scene))
        try:
            path = record(body, args.out, args.frames)
        finally:
            body.close()
    except (RobotAssistantError, ValueError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    print(f"recorded {args.frames} frame(s) to {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
