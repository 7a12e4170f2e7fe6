"""Camera views that frame what a labeler works on, free of viser.

Every view looks at a sphere (a cloud's robust bounding sphere, or an ROI's crop sphere) so that
it fills most of the part of the browser window that the control panel leaves free, and is
centred there. Camera-frame conventions (Kinect): x right, y down, z forward; the sensor looks
along +z, so "from the sensor's side" means looking along +z with y down. Lengths in metres,
angles in radians.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["KINECT_VFOV", "PANEL_FRACTION", "View", "cloud_sphere", "fit_cloud", "fit_sphere", "panel_fraction", "side_view"]

#: Vertical field of view of the Kinect V2 depth camera (424 rows, fy = 365.5 px).
KINECT_VFOV = float(2.0 * np.arctan(212.0 / 365.5))
#: Width (CSS px, with its margin) of viser's control panel at control_width="large", on the right.
PANEL_WIDTH_PX = 400
#: The fraction of the window's width that panel covers when the width is unknown (1280 px).
PANEL_FRACTION = PANEL_WIDTH_PX / 1280
#: The sphere's angular radius as a fraction of the free half-extent.
FILL = 0.8

SENSOR_FORWARD = np.array([0.0, 0.0, 1.0])
SENSOR_UP = np.array([0.0, -1.0, 0.0])


@dataclass(frozen=True)
class View:
    """A camera: ``position`` and ``look_at`` (3,) m, ``up`` (3,) unit, vertical ``fov`` rad."""

    position: np.ndarray
    look_at: np.ndarray
    up: np.ndarray
    fov: float


def panel_fraction(image_width_px: float) -> float:
    """The fraction of a ``image_width_px`` wide view that the control panel covers (at most
    half; :data:`PANEL_FRACTION` when the width is not known yet)."""
    w = float(image_width_px)
    return min(0.5, PANEL_WIDTH_PX / w) if np.isfinite(w) and w > 0 else PANEL_FRACTION


def cloud_sphere(points: np.ndarray) -> tuple[np.ndarray, float]:
    """A robust bounding sphere of a cloud (N,3) m: the centre and half-diagonal of the box
    between the 2nd and 98th percentile of each axis, so flying pixels don't set the view."""
    pts = np.asarray(points, dtype=np.float64)
    if len(pts) == 0:
        return np.array([0.0, 0.0, 1.0]), 0.5
    lo, hi = np.percentile(pts, [2.0, 98.0], axis=0)
    return (lo + hi) / 2.0, max(float(np.linalg.norm(hi - lo)) / 2.0, 0.01)


def fit_sphere(
    center: np.ndarray,
    radius: float,
    *,
    forward: np.ndarray = SENSOR_FORWARD,
    up: np.ndarray = SENSOR_UP,
    fov: float = KINECT_VFOV,
    aspect: float = 16.0 / 9.0,
    panel_fraction: float = PANEL_FRACTION,
) -> View:
    """Look along ``forward`` at the sphere (``center``, ``radius``) so that it fills
    :data:`FILL` of the free part of the view (the window less the panel on the right) and sits
    in its middle. The camera looks parallel to ``forward``; its look-at point (the orbit pivot)
    lies on the view axis at the sphere's depth."""
    c = np.asarray(center, dtype=np.float64).reshape(3)
    right, u, f = _basis(forward, up)
    free = 1.0 - float(panel_fraction)
    t_v = float(np.tan(fov / 2.0))
    t_h = t_v * float(aspect)
    half = min(t_v, t_h * free)  # the free region's half extent, as a tangent
    d = float(radius) / float(np.sin(np.arctan(FILL * half)))
    x_c = free - 1.0  # the free region's centre in normalised device x (the panel is at +1)
    position = c - f * d - right * (x_c * d * t_h)
    return View(position, position + f * d, u, float(fov))


def _basis(forward: np.ndarray, up: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    f = np.asarray(forward, dtype=np.float64).reshape(3)
    f = f / np.linalg.norm(f)
    u = np.asarray(up, dtype=np.float64).reshape(3)
    u = u - (u @ f) * f
    u = u / np.linalg.norm(u)
    return np.cross(f, u), u, f


def fit_cloud(
    points: np.ndarray,
    *,
    forward: np.ndarray = SENSOR_FORWARD,
    up: np.ndarray = SENSOR_UP,
    fov: float = KINECT_VFOV,
    aspect: float = 16.0 / 9.0,
    panel_fraction: float = PANEL_FRACTION,
) -> View:
    """Look along ``forward`` at a cloud (N,3) m so that the box between the 2nd and 98th
    percentile of its points (in the view's axes; flying pixels don't set the view) fills
    :data:`FILL` of the free part of the view at its front face, centred there. A flat scene
    (a room, a head from the front) fills the view, which its bounding sphere would not."""
    pts = np.asarray(points, dtype=np.float64)
    if len(pts) == 0:
        return fit_sphere(np.array([0.0, 0.0, 1.0]), 0.5, forward=forward, up=up, fov=fov, aspect=aspect, panel_fraction=panel_fraction)
    right, u, f = _basis(forward, up)
    local = pts @ np.stack([right, u, f], axis=1)
    lo, hi = np.percentile(local, [2.0, 98.0], axis=0)
    half_w, half_h = max((hi[0] - lo[0]) / 2.0, 0.005), max((hi[1] - lo[1]) / 2.0, 0.005)
    free = 1.0 - float(panel_fraction)
    t_v = float(np.tan(fov / 2.0))
    t_h = t_v * float(aspect)
    d = max(half_w / (FILL * t_h * free), half_h / (FILL * t_v))
    x_c = free - 1.0
    cx, cy = (lo[0] + hi[0]) / 2.0, (lo[1] + hi[1]) / 2.0
    position = right * (cx - x_c * d * t_h) + u * cy + f * (lo[2] - d)
    return View(position, position + f * (d + (hi[2] - lo[2]) / 2.0), u, float(fov))


def side_view(center: np.ndarray, radius: float, side: str, **kw: float) -> View:
    """From the cloud's left (``side="left"``: camera at -x looking +x) or right, y down."""
    forward = np.array([1.0, 0.0, 0.0]) if side == "left" else np.array([-1.0, 0.0, 0.0])
    return fit_sphere(center, radius, forward=forward, **kw)


def project(view: View, point: np.ndarray, aspect: float) -> tuple[float, float]:
    """Normalised device coordinates (x right, y up, each -1..1 across the window) of ``point``
    in ``view``: for tests and for checking a view frames what it should."""
    right, u, f = _basis(view.look_at - view.position, view.up)
    rel = np.asarray(point, dtype=np.float64) - view.position
    depth = rel @ f
    t_v = np.tan(view.fov / 2.0)
    return float((rel @ right) / (depth * t_v * aspect)), float((rel @ u) / (depth * t_v))
