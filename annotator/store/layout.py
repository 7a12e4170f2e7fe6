"""On-disk layout of a store ``S.h5``: the label file (checkpoint) and the frame cloud files.

Files of a store at ``S.h5``::

    S.h5            label file (checkpoint): frame index, rois, references, demonstrations,
                    predictions as column datasets; replaced only atomically
    S.h5.journal    records added since that checkpoint (see annotator.store.journal)
    S.h5.lock       write lock (flock), holds the last writer's PID
    S.frames/       one immutable HDF5 file per frame cloud

    S.h5.prev       the previous checkpoint (a hard link kept when a checkpoint replaces S.h5;
                    a copy of S.h5 after a recovery or the first write to a store without one)
    S.h5.journal.prev  the journal that followed S.h5.prev (its records are in S.h5)

Every file is written to a ``.tmp`` sibling, fsynced, renamed into place, and the directory is
fsynced, so a crash leaves either the old or the new version, never a torn one. Every HDF5 file
is built in memory and written with a checksum header (:mod:`annotator.store.integrity`), so
HDF5 itself never writes to disk (a full disk is a clean OSError) and damage is found before
h5py parses anything.
"""

from __future__ import annotations

import hashlib
import json
import os
import re
import shutil
import uuid
import warnings
from contextlib import contextmanager
from pathlib import Path
from typing import Iterator

import h5py
import numpy as np

from annotator.atomic import fsync_path
from annotator.clouds.camera import CameraIntrinsics, depth_to_points
from annotator.clouds.frame import Frame
from annotator.errors import NewerSchemaError, SchemaError, StoreDamagedError, StoreError
from annotator.store.integrity import frame_image, read_verified, write_file
from annotator.store.records import Demonstration, pred_to_dict
from annotator.store.state import StoreState

__all__ = [
    "SCHEMA_VERSION",
    "checkpoint_bytes",
    "keep_copies",
    "keep_previous",
    "FORMAT_NAME",
    "StorePaths",
    "write_checkpoint",
    "read_checkpoint",
    "write_cloud",
    "read_cloud",
    "frame_record_from_cloud",
]

#: Version of the label-file layout written by this code. History: 0 = prototype layout
#: (``/labels`` (N,6) + ``/frame_ids``, one annotator; migrated on open), 1 = this layout.
SCHEMA_VERSION = 1
FORMAT_NAME = "annotator-label-store"

_STR = h5py.string_dtype("utf-8")
_GZIP = {"compression": "gzip", "compression_opts": 4, "shuffle": True}


class StorePaths:
    """The paths that make up the store at ``path``."""

    def __init__(self, path: str | os.PathLike) -> None:
        self.label = Path(path).expanduser().absolute()
        self.journal = self.label.with_name(self.label.name + ".journal")
        self.lock = self.label.with_name(self.label.name + ".lock")
        self.tmp = self.label.with_name(self.label.name + ".tmp")
        self.prev = self.label.with_name(self.label.name + ".prev")
        self.journal_prev = self.journal.with_name(self.journal.name + ".prev")
        stem = self.label.stem if self.label.suffix.lower() in (".h5", ".hdf5") else self.label.name
        self.frames = self.label.with_name(stem + ".frames")

    def cloud_name(self, frame_id: str) -> str:
        safe = re.sub(r"[^A-Za-z0-9._-]+", "_", frame_id)[:80]
        return f"{safe}-{hashlib.sha1(frame_id.encode('utf-8')).hexdigest()[:10]}.h5"


# ---------------------------------------------------------------- column tables

# kind: str | json | i8 | f8 | bool | vec3 | shape
FRAME_COLUMNS = [
    ("frame_id", "str"), ("has_cloud", "bool"), ("cloud_file", "str"), ("encoding", "str"),
    ("n_points", "i8"), ("n_valid", "i8"), ("shape", "shape"), ("camera_id", "str"), ("source", "str"),
    ("group", "str"), ("split", "str"), ("metadata", "json"), ("capture_time", "f8"), ("added_at", "f8"),
    ("digest", "str"),
]
ROI_COLUMNS = [("frame_id", "str"), ("roi_id", "str"), ("center", "vec3"), ("provenance", "str")]
#: Columns a label file written before them lacks; read as empty (older readers skip them).
OPTIONAL_COLUMNS = {("rois", "provenance")}
REF_COLUMNS = [("frame_id", "str"), ("roi_id", "str"), ("p0", "vec3"), ("nz", "vec3")]
DEMO_COLUMNS = [
    ("frame_id", "str"), ("roi_id", "str"), ("annotator", "str"), ("round", "i8"), ("p0", "vec3"),
    ("nz", "vec3"), ("status", "str"), ("comment", "str"), ("created_at", "f8"), ("tool_version", "str"),
    ("provenance", "str"), ("uid", "str"),
]
PRED_COLUMNS = [
    ("model_id", "str"), ("frame_id", "str"), ("roi_id", "str"), ("p0", "vec3"), ("nz", "vec3"),
    ("inference_ms", "f8"), ("crop_center", "vec3"), ("created_at", "f8"),
]


def _write_table(f: h5py.File, name: str, columns: list[tuple[str, str]], rows: list[dict] | None,
                 cols: dict | None = None, n: int | None = None) -> None:
    """Write a column table from row dicts, or from ready columns (``cols``, ``n`` rows)."""
    g = f.create_group(name)
    g.attrs["n_rows"] = len(rows) if rows is not None else int(n)
    for col, kind in columns:
        vals = cols[col] if cols is not None else [r.get(col) for r in rows]
        if kind == "vec3" and isinstance(vals, np.ndarray):
            g.create_dataset(col, data=vals.reshape(-1, 3).astype(np.float64))
            continue
        if kind == "str":
            data = np.array([v or "" for v in vals], dtype=object)
            g.create_dataset(col, data=data, dtype=_STR)
        elif kind == "json":
            data = np.array([json.dumps(v or {}, sort_keys=True) for v in vals], dtype=object)
            g.create_dataset(col, data=data, dtype=_STR)
        elif kind == "i8":
            g.create_dataset(col, data=np.array(vals, dtype=np.int64).reshape(-1))
        elif kind == "bool":
            g.create_dataset(col, data=np.array(vals, dtype=bool).reshape(-1))
        elif kind == "f8":
            g.create_dataset(col, data=np.array([np.nan if v is None else v for v in vals], dtype=np.float64).reshape(-1))
        elif kind == "vec3":
            arr = np.array([[np.nan] * 3 if v is None else v for v in vals], dtype=np.float64).reshape(-1, 3)
            g.create_dataset(col, data=arr)
        elif kind == "shape":
            arr = np.array([[0, 0] if not v else v for v in vals], dtype=np.int64).reshape(-1, 2)
            g.create_dataset(col, data=arr)
        else:  # pragma: no cover
            raise AssertionError(kind)


def _read_table(f: h5py.File, name: str, columns: list[tuple[str, str]], where: object = None) -> list[dict]:
    where = f.filename if where is None else where
    if name not in f:
        raise SchemaError(f"{where}: missing group /{name}")
    g = f[name]
    n = int(g.attrs.get("n_rows", 0))
    cols: dict[str, list] = {}
    for col, kind in columns:
        if col not in g and (name, col) in OPTIONAL_COLUMNS:
            cols[col] = [""] * n
            continue
        if col not in g:
            raise SchemaError(f"{where}: missing dataset /{name}/{col}")
        ds = g[col]
        if kind in ("str", "json"):
            vals = ds.asstr()[()].tolist() if n else []
            if kind == "json":
                vals = [json.loads(v) for v in vals]
        elif kind == "vec3":
            arr = ds[()]
            vals = [None if not np.all(np.isfinite(r)) else r.tolist() for r in arr]
        elif kind == "shape":
            vals = [None if r[0] == 0 else [int(r[0]), int(r[1])] for r in ds[()]]
        elif kind == "f8":
            vals = [None if np.isnan(v) else float(v) for v in ds[()]]
        elif kind == "bool":
            vals = [bool(v) for v in ds[()]]
        else:
            vals = [int(v) for v in ds[()]]
        if len(vals) != n:
            raise SchemaError(f"{where}: /{name}/{col} has {len(vals)} rows, expected {n}")
        cols[col] = vals
    return [{c: cols[c][i] for c, _ in columns} for i in range(n)]


def _read_demos(f: h5py.File, where: object = None) -> list[Demonstration]:
    """The demonstrations table, column-wise (fast path of _read_table for the biggest table)."""
    where = f.filename if where is None else where
    if "demonstrations" not in f:
        raise SchemaError(f"{where}: missing group /demonstrations")
    g = f["demonstrations"]
    n = int(g.attrs.get("n_rows", 0))
    cols = {}
    for col, kind in DEMO_COLUMNS:
        if col not in g:
            raise SchemaError(f"{where}: missing dataset /demonstrations/{col}")
        ds = g[col]
        cols[col] = (ds.asstr()[()].tolist() if n else []) if kind == "str" else ds[()]
        if len(cols[col]) != n:
            raise SchemaError(f"{where}: /demonstrations/{col} has {len(cols[col])} rows, expected {n}")
    p0 = np.ascontiguousarray(cols["p0"], dtype=np.float64).reshape(-1, 3)
    nz = np.ascontiguousarray(cols["nz"], dtype=np.float64).reshape(-1, 3)
    p0.setflags(write=False)
    nz.setflags(write=False)
    rounds = cols["round"].tolist()
    created = cols["created_at"].tolist()
    return [
        Demonstration(cols["frame_id"][i], cols["roi_id"][i], cols["annotator"][i], int(rounds[i]), p0[i], nz[i],
                      cols["status"][i], cols["comment"][i], float(created[i]), cols["tool_version"][i],
                      cols["provenance"][i], cols["uid"][i])
        for i in range(n)
    ]


@contextmanager
def _memory_file() -> Iterator[h5py.File]:
    """A new HDF5 file that lives only in memory (HDF5 never touches the disk)."""
    f = h5py.File(f"annotator-{uuid.uuid4().hex}.h5", "w", driver="core", backing_store=False,
                  libver=("earliest", "v110"))
    try:
        yield f
    finally:
        f.close()


def _image(f: h5py.File) -> bytes:
    f.flush()
    return bytes(f.id.get_file_image())


def _open_image(image: bytes) -> h5py.File:
    return h5py.File(h5py.h5f.open_file_image(image), "r")


def _copy_replace(src: Path, dst: Path) -> None:
    """Make ``dst`` a copy of ``src`` (own inode and blocks), atomically: copied in pieces to a
    ``.tmp`` sibling (no second copy of a label file in memory), fsynced, renamed over ``dst``."""
    tmp = dst.with_name(dst.name + ".tmp")
    try:
        shutil.copyfile(src, tmp)
        fsync_path(tmp)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise
    os.replace(tmp, dst)


def _link_replace(src: Path, dst: Path) -> None:
    """Make ``dst`` a hard link to ``src`` (a copy where links are not supported), atomically."""
    tmp = dst.with_name(dst.name + ".tmp")
    tmp.unlink(missing_ok=True)
    try:
        os.link(src, tmp)
    except OSError:
        _copy_replace(src, dst)
        return
    os.replace(tmp, dst)


def keep_previous(paths: StorePaths) -> bool:
    """Keep the current label file and its journal as ``S.h5.prev`` / ``S.h5.journal.prev`` (hard
    links), if the label file verifies. Returns whether it was kept. Called before a checkpoint
    replaces the label file; the journal is linked second so that the kept pair always chains
    (see docs/store.md, "Recovery")."""
    if not paths.label.exists():
        return False
    try:
        read_verified(paths.label, "label file")
    except (StoreError, OSError) as exc:
        warnings.warn(f"{paths.label}: not kept as the previous checkpoint: {exc}", RuntimeWarning, stacklevel=3)
        return False
    _link_replace(paths.label, paths.prev)
    if paths.journal.exists():
        _link_replace(paths.journal, paths.journal_prev)
    fsync_path(paths.label.parent)
    return True


def keep_copies(paths: StorePaths) -> None:
    """Keep the label file and its journal as ``S.h5.prev`` / ``S.h5.journal.prev`` as COPIES (own
    inodes, own blocks), not hard links, after checking the label file: a link to a file that
    stays in place would share its next media fault. Label first, journal second, so the pair
    always chains. Used after a recovery and on the first write to a store that has no
    ``S.h5.prev`` (a copied store), so that no label file is ever the only one."""
    read_verified(paths.label, "label file")
    for src, dst in ((paths.label, paths.prev), (paths.journal, paths.journal_prev)):
        if src.exists():
            _copy_replace(src, dst)
    fsync_path(paths.label.parent)


def checkpoint_bytes(paths: StorePaths, state: StoreState, journal_gen: str, journal_offset: int, next_gen: str) -> bytes:
    """The label file's bytes (checksum header + HDF5 image) for ``state``."""
    from annotator._version import __version__

    with _memory_file() as f:
        f.attrs["format"] = FORMAT_NAME
        f.attrs["schema_version"] = SCHEMA_VERSION
        f.attrs["tool_version"] = __version__
        f.attrs["journal_gen"] = journal_gen
        f.attrs["journal_offset"] = int(journal_offset)
        f.attrs["journal_next_gen"] = next_gen
        f.attrs["frames_dir"] = paths.frames.name
        _write_table(f, "frames", FRAME_COLUMNS, list(state.frames.values()))
        _write_table(f, "rois", ROI_COLUMNS, [
            {"frame_id": r.frame_id, "roi_id": r.roi_id, "center": r.center.tolist(), "provenance": r.provenance}
            for r in state.rois.values()
        ])
        _write_table(f, "references", REF_COLUMNS, [
            {"frame_id": r.frame_id, "roi_id": r.roi_id, "p0": r.p0.tolist(), "nz": r.nz.tolist()}
            for r in state.refs.values()
        ])
        ds = state.demos
        _write_table(f, "demonstrations", DEMO_COLUMNS, None, n=len(ds), cols={
            "frame_id": [d.frame_id for d in ds], "roi_id": [d.roi_id for d in ds],
            "annotator": [d.annotator for d in ds], "round": [d.round for d in ds],
            "p0": np.array([d.p0 for d in ds], dtype=np.float64).reshape(-1, 3),
            "nz": np.array([d.nz for d in ds], dtype=np.float64).reshape(-1, 3),
            "status": [d.status for d in ds], "comment": [d.comment for d in ds],
            "created_at": [d.created_at for d in ds], "tool_version": [d.tool_version for d in ds],
            "provenance": [d.provenance for d in ds], "uid": [d.uid for d in ds],
        })
        _write_table(f, "predictions", PRED_COLUMNS, [
            pred_to_dict(p) for by_roi in state.preds.values() for p in by_roi.values()
        ])
        image = _image(f)
    return frame_image(image)  # after the in-memory file is closed: two copies of the image at once, not three


def write_checkpoint(paths: StorePaths, state: StoreState, journal_gen: str, journal_offset: int, next_gen: str,
                     *, keep_prev: bool = True) -> None:
    """Write the whole state as the label file, atomically (tmp + fsync + rename + dir fsync),
    keeping the one it replaces as ``S.h5.prev`` (``keep_prev``).

    ``journal_gen``/``journal_offset``: the journal generation and byte offset this checkpoint
    already contains; ``next_gen``: the generation of the fresh journal that follows it. A full
    disk raises OSError with the label file untouched and no temporary file left.
    """
    data = checkpoint_bytes(paths, state, journal_gen, journal_offset, next_gen)
    write_file(paths.tmp, data)
    if keep_prev:
        keep_previous(paths)
    os.replace(paths.tmp, paths.label)
    fsync_path(paths.label.parent)


_PARSE_ERRORS = (KeyError, ValueError, TypeError, AttributeError, IndexError, OverflowError, OSError, RuntimeError)


def read_checkpoint(path: Path) -> tuple[StoreState, dict]:
    """Read a label file -> (state, meta). meta: schema_version, journal_gen, journal_offset,
    journal_next_gen, migrated_from (None or the old version), checksummed (bool). Raises
    StoreDamagedError for a file that fails its checksum (before h5py parses it), SchemaError
    for files this code cannot read."""
    try:
        image, verified = read_verified(Path(path), "label file")
    except FileNotFoundError as exc:
        raise StoreError(f"{path}: the label file is missing") from exc
    # Past a verified checksum a parse failure is a bug (SchemaError); in a file without one it is damage.
    failed = SchemaError if verified else StoreDamagedError
    try:
        f = _open_image(image)
    except _PARSE_ERRORS as exc:
        raise failed(f"{path}: the label file is damaged or not readable HDF5 ({exc}; it has no checksum, written "
                     "before checksums existed)" if not verified else f"{path}: not a readable HDF5 file ({exc})") from exc
    try:
        with f:
            state, meta = _read_checkpoint_file(f, path)
    except (SchemaError, StoreDamagedError):
        raise
    except (StoreError, *_PARSE_ERRORS) as exc:
        raise failed(f"{path}: the label file is damaged or unreadable ({type(exc).__name__}: {exc})") from exc
    meta["checksummed"] = verified
    return state, meta


def _read_checkpoint_file(f: h5py.File, path: Path) -> tuple[StoreState, dict]:
    if "schema_version" not in f.attrs:
        raise SchemaError(f"{path}: not an annotator label store (no schema_version attribute)")
    raw = f.attrs["schema_version"]
    try:
        version = int(raw)
        if version != raw:
            raise ValueError
    except (TypeError, ValueError):
        raise SchemaError(f"{path}: unknown schema version {raw!r}") from None
    if version > SCHEMA_VERSION:
        raise NewerSchemaError(
            f"{path}: schema version {version} is newer than this annotator reads (up to "
            f"{SCHEMA_VERSION}); upgrade annotator to open it"
        )
    if version == 0:
        from annotator.store.migrate import read_v0

        state = read_v0(f, str(path))
        return state, {"schema_version": 0, "journal_gen": "", "journal_offset": 0,
                       "journal_next_gen": "", "migrated_from": 0}
    if version < 0:
        raise SchemaError(f"{path}: unknown schema version {version}")
    if f.attrs.get("format") != FORMAT_NAME:
        raise SchemaError(f"{path}: format attribute is {f.attrs.get('format')!r}, expected {FORMAT_NAME!r}")
    state = StoreState()
    for rec in _read_table(f, "frames", FRAME_COLUMNS, path):
        rec["k"] = "frame"
        state.apply(rec)
    for rec in _read_table(f, "rois", ROI_COLUMNS, path):
        rec["k"] = "roi"
        state.apply(rec)
    for rec in _read_table(f, "references", REF_COLUMNS, path):
        rec["k"] = "ref"
        state.apply(rec)
    for d in _read_demos(f, path):
        state.add_demo(d)
    for rec in _read_table(f, "predictions", PRED_COLUMNS, path):
        rec["k"] = "pred"
        state.apply(rec)
    meta = {
        "schema_version": version,
        "journal_gen": str(f.attrs.get("journal_gen", "")),
        "journal_offset": int(f.attrs.get("journal_offset", 0)),
        "journal_next_gen": str(f.attrs.get("journal_next_gen", "")),
        "migrated_from": None,
    }
    return state, meta


# ---------------------------------------------------------------- frame clouds


def frame_digest(frame: Frame) -> str:
    """SHA-1 of the points' and colours' bytes (C order), hashed in place (no copy of a cloud)."""
    h = hashlib.sha1(memoryview(np.ascontiguousarray(frame.points)).cast("B"))
    if frame.colors is not None:
        h.update(memoryview(np.ascontiguousarray(frame.colors)).cast("B"))
    return h.hexdigest()


def _same_points(a: np.ndarray, b: np.ndarray) -> bool:
    """Bit-exact on finite values, same NaN positions (NaN payloads are not kept)."""
    if a.shape != b.shape:
        return False
    fa, fb = np.isfinite(a), np.isfinite(b)
    if not np.array_equal(fa, fb):
        return False
    return bool(np.array_equal(a.view(np.uint32)[fa], b.view(np.uint32)[fb]))


def choose_encoding(frame: Frame) -> tuple[str, np.ndarray]:
    """Smallest exact encoding of the points: ``depth_u16`` (integer depth units), ``depth_f32``
    (z only; x, y rebuilt by depth_to_points) or ``xyz``. Returns (encoding, data)."""
    pts = frame.points
    if frame.shape is not None and frame.intrinsics is not None and len(pts):
        h, w = frame.shape
        intr = frame.intrinsics
        z = pts[:, 2].reshape(h, w)
        zc = np.where(np.isfinite(z) & (z > 0), z, np.float32(np.nan)).astype(np.float32)
        if _same_points(depth_to_points(zc, intr), pts):
            scale = np.float32(intr.depth_scale)
            with np.errstate(invalid="ignore"):
                units = np.rint(np.nan_to_num(zc, nan=0.0).astype(np.float64) * float(scale))
            if units.max(initial=0) < 65536:
                d16 = units.astype(np.uint16)
                if _same_points(_z_from_u16(d16, scale), zc):
                    return "depth_u16", d16
            return "depth_f32", zc
    return "xyz", pts


def _z_from_u16(d16: np.ndarray, scale: np.float32) -> np.ndarray:
    z = d16.astype(np.float32) / np.float32(scale)
    return np.where(d16 > 0, z, np.float32(np.nan)).astype(np.float32)


def write_cloud(path: Path, frame: Frame, frame_id: str, record: dict | None = None) -> str:
    """Write one frame's cloud file atomically, with its checksum; returns the encoding used.
    ``record``: the frame record's ``group`` and ``split``, kept as attributes so recovery can
    rebuild the frame from this file alone (:func:`frame_record_from_cloud`). No time is kept: the
    same frame must give the same bytes (the bundled sample regenerates byte for byte), and the
    file's mtime is when it was added."""
    encoding, data = choose_encoding(frame)
    tmp = path.with_name(path.name + ".tmp")
    n = len(frame.points)
    with _memory_file() as f:
        f.attrs["format"] = "annotator-frame"
        f.attrs["schema_version"] = SCHEMA_VERSION
        f.attrs["frame_id"] = frame_id
        f.attrs["encoding"] = encoding
        f.attrs["n_points"] = n
        f.attrs["shape"] = np.array(frame.shape if frame.shape else (0, 0), dtype=np.int64)
        f.attrs["source"] = frame.source
        f.attrs["camera_id"] = frame.camera_id
        f.attrs["capture_time"] = np.nan if frame.capture_time is None else float(frame.capture_time)
        f.attrs["metadata"] = json.dumps(frame.metadata, sort_keys=True)
        f.attrs["intrinsics"] = json.dumps(frame.intrinsics.as_dict() if frame.intrinsics else None)
        for key in ("group", "split"):
            if record and key in record:
                f.attrs[key] = record[key]
        if encoding == "xyz":
            rows = max(1, min(n, 65536))
            f.create_dataset("points", data=data, chunks=(rows, 3) if n else None, **(_GZIP if n else {}))
        else:
            h, w = data.shape
            f.create_dataset("depth", data=data, chunks=(max(1, min(h, 65536 // max(w, 1))), w), **_GZIP)
        if frame.colors is not None:
            rows = max(1, min(n, 65536))
            f.create_dataset("colors", data=frame.colors, chunks=(rows, 3) if n else None, **(_GZIP if n else {}))
        if frame.extrinsics is not None:
            f.create_dataset("extrinsics", data=frame.extrinsics)
        blob = frame_image(_image(f))
    write_file(tmp, blob)
    os.replace(tmp, path)
    fsync_path(path.parent)
    return encoding


def read_cloud(path: Path) -> Frame:
    """Read a frame cloud file back into a Frame (points bit-exact on finite values); its
    checksum is verified first (StoreDamagedError naming the file when it fails)."""
    try:
        image, _ = read_verified(Path(path), "frame cloud file")
    except FileNotFoundError as exc:
        raise StoreError(f"{path}: the frame cloud file is missing") from exc
    except StoreDamagedError as exc:
        raise StoreDamagedError(f"{exc}; the store cannot rebuild a cloud: re-import the frame from its source "
                                "or restore the file from a backup", path) from exc
    try:
        f = _open_image(image)
    except _PARSE_ERRORS as exc:
        raise StoreError(f"{path}: cannot read the frame cloud ({exc})") from exc
    with f:
        try:
            return _frame_from_file(f, path)
        except (KeyError, ValueError, TypeError, AttributeError, OSError) as exc:  # a damaged or foreign file
            raise StoreError(f"{path}: damaged frame cloud file ({type(exc).__name__}: {exc})") from exc


def _frame_from_file(f: h5py.File, path: Path) -> Frame:
    """The Frame stored in an open cloud file (read_cloud turns a damaged file into StoreError)."""
    encoding = str(f.attrs["encoding"])
    shape_a = [int(v) for v in f.attrs["shape"]]
    shape = None if shape_a[0] == 0 else (shape_a[0], shape_a[1])
    intr_d = json.loads(f.attrs["intrinsics"])
    intr = CameraIntrinsics.from_dict(intr_d) if intr_d else None
    if encoding == "xyz":
        points = f["points"][()]
    elif encoding in ("depth_f32", "depth_u16"):
        d = f["depth"][()]
        z = _z_from_u16(d, np.float32(intr.depth_scale)) if encoding == "depth_u16" else d
        points = depth_to_points(z, intr)
    else:
        raise SchemaError(f"{path}: unknown cloud encoding {encoding!r}")
    colors = f["colors"][()] if "colors" in f else None
    ext = f["extrinsics"][()] if "extrinsics" in f else None
    ct = float(f.attrs["capture_time"])
    return Frame(
        points=points, colors=colors, shape=shape, intrinsics=intr, extrinsics=ext,
        source=str(f.attrs["source"]), camera_id=str(f.attrs["camera_id"]),
        capture_time=None if np.isnan(ct) else ct, metadata=json.loads(f.attrs["metadata"]),
    )


def frame_record_from_cloud(path: Path) -> dict:
    """The frame record (journal form) of a verified cloud file, for recovery when the label
    file that listed it is lost. ``group`` and ``split`` come from the file's attributes (""
    in files written before they were kept), ``added_at`` is the file's mtime."""
    image, _ = read_verified(Path(path), "frame cloud file")
    try:
        with _open_image(image) as f:
            frame = _frame_from_file(f, path)
            attrs = {k: f.attrs[k] for k in ("frame_id", "encoding", "group", "split") if k in f.attrs}
    except (*_PARSE_ERRORS, SchemaError) as exc:
        raise StoreError(f"{path}: damaged frame cloud file ({type(exc).__name__}: {exc})") from exc
    ct = frame.capture_time
    return {
        "k": "frame", "frame_id": str(attrs["frame_id"]), "has_cloud": True, "cloud_file": Path(path).name,
        "encoding": str(attrs["encoding"]), "n_points": frame.n_points, "n_valid": frame.n_valid,
        "shape": list(frame.shape) if frame.shape else None, "camera_id": frame.camera_id, "source": frame.source,
        "group": str(attrs.get("group", "")), "split": str(attrs.get("split", "")),
        "metadata": {str(k): str(v) for k, v in frame.metadata.items()},
        "capture_time": ct if ct is not None and np.isfinite(ct) else None,
        "added_at": os.stat(path).st_mtime, "digest": frame_digest(frame),
    }


def new_gen() -> str:
    return uuid.uuid4().hex
