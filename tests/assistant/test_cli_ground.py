"""`robot-assistant ground`: JSON Lines shape, batches that never abort, exit codes 0/1/2."""
from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest

from assistant.cli import main
from assistant.commands.ground import Parsed, ground_one
from robot.config import REPO_ROOT

FIGURE2 = str(REPO_ROOT / "scenes" / "figure2.yaml")
KEYS = {"schema", "instruction", "annotation", "target", "probability", "ambiguous", "candidates", "references",
        "timing_ms"}
STAGES = {"capture", "segmentation", "attributes", "parse", "grounding"}


def run(capsys, *argv):
    code = main(["ground", *argv])
    out, err = capsys.readouterr()
    return code, out, err


def test_missing_scene_file_is_bad_input_as_one_line(capsys, tmp_path):
    code, out, err = run(capsys, "--scene", str(tmp_path / "nope.yaml"), "the red block")
    assert code == 2 and out == ""
    assert "nope.yaml" in err and len(err.strip().splitlines()) == 1


def test_missing_scene_file_with_json_is_a_json_error_on_stdout(capsys, tmp_path):
    code, out, err = run(capsys, "--scene", str(tmp_path / "nope.yaml"), "--json", "the red block")
    assert code == 2 and err == ""
    (doc,) = [json.loads(line) for line in out.splitlines()]
    assert doc["schema"] == 1 and doc["error"]["kind"] == "scene" and "nope.yaml" in doc["error"]["message"]


def test_an_unparsed_instruction_is_a_record_not_an_abort():
    item = Parsed("pick up the zorblax", None, 1.0,
                  {"kind": "unknown_word", "message": "I don't know the word 'zorblax'.", "word": "zorblax"})
    record, ok = ground_one(item, None, None, None)
    assert not ok and record["schema"] == 1 and record["target"] is None
    assert record["error"]["word"] == "zorblax" and record["timing_ms"]["parse"] == 1.0


@pytest.mark.slow
def test_oracle_json_lines_and_exit_codes(capsys):
    code, out, err = run(capsys, "--scene", FIGURE2, "--perception", "oracle", "--json",
                         "pick up the cup that is to the right of the leftmost block",
                         "pick up the purple object", "pick up the zorblax", "the green bowl")
    assert code == 1, err
    lines = [json.loads(line) for line in out.strip().splitlines()]
    assert len(lines) == 4 and all(r["schema"] == 1 for r in lines)
    first, purple, zorblax, bowl = lines
    assert KEYS <= set(first) and set(first["timing_ms"]) == STAGES and "error" not in first
    assert first["annotation"] == "cup(right(leftmost(block)))"
    assert first["target"] == "o2" and first["ambiguous"] is False
    assert first["candidates"][0] == {"id": "o2", "probability": first["probability"]}
    assert [c["probability"] for c in first["candidates"]] == sorted((c["probability"] for c in first["candidates"]), reverse=True)
    assert first["references"] == [{"variable": "X1", "id": "o1", "labels": ["block", "leftmost"]},
                                   {"variable": "X2", "id": "o2", "labels": ["cup", "right"], "landmark": "X1"}]
    assert purple["target"] is None and purple["error"] == {"kind": "no_match", "message": "I see no purple object.",
                                                            "word": None}
    assert zorblax["target"] is None and zorblax["error"]["kind"] == "unknown_word"
    assert zorblax["error"]["word"] == "zorblax"
    assert bowl["target"] == "o5" and bowl["probability"] > 0.9


@pytest.mark.slow
def test_oracle_human_lines_all_grounded_by_shipped_scene_name(capsys):
    code, out, _ = run(capsys, "--scene", "figure2", "--perception", "oracle",
                       "the leftmost block", "the rightmost object")
    assert code == 0
    lines = out.strip().splitlines()
    assert len(lines) == 2 and "-> o1" in lines[0] and "-> o6" in lines[1]


@pytest.mark.slow
def test_a_closed_stdout_ends_quietly():
    # 300 records (~150 kB) overflow the pipe buffer after the reader has gone: the writer gets EPIPE.
    argv = [sys.executable, "-m", "assistant.cli", "ground", "--scene", FIGURE2, "--perception", "oracle",
            "--json", *["the leftmost block"] * 300]
    proc = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, cwd=REPO_ROOT,
                            env={**os.environ, "PYTHONUNBUFFERED": "1"})
    first = proc.stdout.readline()
    proc.stdout.close()
    err = proc.stderr.read().decode()
    code = proc.wait(timeout=120)
    assert json.loads(first)["target"] == "o1"
    assert code == 141 and "Traceback" not in err and "BrokenPipe" not in err and "Exception ignored" not in err


def test_ground_json_reports_corrections_viewpoint_and_counts():
    """`ground --json` says which words it read as others, a speaker-frame direction, and a count."""
    import json
    import subprocess
    import sys

    out = subprocess.run([sys.executable, "-m", "assistant.cli", "ground", "--scene", "scenes/figure2.yaml",
                          "--perception", "oracle", "--json", "pick up the blok on my left", "the two cups"],
                         capture_output=True, text=True, cwd=str(__import__("pathlib").Path(__file__).resolve().parents[2]))
    first, second = [json.loads(line) for line in out.stdout.splitlines()]
    assert first["corrections"] == [{"said": "blok", "read_as": "block", "message": "I read 'blok' as 'block'."}]
    assert first["viewpoint"] == "speaker" and first["target"] == "o3"     # my left = the robot's right
    assert second["count"] == 2 and sorted(second["targets"]) == ["o2", "o4"]
