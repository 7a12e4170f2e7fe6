"""The plane editor both apps use: the scissor mesh on a gizmo, and its cutting plane.

The tool sits on three nested transform controls (see :mod:`annotator.app.tool`): ``NAME``
moves P0, ``NAME/rx`` and ``NAME/rx/ry`` tilt nz; there is no ring for the roll about nz, which
is not part of the label. The mesh, the disc, the P0 dot and the nz arrow hang under ``ry``.
Coordinates are the cloud's camera frame (metres), the one display frame of both apps.

Drags arrive as viser events on its event loop, in message order; the editor folds each into
the chain's pose there and hands ``(p0, nz, phase)`` to ``on_move`` (which queues it on the
browser's worker), so the pose that counts is the last one the browser sent.
"""

from __future__ import annotations

from contextlib import nullcontext
from typing import Any, Callable, ContextManager

import numpy as np

from annotator.app import scene as scene_draw
from annotator.app.tool import GizmoPose, PoseSequencer, gimbal_quaternions, plane_from_gizmos

__all__ = ["PlaneEditor"]

#: Colours of the plane: a pose the labeler placed, a starting pose nobody placed yet, and a
#: model's suggestion nobody has acted on.
PLACED = (230, 40, 40)
UNPLACED = (150, 150, 150)
SUGGESTED = (60, 110, 235)


class PlaneEditor:
    """A draggable scissor tool under ``name`` in ``scene`` (a viser ``SceneApi``).

    ``on_move(p0, nz, phase)`` is called for every drag of the user (``phase`` "start",
    "update" or "end"); :meth:`place` moves the tool from the server without calling it.
    ``atomic``: the client's ``atomic`` (one message batch per placement).
    """

    def __init__(
        self,
        scene: Any,
        name: str = "/tool",
        *,
        on_move: Callable[[np.ndarray, np.ndarray, str], None] | None = None,
        scale: float = 0.12,
        disc_radius: float = 0.05,
        atomic: Callable[[], ContextManager] | None = None,
    ) -> None:
        self.scene = scene
        self.atomic = atomic
        self.name = name
        self.on_move = on_move
        self.disc_radius = float(disc_radius)
        self.poses = PoseSequencer()
        kw = dict(depth_test=False, line_width=3.0)
        self.g_tool = scene.add_transform_controls(name, scale=scale, disable_rotations=True, **kw)
        self.g_rx = scene.add_transform_controls(
            f"{name}/rx", scale=scale * 4 / 3, active_axes=(False, True, True), disable_axes=True, disable_sliders=True, **kw
        )
        self.g_ry = scene.add_transform_controls(
            f"{name}/rx/ry", scale=scale * 13 / 12, active_axes=(True, False, True), disable_axes=True, disable_sliders=True, **kw
        )
        self.mesh = scene_draw.draw_tool(scene, f"{name}/rx/ry/scissors")
        self._color: tuple[int, int, int] | None = None
        self.plane_nodes: scene_draw.PlaneNodes | None = None
        self.set_style(placed=True)
        for gizmo, handle in (("tool", self.g_tool), ("rx", self.g_rx), ("ry", self.g_ry)):
            self.poses.set(gizmo, GizmoPose(tuple(map(float, handle.position)), tuple(map(float, handle.wxyz))))
            handle.on_update(self._make_callback(gizmo))

    def _make_callback(self, gizmo: str) -> Callable[[Any], Any]:
        async def on_update(event: Any) -> None:
            if event.client_id is None:
                return
            t = event.target
            self.poses.apply(self.poses.ticket(), gizmo, GizmoPose(tuple(map(float, t.position)), tuple(map(float, t.wxyz))))
            if self.on_move is not None:
                p0, nz = self.plane()
                self.on_move(p0, nz, str(getattr(event, "phase", "update")))

        return on_update

    def plane(self) -> tuple[np.ndarray, np.ndarray]:
        """(P0, nz) of the tool as the browser last showed it."""
        return plane_from_gizmos(self.poses.get("tool"), self.poses.get("rx"), self.poses.get("ry"))

    def place(self, p0: np.ndarray, nz: np.ndarray) -> None:
        """Put the tool at (p0, nz) in the browser."""
        q_rx, q_ry = gimbal_quaternions(nz)
        placed = {
            "tool": GizmoPose(tuple(float(v) for v in p0), (1.0, 0.0, 0.0, 0.0)),
            "rx": GizmoPose((0.0, 0.0, 0.0), tuple(map(float, q_rx))),
            "ry": GizmoPose((0.0, 0.0, 0.0), tuple(map(float, q_ry))),
        }
        if all(self.poses.get(g) == pose for g, pose in placed.items()):
            return
        with self.atomic() if self.atomic is not None else nullcontext():
            for handle, g in ((self.g_tool, "tool"), (self.g_rx, "rx"), (self.g_ry, "ry")):
                handle.position = placed[g].position
                handle.wxyz = placed[g].wxyz
        for g, pose in placed.items():
            self.poses.set(g, pose)

    def set_style(self, *, placed: bool, suggested: bool = False, color: tuple[int, int, int] | None = None) -> None:
        """Red plane for a pose the labeler gave, grey for a starting pose nobody placed, blue
        for a model's suggestion nobody acted on; ``color`` overrides (review's own colours)."""
        color = color or (PLACED if placed else SUGGESTED if suggested else UNPLACED)
        if color == self._color:
            return
        self._color = color
        self.plane_nodes = scene_draw.draw_plane(
            self.scene, f"{self.name}/rx/ry/plane", np.zeros(3), np.array([0.0, 0.0, 1.0]),
            color=color, radius=self.disc_radius, opacity=0.35 if placed or suggested else 0.2,
        )

    @property
    def visible(self) -> bool:
        return bool(self.g_tool.visible)

    @visible.setter
    def visible(self, value: bool) -> None:
        self.g_tool.visible = bool(value)

    def show_mesh(self, show: bool) -> None:
        """Show or hide the scissor mesh; the disc, the dot and the arrow stay."""
        self.mesh.visible = bool(show)

    @property
    def mesh_shown(self) -> bool:
        return bool(self.mesh.visible)

