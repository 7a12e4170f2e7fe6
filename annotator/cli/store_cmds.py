"""Subcommands over the label store: import, import-planes, label, info, merge, export-labels.

Each one parses its arguments, calls the Python API of annotator.store and prints what it did.
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Callable, Literal, Optional

import tyro

from annotator.errors import AnnotatorError, StoreError
from annotator.geometry import DEFAULT_ROB
from annotator.store.provenance import CLI_LABEL
from annotator.store.status import Status, StoredStatus

__all__ = ["COMMANDS", "import_clouds", "import_planes", "label", "info", "merge", "export_labels", "recover"]


def _existing_store(path: Path, readonly: bool = True):
    from annotator.store import LabelStore

    if not Path(path).is_file():
        raise StoreError(f"{path}: no such store file")
    return LabelStore(path, readonly=readonly)


# ---------------------------------------------------------------- import


def import_clouds(
    paths: tyro.conf.Positional[list[Path]],
    store: Path,
    annotator: Optional[str] = None,
    round: int = 1,
    group: str = "",
    split: str = "",
    format: Optional[str] = None,
    intrinsics: Optional[Path] = None,
    max_points: Optional[int] = None,
    max_decoded_mb: Optional[int] = None,
    max_file_mb: Optional[int] = None,
    no_planes: bool = False,
) -> int:
    """Import clouds into a label store (created if missing), all or nothing per file.

    Every reader of annotator.clouds: PCD, PLY, depth PNG (+ colour, intrinsics), NPY/NPZ, ROS
    bags, paper-layout directories (NAME.ply + NAME.json) and directories of cloud files. Each
    cloud becomes a frame named after its file (bag: BAG/TOPIC/INDEX); the planes of a paper-layout sample become ROIs
    roi0, roi1, ... (centred on the cloud's bounding box) with one demonstration each by
    --annotator in --round. Prints what was imported and what was refused and why; exits 1
    when anything was refused. An import that refuses every file creates no store.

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
        max_points: Most points per frame (default 10,000,000; docs/clouds.md, "Limits").
        max_decoded_mb: Most MiB a reader decodes per frame or compressed chunk (default 128).
        max_file_mb: Largest cloud file read into memory, MiB (default 1024).
        no_planes: Import a paper-layout sample's ROIs but not its planes (to label it afresh).
    """
    from annotator.clouds import set_read_limits
    from annotator.store.cloud_import import import_clouds as _import

    given = {"max_points": max_points, "max_decoded_bytes": None if max_decoded_mb is None else max_decoded_mb << 20,
             "max_file_bytes": None if max_file_mb is None else max_file_mb << 20}
    try:
        set_read_limits(**{k: v for k, v in given.items() if v is not None})
    except ValueError as exc:
        raise AnnotatorError(str(exc)) from None

    rep = _import(paths, store, annotator=annotator, round=round, group=group, split=split,
                  format=format, intrinsics=intrinsics, planes=not no_planes)
    print(rep)
    return 0 if rep.ok else 1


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
        store: The label store (.h5), created if missing (unless every file is refused).
        annotator: Import as this annotator's demonstrations.
        round: Round of the demonstrations.
        model_id: Import as this model's predictions instead.
        split: Split of the frames created (train, val, test, ...).
        key: Frame-id prefix instead of the file name (only with one file).
        roi: ROI id of every row.
    """
    from annotator.store.plane_rows import import_planes as _import

    rep = _import(files, store, annotator=annotator, round=round, model_id=model_id, split=split, key=key, roi=roi)
    print(rep)
    return 0 if rep.ok else 1


# ---------------------------------------------------------------- label, info


def label(
    store: tyro.conf.Positional[Path],
    frame: str,
    roi: str,
    p0: tuple[float, float, float],
    nz: tuple[float, float, float],
    annotator: str,
    round: int = 1,
    status: StoredStatus = Status.OK,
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
        d = s.add_demonstration(frame, roi, p0, nz, annotator, round, status=status, comment=comment, provenance=CLI_LABEL)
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
        summ["problems"] = list(s.problems)
    if json:
        print(_json.dumps(summ, indent=2))
        return 0
    print(f"{summ['path']} (schema {summ['schema_version']})")
    splits = ", ".join(f"{k or '(none)'} {v}" for k, v in sorted(summ["splits"].items()))
    print(f"frames: {summ['frames']} ({summ['frames_with_cloud']} with a cloud; splits: {splits or '-'})")
    print(f"ROIs: {summ['rois']} ({summ['rois_without_label']} without any label); references: {summ['references']}")
    print(f"demonstrations: {summ['demonstration_versions']} versions")
    for name, e in sorted(summ["labels"].items()):
        print(f"  {name}: {e['labelled']} labelled ({e[Status.OK]} ok, {e[Status.UNSURE]} unsure, {e[Status.SKIP]} skip), "
              f"{e['unlabelled']} unlabelled, {e[Status.DELETED]} deleted")
    models = ", ".join(f"{m} ({n})" for m, n in summ["models"].items())
    print(f"models: {models or '-'}")
    if summ["journal_records"]:
        print(f"journal: {summ['journal_records']} records since the last checkpoint (info --checkpoint folds them in)")
    for problem in summ["problems"]:
        print(f"problem: {problem}")
    return 0


def recover(store: tyro.conf.Positional[Path]) -> int:
    """Rebuild a damaged store from its intact files: the label file if it verifies, else the
    previous checkpoint (S.h5.prev) and its journal, then the journal; undoes single flipped bits
    in journal records, lists what it cannot repair, and keeps the damaged files (*.damaged-STAMP).
    Exits 1 if any record could not be brought back.

    Args:
        store: The label store (.h5).
    """
    from annotator.store import recover_store

    report = recover_store(store)
    print(report)
    return 1 if report.skipped else 0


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
    CSV text cells that a spreadsheet would run as a formula (= + - @) get a leading '. Files
    are written atomically with the usual mode (umask).

    Args:
        store: The label store (.h5); opened read-only.
        format: json | csv | paper (a directory of NAME.ply + NAME.json, status ok/unsure only;
            frame ids that are no file names, e.g. bag/topic/0, get safe names, all listed in
            OUT/frame_ids.json, which `annotator import` reads back).
        out: Output file (json/csv; default stdout) or directory (paper; required).
        annotator: Only this annotator's labels.
        round: Only this round.
        model_id: Export this model's predictions instead of demonstrations (json/csv).
        rob: Robot-cell vector fixing the tool roll (camera frame), as in geometry.tool_pose.
        all_versions: Every version (history, deleted included) instead of the latest labels.
    """
    from annotator.store import export_paper
    from annotator.store.row_export import export_rows

    with _existing_store(store) as s:
        if format == "paper":
            if out is None:
                raise AnnotatorError("--format paper needs --out DIR")
            if model_id is not None or all_versions:
                raise AnnotatorError("--format paper exports the latest demonstrations only")
            exp = export_paper(s, out, annotator=annotator, round=round)
            print(f"wrote {exp.n_samples} samples (NAME.ply + NAME.json) to {out}")
            if exp.renamed:
                print(f"  {len(exp.renamed)} frame ids are no file names: their names are in {out / 'frame_ids.json'}")
            for note in exp.notes:
                print(f"  left out {note}")
            return 0
        n = export_rows(s, sys.stdout if out is None else out, format, annotator=annotator, round=round,
                        model_id=model_id, rob=rob, all_versions=all_versions)
    if out is not None:
        print(f"wrote {n} rows to {out}", file=sys.stderr)
    return 0


COMMANDS: dict[str, Callable] = {
    "import": import_clouds,
    "import-planes": import_planes,
    "label": label,
    "info": info,
    "merge": merge,
    "export-labels": export_labels,
    "recover": recover,
}
