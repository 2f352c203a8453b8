"""robot.files and the task library on disk: atomic writes under kill -9, two writers, modes, backups."""
from __future__ import annotations

import os
import random
import signal
import time

import pytest

from robot.files import atomic_write, keep_aside, temp_files
from tasks.definition import ObjectFilter, TaskDefinition
from tasks.library import TaskLibrary

KILL_TRIALS = 40


def _task(word: str, n: int = 0) -> TaskDefinition:
    return TaskDefinition(word, "stack", ObjectFilter("block"), "on", order="largest_bottom", taught_objects=n)


def _library_text(tmp_path, words, n):
    lib = TaskLibrary(tmp_path / "scratch.yaml")
    for w in words:
        lib.add(_task(w, n))
    return lib.to_yaml()


def test_atomic_write_keeps_the_mode_and_leaves_no_temp(tmp_path):
    path = tmp_path / "f.txt"
    atomic_write(path, "one")
    assert path.stat().st_mode & 0o777 == 0o666 & ~_umask()
    os.chmod(path, 0o640)
    atomic_write(path, b"two")
    assert path.read_text() == "two" and path.stat().st_mode & 0o777 == 0o640
    assert temp_files(path) == []


def _umask() -> int:
    m = os.umask(0)
    os.umask(m)
    return m


def test_a_failed_write_removes_its_temp(tmp_path, monkeypatch):
    path = tmp_path / "f.txt"
    atomic_write(path, "old")

    def refuse(src, dst):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(os, "replace", refuse)
    with pytest.raises(OSError):
        atomic_write(path, "new")
    monkeypatch.undo()
    assert path.read_text() == "old" and temp_files(path) == []


def test_keep_aside_numbers_backups_instead_of_overwriting(tmp_path):
    path = tmp_path / "tasks.yaml"
    for text in ("first", "second", "third"):
        path.write_text(text)
        keep_aside(path)
    names = {p.name: p.read_text() for p in tmp_path.iterdir() if "corrupt" in p.name}
    assert names == {"tasks.yaml.corrupt": "first", "tasks.yaml.corrupt.1": "second", "tasks.yaml.corrupt.2": "third"}


def test_the_task_library_keeps_its_mode(tmp_path):
    path = tmp_path / "tasks.yaml"
    lib = TaskLibrary(path)
    lib.add(_task("stack"))
    lib.save()
    os.chmod(path, 0o644)
    lib.add(_task("pile"))
    lib.save()
    assert path.stat().st_mode & 0o777 == 0o644


@pytest.mark.slow
def test_kill_9_mid_save_leaves_old_or_new_content_and_next_load_cleans_temps(tmp_path):
    """A child saves two alternating large libraries; it is SIGKILLed at seeded random moments."""
    path = tmp_path / "tasks.yaml"
    words = [f"task{i:03d}" for i in range(120)]
    old, new = _library_text(tmp_path, words, 1), _library_text(tmp_path, words, 2)
    atomic_write(path, old)
    rng = random.Random(20)
    outcomes = {"old": 0, "new": 0, "temps left by the kill": 0}
    for _ in range(KILL_TRIALS):
        pid = os.fork()
        if pid == 0:                       # child: save old and new alternately until killed
            try:
                while True:
                    atomic_write(path, new)
                    atomic_write(path, old)
            finally:
                os._exit(0)
        time.sleep(rng.uniform(0.0, 0.05))
        os.kill(pid, signal.SIGKILL)
        os.waitpid(pid, 0)
        text = path.read_text()
        assert text in (old, new)
        outcomes["old" if text == old else "new"] += 1
        outcomes["temps left by the kill"] += len(temp_files(path)) > 0
        lib = TaskLibrary.load(path, builtins={})          # parses; and removes the killed writer's temp
        assert len(lib.tasks) == len(words) and temp_files(path) == []
    print(f"kill -9 trials: {KILL_TRIALS}, {outcomes}")
    assert outcomes["old"] + outcomes["new"] == KILL_TRIALS


@pytest.mark.slow
def test_two_processes_saving_at_once_lose_nothing(tmp_path):
    """Two sessions each hold a library loaded at start and save after every task they learn."""
    path = tmp_path / "tasks.yaml"
    per_writer = 30
    pids = []
    for who in ("a", "b"):
        pid = os.fork()
        if pid == 0:
            code = 1
            try:
                lib, _ = TaskLibrary.load_or_empty(path, builtins={})
                for i in range(per_writer):
                    lib.add(_task(f"{who}{i:03d}", i))
                    lib.save()
                code = 0
            finally:
                os._exit(code)
        pids.append(pid)
    assert all(os.waitpid(pid, 0)[1] == 0 for pid in pids)
    names = TaskLibrary.load(path, builtins={}).names()
    assert len(names) == 2 * per_writer and temp_files(path) == []


def test_two_sessions_that_each_taught_one_task_keep_both(tmp_path):
    path = tmp_path / "tasks.yaml"
    first, _ = TaskLibrary.load_or_empty(path, builtins={})
    second, _ = TaskLibrary.load_or_empty(path, builtins={})
    first.add(_task("stack"))
    first.save()
    second.add(_task("pile"))
    second.save()
    assert TaskLibrary.load(path, builtins={}).names() == ["pile", "stack"]
    second.remove("stack")          # a removal is a change too: it is not resurrected by the merge
    second.save()
    first.add(_task("tower"))
    first.save()
    assert TaskLibrary.load(path, builtins={}).names() == ["pile", "tower"]


def test_a_corrupt_library_is_kept_aside_with_numbered_backups(tmp_path):
    path = tmp_path / "tasks.yaml"
    for i in range(2):
        path.write_text(f"version: 2\ntasks:\n  sort: {{word: sort, goal: [partition]}}\ncount: 1\n# {i}\n")
        lib, warning = TaskLibrary.load_or_empty(path, builtins={})
        assert lib.corrupt and "tasks.sort.goal" in warning and "\n" not in warning
    assert sorted(p.name for p in tmp_path.iterdir() if "corrupt" in p.name) == \
        ["tasks.yaml.corrupt", "tasks.yaml.corrupt.1"]
