"""`robot-assistant serve`: bad input is one line and exit 2; a real server prints its URL (and token)."""
from __future__ import annotations

import os
import re
import subprocess
import sys
import time
import urllib.error
import urllib.request

import pytest

from assistant.cli import main
from robot.config import REPO_ROOT


def test_a_bad_scene_or_port_is_one_line_and_exit_2(tmp_path, capsys):
    assert main(["serve", "--scene", str(tmp_path / "none.yaml")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "none.yaml" in err[0] and "Traceback" not in err[0]
    assert main(["serve", "--port", "70000"]) == 2
    assert "--port 70000" in capsys.readouterr().err


@pytest.mark.slow
def test_serve_off_loopback_prints_a_token_the_server_requires(tmp_path):
    env = {**os.environ, "ROBOT_ASSISTANT_HOME": str(REPO_ROOT), "PYTHONUNBUFFERED": "1"}
    proc = subprocess.Popen([sys.executable, "-m", "assistant.cli", "serve", "--scene", "figure2", "--host", "0.0.0.0",
                             "--port", "0", "--tasks", str(tmp_path / "tasks.yaml")],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env, cwd=tmp_path)
    try:
        line = proc.stdout.readline()
        m = re.search(r"http://0\.0\.0\.0:(\d+)/\?token=(\S+)", line)
        assert m, line + proc.stderr.read() if proc.poll() is not None else line
        port, token = m.groups()
        base = f"http://127.0.0.1:{port}"
        deadline = time.monotonic() + 60
        while True:                                  # listening begins just after the URL is printed
            try:
                body = urllib.request.urlopen(f"{base}/transcript?token={token}", timeout=30).read().decode()
                break
            except urllib.error.URLError:
                assert time.monotonic() < deadline and proc.poll() is None
                time.sleep(0.2)
        assert "figure2.yaml" in body
        with pytest.raises(urllib.error.HTTPError) as e:
            urllib.request.urlopen(f"{base}/transcript", timeout=30)
        assert e.value.code == 403
        assert "robot-assistant" in urllib.request.urlopen(f"{base}/", timeout=30).read().decode()
    finally:
        proc.terminate()
        proc.wait(60)
