"""Durable file writes: a file is replaced whole or not at all, and survives a crash once written.

Write to a temporary file beside the target, fsync it, rename it over the target, fsync the
directory (the rename itself is only durable once the directory entry is on disk).
:func:`read_fd` is the reading side: at most a given number of bytes from an open descriptor.
A whole directory is published the same way: built in :func:`aside_dir`, swapped in by
:func:`publish_dir` (one ``renameat2(RENAME_EXCHANGE)`` on Linux), so a reader or a crash sees the
old directory or the new one, never a mix.
"""

from __future__ import annotations

import ctypes
import errno
import os
import shutil
import tempfile
import uuid
from contextlib import contextmanager
from pathlib import Path
from typing import IO, Iterator

__all__ = ["aside_dir", "atomic_write", "commit_tmp", "fsync_path", "publish_dir", "read_fd", "remove_dir_leftovers"]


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


def _exchange(a: Path, b: Path) -> bool:
    """Swap the paths ``a`` and ``b`` in one step (Linux ``renameat2(RENAME_EXCHANGE)``); False
    where the C library or the file system does not offer it."""
    try:
        fn = ctypes.CDLL(None, use_errno=True).renameat2
    except (OSError, AttributeError):
        return False
    at_fdcwd, rename_exchange = -100, 2
    if fn(at_fdcwd, os.fsencode(a), at_fdcwd, os.fsencode(b), rename_exchange) == 0:
        return True
    err = ctypes.get_errno()
    if err in (errno.ENOSYS, errno.EINVAL, errno.ENOTSUP, errno.EOPNOTSUPP):
        return False
    raise OSError(err, os.strerror(err), str(a))


def aside_dir(target: str | os.PathLike) -> Path:
    """A new empty directory beside ``target`` to build its replacement in:
    ``.NAME.new-PID-RAND`` (the PID lets :func:`remove_dir_leftovers` tell a live build from a
    killed one)."""
    target = Path(target)
    d = target.parent / f".{target.name}.new-{os.getpid()}-{uuid.uuid4().hex[:8]}"
    d.mkdir()
    return d


def publish_dir(new: Path, target: str | os.PathLike) -> None:
    """Make the finished directory ``new`` (from :func:`aside_dir`) be ``target``, replacing the
    old one whole: exchanged in one step where the system can, else by two renames (a crash
    between them leaves the old directory as ``.NAME.old-PID-*``, which
    :func:`remove_dir_leftovers` puts back). The old contents are then removed."""
    target = Path(target)
    fsync_path(new)
    if not target.exists():
        os.rename(new, target)
    elif _exchange(new, target):
        shutil.rmtree(new)  # now the old directory
    else:
        old = target.parent / f".{target.name}.old-{os.getpid()}-{uuid.uuid4().hex[:8]}"
        os.rename(target, old)
        os.rename(new, target)
        shutil.rmtree(old)
    fsync_path(target.parent)


def _pid_alive(name: str) -> bool:
    try:
        pid = int(name.rsplit("-", 2)[-2])
        os.kill(pid, 0)
    except (ValueError, IndexError, ProcessLookupError):
        return False
    except PermissionError:
        return True
    return True


def remove_dir_leftovers(target: str | os.PathLike) -> None:
    """Clean up after killed :func:`publish_dir` users of ``target``: unfinished builds are
    removed; an old directory moved aside is put back when ``target`` is missing (the crash
    fell between the two renames), removed otherwise."""
    target = Path(target)
    for kind in ("new", "old"):
        for d in sorted(target.parent.glob(f".{target.name}.{kind}-*")):
            if _pid_alive(d.name):
                continue
            if kind == "old" and not target.exists():
                os.rename(d, target)
            else:
                shutil.rmtree(d, ignore_errors=True)
