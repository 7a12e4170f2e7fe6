"""Durable file writes: a file is replaced whole or not at all, and survives a crash once written.

Write to a temporary file beside the target, fsync it, rename it over the target, fsync the
directory (the rename itself is only durable once the directory entry is on disk).
:func:`read_fd` is the reading side: at most a given number of bytes from an open descriptor.
"""

from __future__ import annotations

import os
import tempfile
from contextlib import contextmanager
from pathlib import Path
from typing import IO, Iterator

__all__ = ["atomic_write", "commit_tmp", "fsync_path", "read_fd"]


def read_fd(fd: int, size: int) -> bytes:
    """Up to ``size`` bytes from file descriptor ``fd``'s current offset (fewer at end of
    file), read in 16 MiB pieces so a short read never stops it early."""
    chunks, left = [], int(size)
    while left > 0:
        b = os.read(fd, min(left, 1 << 24))
        if not b:
            break
        chunks.append(b)
        left -= len(b)
    return b"".join(chunks)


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
