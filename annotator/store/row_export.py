"""Label rows out of a label store (``annotator export-labels`` as JSON or CSV).

:func:`label_rows` gives an open store's demonstrations or a model's predictions as rows (dicts)
with the 6-DoF tool pose; :func:`export_rows` writes them as JSON or CSV as they are made (memory
does not grow with the store beyond its own state), :func:`write_rows` / :func:`rows_text` a list
of rows; every file atomically with the usual umask mode.

Units: P0 and positions in metres, nz unit normals, both in the camera frame of their frame.
"""

from __future__ import annotations

import csv
import io
import json
import os
from pathlib import Path
from typing import Iterable, Iterator, Literal, Optional, Sequence, TextIO

import numpy as np

from annotator.errors import AnnotatorError, StoreError
from annotator.geometry import DEFAULT_ROB

__all__ = ["csv_text", "export_rows", "iter_label_rows", "label_rows", "rows_text", "write_rows"]


def _pose_fields(p0: np.ndarray, nz: np.ndarray, rob: Sequence[float]) -> dict:
    """The tool pose of one label; where ``rob`` is parallel to nz (roll undefined, see
    annotator.geometry) no pose but the reason, as ``pose_error``."""
    from annotator.geometry import RollUndefinedError, tool_pose

    if not (np.all(np.isfinite(p0)) and np.all(np.isfinite(nz))):
        return {"position": None, "quaternion_wxyz": None}
    try:
        pos, quat = tool_pose(p0, nz, rob)
    except RollUndefinedError as exc:
        return {"position": None, "quaternion_wxyz": None, "pose_error": str(exc)}
    return {"position": pos.tolist(), "quaternion_wxyz": quat.tolist()}


def iter_label_rows(
    store,
    *,
    annotator: Optional[str] = None,
    round: Optional[int] = None,
    model_id: Optional[str] = None,
    rob: Sequence[float] = DEFAULT_ROB,
    all_versions: bool = False,
) -> Iterator[dict]:
    """Rows (dicts), made one at a time, of an open store's latest demonstrations (every
    version with ``all_versions``, deleted included), or of ``model_id``'s predictions, each
    with the 6-DoF tool pose (position = P0 m, quaternion w x y z from nz and the cell vector
    ``rob``). A malformed ``rob`` (GeometryError) or an unknown model (StoreError) raises here,
    before any row."""
    from annotator.geometry import roll_defined

    roll_defined(np.array([0.0, 0.0, 1.0]), rob)  # validates rob (finite, non-zero)
    if model_id is not None:
        if model_id not in store.model_ids():
            raise StoreError(f"no predictions of model {model_id!r}; models: {', '.join(store.model_ids()) or 'none'}")
        return (_prediction_row(p, rob) for p in store.predictions(model_id))
    demos = store.demonstrations(annotator=annotator, round=round, latest=not all_versions, include_deleted=all_versions)
    return (_demonstration_row(d, rob) for d in demos)


def label_rows(store, **selection) -> list[dict]:
    """:func:`iter_label_rows` (same arguments) as a list."""
    return list(iter_label_rows(store, **selection))


def _prediction_row(p, rob: Sequence[float]) -> dict:
    return {"frame_id": p.frame_id, "roi_id": p.roi_id, "model_id": p.model_id,
            "p0": p.p0.tolist(), "nz": p.nz.tolist(),
            "inference_ms": None if np.isnan(p.inference_ms) else p.inference_ms,
            "crop_center": None if not np.all(np.isfinite(p.crop_center)) else p.crop_center.tolist(),
            "created_at": p.created_at, **_pose_fields(p.p0, p.nz, rob)}


def _demonstration_row(d, rob: Sequence[float]) -> dict:
    return {"frame_id": d.frame_id, "roi_id": d.roi_id, "annotator": d.annotator, "round": d.round,
            "status": d.status, "p0": d.p0.tolist() if d.has_plane else None,
            "nz": d.nz.tolist() if d.has_plane else None, "comment": d.comment, "created_at": d.created_at,
            "tool_version": d.tool_version, "provenance": d.provenance, "uid": d.uid,
            **_pose_fields(d.p0, d.nz, rob)}


def _any_pose_error(store, *, annotator=None, round=None, model_id=None, rob=DEFAULT_ROB, all_versions=False) -> bool:
    """Whether any row of :func:`iter_label_rows` (same selection) will have a ``pose_error``:
    a finite plane whose nz ``rob`` leaves the roll undefined (``geometry.roll_defined``, the
    test ``tool_pose`` applies), checked 4096 normals at a time."""
    from annotator.geometry import roll_defined

    if model_id is not None:
        src = store.predictions(model_id)
    else:
        src = store.demonstrations(annotator=annotator, round=round, latest=not all_versions,
                                   include_deleted=all_versions)
    for i in range(0, len(src), 4096):
        nz = [x.nz for x in src[i:i + 4096] if np.all(np.isfinite(x.p0)) and np.all(np.isfinite(x.nz))]
        if nz and not np.all(roll_defined(np.array(nz), rob)):
            return True
    return False


_FORMULA_START = ("=", "+", "-", "@", "\t", "\r")


def _cell(text: str) -> str:
    """A text cell a spreadsheet will not run: one starting with = + - @ (or tab / CR) gets a
    leading apostrophe (OWASP's advice against CSV formula injection)."""
    return "'" + text if text.startswith(_FORMULA_START) else text


def _flat(r: dict) -> dict:
    """One row as CSV cells (see :func:`csv_text`)."""
    f = {}
    for k, v in r.items():
        if k in ("p0", "nz", "position", "crop_center"):
            for ax, x in zip("xyz", v if v is not None else [None] * 3):
                f[f"{k}_{ax}"] = "" if x is None else repr(float(x))
        elif k == "quaternion_wxyz":
            for ax, x in zip("wxyz", v if v is not None else [None] * 4):
                f[f"q{ax}"] = "" if x is None else repr(float(x))
        elif isinstance(v, float):
            f[k] = repr(v)
        elif isinstance(v, str):
            f[k] = _cell(v)
        else:
            f[k] = "" if v is None else v
    return f


def csv_text(rows: list[dict]) -> str:
    """Rows of :func:`label_rows` as CSV: vectors flattened to ``p0_x``..., quaternion to
    ``qw qx qy qz``, floats written exactly (repr), text cells neutralised (:func:`_cell`); the
    columns are every row's, in the order they first appear."""
    out = io.StringIO()
    flat = [_flat(r) for r in rows]
    w = csv.DictWriter(out, fieldnames=list(dict.fromkeys(k for f in flat for k in f)), lineterminator="\n")
    w.writeheader()
    w.writerows(flat)
    return out.getvalue()


def _json_chunks(rows: Iterable[dict]) -> Iterator[str]:
    """``json.dumps(list(rows), indent=1) + "\n"``, a row at a time (a row's text has newlines
    only between its tokens, so indenting each of its lines by one space nests it)."""
    enc = json.JSONEncoder(indent=1)  # what json.dumps(r, indent=1) makes per call
    first = True
    for r in rows:
        yield ("[\n " if first else ",\n ") + enc.encode(r).replace("\n", "\n ")
        first = False
    yield "[]\n" if first else "\n]\n"


def _csv_chunks(rows: Iterable[dict], extra: Sequence[str] = ()) -> Iterator[str]:
    """:func:`csv_text` a row at a time, for rows that all have the first row's columns, in its
    order, plus at most ``extra`` (columns some later row adds at its end)."""
    buf = io.StringIO()
    w = None
    for r in rows:
        f = _flat(r)
        if w is None:
            w = csv.DictWriter(buf, fieldnames=list(f) + [k for k in extra if k not in f], lineterminator="\n")
            w.writeheader()
        w.writerow(f)
        yield buf.getvalue()
        buf.seek(0)
        buf.truncate()
    if w is None:
        yield "\n"  # csv_text([]): an empty header line


def _umask_mode() -> int:
    """The mode a plain ``open(..., 'w')`` gives a new file: 0o666 less the umask (0644 usually).
    Read from /proc where it can be (setting the umask to read it is not thread-safe)."""
    try:
        with open("/proc/self/status", encoding="ascii") as fh:
            mask = next(int(ln.split()[1], 8) for ln in fh if ln.startswith("Umask:"))
    except (OSError, StopIteration, ValueError, IndexError):
        mask = os.umask(0)
        os.umask(mask)
    return 0o666 & ~mask


def _write_chunks(out: str | os.PathLike | TextIO, chunks: Iterable[str]) -> None:
    """Write text to a stream, or to a file atomically with the umask's file mode (a re-export
    never leaves half a file)."""
    from annotator.atomic import atomic_write

    if hasattr(out, "write"):
        for c in chunks:
            out.write(c)
        return
    with atomic_write(Path(out), "w", encoding="utf-8") as fh:
        os.fchmod(fh.fileno(), _umask_mode())
        for c in chunks:
            fh.write(c)


def _check_format(format: str) -> None:
    if format not in ("json", "csv"):
        raise AnnotatorError(f"unknown export format {format!r} (json or csv)")


def write_rows(rows: list[dict], out: str | os.PathLike, format: Literal["json", "csv"] = "json") -> Path:
    """Write :func:`label_rows` rows (or any rows of plain values) as JSON or CSV, atomically,
    with the umask's file mode."""
    _check_format(format)
    _write_chunks(out, _json_chunks(rows) if format == "json" else [csv_text(rows)])
    return Path(out)


def rows_text(rows: list[dict], format: Literal["json", "csv"] = "json") -> str:
    """:func:`label_rows` rows as JSON (indented, one object per row) or CSV text."""
    return json.dumps(rows, indent=1) + "\n" if format == "json" else csv_text(rows)


def export_rows(store, out: str | os.PathLike | TextIO, format: Literal["json", "csv"] = "json", **selection) -> int:
    """Write the rows of :func:`iter_label_rows` (``selection``: its keyword arguments) to
    ``out`` (a file, atomically with the umask's mode, or an open text stream) as they are
    made, never all of them in memory; the bytes are those of :func:`write_rows` of
    :func:`label_rows`. Returns the number of rows."""
    _check_format(format)
    rows = iter_label_rows(store, **selection)  # validates before anything is written
    n = 0

    def counted() -> Iterator[dict]:
        nonlocal n
        for r in rows:
            n += 1
            yield r

    extra = ("pose_error",) if format == "csv" and _any_pose_error(store, **selection) else ()
    _write_chunks(out, _json_chunks(counted()) if format == "json" else _csv_chunks(counted(), extra))
    return n
