"""Durable file writes: a file is replaced whole or not at all, and survives a crash once written.

Write to a temporary file beside the target, fsync it, rename it over the target, fsync the
directory (the rename itself is only durable once the directory entry is on disk).
"""

from __future__ import annotations

import os
import tempfile
from contextlib import contextmanager
from pathlib import Path
from typing import IO, Iterator

__all__ = ["atomic_write", "commit_tmp", "fsync_path"]


def fsync_path(path: str | os.PathLike) -> None:
    """fsync a file or a directory by path."""
    fd = os.open(path, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


def commit_tmp(tmp: str | os.PathLike, target: str | os.PathLike) -> None:
    """Durably move a finished temporary file over ``target`` (fsync, rename, fsync the directory).

    For files written by a library that needs a path of its own (h5py) rather than an open file.
    """
    fsync_path(tmp)
    os.replace(tmp, target)
    fsync_path(Path(target).parent)


@contextmanager
def atomic_write(path: str | os.PathLike, mode: str = "wb", encoding: str | None = None) -> Iterator[IO]:
    """Open a temporary file beside ``path``; on a clean exit it durably replaces ``path``.

    On an exception the temporary file is removed and ``path`` is left as it was.
    """
    target = Path(path)
    target.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=target.parent)
    try:
        with os.fdopen(fd, mode, encoding=encoding) as fh:
            yield fh
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, target)
        fsync_path(target.parent)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
