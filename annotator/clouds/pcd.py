"""PCL ``.pcd`` files (DATA ascii, binary, binary_compressed; VERSION 0.7 and the older .5/.6
that PCL still reads, e.g. its ``bunny.pcd``) via pypcd4.

The header is checked here before pypcd4 touches the data, so that a truncated or edited file
gives a CloudReadError saying what is wrong instead of a huge allocation or a parser traceback:
the declared points and values per point are checked against the file size and the limits
(``MAX_POINTS`` points, ``MAX_VALUES_PER_POINT`` values per point) before any array is built.
Older headers are brought to 0.7 form for pypcd4: a missing COUNT means 1 per field (as PCL
reads it), a missing WIDTH means POINTS, a missing POINTS means WIDTH x HEIGHT.
"""

from __future__ import annotations

import io
import struct
from pathlib import Path

import numpy as np

from annotator.clouds._common import check_decoded, check_points, finish_frame, library_boundary, read_bytes, unpack_rgb
from annotator.clouds.frame import Frame
from annotator.errors import CloudReadError

__all__ = ["read_pcd"]

_HEADER_KEYS = ("VERSION", "FIELDS", "SIZE", "TYPE", "COUNT", "WIDTH", "HEIGHT", "VIEWPOINT", "POINTS", "DATA")
_MAX_HEADER_BYTES = 64 * 1024
_LZF_MAX_RATIO = 100  # LZF cannot expand more than ~88x (a 3-byte back-reference covers 264 bytes)
#: Most values (sum of COUNT) one point may have: PCL's largest descriptors (shape context,
#: 1980 values) fit; 10 million does not.
MAX_VALUES_PER_POINT = 4096
_OLD_VERSIONS = (".5", "0.5", ".6", "0.6")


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


def _entries(lines: list[str]) -> dict[str, list[str]]:
    return {ln.split()[0].upper(): ln.split()[1:] for ln in lines}


def _normalize_header(path: Path, lines: list[str]) -> tuple[list[str], str]:
    """Header lines in the 0.7 form pypcd4 parses, and the file's VERSION as written."""
    e = _entries(lines)
    version = " ".join(e.get("VERSION", ["0.7"]))
    if "VERSION" in e and version in _OLD_VERSIONS:
        e["VERSION"] = ["0.7"]
    if "FIELDS" in e and "COUNT" not in e:
        e["COUNT"] = ["1"] * len(e["FIELDS"])
    if "WIDTH" not in e and "POINTS" in e:
        e["WIDTH"] = list(e["POINTS"])
        e.setdefault("HEIGHT", ["1"])
    if "POINTS" not in e and "WIDTH" in e:
        try:
            e["POINTS"] = [str(int(e["WIDTH"][0]) * int(e.get("HEIGHT", ["1"])[0]))]
        except (ValueError, IndexError):
            pass
    order = [k for k in _HEADER_KEYS if k in e]
    return [" ".join([k, *e[k]]) for k in order], version


def _check_declared_sizes(path: Path, lines: list[str], body: int) -> None:
    """Points x values per point against the limits and the data's size, before pypcd4 builds
    a dtype (it makes one field per value: COUNT 10000000 took 14 s and 2.75 GB)."""
    e = _entries(lines)
    try:
        counts = [int(v) for v in e.get("COUNT", [])]
        sizes = [int(v) for v in e.get("SIZE", [])]
        points = int(e.get("POINTS", ["0"])[0])
    except (ValueError, IndexError):
        raise CloudReadError(path, "PCD header: SIZE, COUNT and POINTS must be integers") from None
    if any(c < 1 for c in counts) or any(v < 1 for v in sizes) or points < 0:
        raise CloudReadError(path, "PCD header: SIZE and COUNT must be >= 1 and POINTS >= 0")
    values = sum(counts)
    if values > MAX_VALUES_PER_POINT:
        raise CloudReadError(path, f"PCD header declares {values} values per point (COUNT), more than the limit of "
                                   f"{MAX_VALUES_PER_POINT}")
    check_points(path, points, "PCD header")
    encoding = " ".join(e.get("DATA", [""])).lower()
    if encoding == "ascii":
        need = points * values * 2 - 1 if points else 0  # one character and a separator per value at least
        if body < need:
            raise CloudReadError(path, f"truncated: {points} points x {values} values need at least {need} bytes "
                                       f"of ascii data, found {body}")
    elif encoding == "binary" and len(sizes) == len(counts):
        need = points * sum(s * c for s, c in zip(sizes, counts))
        if body < need:
            raise CloudReadError(path, f"truncated: {points} points need {need} bytes of data, found {body}")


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
    path = Path(path)
    data = read_bytes(path)  # a FIFO or device is refused here, before pypcd4 (~0.5 s to import) loads
    from pypcd4 import PointCloud
    from pypcd4.pypcd4 import PCD_TYPE_TO_NUMPY_TYPE, MetaData

    lines, offset = _split_header(path, data)
    lines, version = _normalize_header(path, lines)
    _check_declared_sizes(path, lines, len(data) - offset)
    header = ("\n".join(lines) + "\n").encode("utf-8")
    data, offset = header + data[offset:], len(header)  # what pypcd4 parses: the checked header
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
    check_decoded(path, need, f"PCD data ({meta.points} points x {dtype.itemsize} bytes)")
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
        "pcd_version": version,
        "encoding": encoding,
        "fields": " ".join(meta.fields),
        "viewpoint": " ".join(f"{v:g}" for v in meta.viewpoint),
    }
    return finish_frame(path, pts, colors, shape, metadata=metadata, owned=True)

