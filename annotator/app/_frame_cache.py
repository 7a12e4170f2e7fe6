"""The frame cache as a part an app holds (composition, not a base class): the shape
``annotator.labeling.frames.FrameCache`` gives the cache itself. Only until that lands: then
review imports it from there and this module goes."""

from __future__ import annotations

from typing import Any, Callable

from annotator.app import frames

__all__ = ["FrameCache"]


class FrameCache(frames.FrameCache):
    """An LRU cache of ``size`` prepared frames with one prefetch thread; ``read(frame_id)``
    reads a store frame (raising AnnotatorError when it cannot be read); its owner calls
    :meth:`close` when it shuts down."""

    def __init__(self, read: Callable[[str], Any], size: int, *, prefetch: bool = True,
                 thread_name: str = "annotator-prefetch") -> None:
        super().__init__(size, prefetch=prefetch, thread_name=thread_name)
        self._read = read

    @property
    def size(self) -> int:
        return self._cache_size

    def _read_frame(self, frame_id: str) -> Any:
        return self._read(frame_id)

    def clear(self) -> None:
        """Forget every cached frame (the next :meth:`prepared` reads again)."""
        with self._cache_lock:
            self._cache.clear()

    def close(self) -> None:
        """Stop the prefetch thread (waits for a read in progress; cancels queued ones)."""
        self._stop_prefetch()
