"""CLI conventions: --version, help for every option, one-line and JSON errors, exit codes, logging."""
from __future__ import annotations

import argparse
import json

import pytest

from assistant import cli
from assistant.cli import build_parser, main
from assistant.commands.output import error_json
from assistant.grounding.errors import GroundingError
from assistant.language.errors import LanguageError
from robot.errors import SceneError


def _subparsers(ap: argparse.ArgumentParser) -> dict[str, argparse.ArgumentParser]:
    (action,) = [a for a in ap._actions if isinstance(a, argparse._SubParsersAction)]
    return dict(action.choices)


def test_version(capsys):
    with pytest.raises(SystemExit) as e:
        main(["--version"])
    assert e.value.code == 0 and capsys.readouterr().out.startswith("robot-assistant ")


def test_every_option_of_every_subcommand_has_help():
    ap = build_parser()
    missing = [f"{name} {a.option_strings or a.dest}" for name, p in [("", ap), *_subparsers(ap).items()]
               for a in p._actions if not isinstance(a, argparse._SubParsersAction)
               and (not a.help or a.help == argparse.SUPPRESS)]
    assert missing == []
    for p in _subparsers(ap).values():
        assert "-v, --verbose" in p.format_help()      # every help page renders (no stray % in help texts)
    assert set(_subparsers(ap)) >= {"demo", "chat", "perceive", "ground", "dialog", "adapt", "train", "bench"}


def test_a_missing_config_file_is_exit_2_and_one_line(capsys, tmp_path):
    assert main(["--config", str(tmp_path / "none.yaml"), "train"]) == 2
    out, err = capsys.readouterr()
    assert out == "" and err.startswith("error: ") and "none.yaml" in err and err.count("\n") == 1


@pytest.mark.parametrize("argv,kind", [(["ground", "--json"], "usage"),
                                       (["--config", "/no/such.yaml", "ground", "--scene", "x", "--json", "a"],
                                        "config")])
def test_json_errors_are_json_on_stdout(argv, kind, capsys):
    assert main(argv) == 2
    out, err = capsys.readouterr()
    doc = json.loads(out)
    assert err == "" and doc["schema"] == 1 and doc["error"]["kind"] == kind and doc["error"]["message"]


def test_an_unexpected_exception_is_one_sentence_and_exit_70(monkeypatch, capsys):
    import assistant.commands.train as train

    monkeypatch.setattr(train, "run", lambda args, config: {}["boom"])
    assert main(["train"]) == cli.INTERNAL_ERROR
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "KeyError" in err and "Traceback" not in err


def test_a_broken_pipe_ends_quietly(monkeypatch, capsys):
    import assistant.commands.train as train

    def run(args, config):
        raise BrokenPipeError

    monkeypatch.setattr(train, "run", run)
    assert main(["train"]) == cli.BROKEN_PIPE
    assert capsys.readouterr().err == ""


def test_verbosity_sets_the_log_level(monkeypatch):
    import logging

    import assistant.commands.train as train

    seen = []
    monkeypatch.setattr(train, "run", lambda args, config: seen.append(logging.getLogger().level) or 0)
    assert main(["-q", "train"]) == 0 and main(["train", "-v"]) == 0 and main(["train"]) == 0
    assert seen == [logging.WARNING, logging.DEBUG, logging.INFO]


@pytest.mark.parametrize("exc,kind,word", [
    (LanguageError("I don't know the word 'glorp'.", word="glorp"), "unknown_word", "glorp"),
    (LanguageError("I did not understand."), "not_understood", None),
    (GroundingError("I see no purple block."), "no_match", None),
    (GroundingError("Which one?", kind="ambiguous"), "ambiguous", None),
    (SceneError("s.yaml: bad"), "scene", None),
    (ValueError("x"), "internal", None)])
def test_error_kinds(exc, kind, word):
    e = error_json(exc)
    assert (e["kind"], e["word"]) == (kind, word) and e["message"]


def test_progress_bars_draw_nothing_into_a_pipe(capsys):
    import io

    from robot.log import ProgressBar

    stream = io.StringIO()
    bar = ProgressBar("views", stream=stream)
    for i in range(1, 11):
        bar(i, 10)
    assert stream.getvalue() == ""
