"""The tool gizmo's math, free of viser: gimbal angles, poses, click picking, update ordering.

The scissor tool sits on three nested transform controls so the annotator is never asked for
the roll about nz (it is not part of the label):

- ``/tool``           translation only (camera-frame axes): its position is P0;
- ``/tool/rx``        rotation about the tool's x-axis only;
- ``/tool/rx/ry``     rotation about the (tilted) y-axis only; the scissor mesh hangs here.

So ``nz = R_tool R_rx R_ry e_z`` and every unit normal is reachable (``rx`` sets the elevation,
``ry`` the azimuth) without a z ring. Positions are metres in the cloud's camera frame,
quaternions (w, x, y, z).
"""

from __future__ import annotations

import threading
from dataclasses import dataclass

import numpy as np

from annotator.geometry import quaternion_to_matrix

__all__ = [
    "GizmoPose",
    "PoseSequencer",
    "gimbal_quaternions",
    "pick_point",
    "roi_center_near",
    "plane_from_gizmos",
]


def _axis_quat(axis: int, angle: float) -> np.ndarray:
    q = np.zeros(4)
    q[0] = np.cos(angle / 2.0)
    q[1 + axis] = np.sin(angle / 2.0)
    return q


def gimbal_quaternions(nz: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Quaternions (w,x,y,z) of the ``rx`` and ``ry`` gizmos that point the tool z-axis along ``nz``.

    ``R_x(a) R_y(b) e_z = (sin b, -sin a cos b, cos a cos b)``, so ``b = asin(nz_x)``,
    ``a = atan2(-nz_y, nz_z)``.
    """
    n = np.asarray(nz, dtype=np.float64).reshape(3)
    n = n / np.linalg.norm(n)
    b = float(np.arcsin(np.clip(n[0], -1.0, 1.0)))
    a = float(np.arctan2(-n[1], n[2])) if np.hypot(n[1], n[2]) > 1e-12 else 0.0
    return _axis_quat(0, a), _axis_quat(1, b)


@dataclass(frozen=True)
class GizmoPose:
    """Local pose of one gizmo relative to its parent: position (3,) m, wxyz (4,)."""

    position: tuple[float, float, float]
    wxyz: tuple[float, float, float, float]


def plane_from_gizmos(tool: GizmoPose, rx: GizmoPose, ry: GizmoPose) -> tuple[np.ndarray, np.ndarray]:
    """P0 (3,) m and unit nz (3,) from the three gizmos' local poses (the chain tool -> rx -> ry)."""
    r_tool = quaternion_to_matrix(np.asarray(tool.wxyz, dtype=np.float64))
    r_rx = quaternion_to_matrix(np.asarray(rx.wxyz, dtype=np.float64))
    r_ry = quaternion_to_matrix(np.asarray(ry.wxyz, dtype=np.float64))
    p_tool = np.asarray(tool.position, dtype=np.float64)
    p0 = p_tool + r_tool @ (np.asarray(rx.position, dtype=np.float64) + r_rx @ np.asarray(ry.position, dtype=np.float64))
    rot = r_tool @ r_rx @ r_ry
    nz = rot[:, 2] / np.linalg.norm(rot[:, 2])
    return p0, nz


class PoseSequencer:
    """Keeps the newest pose per gizmo when updates may be applied out of order.

    Each update carries a sequence number taken where updates are still in arrival order (the
    websocket message order, on viser's event loop); :meth:`apply` ignores any update older than
    the one already applied for that gizmo, so a late thread never overwrites a newer pose.
    """

    def __init__(self) -> None:
        self._lock = threading.Lock()
        self._next = 0
        self._latest: dict[str, tuple[int, GizmoPose]] = {}

    def ticket(self) -> int:
        """The next sequence number (call in arrival order)."""
        with self._lock:
            self._next += 1
            return self._next

    def apply(self, seq: int, gizmo: str, pose: GizmoPose) -> bool:
        """Record ``pose`` for ``gizmo`` unless a newer one was applied; True if it was applied."""
        with self._lock:
            current = self._latest.get(gizmo)
            if current is not None and current[0] >= seq:
                return False
            self._latest[gizmo] = (seq, pose)
            return True

    def set(self, gizmo: str, pose: GizmoPose) -> None:
        """Record a pose the server placed. It keeps the sequence number of the last browser
        update, so any browser update stamped later (it was sent after the user saw this
        placement, or after the action that caused it) still replaces it."""
        with self._lock:
            current = self._latest.get(gizmo)
            self._latest[gizmo] = (current[0] if current is not None else 0, pose)

    def get(self, gizmo: str) -> GizmoPose | None:
        with self._lock:
            current = self._latest.get(gizmo)
            return None if current is None else current[1]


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
    rel = pts - o
    t = rel @ d
    # Squared distances to the ray as |rel x d|^2: no cancellation (|rel|^2 - t^2 in float32
    # loses millimetres at 10 m), no square root per point.
    cross = rel @ np.array([[0.0, -d[2], d[1]], [d[2], 0.0, -d[0]], [-d[1], d[0], 0.0]], dtype=np.float32)
    perp2 = np.einsum("ij,ij->i", cross, cross)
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


def roi_center_near(points: np.ndarray, point: np.ndarray, radius_m: float = 0.05) -> np.ndarray:
    """Centre (3,) m for a new ROI picked at ``point``: the mean of the cloud points within
    ``radius_m`` of it (the ear's local centroid, a steadier crop centre than the click itself,
    and not the annotator's cut point, which a blind second round must not be shown)."""
    pts = np.asarray(points, dtype=np.float64)
    p = np.asarray(point, dtype=np.float64).reshape(3)
    near = pts[np.einsum("ij,ij->i", pts - p, pts - p) <= radius_m * radius_m]
    return near.mean(axis=0) if len(near) else p.copy()
