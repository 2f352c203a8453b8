"""Commands declared above the assistant (entry points ``robot_assistant.commands``): found, parsed, checked."""
from __future__ import annotations

import argparse
import types

import pytest

from assistant import cli
from robot.errors import RobotAssistantError


def test_bench_is_found_through_its_entry_point_not_an_import():
    plugins = cli._plugin_commands()
    assert plugins["bench"].__name__ == "bench.command"
    args = cli.build_parser().parse_args(["bench", "--quick", "--scale", "S"])
    assert args.command == "bench" and args.quick and args.out == "out/bench"


def test_a_plugin_named_like_a_builtin_is_refused(monkeypatch):
    clash = types.SimpleNamespace(HELP="x", add_arguments=lambda p: None, run=lambda a, c: 0)
    monkeypatch.setattr(cli, "_plugin_commands", lambda: {"ground": clash})
    with pytest.raises(RobotAssistantError, match="'ground' clashes with the built-in.*rename it"):
        cli.build_parser()


def test_a_plugin_command_runs_and_its_errors_print_as_one_line(monkeypatch, capsys):
    class Refused(RobotAssistantError):
        exit_code = 1

    def run(args: argparse.Namespace, config) -> int:
        raise Refused(f"hello {args.name} refused; try again")

    hello = types.SimpleNamespace(HELP="say hello", run=run,
                                  add_arguments=lambda p: p.add_argument("--name", default="you"))
    monkeypatch.setattr(cli, "_plugin_commands", lambda: {"hello": hello})
    assert cli.main(["hello", "--name", "Ann"]) == 1
    err = capsys.readouterr().err
    assert err == "error: hello Ann refused; try again\n"
