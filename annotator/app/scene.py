"""Scene drawing shared by the labeling app and the review app.

Every function takes a viser ``SceneApi`` (``client.scene`` for per-browser content, or
``server.scene``), a scene-node name, and geometry in the cloud's camera frame (metres;
Kinect convention: x right, y down, z forward). Each returns the handle(s) it created, and
re-drawing under the same name replaces the old node (viser removes same-name nodes), so
callers that redraw per frame do not accumulate scene data.
"""

from __future__ import annotations

import functools
import io
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from annotator.app.palette import PALETTE, rim_color
from annotator.errors import AnnotatorError
from annotator.labeling.frames import cloud_origin, depth_colors, relative_float16
from annotator.model.crop import DEFAULT_RADIUS_M

if TYPE_CHECKING:  # pragma: no cover
    import viser

__all__ = [
    "SCISSOR_GLB",
    "PlaneNodes",
    "cloud_colors",
    "draw_cloud",
    "draw_crop_sphere",
    "draw_plane",
    "draw_rim",
    "draw_tool",
    "remove_nodes",
    "scissor_glb_bytes",
]

#: The scissor mesh, package data of ``annotator`` (tool frame: origin = P0, +z = nz, metres).
SCISSOR_GLB = Path(__file__).resolve().parents[1] / "assets" / "scissors.glb"



@functools.lru_cache(maxsize=1)
def scissor_glb_bytes(path: Path = SCISSOR_GLB) -> bytes:
    """The scissor mesh as GLB bytes (read once)."""
    try:
        return Path(path).read_bytes()
    except OSError as exc:
        raise AnnotatorError(
            f"{path}: cannot read the scissor mesh ({exc.strerror}); rebuild it with "
            "`python annotator/assets/make_scissor_mesh.py` in a source checkout"
        ) from exc


def cloud_colors(points: np.ndarray, colors: np.ndarray | None, mode: str = "rgb") -> np.ndarray:
    """Colours to draw: the cloud's own RGB (``mode="rgb"``, falling back to depth where the
    cloud has none) or by depth (``mode="depth"``). (N,3) uint8."""
    if mode not in ("rgb", "depth"):
        raise ValueError(f"colour mode must be 'rgb' or 'depth', got {mode!r}")
    if mode == "rgb" and colors is not None:
        return np.ascontiguousarray(colors, dtype=np.uint8)
    return depth_colors(points)


def draw_cloud(
    scene: "viser.SceneApi",
    name: str,
    points: np.ndarray,
    colors: np.ndarray | None = None,
    *,
    mode: str = "rgb",
    point_size: float = 0.003,
    assume_finite: bool = False,
    origin: np.ndarray | None = None,
) -> Any:
    """Draw a cloud (only finite points are sent) of ``point_size`` metres, as float16
    positions relative to its :func:`cloud_origin` with the node placed there (half the bytes
    of float32; the error is ``relative_float16``'s rounding). With ``origin`` the ``points``
    are already relative to it (float16, as :meth:`PreparedFrame.display` has them ready).
    ``assume_finite=True`` skips the finiteness pass for points already filtered."""
    pts = np.asarray(points)
    valid = None if assume_finite else np.all(np.isfinite(pts), axis=1)
    if valid is not None and not valid.all():
        pts = pts[valid]
        colors = None if colors is None else np.asarray(colors)[valid]
    if origin is None:
        origin = cloud_origin(pts)
        rel, absolute = relative_float16(pts, origin), pts
    else:
        rel, absolute = np.asarray(pts, dtype=np.float16), None
    if absolute is None and (colors is None or mode == "depth"):  # coloured by depth: from the positions
        absolute = rel.astype(np.float32) + np.asarray(origin, dtype=np.float32)
    cols = cloud_colors(rel if absolute is None else absolute, colors, mode)
    return scene.add_point_cloud(
        name,
        points=np.ascontiguousarray(rel),
        colors=cols,
        point_size=float(point_size),
        point_shape="rounded",
        precision="float16",
        position=tuple(float(v) for v in origin),
    )


@dataclass
class PlaneNodes:
    """The nodes of one drawn plane; ``remove()`` takes them all out of the scene."""

    dot: Any
    arrow: Any
    disc: Any
    rim: Any = None

    def remove(self) -> None:
        remove_nodes([self.dot, self.arrow, self.disc, self.rim])


def _basis(nz: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Two unit vectors spanning the plane with normal ``nz``."""
    helper = np.array([1.0, 0.0, 0.0]) if abs(nz[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    u = np.cross(nz, helper)
    u /= np.linalg.norm(u)
    return u, np.cross(nz, u)


def disc_mesh(p0: np.ndarray, nz: np.ndarray, radius: float, sections: int = 48) -> tuple[np.ndarray, np.ndarray]:
    """Triangle-fan disc of ``radius`` m in the plane (p0, nz): (vertices (S+1,3), faces (S,3))."""
    u, v = _basis(nz)
    ang = np.linspace(0.0, 2.0 * np.pi, sections, endpoint=False)
    rim = p0 + radius * (np.cos(ang)[:, None] * u + np.sin(ang)[:, None] * v)
    verts = np.vstack([p0[None], rim]).astype(np.float32)
    idx = np.arange(sections)
    faces = np.stack([np.zeros(sections, dtype=np.int64), 1 + idx, 1 + (idx + 1) % sections], axis=1).astype(np.uint32)
    return verts, faces


def draw_rim(
    scene: "viser.SceneApi", name: str, p0: np.ndarray, nz: np.ndarray, radius: float, *,
    color: tuple[int, int, int], thickness_px: float = 2.5, sections: int = 48,
) -> Any:
    """The outline of a disc (``radius`` m about ``p0`` in the plane with normal ``nz``) as
    line segments of ``thickness_px`` screen pixels: it shows where the disc is inside a cloud,
    where a translucent disc is lost among the points."""
    u, v = _basis(np.asarray(nz, dtype=np.float64) / np.linalg.norm(nz))
    ang = np.linspace(0.0, 2.0 * np.pi, sections + 1)
    ring = np.asarray(p0, dtype=np.float64) + radius * (np.cos(ang)[:, None] * u + np.sin(ang)[:, None] * v)
    segs = np.stack([ring[:-1], ring[1:]], axis=1).astype(np.float32)
    return scene.add_line_segments(name, points=segs, colors=color, thickness=thickness_px, thickness_units="screen")


def draw_plane(
    scene: "viser.SceneApi",
    name: str,
    p0: np.ndarray,
    nz: np.ndarray,
    *,
    color: tuple[int, int, int] = PALETTE["placed"],
    point_color: tuple[int, int, int] = PALETTE["p0"],
    radius: float = 0.06,
    arrow_length: float = 0.08,
    opacity: float = 0.35,
) -> PlaneNodes:
    """Draw a cutting plane: P0 as a dot (``point_color``), nz as an arrow and the plane as a
    translucent disc of ``radius`` m with a darker rim (both ``color``). Nodes are
    ``{name}/p0``, ``/nz``, ``/disc``, ``/rim``."""
    p = np.asarray(p0, dtype=np.float64).reshape(3)
    n = np.asarray(nz, dtype=np.float64).reshape(3)
    n = n / np.linalg.norm(n)
    dot = scene.add_icosphere(f"{name}/p0", radius=0.006, color=point_color, subdivisions=2, position=tuple(p))
    arrow = scene.add_arrows(
        f"{name}/nz",
        points=np.array([[p, p + arrow_length * n]], dtype=np.float32),
        colors=color,
        shaft_radius=0.003,
        head_radius=0.008,
        head_length=0.018,
    )
    verts, faces = disc_mesh(p, n, radius)
    disc = scene.add_mesh_simple(
        f"{name}/disc", vertices=verts, faces=faces, color=color, opacity=opacity, side="double",
        cast_shadow=False, receive_shadow=False,
    )
    rim = draw_rim(scene, f"{name}/rim", p, n, radius, color=rim_color(color))
    return PlaneNodes(dot, arrow, disc, rim)


@functools.lru_cache(maxsize=1)
def scissor_parts(path: Path = SCISSOR_GLB) -> tuple[tuple[str, np.ndarray, np.ndarray, tuple[int, int, int]], ...]:
    """The scissor mesh's parts as (name, vertices (V,3) float32 m in the tool frame, faces
    (F,3) uint32, RGB), read once from the GLB (with trimesh, a dependency)."""
    import trimesh

    try:
        scene = trimesh.load(io.BytesIO(scissor_glb_bytes(path)), file_type="glb")
    except AnnotatorError:
        raise
    except Exception as exc:
        raise AnnotatorError(f"{path}: cannot read the scissor mesh ({exc})") from exc
    parts = []
    for node in scene.graph.nodes_geometry:
        transform, geom_name = scene.graph[node]
        geom = scene.geometry[geom_name]
        verts = trimesh.transform_points(geom.vertices, transform).astype(np.float32)
        rgb = tuple(int(c) for c in np.asarray(geom.visual.main_color)[:3])
        parts.append((str(node), verts, np.asarray(geom.faces, dtype=np.uint32), rgb))
    return tuple(parts)


def draw_tool(
    scene: "viser.SceneApi",
    name: str,
    position: np.ndarray = (0.0, 0.0, 0.0),
    wxyz: np.ndarray = (1.0, 0.0, 0.0, 0.0),
    *,
    opacity: float | None = None,
) -> Any:
    """The scissor mesh at a pose (its origin at P0, its z-axis along nz) relative to the parent
    node of ``name``. Use :func:`annotator.geometry.tool_pose` for a plane's pose. ``opacity``
    None: the GLB as it is; else a frame ``name`` holding each part at that opacity (so the
    ear behind the 0.45 m tool stays visible). Returns the node to move or hide."""
    pose = dict(position=tuple(map(float, position)), wxyz=tuple(map(float, wxyz)))
    if opacity is None:
        return scene.add_glb(name, scissor_glb_bytes(), **pose, cast_shadow=False, receive_shadow=False)
    group = scene.add_frame(name, show_axes=False, **pose)
    for part, verts, faces, rgb in scissor_parts():
        scene.add_mesh_simple(f"{name}/{part}", vertices=verts, faces=faces, color=rgb, opacity=float(opacity),
                              cast_shadow=False, receive_shadow=False)
    return group


def sphere_wire_points(center: np.ndarray, radius: float, segments: int = 64) -> np.ndarray:
    """Three great circles (xy, yz, zx) as (3*segments, 2, 3) float32 line segments."""
    c = np.asarray(center, dtype=np.float64).reshape(3)
    ang = np.linspace(0.0, 2.0 * np.pi, segments + 1)
    cos, sin = np.cos(ang), np.sin(ang)
    circles = []
    for a, b in ((0, 1), (1, 2), (2, 0)):
        ring = np.zeros((segments + 1, 3))
        ring[:, a], ring[:, b] = radius * cos, radius * sin
        ring += c
        circles.append(np.stack([ring[:-1], ring[1:]], axis=1))
    return np.concatenate(circles).astype(np.float32)


def draw_crop_sphere(
    scene: "viser.SceneApi",
    name: str,
    center: np.ndarray,
    *,
    radius: float = DEFAULT_RADIUS_M,
    color: tuple[int, int, int] = PALETTE["crop"],
) -> Any:
    """The crop sphere (default 0.15 m, what the model sees) as a wireframe of three circles."""
    return scene.add_line_segments(
        name, points=sphere_wire_points(center, radius), colors=color, thickness=1.5, thickness_units="screen"
    )


def remove_nodes(handles: "list[Any] | None") -> None:
    """Remove scene handles, ignoring ones that are None or already removed."""
    for h in handles or []:
        if h is None:
            continue
        try:
            h.remove()
        except Exception:  # already removed (e.g. with its parent)
            pass
