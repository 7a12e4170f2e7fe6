"""PLY point clouds (ascii and binary, with or without colour) via plyfile; and the PLY writer.

Points are the ``vertex`` element's ``x y z``; colour is ``red green blue`` (also ``r g b`` or
``diffuse_red ...``), uchar or float in [0, 1]. Faces and other elements are ignored. Files we
write carry ``comment annotator shape H W`` so an organized cloud stays organized.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np

from annotator.atomic import atomic_write
from annotator.clouds._common import finish_frame, library_boundary, read_bytes
from annotator.clouds.frame import Frame, colors_to_uint8
from annotator.errors import CloudReadError

__all__ = ["read_ply", "write_ply"]

_COLOR_NAMES = (("red", "green", "blue"), ("r", "g", "b"), ("diffuse_red", "diffuse_green", "diffuse_blue"))
_ELEMENT_RE = re.compile(rb"^element\s+(\S+)\s+(\S+)", re.MULTILINE)
_SHAPE_RE = re.compile(r"^annotator shape (\d+) (\d+)$")
_CAMERA_RE = re.compile(r"^annotator camera_id (\S+)$")


def _check_counts(path: Path, data: bytes) -> None:
    """Refuse element counts the file cannot hold before plyfile allocates for them."""
    end = data.find(b"end_header")
    if not data.startswith(b"ply"):
        raise CloudReadError(path, "not a PLY file (no 'ply' magic line)")
    if end < 0:
        raise CloudReadError(path, "PLY header has no end_header line")
    for m in _ELEMENT_RE.finditer(data[:end]):
        name, text = (g.decode("utf-8", errors="replace") for g in m.groups())
        try:
            count = int(text)
        except ValueError:
            raise CloudReadError(path, f"PLY element {name!r} has a bad count {text!r}") from None
        if count < 0 or count > len(data):
            raise CloudReadError(path, f"truncated: PLY element {name!r} claims {count} rows in a {len(data)}-byte file")


def read_ply(path: str | Path) -> Frame:
    """Read a PLY point cloud into a Frame (coordinates as stored, cast to float32)."""
    from plyfile import PlyData

    path = Path(path)
    data = read_bytes(path)
    _check_counts(path, data)
    with library_boundary(path, "bad PLY file"):
        ply = PlyData.read(str(path))  # from the path, so plyfile can memory-map binary data
    names = [e.name for e in ply.elements]
    if "vertex" not in names:
        raise CloudReadError(path, f"PLY has no 'vertex' element (elements: {names})")
    vert = ply["vertex"].data
    props = vert.dtype.names or ()
    for axis in "xyz":
        if axis not in props:
            raise CloudReadError(path, f"PLY vertex has no {axis!r} property (properties: {list(props)})")
    with library_boundary(path, "bad PLY vertex data"):
        pts = np.stack([np.asarray(vert[a], dtype=np.float64) for a in "xyz"], axis=1)
        colors = None
        for triple in _COLOR_NAMES:
            if all(c in props for c in triple):
                colors = colors_to_uint8(np.stack([np.asarray(vert[c]) for c in triple], axis=1))
                break
    shape = None
    camera_id = ""
    for comment in ply.comments:
        if (m := _SHAPE_RE.match(comment.strip())) and int(m.group(1)) * int(m.group(2)) == len(pts):
            shape = (int(m.group(1)), int(m.group(2)))
        if m := _CAMERA_RE.match(comment.strip()):
            camera_id = m.group(1)
    fmt = "ascii" if ply.text else ("binary_big_endian" if ply.byte_order == ">" else "binary_little_endian")
    return finish_frame(path, pts, colors, shape, camera_id=camera_id, metadata={"format": "ply", "encoding": fmt})


def write_ply(path: str | Path, frame: Frame, *, text: bool = False) -> Path:
    """Write ``frame`` as PLY: float32 ``x y z`` (+ uchar ``red green blue`` when it has colours).

    Binary little-endian by default (``text=True`` for ascii). Every point is written, NaN ones
    included, in order; an organized frame's (H, W) goes into a header comment. Atomic: written to
    a temporary file in the same directory, then renamed over ``path``. Returns ``path``.
    """
    from plyfile import PlyData, PlyElement

    path = Path(path)
    fields = [("x", "<f4"), ("y", "<f4"), ("z", "<f4")]
    if frame.colors is not None:
        fields += [("red", "u1"), ("green", "u1"), ("blue", "u1")]
    rec = np.empty(frame.n_points, dtype=fields)
    for i, a in enumerate("xyz"):
        rec[a] = frame.points[:, i]
    if frame.colors is not None:
        for i, c in enumerate(("red", "green", "blue")):
            rec[c] = frame.colors[:, i]
    comments = ["written by annotator"]
    if frame.shape is not None:
        comments.append(f"annotator shape {frame.shape[0]} {frame.shape[1]}")
    if frame.camera_id and not any(ch.isspace() for ch in frame.camera_id):
        comments.append(f"annotator camera_id {frame.camera_id}")
    ply = PlyData([PlyElement.describe(rec, "vertex")], text=text, byte_order="<", comments=comments)
    with atomic_write(path, "wb") as fh:
        ply.write(fh)
    return path
