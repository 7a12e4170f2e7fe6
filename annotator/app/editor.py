"""The plane editor both apps use: the scissor tool and its cutting plane, moved by its own
drag handles (viser's scene-node drags), in the cloud's camera frame (metres).

Nodes under ``NAME``, a frame at P0 whose z-axis is nz (the picture's roll about nz comes
from :func:`annotator.geometry.drawing_rotation`; it is not part of the label):

- ``NAME/scissors``: the scissor mesh, semi-transparent so the ear shows through (H hides it);
- ``NAME/plane/disc``, ``/rim``, ``/nz``: the cutting plane, its outline, the nz arrow;
- ``NAME/p0``: the P0 dot. Drag it to move P0 across the view (in the plane through P0 facing
  the camera); Shift+drag to move it nearer / farther along the line of sight (up = farther),
  so P0 stays under the pointer;
- ``NAME/aim``: the knob at the tip of nz. Drag it to aim nz (P0 stays): nz turns like a
  trackball, about the axis across the drag, by the pointer's travel over the arrow's length
  (the knob follows the pointer while it faces the camera; a pixel is the same angle
  everywhere, so nz is as easy to set across the view as towards it).

The handles catch only drags: viser fires a node drag once a press travels a few pixels, and
a press without motion on a handle is a click on whatever is behind it (the cloud). So the
tool never swallows a click aimed at the cloud (viser's transform controls did: a click on the
expert's cut point grabbed an arrow and placed nothing).

Drags arrive on viser's event loop in message order; the editor computes the pose there,
moves the nodes, and hands ``(p0, nz, phase)`` to ``on_move`` (which queues it on the
browser's worker), so the pose that counts is the last one the browser asked for.
"""

from __future__ import annotations

import threading
from contextlib import nullcontext
from typing import Any, Callable, ContextManager

import numpy as np

from annotator.app import scene as scene_draw
from annotator.app.palette import PALETTE, rim_color
from annotator.geometry import drawing_rotation, matrix_to_quaternion, quaternion_to_matrix

__all__ = ["PlaneEditor", "aim"]

#: Opacity of the disc: a plane someone gave (placed, suggested) and a starting pose.
DISC_OPACITY = {"given": 0.45, "start": 0.25}
#: The scissor mesh's opacity (the ear behind it stays visible).
MESH_OPACITY = 0.45


def rodrigues(v: np.ndarray, axis: np.ndarray, angle: float) -> np.ndarray:
    """``v`` (3,) turned by ``angle`` rad about the unit ``axis``."""
    return v * np.cos(angle) + np.cross(axis, v) * np.sin(angle) + axis * float(axis @ v) * (1.0 - np.cos(angle))


def aim(nz: np.ndarray, forward: np.ndarray, drag: np.ndarray, arm: float) -> np.ndarray:
    """nz (3,) after an aim drag of ``drag`` (m, the pointer's travel on the drag plane, which
    faces the camera): a trackball turn about the axis in that plane across the travel
    (``drag x forward``) by ``|drag| / arm`` rad, so the knob at ``arm`` from P0 keeps under
    the pointer while it faces the camera, and one pixel is the same angle wherever it is."""
    d = np.asarray(drag, dtype=np.float64) - float(np.asarray(drag) @ forward) * forward
    n = float(np.linalg.norm(d))
    if n < 1e-12:
        return np.asarray(nz, dtype=np.float64).copy()
    out = rodrigues(np.asarray(nz, dtype=np.float64), np.cross(d, forward) / n, n / arm)
    return out / np.linalg.norm(out)


class PlaneEditor:
    """A draggable scissor tool under ``name`` in ``scene`` (a viser ``SceneApi``).

    ``on_move(p0, nz, phase)`` is called for every drag of the user (``phase`` "start",
    "update" or "end"); :meth:`place` moves the tool from the server without calling it.
    ``camera()``: the browser's camera as (position (3,), wxyz (4,)) in the scene's frame (a
    drag needs the line of sight). ``atomic``: the client's ``atomic`` (one message batch per
    placement). ``scale``: the handles' size (m): the arrow is 2/3 of it long.
    """

    def __init__(
        self,
        scene: Any,
        name: str = "/tool",
        *,
        on_move: Callable[[np.ndarray, np.ndarray, str], None] | None = None,
        camera: Callable[[], tuple[Any, Any]] | None = None,
        scale: float = 0.12,
        disc_radius: float = 0.05,
        atomic: Callable[[], ContextManager] | None = None,
    ) -> None:
        self.scene = scene
        self.atomic = atomic
        self.name = name
        self.on_move = on_move
        self.camera = camera
        self.disc_radius = float(disc_radius)
        self.arrow_length = float(scale) * 2.0 / 3.0
        self._lock = threading.Lock()
        self._p0 = np.zeros(3)
        self._nz = np.array([0.0, 0.0, 1.0])
        self._drag: dict[str, Any] | None = None
        self.root = scene.add_frame(name, show_axes=False)
        self.mesh = scene_draw.draw_tool(scene, f"{name}/scissors", opacity=MESH_OPACITY)
        amber = PALETTE["p0"]
        self.dot = scene.add_icosphere(f"{name}/p0", radius=scale / 16.0, color=amber, subdivisions=2)
        self.knob = scene.add_icosphere(
            f"{name}/aim", radius=scale / 12.0, color=amber, subdivisions=2, position=(0.0, 0.0, self.arrow_length)
        )
        self.dot.on_drag("left")(self._on_drag("move"))
        self.dot.on_drag("left", modifier="shift")(self._on_drag("depth"))
        self.knob.on_drag("left")(self._on_drag("aim"))
        self._color: tuple[int, int, int] | None = None
        self._plane_nodes: list[Any] = []
        self.set_style(placed=True)

    # ---- the pose ------------------------------------------------------------------------------
    def plane(self) -> tuple[np.ndarray, np.ndarray]:
        """(P0, nz) of the tool as the browser was last told to show it."""
        with self._lock:
            return self._p0.copy(), self._nz.copy()

    def _show(self, p0: np.ndarray, nz: np.ndarray) -> None:
        """Move the nodes to (p0, nz) and remember it (caller holds no lock)."""
        with self._lock:
            self._p0, self._nz = np.array(p0, dtype=np.float64), np.array(nz, dtype=np.float64)
        self.root.position = tuple(float(v) for v in p0)
        self.root.wxyz = tuple(float(v) for v in matrix_to_quaternion(drawing_rotation(nz)))

    def place(self, p0: np.ndarray, nz: np.ndarray) -> None:
        """Put the tool at (p0, nz) in the browser (no ``on_move``)."""
        p0 = np.asarray(p0, dtype=np.float64).reshape(3)
        nz = np.asarray(nz, dtype=np.float64).reshape(3)
        nz = nz / np.linalg.norm(nz)
        cur_p, cur_n = self.plane()
        if np.array_equal(cur_p, p0) and np.array_equal(cur_n, nz):
            return
        with self.atomic() if self.atomic is not None else nullcontext():
            self._show(p0, nz)

    # ---- drags -----------------------------------------------------------------------------------
    def _view(self) -> tuple[np.ndarray, np.ndarray]:
        """The camera's position and rotation (columns: right, down, forward), or a camera at
        the origin looking +z where the browser told none."""
        try:
            pos, wxyz = self.camera() if self.camera is not None else (None, None)
            pos = np.asarray(pos, dtype=np.float64).reshape(3)
            rot = quaternion_to_matrix(np.asarray(wxyz, dtype=np.float64).reshape(4))
            if np.all(np.isfinite(pos)) and np.all(np.isfinite(rot)):
                return pos, rot
        except Exception:
            pass
        return np.zeros(3), np.eye(3)

    def _on_drag(self, kind: str) -> Callable[[Any], Any]:
        async def on_drag(event: Any) -> None:
            phase = str(event.phase)
            end = np.asarray(event.end_position, dtype=np.float64)
            if phase == "start" or self._drag is None:
                p0, nz = self.plane()
                cam, rot = self._view()
                grab = np.asarray(event.start_position, dtype=np.float64)
                self._drag = {"kind": kind, "p0": p0, "nz": nz, "cam": cam, "up": -rot[:, 1], "fwd": rot[:, 2], "grab": grab}
            g = self._drag
            if g["kind"] != kind:  # a modifier changed mid-drag: viser starts a new segment
                g = self._drag = None
                return await on_drag(event)
            if kind == "move":  # (the grab point's offset kept; exact where the grab is P0 itself)
                p0, nz = end + (g["p0"] - g["grab"]), g["nz"]
            elif kind == "depth":
                sight = g["p0"] - g["cam"]
                sight /= np.linalg.norm(sight)
                p0, nz = g["p0"] + float((end - g["grab"]) @ g["up"]) * sight, g["nz"]
            else:
                p0, nz = g["p0"], aim(g["nz"], g["fwd"], end - g["grab"], self.arrow_length)
            if phase == "end":
                self._drag = None
            self._show(p0, nz)
            if self.on_move is not None:
                self.on_move(p0.copy(), nz.copy(), phase)

        return on_drag

    # ---- looks -----------------------------------------------------------------------------------
    def set_style(self, *, placed: bool, suggested: bool = False, color: tuple[int, int, int] | None = None) -> None:
        """The plane's colour (:mod:`annotator.app.palette`): placed for a pose the labeler
        gave, suggested for a model's suggestion nobody acted on, start for a starting pose
        nobody placed; ``color`` overrides (review's own roles)."""
        color = color or PALETTE["placed" if placed else "suggested" if suggested else "start"]
        if color == self._color:
            return
        self._color = color
        given = placed or suggested or color != PALETTE["start"]
        base = f"{self.name}/plane"
        verts, faces = scene_draw.disc_mesh(np.zeros(3), np.array([0.0, 0.0, 1.0]), self.disc_radius)
        self._plane_nodes = [
            self.scene.add_mesh_simple(f"{base}/disc", vertices=verts, faces=faces, color=color,
                                       opacity=DISC_OPACITY["given" if given else "start"], side="double",
                                       cast_shadow=False, receive_shadow=False),
            scene_draw.draw_rim(self.scene, f"{base}/rim", np.zeros(3), np.array([0.0, 0.0, 1.0]), self.disc_radius,
                                color=rim_color(color)),
            self.scene.add_arrows(f"{base}/nz", points=np.array([[[0.0, 0.0, 0.0], [0.0, 0.0, self.arrow_length]]], dtype=np.float32),
                                  colors=color, shaft_radius=0.003, head_radius=0.007, head_length=0.015),
        ]

    @property
    def visible(self) -> bool:
        return bool(self.root.visible)

    @visible.setter
    def visible(self, value: bool) -> None:
        self.root.visible = bool(value)

    def show_mesh(self, show: bool) -> None:
        """Show or hide the scissor mesh; the disc, the dot, the arrow and the knob stay."""
        self.mesh.visible = bool(show)

    @property
    def mesh_shown(self) -> bool:
        return bool(self.mesh.visible)
