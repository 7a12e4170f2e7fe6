"""Import of plane rows into a label store (``annotator import-planes``).

:func:`read_plane_rows` reads (N,6) ``[P0, nz]`` rows (.npy/.csv); :func:`import_planes` stores
them as an annotator's demonstrations or a model's predictions, all or nothing per file.

Units: P0 in metres, nz unit normals.
"""

from __future__ import annotations

import io
import os
import re
from pathlib import Path
from typing import Iterable, Optional

import numpy as np

from annotator.errors import AnnotatorError
from annotator.store.cloud_import import ImportedFile, ImportReport, _LazyStore
from annotator.store.provenance import plane_row_provenance

__all__ = ["default_key", "import_planes", "read_plane_rows"]


def _is_header(line: str) -> bool:
    """A CSV line with a field that is not a number but has letters (``p0x``); ``1E-3``, ``nan``
    and ``inf`` are numbers, so a first row of data is never dropped."""
    for fld in line.split(","):
        try:
            float(fld)
        except ValueError:
            if re.search(r"[A-Za-z_]", fld):
                return True
    return False


def read_plane_rows(path: str | os.PathLike) -> np.ndarray:
    """(N,6) float64 rows ``[P0x, P0y, P0z, nzx, nzy, nzz]`` from a .npy or .csv file (a CSV may
    have one header line). Raises AnnotatorError naming the file and what is wrong."""
    path = Path(path)
    if not path.is_file():
        raise AnnotatorError(f"{path}: no such file")
    try:
        if path.suffix.lower() == ".npy":
            arr = np.load(path, allow_pickle=False)
        elif path.suffix.lower() == ".csv":
            lines = [ln for ln in path.read_text().splitlines() if ln.strip()]
            if lines and _is_header(lines[0]):
                lines = lines[1:]
            arr = np.loadtxt(io.StringIO("\n".join(lines)), delimiter=",", ndmin=2) if lines else np.zeros((0, 6))
        else:
            raise AnnotatorError(f"{path}: expected a .npy or .csv file of [P0, nz] rows")
    except (OSError, ValueError) as exc:
        raise AnnotatorError(f"{path}: cannot read label rows: {exc}") from exc
    arr = np.asarray(arr)
    if arr.ndim != 2 or arr.shape[1] != 6 or not np.issubdtype(arr.dtype, np.number):
        raise AnnotatorError(f"{path}: expected (N,6) rows [P0x, P0y, P0z, nzx, nzy, nzz], got shape {arr.shape} {arr.dtype}")
    return arr.astype(np.float64)


def default_key(path: str | os.PathLike) -> str:
    """``head_test_demonstrated.npy`` -> ``head_test``: the demonstrated and predicted files of
    one set share their frame ids."""
    return re.sub(r"_(demonstrated|predicted|pred|labels?|gt)$", "", Path(path).stem)


def import_planes(
    files: Iterable[str | os.PathLike],
    store: object,
    *,
    annotator: Optional[str] = None,
    round: int = 1,
    model_id: Optional[str] = None,
    split: str = "",
    key: Optional[str] = None,
    roi: str = "roi0",
) -> ImportReport:
    """Import label rows (:func:`read_plane_rows`) as ``annotator``'s demonstrations or
    ``model_id``'s predictions, all or nothing per file.

    Row i of FILE becomes frame KEY/iiii (a cloud-less frame unless it exists) with ROI ``roi``;
    KEY is ``key`` or :func:`default_key` of the file, so the demonstrated and predicted rows of
    one set pair up. ``store``: a path (created on the first accepted file) or an open LabelStore.
    """
    from annotator.geometry import CuttingPlane
    from annotator.store.records import PredictionIn

    files = [Path(p) for p in files]
    if not files:
        raise AnnotatorError("name the .npy/.csv files to import")
    if (annotator is None) == (model_id is None):
        raise AnnotatorError("give either --annotator NAME (demonstrations) or --model-id ID (predictions)")
    if key is not None and len(files) != 1:
        raise AnnotatorError("--key names the frames of one file; give one file with it")
    what = f"demonstrations by {annotator} round {round}" if annotator is not None else f"predictions of {model_id}"
    lazy = _LazyStore(store)
    rep = ImportReport(store=lazy.path, kind="planes")
    try:
        for path in files:
            try:
                rows = read_plane_rows(path)
                prefix = key or default_key(path)
                planes = []
                for i, row in enumerate(rows):
                    try:
                        planes.append(CuttingPlane.from_array(row))
                    except ValueError as exc:
                        raise AnnotatorError(f"row {i}: {exc}") from None
                fids = [f"{prefix}/{i:04d}" for i in range(len(rows))]
                s = lazy.get()
                with s.batch():
                    for i, fid in enumerate(fids):
                        if not s.has_frame(fid):
                            s.add_cloudless_frame(fid, source=f"{path.name}#{i}", split=split)
                        if not any(r.roi_id == roi for r in s.rois(fid)):
                            s.add_roi(fid, roi, (0.0, 0.0, 0.0))
                    if annotator is not None:
                        for i, (fid, pl) in enumerate(zip(fids, planes)):
                            s.add_demonstration(fid, roi, pl.p0, pl.nz, annotator, round,
                                                provenance=plane_row_provenance(path.name, i))
                    else:
                        s.add_predictions(model_id, [PredictionIn(fid, roi, pl.p0, pl.nz) for fid, pl in zip(fids, planes)])
                lazy.wrote = lazy.wrote or bool(fids)
                rep.imported.append(ImportedFile(path, fids, len(rows), what))
            except AnnotatorError as exc:
                rep.refused.append((path, str(exc)))
    finally:
        lazy.close()
    rep.created = lazy.created and lazy.wrote
    return rep
