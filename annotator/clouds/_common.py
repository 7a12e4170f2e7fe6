"""What every reader shares: the library-boundary error wrapper, colour unpacking, Frame assembly."""

from __future__ import annotations

import os
import stat
from contextlib import contextmanager
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Iterator

import numpy as np

from annotator.atomic import read_fd
from annotator.clouds.camera import CameraIntrinsics
from annotator.clouds.frame import Frame
from annotator.errors import CloudReadError

__all__ = ["MAX_DECODED_BYTES", "MAX_FILE_BYTES", "MAX_POINTS", "ReadLimits", "check_decoded", "check_name",
           "check_points", "check_regular", "finish_frame", "library_boundary", "read_bytes", "read_limits",
           "set_read_limits", "unpack_rgb"]

_MAX_CAUSE_CHARS = 240
#: Most points a reader accepts in one frame by default (a Kinect V2 frame has 217,088). Declared
#: counts are checked against it, and against the file size, before anything is allocated.
#: With these defaults no input file makes an import use more than 1 GB (docs/clouds.md).
MAX_POINTS = 10_000_000
#: Most bytes a reader decodes for one frame by default: the uncompressed records of a PCD, an
#: NPZ member, a depth image's pixels, a bag's decompressed chunk or PointCloud2 data.
MAX_DECODED_BYTES = 128 << 20
#: Largest cloud file read into memory by default (bytes).
MAX_FILE_BYTES = 1 << 30


@dataclass(frozen=True)
class ReadLimits:
    """The bounds every reader checks before it allocates (see :func:`set_read_limits`):
    ``max_points`` per frame, ``max_decoded_bytes`` decoded per frame (or per compressed chunk of
    a bag), ``max_file_bytes`` per file read into memory."""

    max_points: int = MAX_POINTS
    max_decoded_bytes: int = MAX_DECODED_BYTES
    max_file_bytes: int = MAX_FILE_BYTES

    def __post_init__(self) -> None:
        for name in ("max_points", "max_decoded_bytes", "max_file_bytes"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int) or v < 1:
                raise ValueError(f"read limits: {name} must be a positive whole number, got {v!r}")


_limits = ReadLimits()


def read_limits() -> ReadLimits:
    """The limits in force (the defaults unless :func:`set_read_limits` changed them)."""
    return _limits


def set_read_limits(**changes: int) -> ReadLimits:
    """Change the limits for this process (``max_points=``, ``max_decoded_bytes=``,
    ``max_file_bytes=``; ``annotator import --max-points`` etc.); returns the previous ones, to
    restore with ``set_read_limits(**vars(previous))``."""
    global _limits
    previous = _limits
    _limits = replace(_limits, **changes)
    return previous


def check_decoded(path: object, n_bytes: int, what: str) -> None:
    """Refuse decoding ``n_bytes`` (declared, before anything is decoded) above the limit."""
    limit = _limits.max_decoded_bytes
    if n_bytes > limit:
        raise CloudReadError(path, f"{what} would decode to {n_bytes} bytes, more than the limit of {limit} "
                                   "(annotator import --max-decoded-mb)")


def _describe(exc: BaseException) -> str:
    text = str(exc).strip().splitlines()[0] if str(exc).strip() else ""
    errors = getattr(exc, "errors", None)
    if callable(errors):  # pydantic (pypcd4's header model): name the offending header entries
        try:
            items = errors()[:3]
            text = "; ".join(f"{'.'.join(str(x) for x in e.get('loc', ()))}: {e.get('msg', '')}" for e in items)
        except Exception:  # noqa: BLE001 - best effort; keep the first line
            pass
    if len(text) > _MAX_CAUSE_CHARS:
        text = text[:_MAX_CAUSE_CHARS] + "..."
    return f"{type(exc).__name__}: {text}" if text else type(exc).__name__


@contextmanager
def library_boundary(path: object, what: str) -> Iterator[None]:
    """Turn anything a parser library raises into ``CloudReadError(path, "what: cause")``.

    Broad on purpose: this is the one place where third-party parsers meet our API, and a
    caller must only ever see our error type (the original is chained as ``__cause__``).
    """
    try:
        yield
    except CloudReadError:
        raise
    except Exception as exc:  # noqa: BLE001 - the library boundary, re-raised with the cause chained
        raise CloudReadError(path, f"{what}: {_describe(exc)}") from exc


def check_name(path: object) -> None:
    """Refuse a file name that is not UTF-8 (Python keeps its bytes as surrogate escapes, which
    nothing downstream can store or print): CloudReadError naming it with ``\\xNN`` escapes."""
    try:
        str(path).encode("utf-8")
    except UnicodeEncodeError:
        raise CloudReadError(path, "the file name is not valid UTF-8; rename the file (e.g. with convmv) to import it") from None


def read_bytes(path: Path, max_bytes: int | None = None) -> bytes:
    """The whole file; CloudReadError if it is missing, unreadable, empty, not a regular file
    (a FIFO, a device such as /dev/zero, also behind a symlink: never read), has a non-UTF-8
    name, or is larger than ``max_bytes`` (default: the ``max_file_bytes`` limit)."""
    check_name(path)
    limit = _limits.max_file_bytes if max_bytes is None else max_bytes
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK)  # O_NONBLOCK: opening a FIFO does not wait for a writer
    except FileNotFoundError as exc:
        raise CloudReadError(path, "no such file") from exc
    except IsADirectoryError as exc:
        raise CloudReadError(path, "is a directory, expected a file") from exc
    except OSError as exc:
        try:  # a socket cannot be opened (ENXIO): say what it is
            _refuse_special(path, os.stat(path))
        except OSError:
            pass
        raise CloudReadError(path, f"cannot read: {_describe(exc)}") from exc
    try:
        st = os.fstat(fd)
        if stat.S_ISDIR(st.st_mode):
            raise CloudReadError(path, "is a directory, expected a file")
        _refuse_special(path, st)
        if st.st_size > limit:
            raise CloudReadError(path, f"file is {st.st_size} bytes, more than the {limit}-byte limit of this reader "
                                       "(annotator import --max-file-mb)")
        data = read_fd(fd, st.st_size)
    except CloudReadError:
        raise
    except OSError as exc:
        raise CloudReadError(path, f"cannot read: {_describe(exc)}") from exc
    finally:
        os.close(fd)
    if not data:
        raise CloudReadError(path, "empty file")
    return data


def _refuse_special(path: object, st: os.stat_result) -> None:
    if stat.S_ISDIR(st.st_mode):
        raise CloudReadError(path, "is a directory, expected a file")
    if not stat.S_ISREG(st.st_mode):
        kind = ("a FIFO (named pipe)" if stat.S_ISFIFO(st.st_mode) else "a character device" if stat.S_ISCHR(st.st_mode)
                else "a block device" if stat.S_ISBLK(st.st_mode) else "a socket" if stat.S_ISSOCK(st.st_mode)
                else "not a regular file")
        raise CloudReadError(path, f"is {kind}, not a regular file; refusing to read it")


def check_regular(path: object) -> None:
    """CloudReadError unless ``path`` (followed through symlinks) is a regular file: what a
    library that opens files itself (rosbags) must be given; a FIFO would block it, a device
    feed it forever. Only ``stat``: nothing is opened."""
    try:
        st = os.stat(path)
    except FileNotFoundError as exc:
        raise CloudReadError(path, "no such file") from exc
    except OSError as exc:
        raise CloudReadError(path, f"cannot read: {_describe(exc)}") from exc
    _refuse_special(path, st)


def check_points(path: object, n: int, what: str = "cloud") -> None:
    """Refuse a declared point count above the ``max_points`` limit before anything is allocated."""
    limit = _limits.max_points
    if n > limit:
        raise CloudReadError(path, f"{what} declares {n} points, more than the limit of {limit} "
                                   "(annotator import --max-points)")


def unpack_rgb(values: np.ndarray) -> np.ndarray:
    """PCL-style packed colour -> (N,3) uint8 RGB.

    Works for both conventions: ``rgb`` as a float32 whose bits hold 0x00RRGGBB and ``rgba`` as a
    uint32 0xAARRGGBB (alpha dropped). Any 4-byte type is reinterpreted bit for bit.
    """
    v = np.ascontiguousarray(values).reshape(-1)
    if v.dtype.itemsize != 4:
        raise ValueError(f"packed colour must be a 4-byte field, got {v.dtype}")
    native = v.astype(v.dtype.newbyteorder("="), copy=False)  # big-endian fields: swap, then view bits
    u = np.ascontiguousarray(native).view(np.uint32)
    out = np.empty((len(u), 3), dtype=np.uint8)
    out[:, 0] = (u >> 16) & 0xFF
    out[:, 1] = (u >> 8) & 0xFF
    out[:, 2] = u & 0xFF
    return out


def finish_frame(
    path: object,
    points: np.ndarray,
    colors: np.ndarray | None = None,
    shape: tuple[int, int] | None = None,
    *,
    intrinsics: CameraIntrinsics | None = None,
    source: str | None = None,
    camera_id: str = "",
    capture_time: float | None = None,
    metadata: dict[str, str] | None = None,
    owned: bool = False,
) -> Frame:
    """Validate and build the Frame: points cast to float32, any row with a non-finite
    coordinate set entirely to NaN (kept in place, never dropped), and an error for clouds with
    no points or no finite point. ``owned``: ``points`` is the reader's own array (no one else
    holds it), so a C-contiguous float32 one is not copied."""
    pts = np.asarray(points)
    if pts.ndim != 2 or pts.shape[1] != 3:
        raise CloudReadError(path, f"points must be (N,3), got shape {pts.shape}")
    if len(pts) == 0:
        raise CloudReadError(path, "cloud has no points")
    with np.errstate(over="ignore", invalid="ignore"):
        # float64 beyond float32 range becomes inf -> NaN below; a reader's own fresh float32
        # array is used as it is (a copy of a 10M-point cloud is 120 MB)
        pts = pts if owned and pts.dtype == np.float32 and pts.flags.c_contiguous and pts.flags.writeable \
            else np.array(pts, dtype=np.float32)
    bad = ~np.isfinite(pts).all(axis=1)
    if bad.all():
        raise CloudReadError(path, f"no finite point: all {len(pts)} points are NaN/inf")
    if bad.any():
        pts[bad] = np.nan
    try:
        return Frame(
            points=pts,
            colors=colors,
            shape=shape,
            intrinsics=intrinsics,
            source=str(path) if source is None else source,
            camera_id=camera_id,
            capture_time=capture_time,
            metadata=dict(metadata or {}),
        )
    except ValueError as exc:
        raise CloudReadError(path, str(exc)) from exc
