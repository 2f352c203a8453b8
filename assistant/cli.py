"""`robot-assistant` command line: parses arguments and dispatches to assistant.commands.*.

A RobotAssistantError is printed as one line on stderr (no traceback) with its exit code.
"""
from __future__ import annotations

import argparse
import importlib
import sys

from robot.config import load_config
from robot.errors import RobotAssistantError


def build_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="robot-assistant", description=__doc__.splitlines()[0])
    ap.add_argument("--config", default=None, help="config file (default: the repository's config.yaml)")
    sub = ap.add_subparsers(dest="command", required=True)

    s = sub.add_parser("demo", help="run the paper's scenarios end to end (headless by default)")
    s.add_argument("--gui", action="store_true")
    s.add_argument("--out", default="out/demo")

    s = sub.add_parser("chat", help="typed (or spoken) conversation with the robot")
    s.add_argument("--scene", default=None)
    s.add_argument("--gui", action="store_true")
    s.add_argument("--speech", default=None, metavar="mic|FILE.wav")
    s.add_argument("--profile", default=None, metavar="DIR",
                   help="speech profile from `robot-assistant adapt` (overrides speech.adaptation)")
    s.add_argument("--tasks", default=None, help="task library file (default from config)")

    s = sub.add_parser("perceive", help="segment a frame and label its objects")
    s.add_argument("--scene", default=None)
    s.add_argument("--color", default=None)
    s.add_argument("--depth", default=None)
    s.add_argument("--depth-scale", type=float, default=1000.0, help="depth units per metre (default 1000: mm)")
    s.add_argument("--fx", type=float, default=525.0)
    s.add_argument("--fy", type=float, default=525.0)
    s.add_argument("--cx", type=float, default=319.5)
    s.add_argument("--cy", type=float, default=239.5)
    s.add_argument("--json", action="store_true")
    s.add_argument("--out", default=None)

    s = sub.add_parser("ground", help="find the object each instruction refers to")
    s.add_argument("--scene", required=True)
    s.add_argument("instructions", nargs="+")
    s.add_argument("--json", action="store_true")
    s.add_argument("--perception", choices=["full", "oracle"], default="full")

    s = sub.add_parser("dialog", help="run scripted dialogs (YAML) and check their expectations")
    s.add_argument("scripts", nargs="+")
    s.add_argument("--json", action="store_true")
    s.add_argument("--tasks", default=None, help="task library file (default from config)")

    s = sub.add_parser("adapt", help="adapt the speech model to its speakers (a speech profile)")
    s.add_argument("--out", default=None, help="profile directory to write")
    s.add_argument("--recordings", default=None, help="YAML list of {wav, text}: your own recordings")
    s.add_argument("--voices", default="all", help="synthetic voices to enrol (without --recordings)")
    s.add_argument("-n", type=int, default=150, help="adaptation sentences per synthetic voice")
    s.add_argument("--method", choices=["map", "mllr"], default="map")
    s.add_argument("--keep", default=None, help="keep the work directory (features, logs) here")
    s.add_argument("--write-prompts", default=None, metavar="FILE.yaml",
                   help="write -n sentences to record as a --recordings file and stop")

    s = sub.add_parser("train", help="train the attribute classifiers")
    s.add_argument("--quick", action="store_true")

    s = sub.add_parser("bench", help="accuracy and timing tables and plots")
    s.add_argument("--quick", action="store_true")
    s.add_argument("--out", default="out/bench")
    s.add_argument("--workers", type=int, default=None)
    return ap


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        config = load_config(args.config)
        module = importlib.import_module(f"assistant.commands.{args.command}")
        return int(module.run(args, config))
    except RobotAssistantError as e:
        print(f"error: {e}", file=sys.stderr)
        return e.exit_code
    except KeyboardInterrupt:
        return 130


if __name__ == "__main__":
    sys.exit(main())
