"""Reading older label-file layouts.

Schema 0 (the prototype layout, before frames and ROIs were stored)::

    /            attrs: schema_version = 0, annotator (str), created_at (float, optional)
    /frame_ids   (N,) str     one sample id per row
    /labels      (N,6) float64 [P0x, P0y, P0z, nzx, nzy, nzz], metres

It migrates to cloud-less frames with one ROI ``roi0`` (centre at the origin) and round-1
``ok`` demonstrations by that annotator. The uids are derived from the row content, so a
read-only open migrates to the same records every time.
"""

from __future__ import annotations

import hashlib

import h5py
import numpy as np

from annotator.errors import SchemaError
from annotator.store.records import Demonstration, check_plane, cloudless_frame_record
from annotator.store.state import StoreState
from annotator.store.status import Status

__all__ = ["read_v0"]


def read_v0(f: h5py.File, name: str | None = None) -> StoreState:
    name = f.filename if name is None else name
    for ds in ("frame_ids", "labels"):
        if ds not in f:
            raise SchemaError(f"{name}: schema 0 file without /{ds}; cannot migrate it")
    ids = f["frame_ids"].asstr()[()].tolist()
    labels = np.asarray(f["labels"][()], dtype=np.float64)
    if labels.ndim != 2 or labels.shape[1] != 6 or len(labels) != len(ids):
        raise SchemaError(f"{name}: schema 0 /labels must be (N,6) with N = len(/frame_ids); got {labels.shape}")
    annotator = str(f.attrs.get("annotator", "")).strip()
    if not annotator:
        raise SchemaError(f"{name}: schema 0 file without an annotator attribute; cannot migrate it")
    created = float(f.attrs.get("created_at", 0.0))
    state = StoreState()
    for i, (fid, row) in enumerate(zip(ids, labels)):
        try:
            plane = check_plane(row[:3], row[3:])
        except Exception as exc:
            raise SchemaError(f"{name}: schema 0 row {i} ({fid!r}): {exc}") from exc
        if fid not in state.frames:
            state.apply(cloudless_frame_record(fid, f"migrated from schema 0 ({name})", created))
            state.apply({"k": "roi", "frame_id": fid, "roi_id": "roi0", "center": [0.0, 0.0, 0.0]})
        uid = hashlib.sha1(f"v0:{i}:{fid}:{annotator}:".encode() + row.tobytes()).hexdigest()[:32]
        p0, nz = plane.p0, plane.nz
        state.add_demo(Demonstration(fid, "roi0", annotator, 1, p0, nz, Status.OK, "", created, "schema-0",
                                     "migrated from schema 0", uid))
    return state
