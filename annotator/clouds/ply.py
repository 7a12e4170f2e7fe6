"""PLY point clouds (ascii and binary, with or without colour) via plyfile; and the PLY writer.

Points are the ``vertex`` element's ``x y z``; colour is ``red green blue`` (also ``r g b`` or
``diffuse_red ...``), uchar or float in [0, 1]. Faces and other elements are ignored (truncated
ones with a warning). Header lines may end in spaces or CR LF, as PCL and Open3D accept. Files
we write carry ``comment annotator shape H W`` so an organized cloud stays organized.
"""

from __future__ import annotations

import io
import re
import warnings
from pathlib import Path

import numpy as np

from annotator.atomic import atomic_write
from annotator.clouds._common import check_points, finish_frame, library_boundary, read_bytes
from annotator.clouds.frame import Frame, colors_to_uint8
from annotator.errors import CloudReadError, display_path

__all__ = ["read_ply", "write_ply"]

_COLOR_NAMES = (("red", "green", "blue"), ("r", "g", "b"), ("diffuse_red", "diffuse_green", "diffuse_blue"))
_SHAPE_RE = re.compile(r"^annotator shape (\d+) (\d+)$")
_CAMERA_RE = re.compile(r"^annotator camera_id (\S+)$")


_END_RE = re.compile(rb"end_header[ \t]*\r?\n")


def _split_header(path: Path, data: bytes) -> tuple[list[str], bytes]:
    """Header lines (whitespace-stripped, so ``ply `` with a trailing space and CR LF line ends
    read as PCL and Open3D read them) and the body after ``end_header``."""
    if not data.startswith(b"ply"):
        raise CloudReadError(path, "not a PLY file (no 'ply' magic line)")
    m = _END_RE.search(data, 0, 1 << 20)
    if m is None:
        raise CloudReadError(path, "PLY header has no end_header line")
    try:
        text = data[: m.start()].decode("ascii")
    except UnicodeDecodeError as exc:
        raise CloudReadError(path, f"PLY header is not ASCII text (byte {exc.start})") from None
    lines = [ln.strip() for ln in text.replace("\r\n", "\n").replace("\r", "\n").split("\n")]
    if lines[0] != "ply":
        raise CloudReadError(path, f"not a PLY file (first line {lines[0][:20]!r}, expected 'ply')")
    return [ln for ln in lines if ln], data[m.end():]


def _check_counts(path: Path, lines: list[str], size: int) -> list[tuple[str, int]]:
    """Refuse element counts the file cannot hold before plyfile allocates for them. Returns
    the elements (name, count) in order."""
    elements = []
    for ln in lines:
        parts = ln.split()
        if parts[0] != "element":
            continue
        if len(parts) != 3:
            raise CloudReadError(path, f"PLY header: bad element line {ln[:60]!r}")
        name, text = parts[1], parts[2]
        try:
            count = int(text)
        except ValueError:
            raise CloudReadError(path, f"PLY element {name!r} has a bad count {text!r}") from None
        if count < 0 or count > size:
            raise CloudReadError(path, f"truncated: PLY element {name!r} claims {count} rows in a {size}-byte file")
        if name == "vertex":
            check_points(path, count, "PLY vertex element")
        elements.append((name, count))
    return elements


def _header_upto(lines: list[str], last: str) -> list[str]:
    """The header lines up to and including element ``last`` and its properties."""
    out, keep = [], True
    seen = False
    for ln in lines:
        if ln.startswith("element "):
            if seen:
                keep = False
            if ln.split()[1] == last:
                seen = True
        if keep:
            out.append(ln)
    return out


def _parse(lines: list[str], body: bytes):
    from plyfile import PlyData

    return PlyData.read(io.BytesIO(("\n".join(lines) + "\nend_header\n").encode("ascii") + body))


def read_ply(path: str | Path) -> Frame:
    """Read a PLY point cloud into a Frame (coordinates as stored, cast to float32).

    A file whose elements after ``vertex`` (faces) are truncated or damaged still gives its
    vertices, with a RuntimeWarning saying what was ignored (PCL and Open3D read those too).
    """
    path = Path(path)
    data = read_bytes(path)
    lines, body = _split_header(path, data)
    elements = _check_counts(path, lines, len(data))
    try:
        with library_boundary(path, "bad PLY file"):
            ply = _parse(lines, body)
    except CloudReadError as exc:
        names = [n for n, _ in elements]
        if "vertex" not in names or names[-1] == "vertex":
            raise
        try:  # the vertices may be complete and only what follows them damaged
            ply = _parse(_header_upto(lines, "vertex"), body)
        except Exception:  # noqa: BLE001 - the original error is the one to report
            raise exc from None
        later = [n for n in names[names.index("vertex") + 1:]]
        warnings.warn(f"{display_path(path)}: PLY element(s) {', '.join(later)} after the vertices are truncated or "
                      f"damaged ({exc.problem}); read the {ply['vertex'].count} vertices and ignored the rest",
                      RuntimeWarning, stacklevel=2)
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
