"""The store's inter-process write lock: ``fcntl.flock`` on ``S.h5.lock``, which holds the PID.

Held for one write transaction at a time (an add, a batch, a checkpoint), so several processes
can write the same store in turn; one that cannot get it within ``timeout`` seconds raises
:class:`~annotator.errors.StoreLockedError` naming the holder's PID. flock locks belong to the
open file description and vanish when the holder dies, so a killed writer never leaves the
store locked.
"""

from __future__ import annotations

import fcntl
import os
import time
from pathlib import Path

from annotator.errors import StoreError, StoreLockedError

__all__ = ["WriteLock", "DEFAULT_LOCK_TIMEOUT_S"]

#: How long a writer waits for another process's transaction before giving up (seconds).
DEFAULT_LOCK_TIMEOUT_S = 5.0


class WriteLock:
    """Exclusive, non-reentrant flock on ``path`` (the caller serialises its own threads)."""

    def __init__(self, path: Path, store_name: str, timeout: float = DEFAULT_LOCK_TIMEOUT_S) -> None:
        self.path = Path(path)
        self.store_name = store_name
        self.timeout = float(timeout)
        self._fd: int | None = None
        self.held = False

    def _open(self) -> int:
        if self._fd is None:
            try:
                self._fd = os.open(self.path, os.O_RDWR | os.O_CREAT, 0o644)
            except OSError as exc:
                raise StoreError(f"cannot open the lock file {self.path}: {exc.strerror}") from exc
        return self._fd

    def holder_pid(self) -> int | None:
        try:
            with open(self.path, "rb") as f:
                text = f.read(64).decode("ascii", "replace").strip()
            return int(text) if text else None
        except (OSError, ValueError):
            return None

    def acquire(self) -> None:
        fd = self._open()
        deadline = time.monotonic() + self.timeout
        delay = 0.001
        while True:
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
                break
            except BlockingIOError:
                if time.monotonic() >= deadline:
                    pid = self.holder_pid()
                    who = f"PID {pid}" if pid else "another process"
                    raise StoreLockedError(
                        f"store {self.store_name} is in use by {who}: its write lock ({self.path.name}) "
                        f"was not released within {self.timeout:g} s; try again when that process is done"
                    ) from None
                time.sleep(delay)
                delay = min(delay * 2, 0.02)
        me = str(os.getpid()).encode("ascii")
        if os.pread(fd, 64, 0) != me:  # rewrite only when another PID wrote last (no needless metadata churn)
            os.ftruncate(fd, 0)
            os.pwrite(fd, me, 0)
        self.held = True

    def release(self) -> None:
        if self._fd is not None and self.held:
            self.held = False
            fcntl.flock(self._fd, fcntl.LOCK_UN)

    def close(self) -> None:
        self.release()
        if self._fd is not None:
            os.close(self._fd)
            self._fd = None
