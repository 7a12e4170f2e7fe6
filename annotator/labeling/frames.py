"""Frames ready to draw, shared by the labeling rules, the labeling app and the review app.

:class:`PreparedFrame` holds a frame's finite points, colours and what the browser is sent
(positions relative to an origin in float16, :func:`relative_float16`; colours by depth,
:func:`depth_colors`), computed once. :class:`FrameCache` keeps a few of them in an LRU cache
and reads the frame a user will likely open next on one background thread, so a frame switch
rarely waits for the store; its owner passes the function that reads a frame.
"""

from __future__ import annotations

import collections
import threading
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from typing import Any, Callable

import numpy as np

__all__ = ["FrameCache", "PreparedFrame", "cloud_origin", "depth_colors", "grid_spacing", "median_spacing", "relative_float16"]


@dataclass(frozen=True)
class PreparedFrame:
    """A frame ready to draw: finite points (M,3) float32 m (camera frame), their RGB (M,3)
    uint8 or None, and the points' centroid (3,) m."""

    frame_id: str
    points: np.ndarray
    rgb: np.ndarray | None
    centroid: np.ndarray
    _depth: list = field(default_factory=list, repr=False)
    _display: list = field(default_factory=list, repr=False)
    _spacing: list = field(default_factory=list, repr=False)
    _bounds: list = field(default_factory=list, repr=False)

    @classmethod
    def of(cls, frame_id: str, frame: Any) -> "PreparedFrame":
        """From a store frame (``points`` (N,3) m, ``colors`` (N,3) or None, ``valid`` (N,))."""
        valid = frame.valid
        pts = np.ascontiguousarray(frame.points[valid], dtype=np.float32)
        rgb = None if frame.colors is None else np.ascontiguousarray(frame.colors[valid])
        centroid = pts.mean(axis=0).astype(np.float64) if len(pts) else np.array([0.0, 0.0, 1.0])
        prep = cls(frame_id, pts, rgb, centroid)
        if getattr(frame, "shape", None) is not None:
            prep._spacing.append(grid_spacing(frame.points, frame.valid, frame.shape))
        prep.colors("rgb")  # a cloud without RGB is drawn by depth: colour it here, off the draw path
        prep.spacing, prep.bounds, prep.display  # likewise (the prefetch thread pays, not the frame switch)
        return prep

    @property
    def spacing(self) -> float:
        """The cloud's median point spacing (m): the median distance from a sample of points to
        their nearest neighbour (computed once)."""
        if not self._spacing:
            self._spacing.append(median_spacing(self.points))
        return self._spacing[0]

    @property
    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """(lo, hi) (3,) m: the box of the finite points (the sensor origin where there are none)."""
        if not self._bounds:
            if len(self.points):
                self._bounds.append(_box(self.points))
            else:
                self._bounds.append((np.zeros(3), np.zeros(3)))
        return self._bounds[0]

    @property
    def display(self) -> tuple[np.ndarray, np.ndarray]:
        """(positions (M,3) float16 relative to the origin, origin (3,) m): what the browser
        is sent (:func:`annotator.app.scene.draw_cloud` draws it), computed once."""
        if not self._display:
            origin = cloud_origin(self.points)
            self._display.append((relative_float16(self.points, origin), origin))
        return self._display[0]

    def colors(self, mode: str) -> np.ndarray:
        """(M,3) uint8: the RGB (``mode="rgb"``, by depth where the cloud has none) or by depth."""
        if mode == "depth" or self.rgb is None:
            if not self._depth:
                self._depth.append(depth_colors(self.points))
            return self._depth[0]
        return self.rgb


def depth_colors(points: np.ndarray, lo: float | None = None, hi: float | None = None) -> np.ndarray:
    """(N,3) uint8 colours by depth z (m): near = yellow, far = purple (a viridis-like ramp).

    ``lo``/``hi`` default to the 2nd and 98th percentile of z, so flying pixels don't squash
    the ramp. Non-finite points get grey.
    """
    z = np.asarray(points, dtype=np.float32)[:, 2]
    finite = np.isfinite(z)
    if lo is None or hi is None:
        if finite.any():
            p_lo, p_hi = np.percentile(z[finite], [2.0, 98.0])
        else:
            p_lo, p_hi = 0.0, 1.0
        lo = float(p_lo) if lo is None else lo
        hi = float(p_hi) if hi is None else hi
    t = np.clip((np.nan_to_num(z, nan=hi) - lo) / max(hi - lo, 1e-6), 0.0, 1.0)
    # Piecewise-linear viridis approximation, reversed so near points are bright.
    stops = np.array([[253, 231, 37], [94, 201, 98], [33, 145, 140], [59, 82, 139], [68, 1, 84]], dtype=np.float32)
    pos = t * (len(stops) - 1)
    i = np.minimum(pos.astype(np.int64), len(stops) - 2)
    f = (pos - i)[:, None]
    rgb = stops[i] * (1.0 - f) + stops[i + 1] * f
    rgb[~finite] = 128.0
    return rgb.astype(np.uint8)


def cloud_origin(points: np.ndarray) -> np.ndarray:
    """The point (3,) m a cloud is sent relative to: the middle of its bounding box, so that
    float16 positions (10-bit mantissa) keep ~0.5 mm within 2 m of it (a Kinect's own depth
    noise is several mm there). The origin (0, 0, 0) for an empty cloud."""
    pts = np.asarray(points, dtype=np.float32)
    if len(pts) == 0:
        return np.zeros(3)
    lo, hi = _box(pts)
    return (lo + hi) / 2.0


def _box(points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(lo, hi) (3,) float64 m of (N,3) points, N > 0, column by column: numpy's axis-0 min / max
    of an (N,3) array walks it with stride 3 and took 11 ms on a 512x424 frame, these 0.5 ms."""
    cols = [points[:, k] for k in range(3)]
    return np.array([c.min() for c in cols], dtype=np.float64), np.array([c.max() for c in cols], dtype=np.float64)


def relative_float16(points: np.ndarray, origin: np.ndarray) -> np.ndarray:
    """(N,3) float16 positions of ``points`` (m) relative to ``origin``, as the browser gets them."""
    return (np.asarray(points, dtype=np.float32) - np.asarray(origin, dtype=np.float32)).astype(np.float16)


def _nn_dist2(queries: np.ndarray, qidx: np.ndarray | None, cands: np.ndarray) -> np.ndarray:
    """Squared distance from each query (Q,3) to its nearest candidate (brute force), skipping
    the query itself (its index ``qidx`` into ``cands``)."""
    d2 = ((cands[None, :, :] - queries[:, None, :]) ** 2).sum(axis=2)
    if qidx is not None:
        d2[np.arange(len(queries)), qidx] = np.inf
    return d2.min(axis=1)


def grid_spacing(points: np.ndarray, valid: np.ndarray, shape: tuple[int, int]) -> float:
    """Median point spacing (m) of an organized cloud (H*W,3): for each valid pixel, the
    distance to its nearer valid right or lower neighbour (a Kinect pixel's nearest neighbours
    are on the grid, so this is the nearest-neighbour median at a few ms for 512x424)."""
    h, w = (int(v) for v in shape)
    pts = np.asarray(points, dtype=np.float32).reshape(h, w, 3)
    ok = np.asarray(valid, dtype=bool).reshape(h, w)
    d = pts[:, 1:] - pts[:, :-1]
    dx = np.einsum("ijk,ijk->ij", d, d)  # squared: one square root, of the median, at the end
    dx[~(ok[:, 1:] & ok[:, :-1])] = np.inf
    d = pts[1:] - pts[:-1]
    dy = np.einsum("ijk,ijk->ij", d, d)
    dy[~(ok[1:] & ok[:-1])] = np.inf
    best = np.full((h, w), np.inf, dtype=np.float32)
    best[:, :-1] = dx
    best[:-1] = np.minimum(best[:-1], dy)
    finite = best[np.isfinite(best)]
    spacing = float(np.sqrt(np.median(finite))) if len(finite) else 0.0
    return spacing if np.isfinite(spacing) and spacing > 0 else median_spacing(np.asarray(points)[np.asarray(valid, bool)])


def median_spacing(points: np.ndarray, samples: int = 128, seed: int = 0) -> float:
    """Median nearest-neighbour distance (m) of ``samples`` points drawn from ``points`` (N,3);
    5 mm for a cloud of fewer than two points.

    The neighbours are searched in a voxel grid sized from a first guess on a 4,096-point
    subset (on a surface the spacing scales with one over the square root of the density), so
    a 512x424 frame costs tens of milliseconds, not a brute-force pass over every point.
    """
    pts = np.asarray(points, dtype=np.float64)
    n = len(pts)
    if n < 2:
        return 0.005
    rng = np.random.default_rng(seed)
    sub = pts[rng.choice(n, size=min(n, 4096), replace=False)]
    k = min(samples, len(sub))
    guess = float(np.sqrt(np.median(_nn_dist2(sub[:k], np.arange(k), sub)))) * np.sqrt(len(sub) / n)
    if n <= 4096:
        spacing = guess
    else:
        h = max(4.0 * guess, 1e-5)
        lo = pts.min(axis=0)
        cells = np.floor((pts - lo) / h).astype(np.int64) + 1
        dims = cells.max(axis=0) + 2
        keys = (cells[:, 0] * dims[1] + cells[:, 1]) * dims[2] + cells[:, 2]
        order = np.argsort(keys, kind="stable")
        skeys = keys[order]
        qi = rng.choice(n, size=min(samples, n), replace=False)
        off = np.stack(np.meshgrid([-1, 0, 1], [-1, 0, 1], [-1, 0, 1], indexing="ij"), -1).reshape(-1, 3)
        nb = cells[qi][:, None, :] + off[None]
        nkeys = (nb[..., 0] * dims[1] + nb[..., 1]) * dims[2] + nb[..., 2]
        left = np.searchsorted(skeys, nkeys, side="left")
        right = np.searchsorted(skeys, nkeys, side="right")
        best = np.full(len(qi), np.inf)
        for j, i in enumerate(qi):
            idx = np.concatenate([order[a:b] for a, b in zip(left[j], right[j]) if b > a])
            idx = idx[idx != i]
            if len(idx):
                best[j] = float(((pts[idx] - pts[i]) ** 2).sum(axis=1).min())
        finite = best[np.isfinite(best)]
        spacing = float(np.sqrt(np.median(finite))) if len(finite) else guess
    return spacing if np.isfinite(spacing) and spacing > 0 else 0.005


class FrameCache:
    """An LRU cache of ``size`` prepared frames with one prefetch thread (none if not
    ``prefetch``). ``read(frame_id)`` reads a store frame (raising AnnotatorError when it
    cannot be read); its owner calls :meth:`close` when it shuts down."""

    def __init__(
        self, read: Callable[[str], Any], size: int, *, prefetch: bool = True, thread_name: str = "annotator-prefetch"
    ) -> None:
        self._read = read
        self._cache: collections.OrderedDict[str, PreparedFrame] = collections.OrderedDict()
        self.size = max(1, int(size))
        self._cache_lock = threading.Lock()
        self._read_lock = threading.Lock()  # one reader at a time: a prefetch of the same frame finishes first
        self._pending: set[str] = set()
        self._prefetcher = ThreadPoolExecutor(max_workers=1, thread_name_prefix=thread_name) if prefetch else None

    def _cached(self, frame_id: str) -> PreparedFrame | None:
        with self._cache_lock:
            hit = self._cache.get(frame_id)
            if hit is not None:
                self._cache.move_to_end(frame_id)
            return hit

    def prepared(self, frame_id: str) -> PreparedFrame:
        """The frame's finite points and colours, from the cache (read from the store on a miss)."""
        hit = self._cached(frame_id)
        if hit is not None:
            return hit
        with self._read_lock:
            hit = self._cached(frame_id)
            if hit is not None:
                return hit
            prep = PreparedFrame.of(frame_id, self._read(frame_id))
            with self._cache_lock:
                self._cache[frame_id] = prep
                while len(self._cache) > self.size:
                    self._cache.popitem(last=False)
            return prep

    def prefetch(self, frame_id: str) -> None:
        """Read ``frame_id`` into the cache in the background (the frame a user will likely open next)."""
        if self._prefetcher is None:
            return
        with self._cache_lock:
            if frame_id in self._cache or frame_id in self._pending:
                return
            self._pending.add(frame_id)
        try:
            self._prefetcher.submit(self._prefetch_quietly, frame_id)
        except RuntimeError:  # shut down
            with self._cache_lock:
                self._pending.discard(frame_id)

    def _prefetch_quietly(self, frame_id: str) -> None:
        try:
            self.prepared(frame_id)
        except Exception:  # a real read error surfaces when the frame is opened
            pass
        finally:
            with self._cache_lock:
                self._pending.discard(frame_id)

    def clear(self) -> None:
        """Forget every cached frame, once the prefetches queued so far are done (the next
        :meth:`prepared` reads again)."""
        if self._prefetcher is not None:
            try:
                self._prefetcher.submit(lambda: None).result()  # one worker: runs after them
            except RuntimeError:  # closed
                pass
        with self._cache_lock:
            self._cache.clear()

    def close(self) -> None:
        """Stop the prefetch thread (waits for a read in progress; cancels queued ones)."""
        if self._prefetcher is not None:
            self._prefetcher.shutdown(wait=True, cancel_futures=True)
