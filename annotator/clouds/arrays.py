"""NumPy ``.npy`` / ``.npz`` clouds (never unpickled).

Accepted layouts, metres in the camera frame:
- ``.npy``: (N,3) xyz; (N,6) xyz + rgb (uint8 values 0-255, or floats in [0, 1]); (H,W,3) or
  (H,W,6) for an organized cloud; or a structured array with fields ``x y z`` and optionally
  ``rgb``/``rgba`` (packed, as in PCD) or ``r g b``/``red green blue``.
- ``.npz``: ``points`` as above (``xyz`` also accepted) and optional ``colors`` ((N,3) or
  (H,W,3)); an organized cloud is (H,W,3) points.
"""

from __future__ import annotations

import warnings
import zipfile
from pathlib import Path

import numpy as np

from annotator.clouds._common import (check_decoded, check_points, finish_frame, library_boundary, read_bytes,
                                      read_limits, unpack_rgb)
from annotator.clouds.frame import Frame, colors_to_uint8
from annotator.errors import CloudReadError

__all__ = ["read_npy", "read_npz"]


def _split_array(path: Path, arr: np.ndarray, what: str) -> tuple[np.ndarray, np.ndarray | None, tuple[int, int] | None]:
    """points (N,3), colours (N,3)|None, shape|None from one array of the layouts above."""
    if arr.dtype.names:
        names = arr.dtype.names
        for axis in "xyz":
            if axis not in names:
                raise CloudReadError(path, f"{what} has no {axis!r} field (fields: {list(names)})")
        shape = (int(arr.shape[0]), int(arr.shape[1])) if arr.ndim == 2 else None
        if arr.ndim not in (1, 2):
            raise CloudReadError(path, f"{what} must be 1-D or 2-D, got shape {arr.shape}")
        flat = arr.reshape(-1)
        pts = np.stack([np.asarray(flat[a], dtype=np.float64) for a in "xyz"], axis=1)
        colors = None
        for packed in ("rgb", "rgba"):
            if packed in names and flat[packed].dtype.itemsize == 4:
                colors = unpack_rgb(flat[packed])
                break
        else:
            for triple in (("r", "g", "b"), ("red", "green", "blue")):
                if all(c in names for c in triple):
                    colors = np.stack([np.asarray(flat[c]) for c in triple], axis=1)
                    break
        return pts, colors, shape
    if not (np.issubdtype(arr.dtype, np.number) and not np.issubdtype(arr.dtype, np.complexfloating)):
        raise CloudReadError(path, f"{what} must hold real numbers, got dtype {arr.dtype}")
    if arr.ndim == 2 and arr.shape[1] in (3, 6):
        flat, shape = arr, None
    elif arr.ndim == 3 and arr.shape[2] in (3, 6):
        flat, shape = arr.reshape(-1, arr.shape[2]), (int(arr.shape[0]), int(arr.shape[1]))
    else:
        raise CloudReadError(path, f"{what} must be (N,3), (N,6), (H,W,3) or (H,W,6), got shape {arr.shape}")
    colors = flat[:, 3:6] if flat.shape[1] == 6 else None
    return flat[:, :3], colors, shape


def _colors_uint8(path: Path, cols: np.ndarray | None, n: int) -> np.ndarray | None:
    if cols is None:
        return None
    c = np.asarray(cols)
    if c.ndim == 3:
        c = c.reshape(-1, c.shape[2])
    if c.shape != (n, 3):
        raise CloudReadError(path, f"colors must be ({n},3) like the points, got {c.shape}")
    if not np.issubdtype(c.dtype, np.number):
        raise CloudReadError(path, f"colors must be numbers, got dtype {c.dtype}")
    return colors_to_uint8(c)


def read_npy(path: str | Path) -> Frame:
    """Read a ``.npy`` cloud (layouts in the module docstring)."""
    path = Path(path)
    read_bytes(path)
    with library_boundary(path, "bad .npy file"):
        # mmap first: a header that claims more data than the file holds fails cleanly here
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # e.g. numpy's "created on Python 2" note on odd headers
            mm = np.load(path, mmap_mode="r", allow_pickle=False)
            rows = int(np.prod(mm.shape[:-1], dtype=np.int64)) if mm.ndim > 1 and not mm.dtype.names else mm.size
            check_points(path, rows, ".npy array")
            check_decoded(path, int(mm.nbytes), ".npy array")
            arr = np.array(mm)
    with library_boundary(path, "bad .npy array"):
        pts, cols, shape = _split_array(path, arr, "array")
        colors = _colors_uint8(path, cols, len(pts))
    return finish_frame(path, pts, colors, shape, metadata={"format": "npy"})


#: A compressed .npz member may expand at most this much beyond _BOMB_FLOOR bytes (point
#: clouds deflate 1.5-10x; NaN-filled organized frames up to ~100x; a zip bomb ~1000x).
MAX_EXPANSION = 200
_BOMB_FLOOR = 64 << 20


def _check_npz_members(path: Path) -> None:
    """Before anything is decompressed: refuse members whose header claims more data than the
    member holds, more than the ``max_decoded_bytes`` limit, or that expand more than
    MAX_EXPANSION times past 64 MB (a zip bomb: 4.7 MB reaching 5.6 GB)."""
    total = 0
    limit = read_limits().max_decoded_bytes
    with zipfile.ZipFile(path) as zf:
        for info in zf.infolist():
            check_decoded(path, info.file_size, f"member {info.filename!r}")
            if info.file_size > _BOMB_FLOOR and info.file_size > MAX_EXPANSION * max(1, info.compress_size):
                raise CloudReadError(path, f"member {info.filename!r} would expand from {info.compress_size} to "
                                           f"{info.file_size} bytes (more than {MAX_EXPANSION}x): refused as a zip bomb")
            total += info.file_size
            if total > 2 * limit:
                raise CloudReadError(path, f"the archive unpacks to more than {2 * limit} bytes")
            with zf.open(info) as fh:
                version = np.lib.format.read_magic(fh)
                if version == (1, 0):
                    shape, _, dtype = np.lib.format.read_array_header_1_0(fh)
                else:
                    shape, _, dtype = np.lib.format.read_array_header_2_0(fh)
                need = int(np.prod(shape, dtype=np.int64)) * dtype.itemsize
                if need > info.file_size:
                    raise CloudReadError(path, f"truncated: member {info.filename!r} claims {need} bytes, holds {info.file_size}")


def read_npz(path: str | Path) -> Frame:
    """Read a ``.npz`` cloud: ``points`` (or ``xyz``) and optional ``colors``."""
    path = Path(path)
    read_bytes(path)
    with library_boundary(path, "bad .npz file"):
        _check_npz_members(path)
        with np.load(path, allow_pickle=False) as z:
            keys = list(z.keys())
            key = "points" if "points" in keys else ("xyz" if "xyz" in keys else None)
            if key is None:
                raise CloudReadError(path, f"no 'points' array in .npz (arrays: {keys})")
            arr = np.asarray(z[key])
            extra = np.asarray(z["colors"]) if "colors" in keys else None
    with library_boundary(path, "bad .npz arrays"):
        pts, cols, shape = _split_array(path, arr, f"array {key!r}")
        if extra is not None:
            cols = extra
        colors = _colors_uint8(path, cols, len(pts))
    return finish_frame(path, pts, colors, shape, metadata={"format": "npz"})
