"""Subcommands over the label store: import, import-planes, label, info, merge, export-labels."""

from __future__ import annotations

import csv
import io
import json
import re
import sys
from pathlib import Path
from typing import Callable, Literal, Optional

import numpy as np
import tyro

from annotator.errors import AnnotatorError, StoreError
from annotator.geometry import DEFAULT_ROB

__all__ = ["COMMANDS", "import_clouds", "import_planes", "label", "info", "merge", "export_labels"]


def _existing_store(path: Path, readonly: bool = True):
    from annotator.store import LabelStore

    if not Path(path).is_file():
        raise StoreError(f"{path}: no such store file")
    return LabelStore(path, readonly=readonly)


# ---------------------------------------------------------------- import


def _expand(path: Path) -> list[Path]:
    """A paper-layout directory becomes its NAME.ply files (in read_paper_dir's order), so each
    sample is all-or-nothing."""
    from annotator.clouds.paper import paper_plys
    from annotator.clouds.readers import detect_format

    if path.is_dir():
        try:
            fmt = detect_format(path)
        except AnnotatorError:
            return [path]
        if fmt == "paper":
            return paper_plys(path) or [path]
    return [path]


def _roi_center(points: np.ndarray) -> list[float]:
    """Bounding-box centre of the finite points (m); the origin when there are none."""
    valid = points[np.all(np.isfinite(points), axis=1)]
    if not len(valid):
        return [0.0, 0.0, 0.0]
    return ((valid.min(axis=0).astype(np.float64) + valid.max(axis=0)) / 2.0).tolist()


def import_clouds(
    paths: tyro.conf.Positional[list[Path]],
    store: Path,
    annotator: Optional[str] = None,
    round: int = 1,
    group: str = "",
    split: str = "",
    format: Optional[str] = None,
    intrinsics: Optional[Path] = None,
) -> int:
    """Import clouds into a label store (created if missing), all or nothing per file.

    Every reader of annotator.clouds: PCD, PLY, depth PNG (+ colour, intrinsics), NPY/NPZ, ROS
    bags, and paper-layout directories (NAME.ply + NAME.json). Each cloud becomes a frame named
    after its file (bag: BAG/TOPIC/INDEX); the planes of a paper-layout sample become ROIs
    roi0, roi1, ... (centred on the cloud's bounding box) with one demonstration each by
    --annotator in --round. Prints what was imported and what was refused and why; exits 1
    when anything was refused.

    Args:
        paths: Files or directories to import.
        store: The label store (.h5).
        annotator: Who demonstrated the imported planes (required when a file has planes).
        round: Round of those demonstrations (1, 2, ...).
        group: Animal/scene id for every imported frame (leakage-free splits); default none.
        split: Split for every imported frame (train, val, test, ...); default none.
        format: Force a reader (pcd, ply, png, npy, npz, bag, paper) instead of the suffix.
        intrinsics: Camera intrinsics JSON (fx, fy, cx, cy[, width, height, depth_scale]) for depth
            PNGs that have no NAME.intrinsics.json beside them.
    """
    from annotator.clouds import read_path
    from annotator.store import LabelStore
    from annotator.store.layout import frame_digest

    if not paths:
        raise AnnotatorError("name the files or directories to import")
    imported, refused, skipped = [], [], []
    with LabelStore(store) as s:
        for path in [q for p in paths for q in _expand(Path(p))]:
            try:
                items = read_path(path, format, intrinsics=intrinsics)
                if not items:
                    raise AnnotatorError("no clouds in it")
                n_planes = sum(len(it.planes) for it in items)
                if n_planes and not annotator:
                    raise AnnotatorError(f"has {n_planes} demonstrated planes: name who made them with --annotator NAME")
                todo = []
                for it in items:
                    if s.has_frame(it.name):
                        if s.frame_info(it.name).digest == frame_digest(it.frame):
                            skipped.append((path, it.name))
                            continue
                        raise AnnotatorError(f"frame id {it.name!r} is already in the store with a different cloud")
                    todo.append(it)
                with s.batch():
                    for it in todo:
                        fid = s.add_frame(it.frame, it.name, group=group, split=split)
                        center = _roi_center(it.frame.points)
                        for k, plane in enumerate(it.planes):
                            s.add_roi(fid, f"roi{k}", center)
                            s.add_demonstration(fid, f"roi{k}", plane.p0, plane.nz, annotator, round,
                                                provenance=f"import:{path.name}")
                if todo:
                    imported.append((path, len(todo), sum(len(it.planes) for it in todo)))
            except AnnotatorError as exc:
                refused.append((path, str(exc)))
    n_frames = sum(n for _, n, _ in imported)
    n_demos = sum(m for _, _, m in imported)
    print(f"imported {len(imported)} files: {n_frames} frames, {n_demos} demonstrations into {store}")
    if skipped:
        print(f"skipped {len(skipped)} frames already in the store with the same cloud")
    if refused:
        print(f"refused {len(refused)} files:")
        for path, why in refused:
            print(f"  {path}: {why}")
    return 1 if refused else 0


def _is_header(line: str) -> bool:
    """A CSV line with a field that is not a number but has letters (``p0x``); ``1E-3``, ``nan``
    and ``inf`` are numbers, so a first row of data is never dropped."""
    for field in line.split(","):
        try:
            float(field)
        except ValueError:
            if re.search(r"[A-Za-z_]", field):
                return True
    return False


def _load_plane_rows(path: Path) -> np.ndarray:
    if not path.is_file():
        raise AnnotatorError(f"{path}: no such file")
    try:
        if path.suffix.lower() == ".npy":
            arr = np.load(path, allow_pickle=False)
        elif path.suffix.lower() == ".csv":
            text = path.read_text()
            lines = [ln for ln in text.splitlines() if ln.strip()]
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


def default_key(path: Path) -> str:
    """``head_test_demonstrated.npy`` -> ``head_test``: the demonstrated and predicted files of
    one set share their frame ids."""
    return re.sub(r"_(demonstrated|predicted|pred|labels?|gt)$", "", path.stem)


def import_planes(
    files: tyro.conf.Positional[list[Path]],
    store: Path,
    annotator: Optional[str] = None,
    round: int = 1,
    model_id: Optional[str] = None,
    split: str = "",
    key: Optional[str] = None,
    roi: str = "roi0",
) -> int:
    """Import label arrays (one [P0, nz] row of 6 numbers per sample, .npy or .csv) as
    demonstrations (--annotator) or predictions (--model-id), all or nothing per file.

    Row i of FILE becomes frame KEY/iiii (a cloud-less frame unless it exists) with ROI --roi;
    KEY is the file name without a _demonstrated/_predicted suffix, so the same rows of
    head_test_demonstrated.npy and head_test_predicted.npy pair up.

    Args:
        files: .npy or .csv files of (N,6) rows [P0x, P0y, P0z, nzx, nzy, nzz] (metres, unit normal).
        store: The label store (.h5), created if missing.
        annotator: Import as this annotator's demonstrations.
        round: Round of the demonstrations.
        model_id: Import as this model's predictions instead.
        split: Split of the frames created (train, val, test, ...).
        key: Frame-id prefix instead of the file name (only with one file).
        roi: ROI id of every row.
    """
    from annotator.geometry import CuttingPlane
    from annotator.store import LabelStore, PredictionIn

    if not files:
        raise AnnotatorError("name the .npy/.csv files to import")
    if (annotator is None) == (model_id is None):
        raise AnnotatorError("give either --annotator NAME (demonstrations) or --model-id ID (predictions)")
    if key is not None and len(files) != 1:
        raise AnnotatorError("--key names the frames of one file; give one file with it")
    refused = []
    with LabelStore(store) as s:
        for path in files:
            try:
                rows = _load_plane_rows(Path(path))
                prefix = key or default_key(Path(path))
                planes = []
                for i, row in enumerate(rows):
                    try:
                        planes.append(CuttingPlane.from_array(row))
                    except ValueError as exc:
                        raise AnnotatorError(f"row {i}: {exc}") from None
                fids = [f"{prefix}/{i:04d}" for i in range(len(rows))]
                with s.batch():
                    for i, fid in enumerate(fids):
                        if not s.has_frame(fid):
                            s.add_cloudless_frame(fid, source=f"{Path(path).name}#{i}", split=split)
                        if not any(r.roi_id == roi for r in s.rois(fid)):
                            s.add_roi(fid, roi, (0.0, 0.0, 0.0))
                    if annotator is not None:
                        for i, (fid, pl) in enumerate(zip(fids, planes)):
                            s.add_demonstration(fid, roi, pl.p0, pl.nz, annotator, round, provenance=f"import-planes:{Path(path).name}#{i}")
                    else:
                        s.add_predictions(model_id, [PredictionIn(fid, roi, pl.p0, pl.nz) for fid, pl in zip(fids, planes)])
                what = f"demonstrations by {annotator} round {round}" if annotator else f"predictions of {model_id}"
                print(f"imported {path}: {len(rows)} {what} as frames {prefix}/0000..{len(rows) - 1:04d}")
            except AnnotatorError as exc:
                refused.append((path, str(exc)))
    for path, why in refused:
        print(f"refused {path}: {why}")
    return 1 if refused else 0


# ---------------------------------------------------------------- label, info


def label(
    store: tyro.conf.Positional[Path],
    frame: str,
    roi: str,
    p0: tuple[float, float, float],
    nz: tuple[float, float, float],
    annotator: str,
    round: int = 1,
    status: Literal["ok", "skip", "unsure", "deleted"] = "ok",
    comment: str = "",
    create_roi: bool = False,
) -> int:
    """Add one demonstration (scripted labelling: bulk fixes, tests); durable when it returns.

    Args:
        store: The label store (.h5).
        frame: Frame id.
        roi: ROI id on that frame.
        p0: Cut point P0, metres, camera frame.
        nz: Cutting-plane normal (normalised on saving).
        annotator: Who labels.
        round: Annotation round (1, 2, ...).
        status: ok, skip, unsure or deleted.
        comment: Free text.
        create_roi: Create the ROI (centred on P0) if the frame does not have it.
    """
    with _existing_store(store, readonly=False) as s:
        if create_roi and not any(r.roi_id == roi for r in s.rois(frame)):
            s.add_roi(frame, roi, p0)
        d = s.add_demonstration(frame, roi, p0, nz, annotator, round, status=status, comment=comment, provenance="cli:label")
    print(f"labelled {frame}/{roi} by {annotator} round {round}: {status} (version {d.uid})")
    return 0


def info(store: tyro.conf.Positional[Path], json: bool = False, checkpoint: bool = False) -> int:
    """Summarise a store: frames, ROIs, annotators and rounds, labelled/unlabelled counts, models.

    Args:
        store: The label store (.h5).
        json: Print the summary as JSON.
        checkpoint: First fold the journal into the label file, so plain h5py readers see everything.
    """
    import json as _json

    with _existing_store(store, readonly=not checkpoint) as s:
        if checkpoint:
            s.checkpoint()
        summ = s.summary()
    if json:
        print(_json.dumps(summ, indent=2))
        return 0
    print(f"{summ['path']} (schema {summ['schema_version']})")
    splits = ", ".join(f"{k or '(none)'} {v}" for k, v in sorted(summ["splits"].items()))
    print(f"frames: {summ['frames']} ({summ['frames_with_cloud']} with a cloud; splits: {splits or '-'})")
    print(f"ROIs: {summ['rois']} ({summ['rois_without_label']} without any label); references: {summ['references']}")
    print(f"demonstrations: {summ['demonstration_versions']} versions")
    for name, e in sorted(summ["labels"].items()):
        print(f"  {name}: {e['labelled']} labelled ({e['ok']} ok, {e['unsure']} unsure, {e['skip']} skip), "
              f"{e['unlabelled']} unlabelled, {e['deleted']} deleted")
    models = ", ".join(f"{m} ({n})" for m, n in summ["models"].items())
    print(f"models: {models or '-'}")
    if summ["journal_records"]:
        print(f"journal: {summ['journal_records']} records since the last checkpoint (info --checkpoint folds them in)")
    return 0


# ---------------------------------------------------------------- merge


def merge(inputs: tyro.conf.Positional[list[Path]], out: Path, report: Optional[Path] = None) -> int:
    """Merge stores filled on different machines into a new store (deterministic).

    Every version of every label is kept; where two stores edited the same label independently
    both stay in its history, the newer one is latest, and the conflict is listed.

    Args:
        inputs: The stores to merge (read-only).
        out: The new store to write (must not exist).
        report: Also write the merge report (conflicts included) as JSON here.
    """
    from annotator.store.merge import merge_stores, write_report

    if not inputs:
        raise AnnotatorError("name the stores to merge")
    for p in inputs:
        if not Path(p).is_file():
            raise StoreError(f"{p}: no such store file")
    rep = merge_stores(list(inputs), out)
    print(rep)
    if report is not None:
        write_report(rep, report)
    return 0


# ---------------------------------------------------------------- export


def _pose_fields(p0: np.ndarray, nz: np.ndarray, rob: tuple[float, float, float]) -> dict:
    from annotator.geometry import tool_pose

    if not (np.all(np.isfinite(p0)) and np.all(np.isfinite(nz))):
        return {"position": None, "quaternion_wxyz": None}
    try:
        pos, quat = tool_pose(p0, nz, rob)
    except ValueError as exc:
        return {"position": None, "quaternion_wxyz": None, "pose_error": str(exc)}
    return {"position": pos.tolist(), "quaternion_wxyz": quat.tolist()}


def label_rows(s, annotator: Optional[str], round: Optional[int], model_id: Optional[str],
               rob: tuple[float, float, float], all_versions: bool = False) -> list[dict]:
    """Export rows (dicts) of demonstrations or a model's predictions, with 6-DoF tool poses."""
    rows = []
    if model_id is not None:
        if model_id not in s.model_ids():
            raise StoreError(f"no predictions of model {model_id!r}; models: {', '.join(s.model_ids()) or 'none'}")
        for p in s.predictions(model_id):
            rows.append({"frame_id": p.frame_id, "roi_id": p.roi_id, "model_id": p.model_id,
                         "p0": p.p0.tolist(), "nz": p.nz.tolist(),
                         "inference_ms": None if np.isnan(p.inference_ms) else p.inference_ms,
                         "crop_center": None if not np.all(np.isfinite(p.crop_center)) else p.crop_center.tolist(),
                         "created_at": p.created_at, **_pose_fields(p.p0, p.nz, rob)})
        return rows
    for d in s.demonstrations(annotator=annotator, round=round, latest=not all_versions, include_deleted=all_versions):
        rows.append({"frame_id": d.frame_id, "roi_id": d.roi_id, "annotator": d.annotator, "round": d.round,
                     "status": d.status, "p0": d.p0.tolist() if d.has_plane else None,
                     "nz": d.nz.tolist() if d.has_plane else None, "comment": d.comment, "created_at": d.created_at,
                     "tool_version": d.tool_version, "provenance": d.provenance, "uid": d.uid,
                     **_pose_fields(d.p0, d.nz, rob)})
    return rows


def _csv_text(rows: list[dict]) -> str:
    out = io.StringIO()
    flat = []
    for r in rows:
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
            else:
                f[k] = "" if v is None else v
        flat.append(f)
    fields = list(dict.fromkeys(k for f in flat for k in f))
    w = csv.DictWriter(out, fieldnames=fields, lineterminator="\n")
    w.writeheader()
    w.writerows(flat)
    return out.getvalue()


def export_paper(s, out: Path, annotator: Optional[str], round: Optional[int]) -> tuple[int, list[str]]:
    """Write NAME.ply + NAME.json per labelled frame with a cloud (planes with status ok or
    unsure, in ROI order). Returns (samples written, notes on frames left out)."""
    from annotator.clouds import write_paper_sample

    demos = [d for d in s.demonstrations(annotator=annotator, round=round) if d.status in ("ok", "unsure") and d.has_plane]
    by_frame: dict[str, dict[str, list]] = {}
    for d in demos:
        by_frame.setdefault(d.frame_id, {}).setdefault(d.roi_id, []).append(d)
    clash = sorted({f"{fid}/{rid}" for fid, rois in by_frame.items() for rid, ds in rois.items() if len(ds) > 1})
    if clash:
        sets = sorted({f"{d.annotator} round {d.round}" for d in demos})
        raise StoreError(f"{len(clash)} ROIs (e.g. {clash[0]}) have labels from several annotators/rounds "
                         f"({', '.join(sets)}): choose one with --annotator and --round")
    notes = []
    written = 0
    out.mkdir(parents=True, exist_ok=True)
    for fid in s.frame_ids():
        rois = by_frame.get(fid)
        if not rois:
            continue
        if not s.frame_info(fid).has_cloud:
            notes.append(f"{fid}: no cloud (planes-only sample)")
            continue
        order = [r.roi_id for r in s.rois(fid)]
        planes = [rois[r][0].plane for r in order if r in rois]
        try:
            write_paper_sample(out, fid, s.load_frame(fid), planes)
        except ValueError as exc:
            raise StoreError(f"frame {fid!r}: cannot write it in the paper layout: {exc}") from exc
        written += 1
    return written, notes


def export_labels(
    store: tyro.conf.Positional[Path],
    format: Literal["json", "csv", "paper"] = "json",
    out: Optional[Path] = None,
    annotator: Optional[str] = None,
    round: Optional[int] = None,
    model_id: Optional[str] = None,
    rob: tuple[float, float, float] = DEFAULT_ROB,
    all_versions: bool = False,
) -> int:
    """Export labels: JSON or CSV rows with the 6-DoF tool pose, or the paper's PLY + JSON layout.

    JSON/CSV rows: frame, ROI, annotator, round, status, P0 (m), nz, comment, times, and the tool
    pose for the robot (position = P0, quaternion w x y z from nz and the cell vector --rob).

    Args:
        store: The label store (.h5); opened read-only.
        format: json | csv | paper (a directory of NAME.ply + NAME.json, status ok/unsure only).
        out: Output file (json/csv; default stdout) or directory (paper; required).
        annotator: Only this annotator's labels.
        round: Only this round.
        model_id: Export this model's predictions instead of demonstrations (json/csv).
        rob: Robot-cell vector fixing the tool roll (camera frame), as in geometry.tool_pose.
        all_versions: Every version (history, deleted included) instead of the latest labels.
    """
    with _existing_store(store) as s:
        if format == "paper":
            if out is None:
                raise AnnotatorError("--format paper needs --out DIR")
            if model_id is not None or all_versions:
                raise AnnotatorError("--format paper exports the latest demonstrations only")
            n, notes = export_paper(s, out, annotator, round)
            print(f"wrote {n} samples (NAME.ply + NAME.json) to {out}")
            for note in notes:
                print(f"  left out {note}")
            return 0
        rows = label_rows(s, annotator, round, model_id, rob, all_versions)
    text = json.dumps(rows, indent=1) + "\n" if format == "json" else _csv_text(rows)
    if out is None:
        sys.stdout.write(text)
    else:
        from annotator.atomic import atomic_write

        with atomic_write(out, "w", encoding="utf-8") as fh:  # a re-export never leaves half a file
            fh.write(text)
        print(f"wrote {len(rows)} rows to {out}", file=sys.stderr)
    return 0


COMMANDS: dict[str, Callable] = {
    "import": import_clouds,
    "import-planes": import_planes,
    "label": label,
    "info": info,
    "merge": merge,
    "export-labels": export_labels,
}
