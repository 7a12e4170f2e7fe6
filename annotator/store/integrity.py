"""Checksums of the store's HDF5 files, checked before h5py parses a byte of them.

The files are written with ``libver=("earliest", "v110")`` for old readers, and that format keeps
no metadata checksums: a flipped bit can change a label silently or send HDF5 into a loop. So
every HDF5 file the store writes is built in memory and framed by a 512-byte HDF5 *user block*
(which HDF5 itself skips: plain ``h5py.File(path)`` still opens the file)::

    annotator-checksum v1\\n
    sha256 <64 hex digits of the HDF5 image that follows>\\n
    size <its length in bytes>\\n
    <NUL padding to 512 bytes>
    <the HDF5 image>

Reading verifies the whole image first and hands h5py only the verified bytes (from memory).
Files written before checksums existed (HDF5 signature at byte 0) are read unverified.
"""

from __future__ import annotations

import hashlib
import os
import re
import stat
from pathlib import Path

from annotator.atomic import read_fd
from annotator.errors import SchemaError, StoreDamagedError

__all__ = ["HEADER_SIZE", "frame_image", "read_verified", "write_file"]

HEADER_SIZE = 512
_MAGIC = b"annotator-checksum v1\n"
_HDF5_SIG = b"\x89HDF\r\n\x1a\n"
_HEADER_RE = re.compile(rb"^annotator-checksum v1\nsha256 ([0-9a-f]{64})\nsize ([0-9]{1,15})\n\x00*$")
#: Largest store HDF5 file read into memory for verification (a label file of ~10 million
#: demonstrations; frame clouds are a few MB).
MAX_FILE_BYTES = 4 << 30


def frame_image(image: bytes) -> bytes:
    """The file bytes for an HDF5 image: checksum header (user block) + image."""
    head = _MAGIC + b"sha256 %s\nsize %d\n" % (hashlib.sha256(image).hexdigest().encode("ascii"), len(image))
    return head.ljust(HEADER_SIZE, b"\x00") + image


def _bit_distance(a: bytes, b: bytes) -> int:
    return sum(bin(x ^ y).count("1") for x, y in zip(a, b))


def read_verified(path: Path, what: str) -> tuple[bytes, bool]:
    """Read ``path`` and return (HDF5 image, verified). ``verified`` is False for a file without
    a checksum header (written before checksums existed; plain HDF5 from byte 0).

    Raises StoreDamagedError when the checksum or the header does not match, SchemaError for a
    file that is not HDF5 at all, StoreError(-subclass) for unreadable or non-regular files.
    ``what`` names the file's role in messages ("label file", "frame cloud file").
    """
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK)
    except FileNotFoundError:
        raise
    except OSError as exc:
        raise SchemaError(f"{path}: cannot read the {what}: {exc.strerror}") from exc
    try:
        st = os.fstat(fd)
        if not stat.S_ISREG(st.st_mode):
            raise SchemaError(f"{path}: the {what} is not a regular file")
        if st.st_size > MAX_FILE_BYTES:
            raise SchemaError(f"{path}: the {what} is {st.st_size} bytes, more than the {MAX_FILE_BYTES} this reads")
        data = read_fd(fd, st.st_size)
    finally:
        os.close(fd)
    if data[:8] == _HDF5_SIG:
        return data, False
    head = data[:HEADER_SIZE]
    m = _HEADER_RE.match(head) if len(head) == HEADER_SIZE else None
    if m is None:
        looks_ours = (data[HEADER_SIZE:HEADER_SIZE + 8] == _HDF5_SIG or _bit_distance(data[: len(_MAGIC)], _MAGIC) <= 8
                      or (len(head) == HEADER_SIZE and not head.strip(b"\x00")))  # a zeroed block
        if looks_ours:
            raise StoreDamagedError(f"{path}: the {what} is damaged (its checksum header is unreadable)", path)
        raise SchemaError(f"{path}: not a readable HDF5 file (no HDF5 signature)")
    image = data[HEADER_SIZE:]
    if int(m.group(2)) != len(image):
        raise StoreDamagedError(
            f"{path}: the {what} is damaged (truncated or extended: {len(image)} bytes of data, the checksum "
            f"header says {int(m.group(2))})", path)
    if hashlib.sha256(image).hexdigest().encode("ascii") != m.group(1):
        raise StoreDamagedError(f"{path}: the {what} is damaged (checksum mismatch)", path)
    return image, True


def write_file(path: Path, data: bytes) -> None:
    """Write ``data`` to a new file ``path`` and fsync it; on any error (a full disk) the partial
    file is removed and the OSError re-raised."""
    fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644)
    try:
        view = memoryview(data)
        while view:
            n = os.write(fd, view)
            view = view[n:]
        os.fsync(fd)
    except BaseException:
        os.close(fd)
        try:
            os.unlink(path)
        except OSError:
            pass
        raise
    os.close(fd)
