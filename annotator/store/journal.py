"""The append-only journal ``S.h5.journal``: one self-checking record per line.

Line format: ``<crc32 of the JSON bytes, 8 lowercase hex> <JSON>\\n`` (UTF-8). The first line is
a header record ``{"k": "header", "gen": <id>, "schema": <version>, "prev": <id>}``; the
generation id ties the journal to the checkpoint that expects it (see
:mod:`annotator.store.layout`), ``prev`` names the journal generation before it (recovery checks
the chain; absent in journals written before it existed). A last line without its newline (a
write cut short by a crash) is not a record; the store's writer keeps a copy of it before it
truncates it away. A complete line that fails its checksum is reported, never dropped quietly:
see :class:`annotator.store.LabelStore`. Writers append with one ``write`` and ``fsync``.
"""

from __future__ import annotations

import json
import os
import warnings
import zlib
from dataclasses import dataclass, field
from pathlib import Path

from annotator.atomic import fsync_path, read_fd
from annotator.errors import NewerSchemaError, SchemaError, StoreDamagedError, StoreError
from annotator.store.layout import SCHEMA_VERSION

__all__ = ["JournalRead", "encode_line", "decode_line", "repair_line", "read_journal", "append_lines", "create_journal"]


def encode_line(record: dict) -> bytes:
    body = json.dumps(record, separators=(",", ":"), ensure_ascii=False, allow_nan=False).encode("utf-8")
    return b"%08x " % (zlib.crc32(body) & 0xFFFFFFFF) + body + b"\n"


def decode_line(line: bytes) -> dict | None:
    """The record of one line (without its newline), or None if it fails its checksum or parse."""
    if len(line) < 10 or line[8:9] != b" ":
        return None
    body = line[9:]
    try:
        crc = int(line[:8], 16)
    except ValueError:
        return None
    if zlib.crc32(body) & 0xFFFFFFFF != crc:
        return None
    try:
        rec = json.loads(body.decode("utf-8"))
    except (UnicodeDecodeError, ValueError):
        return None
    return rec if isinstance(rec, dict) else None


#: Longest line :func:`repair_line` tries (8 x length checksum tests).
MAX_REPAIR_BYTES = 16384


def repair_line(line: bytes) -> tuple[dict, int] | None:
    """Undo a single flipped bit: (record, bit index) when exactly one single-bit change of
    ``line`` (without its newline) passes the checksum and parses; else None. CRC-32 has a Hamming
    distance of at least 4 at these lengths, so a single-bit error has exactly one correction."""
    if len(line) > MAX_REPAIR_BYTES:
        return None
    found = None
    buf = bytearray(line)
    for i in range(len(buf) * 8):
        buf[i >> 3] ^= 1 << (i & 7)
        if buf[i >> 3] != 0x0A:  # a flip that makes a newline would have split the line
            rec = decode_line(bytes(buf))
            if rec is not None:
                if found is not None:
                    return None
                found = (rec, i)
        buf[i >> 3] ^= 1 << (i & 7)
    return found


@dataclass
class JournalRead:
    """What one read of the journal found."""

    gen: str | None  # header generation; None when the file is missing or has no header yet
    header_end: int  # byte offset just after the header line
    records: list[dict]  # complete, checked records at or after the start offset
    offsets: list[int]  # byte offset of each record's line
    end: int  # byte offset just after the last complete line read
    size: int  # file size at the time of reading (> end: a torn tail)
    ident: tuple[int, int] | None  # (st_dev, st_ino) of the file read
    damaged: list[tuple[int, int]] = field(default_factory=list)  # (offset, length) of complete lines that fail their check
    prev_gen: str | None = None  # the header's "prev" (None: not recorded)


def _ident(st: os.stat_result) -> tuple[int, int]:
    return (st.st_dev, st.st_ino)


def read_journal(path: Path, start: int = 0, expect_ident: tuple[int, int] | None = None) -> JournalRead:
    """Read records from byte offset ``start`` (0 = from the beginning, header included).

    Lines that fail their checksum are skipped with a warning unless they are the torn last line.
    ``start`` must be 0 or the end of a complete line. With ``expect_ident``, a file of a different
    identity raises FileNotFoundError (the caller reloads).
    """
    try:
        fd = os.open(path, os.O_RDONLY)
    except FileNotFoundError:
        if expect_ident is not None:
            raise
        return JournalRead(None, 0, [], [], 0, 0, None)
    try:
        st = os.fstat(fd)
        if expect_ident is not None and _ident(st) != expect_ident:
            raise FileNotFoundError(str(path))
        size = st.st_size
        if start > size:
            raise FileNotFoundError(str(path))  # shrunk: replaced or truncated, reload
        os.lseek(fd, start, os.SEEK_SET)
        data = read_fd(fd, size - start)
    finally:
        os.close(fd)
    gen: str | None = None
    prev_gen: str | None = None
    header_end = 0
    records: list[dict] = []
    offsets: list[int] = []
    damaged: list[tuple[int, int]] = []
    pos = 0
    last_nl = data.rfind(b"\n")
    complete = data[: last_nl + 1] if last_nl >= 0 else b""
    for line in complete.split(b"\n")[:-1] if complete else []:
        line_start = start + pos
        pos += len(line) + 1
        rec = decode_line(line)
        if rec is None:
            if line_start == 0 and not _looks_like_journal(line):
                raise StoreError(f"{path}: not an annotator journal (no header line); move it aside to open the store")
            damaged.append((line_start, len(line) + 1))
            warnings.warn(f"{path}: skipping a corrupt journal line at byte {line_start} ({len(line) + 1} bytes): "
                          "its record is not applied", RuntimeWarning, stacklevel=2)
            continue
        if rec.get("k") == "header":
            if line_start != 0:
                damaged.append((line_start, len(line) + 1))
                warnings.warn(f"{path}: ignoring a stray header at byte {line_start}", RuntimeWarning, stacklevel=2)
                continue
            gen = str(rec.get("gen"))
            prev_gen = None if rec.get("prev") is None else str(rec.get("prev"))
            header_end = pos
            schema = rec.get("schema")
            _check_schema(path, schema)
            continue
        records.append(rec)
        offsets.append(line_start)
    if start == 0 and gen is None and complete:
        if damaged and damaged[0][0] == 0:
            raise StoreDamagedError(f"{path}: the journal's header line is damaged", path)
        raise StoreError(f"{path}: not an annotator journal (no header line); move it aside to open the store")
    return JournalRead(gen, header_end, records, offsets, start + len(complete), size, _ident(st), damaged, prev_gen)


def _looks_like_journal(line: bytes) -> bool:
    """A first line that is a damaged journal header rather than some other file: 8 hex-ish
    characters and a space, or the header's JSON."""
    return (len(line) > 9 and line[8:9] == b" ") or b'"header"' in line or b'"gen"' in line


def _check_schema(path: Path, schema: object) -> None:
    if not isinstance(schema, int) or schema < 1:
        raise SchemaError(f"{path}: unknown journal schema version {schema!r}")
    if schema > SCHEMA_VERSION:
        raise NewerSchemaError(
            f"{path}: journal schema version {schema} is newer than this annotator reads ({SCHEMA_VERSION}); upgrade annotator"
        )


def create_journal(path: Path, gen: str, schema: int, prev_gen: str | None = None) -> tuple[int, tuple[int, int]]:
    """Atomically (re)create the journal with only its header (``prev_gen``: the generation of the
    journal it follows, "" for none). Returns (header_end, identity)."""
    tmp = path.with_name(path.name + ".tmp")
    header = {"k": "header", "gen": gen, "schema": schema}
    if prev_gen is not None:
        header["prev"] = prev_gen
    line = encode_line(header)
    fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644)
    try:
        os.write(fd, line)
        os.fsync(fd)
        st = os.fstat(fd)
    finally:
        os.close(fd)
    os.replace(tmp, path)
    fsync_path(path.parent)
    return len(line), _ident(st)


def append_lines(path: Path, data: bytes, expect_ident: tuple[int, int], truncate_to: int | None = None) -> int:
    """Append ``data`` (complete lines) and fsync; returns the new end offset.

    ``truncate_to`` first cuts a torn tail. The caller holds the write lock.
    """
    fd = os.open(path, os.O_WRONLY)
    try:
        st = os.fstat(fd)
        if _ident(st) != expect_ident:
            raise StoreError(f"{path}: the journal was replaced while the write lock was held")
        end = st.st_size
        if truncate_to is not None and truncate_to != end:
            os.ftruncate(fd, truncate_to)  # cut a torn tail left by a crashed writer
            end = truncate_to
        os.lseek(fd, end, os.SEEK_SET)
        view = memoryview(data)
        while view:
            n = os.write(fd, view)
            view = view[n:]
        os.fdatasync(fd)  # data + the size change; the line is durable from here
        return end + len(data)
    finally:
        os.close(fd)
