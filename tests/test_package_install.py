"""A user's `pip install .`: the wheel built from a copy of the source, installed into a fresh venv
outside the source tree, carries its config, scenes and data and runs from its own files.

No network: the wheel is built without build isolation (setuptools from the test extra) and
installed with --no-deps; the new venv sees the project venv's third-party packages through a
plain path entry (so the project's own editable install is not seen). The user's directories
(XDG_*) point into the temporary directory, so nothing outside it is written.
"""
from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import sysconfig
import time
from pathlib import Path

import pytest

from robot.config import REPO_ROOT

pytestmark = pytest.mark.slow
SKIP = shutil.ignore_patterns(".git", ".venv", ".cache", "out", "build", "dist", "*.egg-info", "__pycache__",
                              ".pytest_cache", "tests", "docs", "tasks.yaml")


def _run(argv: list[str], **kw) -> subprocess.CompletedProcess:
    return subprocess.run(argv, capture_output=True, text=True, timeout=600, **kw)


@pytest.fixture(scope="module")
def installed(tmp_path_factory) -> dict:
    """Build, create the venv, install; returns paths, the user's environment and the timings."""
    tmp = tmp_path_factory.mktemp("install")
    timings: dict[str, float] = {}
    t0 = time.perf_counter()
    src = tmp / "src"
    shutil.copytree(REPO_ROOT, src, symlinks=True, ignore=SKIP)
    wheels = tmp / "wheels"
    build = _run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "-q", "-w", str(wheels),
                  str(src)], cwd=tmp)
    assert build.returncode == 0, build.stderr[-3000:]
    (wheel,) = wheels.glob("robot_assistant-*.whl")
    timings["build_s"] = time.perf_counter() - t0

    t0 = time.perf_counter()
    venv = tmp / "venv"
    assert _run([sys.executable, "-m", "venv", "--without-pip", str(venv)]).returncode == 0
    py = venv / "bin" / "python"
    purelib = Path(_run([str(py), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"]).stdout.strip())
    inst = _run([sys.executable, "-m", "pip", "--python", str(py), "install", "-q", "--no-deps", "--no-index",
                 str(wheel)], cwd=tmp)
    assert inst.returncode == 0, inst.stderr[-3000:]
    (purelib / "project-venv-deps.pth").write_text(sysconfig.get_paths()["purelib"] + "\n")
    timings["install_s"] = time.perf_counter() - t0

    home = tmp / "user"
    env = {k: v for k, v in os.environ.items() if k not in ("ROBOT_ASSISTANT_HOME", "PYTHONPATH")}
    env.update(HOME=str(home), XDG_CACHE_HOME=str(home / "cache"), XDG_DATA_HOME=str(home / "data"),
               XDG_CONFIG_HOME=str(home / "config"), MPLBACKEND="Agg")
    cwd = tmp / "elsewhere"
    cwd.mkdir()
    return {"venv": venv, "purelib": purelib, "env": env, "cwd": cwd, "home": home, "timings": timings}


def ra(installed: dict, *argv: str) -> subprocess.CompletedProcess:
    return _run([str(installed["venv"] / "bin" / "robot-assistant"), *argv], cwd=installed["cwd"],
                env=installed["env"])


def test_it_runs_from_the_installed_files(installed):
    py = installed["venv"] / "bin" / "python"
    where = _run([str(py), "-c", "import assistant, robot.paths as p; print(assistant.__file__); "
                  "print(p.SHIPPED_CONFIG); print(p.cache_dir())"], cwd=installed["cwd"], env=installed["env"])
    pkg, shipped, cache = where.stdout.split()
    assert pkg.startswith(str(installed["purelib"])) and not pkg.startswith(str(REPO_ROOT))
    assert Path(shipped).is_file() and not Path(shipped).is_symlink()
    assert Path(cache) == installed["home"] / "cache" / "robot-assistant"


def test_version_and_help(installed):
    v = ra(installed, "--version")
    assert v.returncode == 0 and v.stdout.strip() == "robot-assistant 0.1.0"
    h = ra(installed, "demo", "--help")
    assert h.returncode == 0 and "--out DIR" in h.stdout and "--gui" in h.stdout


def test_ground_a_packaged_scene(installed):
    t0 = time.perf_counter()
    r = ra(installed, "ground", "--perception", "oracle", "--scene", "ten_objects", "--json", "pick up the red block")
    installed["timings"]["ground_s"] = time.perf_counter() - t0
    assert r.returncode == 0, r.stderr[-2000:]
    (record,) = [json.loads(line) for line in r.stdout.splitlines()]
    assert record["schema"] == 1 and record["target"] == "o1"
    scene = installed["purelib"] / "robot" / "shipped" / "scenes" / "ten_objects.yaml"
    assert ra(installed, "ground", "--perception", "oracle", "--scene", str(scene), "the red block").returncode == 0
    # state went to the user's directories, never next to the package
    assert not any(installed["purelib"].glob(".cache")) and not (installed["purelib"] / "tasks.yaml").exists()
    print(f"install test timings (s): {', '.join(f'{k} {v:.1f}' for k, v in installed['timings'].items())}")


def test_a_missing_config_is_an_error(installed):
    r = ra(installed, "--config", "missing.yaml", "ground", "--scene", "figure2", "the cup")
    assert r.returncode == 2 and "missing.yaml" in r.stderr and r.stderr.strip().count("\n") == 0
