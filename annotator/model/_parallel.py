"""Per-frame work over a store in worker processes, results in order, memory bounded.

Export and predict read one frame at a time; reading (checksum, decompression, depth to
points) and cropping are most of their time and need nothing from the other frames, so
:func:`map_frames` runs them in ``workers`` processes, each with its own read-only
:class:`~annotator.store.LabelStore`, and hands the small results (crops, not frames) back in
the order of the jobs. At most ``2 * workers`` jobs are in flight, so memory does not grow
with the number of frames. ``workers <= 1`` runs everything here, on the open store.
"""

from __future__ import annotations

import collections
from typing import Any, Callable, Iterable, Iterator

from annotator.errors import AnnotatorError

__all__ = ["map_frames"]

_STORE = None  # a worker process's read-only store


def _open(path: str) -> None:
    global _STORE
    from annotator.store import LabelStore

    _STORE = LabelStore(path, readonly=True)


def _call(fn: Callable[[Any, Any], Any], job: Any) -> tuple[bool, Any]:
    """Run ``fn(store, job)`` in a worker; an AnnotatorError comes back as its message (its
    class may not survive pickling), with the class name."""
    try:
        return True, fn(_STORE, job)
    except AnnotatorError as exc:
        return False, (type(exc).__name__, str(exc))


def map_frames(store: Any, fn: Callable[[Any, Any], Any], jobs: Iterable[Any], workers: int = 1) -> Iterator[Any]:
    """``fn(store, job)`` for every job, in order. ``fn`` must be a module-level function and
    ``jobs`` picklable where ``workers > 1``; there each worker opens ``store.path`` read-only
    (frames are immutable, so a frame id reads the same there). An AnnotatorError in a worker
    is raised here as an AnnotatorError with the same message."""
    workers = int(workers)
    if workers <= 1:
        for job in jobs:
            yield fn(store, job)
        return
    import multiprocessing as mp

    ctx = mp.get_context("spawn")  # never fork a process that may hold torch's or HDF5's threads
    with ctx.Pool(workers, initializer=_open, initargs=(str(store.path),)) as pool:
        pending: collections.deque = collections.deque()
        it = iter(jobs)
        for job in it:
            pending.append(pool.apply_async(_call, (fn, job)))
            if len(pending) >= 2 * workers:
                break
        while pending:
            ok, value = pending.popleft().get()
            for job in it:
                pending.append(pool.apply_async(_call, (fn, job)))
                break
            if not ok:
                raise AnnotatorError(f"{value[1]} ({value[0]} in a worker process)")
            yield value
