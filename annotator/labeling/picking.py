"""Click picking: which cloud point a click ray means, where a new ROI goes, and the checks of
a ray or a tool pose a front end sends. Positions are metres in the cloud's camera frame. (The
tool's drag handles are in :mod:`annotator.app.editor`.)"""

from __future__ import annotations

from typing import Any

import numpy as np

__all__ = ["as_pose", "as_ray", "pick_point", "roi_center_near", "under_pointer"]


def _two_vectors(a: Any, b: Any) -> tuple[np.ndarray, np.ndarray] | None:
    try:
        return np.asarray(a, dtype=np.float64).reshape(3), np.asarray(b, dtype=np.float64).reshape(3)
    except (TypeError, ValueError):
        return None


def as_ray(origin: Any, direction: Any) -> tuple[np.ndarray, np.ndarray] | str:
    """A click ray as float64 (3,) origin and direction (any length, not zero), or why it is
    malformed."""
    ray = _two_vectors(origin, direction)
    if ray is None:
        return "ray not 3 numbers"
    o, d = ray
    if not (np.all(np.isfinite(o)) and np.all(np.isfinite(d))) or not np.linalg.norm(d) > 0:
        return "ray not finite"
    return o, d


def as_pose(p0: Any, nz: Any) -> tuple[np.ndarray, np.ndarray] | str:
    """A tool pose as float64 (3,) P0 (m) and unit nz, or why it is malformed."""
    pose = _two_vectors(p0, nz)
    if pose is None:
        return "not 3 numbers each"
    p, n = pose
    norm = float(np.linalg.norm(n)) if np.all(np.isfinite(n)) else 0.0
    if not np.all(np.isfinite(p)) or not norm > 1e-9:
        return "not finite"
    return p, n / norm


def pick_point(
    points: np.ndarray,
    origin: np.ndarray,
    direction: np.ndarray,
    tolerance_m: float,
) -> tuple[int | None, float]:
    """The cloud point a click ray means, and how far the nearest point is from the ray (m).

    A click is taken when the ray passes within ``tolerance_m`` of *some* point in front of the
    camera (the nearest point's distance to the ray, a metric test that does not grow with
    distance). Among the points within the tolerance the front-most surface wins (the points
    at most ``tolerance_m`` behind the front-most one), so a click never picks a point behind
    the surface it hit; on that surface, the point nearest the ray. ``points`` (N,3) m,
    finite; ``origin`` the camera position, ``direction`` the ray (any length). Returns (index or None, nearest distance); None with distance inf when
    no point lies in front of the camera, None with the distance when it exceeds the tolerance.
    """
    pts = np.asarray(points, dtype=np.float32)
    o = np.asarray(origin, dtype=np.float32).reshape(3)
    d = np.asarray(direction, dtype=np.float32).reshape(3)
    norm = float(np.linalg.norm(d))
    if len(pts) == 0 or not np.isfinite(norm) or norm == 0.0:
        return None, float("inf")
    d = d / norm
    # Elementwise, no BLAS call (a threaded gemv stalls for tens of ms on a busy machine).
    # Squared distances to the ray as |rel x d|^2: no cancellation (|rel|^2 - t^2 in float32
    # loses millimetres at 10 m), no square root per point.
    rel = pts - o
    x, y, z = rel[:, 0], rel[:, 1], rel[:, 2]
    t = x * d[0] + y * d[1] + z * d[2]
    cx, cy, cz = y * d[2] - z * d[1], z * d[0] - x * d[2], x * d[1] - y * d[0]
    perp2 = cx * cx
    perp2 += cy * cy
    perp2 += cz * cz
    perp2[t <= 1e-4] = np.inf  # behind (or at) the camera
    best = float(np.sqrt(np.min(perp2)))
    if not np.isfinite(best):
        return None, float("inf")
    tol = float(tolerance_m)
    if best > tol:
        return None, best
    near = np.flatnonzero(perp2 <= tol * tol)
    tn = t[near]
    front = near[tn <= float(tn.min()) + tol]
    return int(front[np.argmin(perp2[front])]), best


def under_pointer(point: np.ndarray, origin: np.ndarray, direction: np.ndarray) -> np.ndarray:
    """Where a click ray (``origin``, ``direction``: any length) means P0 to go, given the cloud
    point it picked: the ray's point at that point's depth (its foot on the ray), (3,) m. P0
    lands under the pointer, on the surface the ray hit, not on the sample beside it (up to
    half a spacing off, 3 at an edge), so a Shift+drag along the line of sight after the click
    moves it along the very ray the labeler aimed through the cut."""
    o = np.asarray(origin, dtype=np.float64).reshape(3)
    d = np.asarray(direction, dtype=np.float64).reshape(3)
    d = d / np.linalg.norm(d)
    return o + float((np.asarray(point, dtype=np.float64).reshape(3) - o) @ d) * d


def roi_center_near(points: np.ndarray, point: np.ndarray, radius_m: float = 0.05) -> np.ndarray:
    """Centre (3,) m for a new ROI picked at ``point``: the mean of the cloud points within
    ``radius_m`` of it (the ear's local centroid, a steadier crop centre than the click itself,
    and not the annotator's cut point, which a blind second round must not be shown)."""
    pts = np.asarray(points, dtype=np.float64)
    p = np.asarray(point, dtype=np.float64).reshape(3)
    near = pts[np.einsum("ij,ij->i", pts - p, pts - p) <= radius_m * radius_m]
    return near.mean(axis=0) if len(near) else p.copy()
