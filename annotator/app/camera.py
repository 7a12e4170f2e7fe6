"""The desktop app's camera: the views of :mod:`annotator.app.views` applied to a browser."""

from __future__ import annotations

from typing import Any, Callable

import numpy as np

from annotator.app import views
from annotator.labeling.session import CLICK_SPACINGS
from annotator.labeling.picking import pick_point

__all__ = ["DesktopCamera", "apply_view", "view_shape"]


def view_shape(client: Any, dpr: float = 1.0) -> dict:
    """The keyword arguments of :mod:`annotator.app.views`' fits for ``client``'s window: the
    Kinect V2's vertical field of view, the window's aspect and the share the panel covers.
    The camera's image width is in device pixels, the panel's in CSS pixels: ``dpr`` (the
    page's device pixel ratio, pinned by ``page.js``) converts."""
    try:
        aspect = float(client.camera.aspect)
        width = float(client.camera.image_width) / float(dpr)
    except Exception:
        aspect, width = 16.0 / 9.0, 0.0
    if not (np.isfinite(aspect) and aspect > 0.1):
        aspect = 16.0 / 9.0
    return dict(fov=views.KINECT_VFOV, aspect=aspect, panel_fraction=views.panel_fraction(width))


def apply_view(client: Any, view: views.View) -> None:
    """Put ``client``'s camera at ``view`` (one message batch)."""
    cam = client.camera
    with client.atomic():
        cam.up_direction = tuple(float(v) for v in view.up)
        cam.fov = view.fov
        cam.position = tuple(float(v) for v in view.position)  # before look_at: its setter drags look_at along
        cam.look_at = tuple(float(v) for v in view.look_at)


class DesktopCamera:
    """One browser's camera (``client.camera``), framing what ``state()`` (the session's
    latest :class:`~annotator.labeling.state.SessionState`) shows."""

    def __init__(self, client: Any, state: Callable[[], Any], dpr: float = 1.0) -> None:
        self.client = client
        self.state = state
        self.dpr = float(dpr)
        self.last_view: views.View | None = None

    def _target(self) -> tuple[np.ndarray, float]:
        """The selected ROI's crop sphere, else the cloud's robust bounding sphere."""
        st = self.state()
        assert st is not None
        if st.crop_center is not None:
            return st.crop_center, st.crop_radius_m
        return views.cloud_sphere(st.frame.points)

    def preset(self, which: str) -> None:
        """``sensor``: fit the ROI's crop sphere (else the cloud) from the sensor's side;
        ``left`` / ``right``: the same from -x / +x. Centred in the view the panel leaves free."""
        if self.state() is None:
            return
        st = self.state()
        center, radius = self._target()
        kw = view_shape(self.client, self.dpr)
        if which != "sensor":
            view = views.side_view(center, radius, which, **kw)
        elif st.crop_center is not None:
            view = views.fit_sphere(center, radius, **kw)
        else:
            view = views.fit_cloud(st.frame.points, **kw)
        self.apply_view(view)

    def apply_view(self, view: views.View) -> None:
        apply_view(self.client, view)
        self.last_view = view

    def orbit_about_tool(self) -> None:
        """Close-up: orbit about the tool's P0, seen from the sensor's side."""
        st = self.state()
        if st is None or st.tool_p0 is None:
            return
        p0 = st.tool_p0
        back = p0 - 0.35 * views.SENSOR_FORWARD
        self.apply_view(views.View(back, p0.copy(), views.SENSOR_UP.copy(), views.KINECT_VFOV))

    def orbit_about_ray(self, origin: np.ndarray, direction: np.ndarray) -> None:
        st = self.state()
        if st is None:
            return
        i, _miss = pick_point(st.frame.points, origin, direction, CLICK_SPACINGS * st.frame.spacing)
        if i is not None:  # the background: the pivot stays
            self.client.camera.look_at = tuple(float(v) for v in st.frame.points[i])
