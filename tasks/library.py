"""The task library: learned task definitions in a YAML file, written atomically.

Layout::

    version: 1
    tasks:
      sort: {word: sort, goal: partition, objects: {name: block, attributes: {}}, group_by: color, ...}

A missing file is an empty library. A corrupt file raises ``TaskLibraryError`` naming it;
``load_or_empty`` lets the app start anyway (built-ins only) and, on the next save, keeps the
corrupt file aside as ``<name>.corrupt`` instead of overwriting it silently.
"""
from __future__ import annotations

import os
import tempfile
from pathlib import Path

import yaml

from robot.errors import TaskLibraryError
from tasks.definition import TaskDefinition

VERSION = 1
BUILTINS = Path(__file__).with_name("builtin.yaml")


def _read(path: Path) -> dict[str, TaskDefinition]:
    try:
        data = yaml.safe_load(path.read_text())
    except (yaml.YAMLError, UnicodeDecodeError) as e:
        raise TaskLibraryError(f"{path}: the task library is not valid YAML ({e}); fix or delete the file") from None
    except OSError as e:
        raise TaskLibraryError(f"{path}: cannot read the task library ({e.strerror})") from None
    if data is None:
        return {}
    if not isinstance(data, dict) or set(data) - {"version", "tasks"}:
        raise TaskLibraryError(f"{path}: a task library must be a mapping with 'version' and 'tasks'; "
                               "fix or delete the file")
    if data.get("version", VERSION) != VERSION:
        raise TaskLibraryError(f"{path}: task library version {data.get('version')!r} is not {VERSION}")
    tasks = data.get("tasks") or {}
    if not isinstance(tasks, dict):
        raise TaskLibraryError(f"{path}: 'tasks' must map task words to definitions")
    out = {}
    for word, entry in tasks.items():
        try:
            task = TaskDefinition.from_dict(entry, f"tasks.{word}")
        except ValueError as e:
            raise TaskLibraryError(f"{path}: {e}; fix or delete the file") from None
        if task.word != word:
            raise TaskLibraryError(f"{path}: tasks.{word} has word {task.word!r}; they must agree")
        out[str(word)] = task
    return out


class TaskLibrary:
    """Learned tasks by word, on top of read-only built-ins; ``save`` writes only learned ones."""

    def __init__(self, path: str | Path | None, tasks: dict[str, TaskDefinition] | None = None,
                 builtins: dict[str, TaskDefinition] | None = None) -> None:
        self.path = Path(path) if path is not None else None
        self.tasks: dict[str, TaskDefinition] = dict(tasks or {})
        self.builtins: dict[str, TaskDefinition] = dict(builtins or {})
        self.corrupt = False            # the file on disk could not be read: keep it aside on save

    @staticmethod
    def load_builtins(path: Path = BUILTINS) -> dict[str, TaskDefinition]:
        return _read(path) if path.exists() else {}

    @classmethod
    def load(cls, path: str | Path, builtins: dict[str, TaskDefinition] | None = None) -> "TaskLibrary":
        """Read ``path`` (missing: empty); ``TaskLibraryError`` if it is corrupt."""
        p = Path(path)
        base = cls.load_builtins() if builtins is None else builtins
        return cls(p, _read(p) if p.exists() else {}, base)

    @classmethod
    def load_or_empty(cls, path: str | Path,
                      builtins: dict[str, TaskDefinition] | None = None) -> tuple["TaskLibrary", str | None]:
        """Like ``load`` but a corrupt file gives built-ins only plus a warning sentence."""
        try:
            return cls.load(path, builtins), None
        except TaskLibraryError as e:
            lib = cls(Path(path), {}, cls.load_builtins() if builtins is None else builtins)
            lib.corrupt = True
            return lib, f"{e}. I start with the built-in tasks only; the file is kept as {Path(path).name}.corrupt when I next save."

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

    def to_yaml(self) -> str:
        data = {"version": VERSION, "tasks": {w: self.tasks[w].to_dict() for w in sorted(self.tasks)}}
        return yaml.safe_dump(data, sort_keys=False, default_flow_style=False)

    def save(self, path: str | Path | None = None) -> Path:
        """Write learned tasks atomically (temp file in the same directory, then os.replace)."""
        target = Path(path) if path is not None else self.path
        if target is None:
            raise TaskLibraryError("this task library has no file; pass a path to save it")
        text = self.to_yaml()
        try:
            target.parent.mkdir(parents=True, exist_ok=True)
            if self.corrupt and target.exists():
                os.replace(target, target.with_name(target.name + ".corrupt"))
                self.corrupt = False
            fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=target.parent)
        except OSError as e:
            raise TaskLibraryError(f"{target}: cannot write the task library ({e.strerror}); "
                                   "check the directory or pass another --tasks FILE") from None
        try:
            with os.fdopen(fd, "w") as f:
                f.write(text)
                f.flush()
                os.fsync(f.fileno())
            os.replace(tmp, target)
        except OSError as e:
            Path(tmp).unlink(missing_ok=True)
            raise TaskLibraryError(f"{target}: cannot write the task library ({e.strerror})") from None
        return target

    def __eq__(self, other: object) -> bool:
        return isinstance(other, TaskLibrary) and self.tasks == other.tasks and self.builtins == other.builtins
