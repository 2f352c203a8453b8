"""`robot-assistant perceive`: the JSON contract, real RGB-D files, output files, bad input."""
from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from assistant.cli import main
from robot.config import DEFAULT_CONFIG, REPO_ROOT

sys.path.insert(0, str(REPO_ROOT / "tests" / "perception"))
from test_segmentation import BLUE, RED, Box, render_boxes  # noqa: E402


@pytest.fixture(scope="module")
def quick_config(tmp_path_factory) -> Path:
    """The repository config, but Perceiver(config) uses the quick models (as tests must)."""
    text = DEFAULT_CONFIG.read_text()
    assert "default_models: full" in text
    path = tmp_path_factory.mktemp("cfg") / "config.yaml"
    path.write_text(text.replace("default_models: full", "default_models: quick"))
    return path


@pytest.mark.slow
def test_scene_json_matches_the_contract(quick_config, capsys, tmp_path):
    scene = REPO_ROOT / "scenes" / "ten_objects.yaml"
    out = tmp_path / "out"
    code = main(["--config", str(quick_config), "perceive", "--scene", str(scene), "--json", "--out", str(out)])
    assert code == 0
    doc = json.loads(capsys.readouterr().out)
    assert set(doc) == {"schema", "objects", "timing_ms"} and doc["schema"] == 1
    assert set(doc["timing_ms"]) == {"capture", "segmentation", "attributes"}
    assert sorted(o["id"] for o in doc["objects"]) == sorted(f"o{i}" for i in range(1, 11))
    for i, o in enumerate(doc["objects"]):
        assert set(o) == {"segment", "id", "centroid", "height", "width", "volume", "labels"}
        assert o["segment"] == i and len(o["centroid"]) == 3
        assert 0 < o["height"] < 0.3 and 0 < o["width"] < 0.3 and 0 < o["volume"] < 0.01
        assert set(o["labels"]) == {"name", "color", "shape", "material"}
        assert abs(sum(o["labels"]["color"].values()) - 1) < 0.01
    for name in ("rgb.png", "depth.png", "overlay.png", "objects.ply"):
        assert (out / name).stat().st_size > 0
    assert (out / "objects.ply").read_text().startswith("ply\n")


def test_real_frame_files_give_null_ids_and_gravity_aligned_metrics(config, quick_config, capsys, tmp_path):
    # block-sized boxes: a segment taller than any catalogue kind it reads as is cut as a tower (perception/towers.py)
    frame = render_boxes(config, [Box(-0.1, 0.70, (0.05, 0.05, 0.05), RED), Box(0.1, 0.75, (0.06, 0.04, 0.07), BLUE)])
    Image.fromarray(frame.rgb).save(tmp_path / "c.png")
    Image.fromarray(np.round(frame.depth * 1000).astype(np.uint16)).save(tmp_path / "d.png")
    code = main(["--config", str(quick_config), "perceive", "--color", str(tmp_path / "c.png"),
                 "--depth", str(tmp_path / "d.png"), "--json"])
    assert code == 0
    objs = json.loads(capsys.readouterr().out)["objects"]
    assert [o["id"] for o in objs] == [None, None]
    assert sorted(round(o["height"], 2) for o in objs) == [0.05, 0.07]
    left, right = objs                                      # numbered left to right in the image
    assert left["centroid"][0] < right["centroid"][0]
    assert right["centroid"][1] > left["centroid"][1]      # farther from the camera: larger y
    assert left["centroid"][2] == pytest.approx(0.025, abs=0.005)


@pytest.mark.parametrize("argv", [["--color", "missing.png", "--depth", "missing.png"], ["--scene", "nope.yaml"], []])
def test_bad_input_is_one_line_and_exit_2(argv, capsys):
    assert main(["perceive", *argv]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("error:") and "\n" not in err
