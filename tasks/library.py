"""The task library: learned task definitions in a YAML file that survives crashes and rivals.

Layout (docs/CONTRACTS.md, robot/schemas/tasks.schema.json)::

    version: 2
    tasks:
      sort: {word: sort, goal: partition, objects: {name: block, attributes: {}}, group_by: color, ...}
    count: 1                      # last, so a truncated file is recognised

- Written through robot.files.atomic_write (temp + fsync + os.replace, mode kept, stale temps
  of a killed writer removed) under the file's inter-process lock.
- Read with robot.yamlio's limits and validated against the schema, so a truncated or wrongly
  typed file is refused as a whole (``TaskLibraryError`` naming the file and key), never loaded
  half-right. ``load_or_empty`` lets the app start anyway (built-ins only) and keeps the bad
  file aside as ``<name>.corrupt`` (``.corrupt.1`` ... if earlier backups exist).
- ``save`` merges: under the lock it re-reads the file and writes what another process saved
  meanwhile plus what this library added, changed or removed since it last read the file, so
  two sessions that each taught a task keep both.
"""
from __future__ import annotations

import contextlib
from pathlib import Path

import yaml

from tasks.errors import TaskLibraryError
from robot.files import atomic_write, clean_stale_temps, keep_aside, locked, temp_files
from robot.schemas import check
from robot.yamlio import clip_text, read_yaml_file
from tasks.definition import SEQUENCE, TaskDefinition
from tasks.goals import GOAL_KINDS

VERSION = 2
BUILTINS = Path(__file__).with_name("builtin.yaml")
FIX = "fix or delete the file"


def _read(path: Path) -> dict[str, TaskDefinition]:
    """The tasks of a library file; TaskLibraryError if it is unreadable or breaks the schema."""
    data = read_yaml_file(path, TaskLibraryError, "task library")
    if data is None:
        return {}
    if not isinstance(data, dict):
        raise TaskLibraryError(f"{path}: a task library must be a mapping with 'version' and 'tasks'; {FIX}")
    if data.get("version") == VERSION and "count" not in data:
        raise TaskLibraryError(f"{path}: the file ends before its closing 'count:' line (truncated?); {FIX}")
    check(data, "tasks", str(path), TaskLibraryError, FIX)
    tasks = data.get("tasks") or {}
    if "count" in data and data["count"] != len(tasks):
        raise TaskLibraryError(f"{path}: count is {data['count']} but the file holds {len(tasks)} tasks "
                               f"(truncated or edited?); {FIX}")
    out = {}
    for word, entry in tasks.items():
        try:
            task = TaskDefinition.from_dict(entry, f"tasks.{word}")
        except (ValueError, TypeError, KeyError, AttributeError) as e:
            raise TaskLibraryError(f"{path}: {clip_text(str(e), 200)}; {FIX}") from None
        if task.goal not in GOAL_KINDS and task.goal != SEQUENCE:
            raise TaskLibraryError(f"{path}: tasks.{clip_text(str(word), 40)}.goal is {clip_text(repr(task.goal), 40)}; "
                                   f"use one of {', '.join([*GOAL_KINDS, SEQUENCE])}; {FIX}")
        if task.word != str(word):
            raise TaskLibraryError(f"{path}: tasks.{clip_text(str(word), 40)} has word "
                                   f"{clip_text(repr(task.word), 40)}; they must agree")
        out[str(word)] = task
    return out


def _clean(path: Path) -> None:
    """Remove temps a killed writer left (best effort: a read-only place is not an error)."""
    with contextlib.suppress(OSError):
        if temp_files(path):            # lock (and create the lock file) only when there is work
            clean_stale_temps(path)


class TaskLibrary:
    """Learned tasks by word, on top of read-only built-ins; ``save`` writes only learned ones."""

    def __init__(self, path: str | Path | None, tasks: dict[str, TaskDefinition] | None = None,
                 builtins: dict[str, TaskDefinition] | None = None) -> None:
        self.path = Path(path) if path is not None else None
        self.tasks: dict[str, TaskDefinition] = dict(tasks or {})
        self.builtins: dict[str, TaskDefinition] = dict(builtins or {})
        self.corrupt = False            # the file on disk could not be read (it was kept aside)
        self._base: dict[str, TaskDefinition] = {}    # the file's tasks when last read or written

    @staticmethod
    def load_builtins(path: Path = BUILTINS) -> dict[str, TaskDefinition]:
        return _read(path) if path.exists() else {}

    @classmethod
    def load(cls, path: str | Path, builtins: dict[str, TaskDefinition] | None = None) -> "TaskLibrary":
        """Read ``path`` (missing: empty); ``TaskLibraryError`` if it is corrupt."""
        p = Path(path)
        base = cls.load_builtins() if builtins is None else builtins
        _clean(p)
        lib = cls(p, _read(p) if p.exists() else {}, base)
        lib._base = dict(lib.tasks)
        return lib

    @classmethod
    def load_or_empty(cls, path: str | Path,
                      builtins: dict[str, TaskDefinition] | None = None) -> tuple["TaskLibrary", str | None]:
        """Like ``load`` but a corrupt file is moved aside and gives built-ins only plus a warning."""
        p = Path(path)
        try:
            return cls.load(p, builtins), None
        except TaskLibraryError as e:
            lib = cls(p, {}, cls.load_builtins() if builtins is None else builtins)
            lib.corrupt = True
            try:
                with locked(p):
                    aside = keep_aside(p) if p.exists() else None
            except OSError as err:
                return lib, (f"{e}. I start with the built-in tasks only; I could not move the file aside "
                             f"({err.strerror}), so my next save replaces it.")
            kept = f"the file is kept as {aside.name}" if aside else "the file is gone"
            return lib, f"{e}. I start with the built-in tasks only; {kept}."

    def get(self, word: str) -> TaskDefinition | None:
        return self.tasks.get(word) or self.builtins.get(word)

    def __contains__(self, word: str) -> bool:
        return self.get(word) is not None

    def names(self) -> list[str]:
        return sorted(set(self.tasks) | set(self.builtins))

    def add(self, task: TaskDefinition) -> None:
        self.tasks[task.word] = task

    def remove(self, word: str) -> bool:
        return self.tasks.pop(word, None) is not None

    def to_yaml(self, tasks: dict[str, TaskDefinition] | None = None) -> str:
        tasks = self.tasks if tasks is None else tasks
        data = {"version": VERSION, "tasks": {w: tasks[w].to_dict() for w in sorted(tasks)}, "count": len(tasks)}
        dumper = getattr(yaml, "CSafeDumper", yaml.SafeDumper)
        return yaml.dump(data, Dumper=dumper, sort_keys=False, default_flow_style=False)

    def _merged(self, target: Path) -> dict[str, TaskDefinition]:
        """What is on disk now, plus this library's changes since it last read the file."""
        disk: dict[str, TaskDefinition] = {}
        if target.exists():
            try:
                disk = _read(target)
            except TaskLibraryError:
                keep_aside(target)      # never overwrite what we cannot read: keep it for the user
        merged = dict(disk)
        for word, task in self.tasks.items():
            if self._base.get(word) != task:
                merged[word] = task
        for word in set(self._base) - set(self.tasks):
            merged.pop(word, None)
        return merged

    def save(self, path: str | Path | None = None) -> Path:
        """Merge with the file on disk and write it atomically, under the file's lock."""
        target = Path(path) if path is not None else self.path
        if target is None:
            raise TaskLibraryError("this task library has no file; pass a path to save it")
        try:
            with locked(target):
                merged = self._merged(target)
                atomic_write(target, self.to_yaml(merged))
        except OSError as e:
            raise TaskLibraryError(f"{target}: cannot write the task library ({e.strerror or e}); "
                                   "check the directory or pass another --tasks FILE") from None
        self.tasks, self._base, self.corrupt = dict(merged), dict(merged), False
        if path is not None:
            self.path = target
        return target

    def __eq__(self, other: object) -> bool:
        return isinstance(other, TaskLibrary) and self.tasks == other.tasks and self.builtins == other.builtins
