"""`robot-assistant ground`: JSON Lines shape, exit codes 0/1/2, oracle perception through pybullet."""
from __future__ import annotations

import json

import pytest

from assistant.cli import main
from robot.config import REPO_ROOT

FIGURE2 = str(REPO_ROOT / "scenes" / "figure2.yaml")
KEYS = {"instruction", "annotation", "target", "probability", "ambiguous", "candidates", "references", "timing_ms"}
STAGES = {"capture", "segmentation", "attributes", "parse", "grounding"}


def run(capsys, *argv):
    code = main(["ground", *argv])
    out, err = capsys.readouterr()
    return code, out, err


def test_missing_scene_file_is_bad_input(capsys, tmp_path):
    code, out, err = run(capsys, "--scene", str(tmp_path / "nope.yaml"), "--json", "the red block")
    assert code == 2 and out == ""
    assert "nope.yaml" in err and len(err.strip().splitlines()) == 1


def test_unknown_word_is_bad_input_naming_it(capsys):
    code, out, err = run(capsys, "--scene", FIGURE2, "--json", "pick up the zorblax")
    assert code == 2 and "zorblax" in err and len(err.strip().splitlines()) == 1


@pytest.mark.slow
def test_oracle_json_lines_and_exit_codes(capsys):
    code, out, err = run(capsys, "--scene", FIGURE2, "--perception", "oracle", "--json",
                         "pick up the cup that is to the right of the leftmost block",
                         "pick up the purple object", "the green bowl")
    assert code == 1, err
    lines = [json.loads(line) for line in out.strip().splitlines()]
    assert len(lines) == 3
    first, purple, bowl = lines
    assert KEYS <= set(first) and set(first["timing_ms"]) == STAGES
    assert first["annotation"] == "cup(right(leftmost(block)))"
    assert first["target"] == "o2" and first["ambiguous"] is False
    assert first["candidates"][0] == {"id": "o2", "probability": first["probability"]}
    assert [c["probability"] for c in first["candidates"]] == sorted((c["probability"] for c in first["candidates"]), reverse=True)
    assert first["references"] == [{"variable": "X1", "id": "o1", "labels": ["block", "leftmost"]},
                                   {"variable": "X2", "id": "o2", "labels": ["cup", "right"], "landmark": "X1"}]
    assert purple["target"] is None and purple["reason"] == "I see no purple object."
    assert bowl["target"] == "o5" and bowl["probability"] > 0.9


@pytest.mark.slow
def test_oracle_human_lines_all_grounded(capsys):
    code, out, _ = run(capsys, "--scene", FIGURE2, "--perception", "oracle",
                       "the leftmost block", "the rightmost object")
    assert code == 0
    lines = out.strip().splitlines()
    assert len(lines) == 2 and "-> o1" in lines[0] and "-> o6" in lines[1]
