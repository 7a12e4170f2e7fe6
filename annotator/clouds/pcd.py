"""PCL ``.pcd`` files (DATA ascii, binary, binary_compressed) via pypcd4.

The header is checked here before pypcd4 touches the data, so that a truncated or edited file
gives a CloudReadError saying what is wrong instead of a huge allocation or a parser traceback.
"""

from __future__ import annotations

import io
import struct
from pathlib import Path

import numpy as np

from annotator.clouds._common import finish_frame, library_boundary, read_bytes, unpack_rgb
from annotator.clouds.frame import Frame
from annotator.errors import CloudReadError

__all__ = ["read_pcd"]

_HEADER_KEYS = ("VERSION", "FIELDS", "SIZE", "TYPE", "COUNT", "WIDTH", "HEIGHT", "VIEWPOINT", "POINTS", "DATA")
_MAX_HEADER_BYTES = 64 * 1024
_LZF_MAX_RATIO = 100  # LZF cannot expand more than ~88x (a 3-byte back-reference covers 264 bytes)


def _split_header(path: Path, data: bytes) -> tuple[list[str], int]:
    """Non-comment header lines up to and including DATA (as pypcd4 reads them), and the body offset."""
    lines: list[str] = []
    pos = 0
    while pos < min(len(data), _MAX_HEADER_BYTES):
        end = data.find(b"\n", pos)
        end = len(data) if end < 0 else end
        raw = data[pos:end]
        pos = end + 1
        try:
            line = raw.decode("utf-8").strip()
        except UnicodeDecodeError as exc:
            raise CloudReadError(path, f"PCD header is not text (line {len(lines) + 1})") from exc
        if not line or line.startswith("#"):
            continue
        lines.append(line)
        key = line.split()[0].upper()
        if key not in _HEADER_KEYS:
            raise CloudReadError(path, f"not a PCD header: unexpected entry {line[:40]!r}")
        if key == "DATA":
            if len(lines) > 10:
                raise CloudReadError(path, "PCD header has more than 10 entries")
            return lines, min(pos, len(data))
    raise CloudReadError(path, "PCD header has no DATA line")


def _ascii_packed(col: np.ndarray) -> np.ndarray:
    """PCL writes an ascii float ``rgb`` as the packed integer (16711680 = red); the float-bits
    form of 0x00RRGGBB is a denormal < 1. Integral values >= 1 therefore mean the integer form."""
    v = col.astype(np.float64)
    fin = v[np.isfinite(v)]
    if fin.size and fin.max() >= 1.0 and fin.min() >= 0 and fin.max() < 2**32 and np.all(fin == np.round(fin)):
        return np.nan_to_num(v).astype(np.uint32)
    return col


def read_pcd(path: str | Path) -> Frame:
    """Read a PCD file into a Frame (metres as stored; organized when HEIGHT > 1).

    Fields used: ``x y z`` (required, any float/int type) and ``rgb`` (packed float32) or
    ``rgba`` (uint32) for colour. Other fields are ignored and listed in ``metadata["fields"]``.
    """
    from pypcd4 import PointCloud
    from pypcd4.pypcd4 import PCD_TYPE_TO_NUMPY_TYPE, MetaData

    path = Path(path)
    data = read_bytes(path)
    lines, offset = _split_header(path, data)
    with library_boundary(path, "bad PCD header"):
        meta = MetaData.parse_header(lines)
    if not (len(meta.fields) == len(meta.size) == len(meta.type) == len(meta.count)):
        raise CloudReadError(path, "PCD header: FIELDS, SIZE, TYPE and COUNT differ in length")
    for name, typ, size in zip(meta.fields, meta.type, meta.size):
        if (typ, size) not in PCD_TYPE_TO_NUMPY_TYPE:
            raise CloudReadError(path, f"PCD field {name!r} has an unknown type: TYPE {typ} SIZE {size}")
    with library_boundary(path, "bad PCD header"):
        dtype = meta.build_dtype()
    for axis in "xyz":
        if axis not in meta.fields:
            raise CloudReadError(path, f"PCD has no {axis!r} field (fields: {' '.join(meta.fields)})")
    if meta.width * meta.height != meta.points:
        raise CloudReadError(
            path, f"PCD header: WIDTH {meta.width} x HEIGHT {meta.height} != POINTS {meta.points}"
        )
    if meta.points == 0:
        raise CloudReadError(path, "cloud has no points (POINTS 0)")
    body = len(data) - offset
    need = meta.points * dtype.itemsize
    encoding = meta.data.value
    if encoding == "binary" and body < need:
        raise CloudReadError(path, f"truncated: {meta.points} points need {need} bytes of data, found {body}")
    if encoding in ("binary_compressed", "binaryscompressed"):
        if body < 8:
            raise CloudReadError(path, "truncated: binary_compressed data has no size header")
        csize, usize = struct.unpack_from("<II", data, offset)
        if usize != need:
            raise CloudReadError(
                path, f"binary_compressed block holds {usize} bytes, {meta.points} points need {need}"
            )
        if csize > body - 8:
            raise CloudReadError(path, f"truncated: compressed block of {csize} bytes, found {body - 8}")
        if csize * _LZF_MAX_RATIO < usize:
            raise CloudReadError(path, f"corrupt compressed block ({csize} bytes cannot hold {usize})")
    if encoding == "ascii" and body < meta.points:
        raise CloudReadError(path, f"truncated: {meta.points} points in {body} bytes of ascii data")

    with library_boundary(path, f"bad PCD {encoding} data"):
        pc = PointCloud.from_fileobj(io.BytesIO(data))
        rec = np.atleast_1d(pc.pc_data)
    if len(rec) != meta.points:
        raise CloudReadError(path, f"truncated: header says {meta.points} points, found {len(rec)}")
    with library_boundary(path, "bad PCD fields"):
        names = rec.dtype.names or ()
        pts = np.stack([rec[n] if n in names else rec[f"{n}__0000"] for n in "xyz"], axis=1)
        colors = None
        for cname in ("rgb", "rgba"):
            if cname in meta.fields:
                col = rec[cname] if cname in names else rec[f"{cname}__0000"]
                if encoding == "ascii" and col.dtype.kind == "f":
                    col = _ascii_packed(col)
                if col.dtype.itemsize == 4:
                    colors = unpack_rgb(col)
                break
    shape = (meta.height, meta.width) if meta.height > 1 else None
    metadata = {
        "format": "pcd",
        "encoding": encoding,
        "fields": " ".join(meta.fields),
        "viewpoint": " ".join(f"{v:g}" for v in meta.viewpoint),
    }
    return finish_frame(path, pts, colors, shape, metadata=metadata)

