"""Files that survive crashes and concurrent writers: the one atomic-write helper.

Every persistent file the program writes (the task library, model and speech caches) goes
through ``atomic_write``: the bytes go to a temporary file in the target's directory, are
fsynced, and replace the target with ``os.replace``, so a reader (or a process killed with
``kill -9`` mid-write) only ever sees the old or the new content. The temp file is removed on
any failure; temps left by a killed writer are removed by the next ``atomic_write`` or
``clean_stale_temps`` of the same target. The target's permission bits are kept (a new file
gets the usual ``0666 & ~umask``, never mkstemp's 0600).

``locked(path)`` is an inter-process lock (``fcntl.flock`` on the sidecar ``.<name>.lock``),
re-entrant within a process, so read-merge-write sequences of two processes do not interleave.
``keep_aside`` moves a corrupt file to ``<name>.corrupt`` (``.corrupt.1``, ``.corrupt.2`` ... when
earlier backups exist: nothing is overwritten).
"""
from __future__ import annotations

import contextlib
import fcntl
import os
import secrets
import threading
from collections.abc import Iterator
from pathlib import Path

_held: dict[str, tuple[int, int]] = {}        # lock path -> (fd, depth) held by this process
_held_guard = threading.Lock()


def _lock_path(path: Path) -> Path:
    return path.with_name(f".{path.name}.lock")


def _temp_prefix(path: Path) -> str:
    return f".{path.name}."


@contextlib.contextmanager
def locked(path: str | Path) -> Iterator[None]:
    """Hold the inter-process lock of ``path`` (blocking); re-entrant in one process."""
    target = Path(path)
    target.parent.mkdir(parents=True, exist_ok=True)
    key = str(_lock_path(target).resolve())
    with _held_guard:
        held = _held.get(key)
        if held is not None:
            _held[key] = (held[0], held[1] + 1)
    if held is None:
        fd = os.open(key, os.O_RDWR | os.O_CREAT, 0o666)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX)
        except BaseException:
            os.close(fd)
            raise
        with _held_guard:
            _held[key] = (fd, 1)
    try:
        yield
    finally:
        with _held_guard:
            fd, depth = _held[key]
            if depth > 1:
                _held[key] = (fd, depth - 1)
            else:
                del _held[key]
                fcntl.flock(fd, fcntl.LOCK_UN)
                os.close(fd)


def temp_files(path: str | Path) -> list[Path]:
    """Temporary files of ``atomic_write(path, ...)`` present in the target's directory."""
    target = Path(path)
    if not target.parent.is_dir():
        return []
    prefix = _temp_prefix(target)
    return sorted(p for p in target.parent.iterdir() if p.name.startswith(prefix) and p.name.endswith(".tmp"))


def clean_stale_temps(path: str | Path) -> int:
    """Remove temps a killed writer of ``path`` left behind; returns how many were removed.

    Under the lock no live writer of ``path`` has a temp open (writers create theirs under it),
    so every temp found is stale.
    """
    removed = 0
    with locked(path):
        for tmp in temp_files(path):
            with contextlib.suppress(FileNotFoundError):
                tmp.unlink()
                removed += 1
    return removed


def _new_file_mode() -> int:
    umask = os.umask(0)
    os.umask(umask)
    return 0o666 & ~umask


def _fsync_dir(directory: Path) -> None:
    with contextlib.suppress(OSError):          # some file systems cannot fsync a directory
        fd = os.open(directory, os.O_RDONLY)
        try:
            os.fsync(fd)
        finally:
            os.close(fd)


def atomic_write(path: str | Path, data: bytes | str, encoding: str = "utf-8") -> Path:
    """Replace ``path`` with ``data`` atomically (temp + fsync + os.replace), keeping its mode.

    Raises OSError (the caller turns it into its own error naming the file); the temp file is
    removed on any failure, including KeyboardInterrupt.
    """
    target = Path(path)
    payload = data.encode(encoding) if isinstance(data, str) else bytes(data)
    target.parent.mkdir(parents=True, exist_ok=True)
    with locked(target):
        for stale in temp_files(target):
            with contextlib.suppress(FileNotFoundError):
                stale.unlink()
        try:
            mode = target.stat().st_mode & 0o7777
        except FileNotFoundError:
            mode = _new_file_mode()
        tmp = target.with_name(f"{_temp_prefix(target)}{secrets.token_hex(4)}.tmp")
        fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)
        try:
            try:
                view = memoryview(payload)
                while view:
                    view = view[os.write(fd, view):]
                os.fchmod(fd, mode)
                os.fsync(fd)
            finally:
                os.close(fd)
            os.replace(tmp, target)
        except BaseException:
            with contextlib.suppress(FileNotFoundError):
                tmp.unlink()
            raise
        _fsync_dir(target.parent)
    return target


def keep_aside(path: str | Path) -> Path:
    """Rename ``path`` to the first free ``<name>.corrupt[.N]`` and return the new path."""
    target = Path(path)
    with locked(target):
        n = 0
        while True:
            aside = target.with_name(f"{target.name}.corrupt" + (f".{n}" if n else ""))
            if not aside.exists():
                break
            n += 1
        os.replace(target, aside)
    return aside
