"""`robot-assistant` command line: parses arguments and dispatches to assistant.commands.* and plugins.

A RobotAssistantError is one line on stderr (no traceback) and its exit code; with ``--json`` it
is ``{"schema": 1, "error": {"kind", "message", "word"}}`` on stdout instead. A closed stdout
(``robot-assistant ground ... | head -1``) ends quietly; Ctrl-C exits 130.
"""
from __future__ import annotations

import argparse
import functools
import importlib
import json
import logging
import os
import sys
from typing import TYPE_CHECKING, Protocol

from assistant.commands.output import error_document
from robot.errors import RobotAssistantError
from robot.plugins import entry_points_of

if TYPE_CHECKING:
    from robot.config import Config

log = logging.getLogger(__name__)

INTERNAL_ERROR = 70          # EX_SOFTWARE: a bug, not the user's input
BROKEN_PIPE = 141            # 128 + SIGPIPE, what a shell reports for a writer whose reader left


class UsageError(RobotAssistantError):
    """The command line itself is wrong (unknown option, missing argument)."""

    kind = "usage"


class InternalError(RobotAssistantError):
    """An unexpected exception: a bug, reported as one sentence."""

    kind = "internal"
    exit_code = INTERNAL_ERROR


class _Parser(argparse.ArgumentParser):
    """argparse that raises UsageError (so ``--json`` can answer in JSON) instead of exiting."""

    def error(self, message: str):  # type: ignore[override]
        raise UsageError(f"{self.prog}: {message} (see {self.prog} --help)")


class PluginCommand(Protocol):
    """A command declared by a package above the assistant (entry point group ``robot_assistant.commands``)."""

    HELP: str

    def add_arguments(self, parser: argparse.ArgumentParser) -> None: ...

    def run(self, args: argparse.Namespace, config: Config) -> int: ...


COMMAND_GROUP = "robot_assistant.commands"


@functools.lru_cache(maxsize=1)
def _plugin_commands() -> dict[str, PluginCommand]:
    """The ``robot_assistant.commands`` entry points (name = command, value = its module), loaded.

    The registry that lets ``bench`` (above the assistant) add `robot-assistant bench` without the
    assistant importing it. A plugin that cannot be imported is left out with a warning.
    """
    found: dict[str, PluginCommand] = {}
    for name, ep in sorted(entry_points_of(COMMAND_GROUP).items()):
        try:
            found[name] = ep.load()
        except (ImportError, AttributeError) as e:
            log.warning("command '%s' left out: cannot import %s (%s); reinstall (make venv)", name, ep.value, e)
    return found


def version() -> str:
    """The installed distribution's version."""
    from importlib.metadata import PackageNotFoundError, version as dist_version

    try:
        return dist_version("robot-assistant")
    except PackageNotFoundError:         # running from a checkout that was never installed
        return "0+unknown"


def _verbosity(p: argparse.ArgumentParser, top: bool) -> None:
    default = 0 if top else argparse.SUPPRESS
    p.add_argument("-v", "--verbose", action="count", default=default,
                   help="debug messages on stderr, with module names and tracebacks")
    p.add_argument("-q", "--quiet", action="count", default=default,
                   help="only warnings and errors on stderr (also hides progress bars)")


def _record(p: argparse.ArgumentParser) -> None:
    p.add_argument("--record", default=None, metavar="FILE",
                   help="record the session to FILE (JSON Lines: turns, replies, perception, grounding, true poses); "
                        "replay it with `robot-assistant dialog --from-record FILE`")


def build_parser() -> argparse.ArgumentParser:
    ap = _Parser(prog="robot-assistant",
                 description="Talk to a simulated LWA3 mobile manipulator with a Kinect: it finds the objects "
                             "your sentence means, picks and places them, and learns tasks from teaching.",
                 epilog="State: caches and the task library live in the user's directories "
                        "(ROBOT_ASSISTANT_HOME=DIR keeps them under DIR). Exit status: 0 done, 1 not done, "
                        "2 bad input, 70 internal error, 130 interrupted.")
    ap.add_argument("--version", action="version", version=f"%(prog)s {version()}")
    ap.add_argument("--config", default=None, metavar="FILE",
                    help="config file (default: config.yaml in the user config directory if present, "
                         "else the shipped defaults; keys left out keep the shipped values)")
    _verbosity(ap, top=True)
    sub = ap.add_subparsers(dest="command", required=True, metavar="COMMAND")
    common = _Parser(add_help=False)
    _verbosity(common, top=False)

    def command(name: str, help_text: str) -> argparse.ArgumentParser:
        return sub.add_parser(name, help=help_text, description=help_text, parents=[common])

    s = command("demo", "run the paper's scenarios end to end (headless by default)")
    s.add_argument("--gui", action="store_true", help="show the simulator's window")
    s.add_argument("--out", default="out/demo", metavar="DIR",
                   help="where transcript.md, per-turn images and GIFs go (default: out/demo)")

    s = command("chat", "typed (or spoken) conversation with the robot; from a pipe: one reply line per input line")
    s.add_argument("--scene", default=None, metavar="FILE",
                   help="scene YAML (default: the shipped scenes/figure10b.yaml; a bare name such as "
                        "figure2 means a shipped scene)")
    s.add_argument("--gui", action="store_true", help="show the simulator's window")
    s.add_argument("--speech", default=None, metavar="mic|FILE.wav",
                   help="speak instead of typing: the microphone, or one recorded WAV file")
    s.add_argument("--profile", default=None, metavar="DIR",
                   help="speech profile from `robot-assistant adapt` (overrides speech.adaptation)")
    s.add_argument("--tasks", default=None, metavar="FILE",
                   help="task library file (default: tasks.library in the config, in the user data directory)")
    _record(s)

    s = command("serve", "a local web page: the robot's view, its map, grounding, questions as buttons, the chat")
    s.add_argument("--scene", default=None, metavar="FILE",
                   help="scene YAML (default: the shipped scenes/figure10b.yaml; a bare name means a shipped scene)")
    s.add_argument("--host", default="127.0.0.1",
                   help="address to listen on (default 127.0.0.1; any other needs the printed token)")
    s.add_argument("--port", type=int, default=8765, help="port (default 8765; 0 picks a free one)")
    s.add_argument("--tasks", default=None, metavar="FILE",
                   help="task library file (default: tasks.library in the config, in the user data directory)")
    _record(s)

    s = command("perceive", "segment a frame and label its objects")
    s.add_argument("--scene", default=None, metavar="FILE", help="scene YAML to build and capture with the Kinect")
    s.add_argument("--color", default=None, metavar="C.png", help="colour image of a real RGB-D frame")
    s.add_argument("--depth", default=None, metavar="D.png", help="registered depth image of the same frame")
    s.add_argument("--depth-scale", type=float, default=1000.0, help="depth units per metre (default 1000: mm)")
    s.add_argument("--fx", type=float, default=525.0, help="focal length x of the real frame in pixels (default 525)")
    s.add_argument("--fy", type=float, default=525.0, help="focal length y in pixels (default 525)")
    s.add_argument("--cx", type=float, default=319.5, help="principal point x in pixels (default 319.5)")
    s.add_argument("--cy", type=float, default=239.5, help="principal point y in pixels (default 239.5)")
    s.add_argument("--json", action="store_true", help="print the JSON contract (errors as JSON too)")
    s.add_argument("--out", default=None, metavar="DIR", help="write rgb.png, depth.png, overlay.png and objects.ply here")

    s = command("ground", "find the object each instruction refers to (one line per instruction)")
    s.add_argument("--scene", required=True, metavar="FILE", help="scene YAML (or a shipped scene's name)")
    s.add_argument("instructions", nargs="+", metavar="INSTRUCTION", help="sentences to ground, each one quoted")
    s.add_argument("--json", action="store_true", help="JSON Lines: one object per instruction (errors as JSON too)")
    s.add_argument("--perception", choices=["full", "oracle"], default="full",
                   help="full: simulated Kinect + perception (default); oracle: the simulator's truth")

    s = command("dialog", "run scripted dialogs (YAML) and check their expectations")
    s.add_argument("scripts", nargs="*", metavar="SCRIPT", help="dialog-script YAML files")
    s.add_argument("--from-record", action="append", default=[], metavar="FILE",
                   help="replay a --record file as a script, its recorded outcomes the expectations (repeatable)")
    s.add_argument("--json", action="store_true", help="one JSON report per script (errors as JSON too)")
    s.add_argument("--tasks", default=None, metavar="FILE",
                   help="task library file (default: tasks.library in the config, in the user data directory)")
    _record(s)

    s = command("adapt", "adapt the speech model to its speakers (a speech profile)")
    s.add_argument("--out", default=None, metavar="DIR", help="profile directory to write")
    s.add_argument("--recordings", default=None, metavar="FILE.yaml", help="YAML list of {wav, text}: your own recordings")
    s.add_argument("--voices", default="all", help="synthetic voices to enrol (without --recordings; default: all)")
    s.add_argument("-n", type=int, default=150, help="adaptation sentences per synthetic voice (default 150)")
    s.add_argument("--method", choices=["map", "mllr"], default="map",
                   help="map: MAP-adapt the model (default); mllr: one global transform")
    s.add_argument("--keep", default=None, metavar="DIR", help="keep the work directory (features, logs) here")
    s.add_argument("--write-prompts", default=None, metavar="FILE.yaml",
                   help="write -n sentences to record as a --recordings file and stop")

    s = command("train", "train the attribute classifiers")
    s.add_argument("--quick", action="store_true", help="the small quick models the tests use (fewer rendered views)")
    s.add_argument("--workers", type=int, default=None, help="local processes rendering the views (default: one per core)")
    s.add_argument("--scheduler", default=None, metavar="ADDRESS", help="render the views on the Dask cluster at ADDRESS")

    for name, plugin in _plugin_commands().items():       # e.g. bench (bench/command.py)
        if name in sub.choices:
            raise RobotAssistantError(f"the '{COMMAND_GROUP}' entry point '{name}' clashes with the built-in "
                                      "command of that name (assistant/commands/); rename it in pyproject.toml")
        plugin.add_arguments(command(name, plugin.HELP))
    return ap


def _wants_json(argv: list[str]) -> bool:
    return "--json" in argv[: argv.index("--") if "--" in argv else len(argv)]


def _report(e: BaseException, as_json: bool) -> None:
    if as_json:
        print(json.dumps(error_document(e)), flush=True)
    else:
        print(f"error: {e}", file=sys.stderr)


def _stdout_gone() -> int:
    """The reader of stdout left: point stdout at devnull so the interpreter's final flush is quiet."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError):      # no real file descriptor (e.g. captured): nothing to flush
        pass
    return BROKEN_PIPE


def main(argv: list[str] | None = None) -> int:
    """Run one command; returns its exit status (0 ok, 1 not done, 2 bad input, 70 a bug, 130 Ctrl-C)."""
    argv = list(sys.argv[1:] if argv is None else argv)
    as_json = _wants_json(argv)
    try:
        args = build_parser().parse_args(argv)
        from robot.log import setup_logging

        setup_logging(int(args.verbose) - int(args.quiet))
        from robot.config import load_config

        config = load_config(args.config)
        plugins = _plugin_commands()
        module = plugins[args.command] if args.command in plugins else \
            importlib.import_module(f"assistant.commands.{args.command}")
        return int(module.run(args, config))
    except BrokenPipeError:
        return _stdout_gone()
    except RobotAssistantError as e:
        try:
            _report(e, as_json)
        except BrokenPipeError:
            return _stdout_gone()
        return e.exit_code
    except KeyboardInterrupt:
        return 130
    except Exception as e:  # noqa: BLE001 - the user sees one sentence; -v shows the traceback
        log.debug("internal error", exc_info=True)
        try:
            _report(InternalError(f"internal error ({type(e).__name__}: {e}); run with -v for the "
                                        "traceback and please report it"), as_json)
        except BrokenPipeError:
            return _stdout_gone()
        return INTERNAL_ERROR


if __name__ == "__main__":
    sys.exit(main())
