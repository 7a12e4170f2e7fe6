"""Export of a label store in the paper's layout (``annotator export-labels --format paper``).

:func:`export_paper` writes ``NAME.ply`` + ``NAME.json`` per labelled frame and
``frame_ids.json`` (:data:`FRAME_IDS_FILE`, which :func:`annotator.store.cloud_import.import_clouds`
reads back), the whole directory swapped in as one step; :func:`safe_names` turns frame ids
into file names.
"""

from __future__ import annotations

import hashlib
import json
import os
import re
import shutil
from dataclasses import dataclass
from pathlib import Path
from typing import Optional, Sequence

from annotator.errors import StoreError
from annotator.store.row_export import _umask_mode
from annotator.store.selection import select_labels
from annotator.store.status import PLANE_STATUSES

__all__ = ["FRAME_IDS_FILE", "PaperExport", "export_paper", "safe_names"]

#: In a paper-layout export: the JSON map ``{file name: frame id}`` of every sample written.
FRAME_IDS_FILE = "frame_ids.json"


@dataclass
class PaperExport:
    """A paper-layout export: ``names`` file name -> frame id of every sample written (also in
    OUT/frame_ids.json), ``notes`` on frames left out."""

    out: Path
    names: dict[str, str]
    notes: list[str]

    @property
    def n_samples(self) -> int:
        return len(self.names)

    @property
    def renamed(self) -> dict[str, str]:
        return {n: f for n, f in self.names.items() if n != f}


_SAFE = re.compile(r"^[A-Za-z0-9][A-Za-z0-9._-]*$")


def safe_names(frame_ids: Sequence[str]) -> dict[str, str]:
    """frame id -> a file name of letters, digits, ``._-`` (a safe id keeps its own name; others
    get ``/`` and other characters replaced by ``_`` and, where that clashes, a short hash),
    unique even on case-insensitive file systems."""
    reserved = {Path(FRAME_IDS_FILE).stem.lower()}
    out: dict[str, str] = {}
    taken = set(reserved)
    for fid in frame_ids:
        if _SAFE.match(fid) and fid.lower() not in taken:
            out[fid] = fid
            taken.add(fid.lower())
    for fid in frame_ids:
        if fid in out:
            continue
        base = re.sub(r"[^A-Za-z0-9._-]+", "_", fid).lstrip("._-")[:80] or "frame"
        name = base
        if name.lower() in taken:
            name = f"{base}-{hashlib.sha1(fid.encode('utf-8', 'surrogateescape')).hexdigest()[:8]}"
        k = 2
        while name.lower() in taken:
            name = f"{base}-{k}"
            k += 1
        out[fid] = name
        taken.add(name.lower())
    return out


def _check_export_dir(out: Path) -> None:
    """A paper export replaces ``out`` whole: refuse a directory that holds anything else than
    a previous export's ``.ply`` / ``.json`` files (and the ``.export-*`` folders a killed export
    of older versions left inside it, which the swap removes)."""
    if not out.exists():
        return
    if not out.is_dir():
        raise StoreError(f"{out}: exists and is not a directory; a paper export writes a directory")
    foreign = sorted(p.name for p in out.iterdir()
                     if not ((p.is_file() and not p.is_symlink() and p.suffix.lower() in (".ply", ".json"))
                             or (p.is_dir() and p.name.startswith(".export-"))))
    if foreign:
        raise StoreError(f"{out}: holds files that are not a paper export ({', '.join(foreign[:5])}"
                         f"{', ...' if len(foreign) > 5 else ''}); the export replaces the whole directory, so "
                         "choose a new or empty one")


def export_paper(store, out: str | os.PathLike, *, annotator: Optional[str] = None, round: Optional[int] = None) -> PaperExport:
    """Write ``NAME.ply`` + ``NAME.json`` per labelled frame with a cloud (planes with status
    ok or unsure, in ROI order) into ``out``, and ``frame_ids.json`` mapping each NAME to its
    frame id (ids such as ``bag/topic/0`` are no file names). The whole directory is built
    beside ``out`` and swapped in as one step only when every sample was written (files with the
    umask's mode): a failed or killed re-export leaves the previous export as it was, never a mix
    of old and new samples, and the next export removes what a killed one left. ``out`` must be
    new, empty or a previous paper export (only ``.ply`` / ``.json`` files). Labels of several annotators or
    rounds on one ROI raise :class:`LabelConflictError` (choose with ``annotator``/``round``).
    Every latest demonstration counts, a reviewer's accepted model prediction included (the
    layout records no provenance)."""
    from annotator.atomic import aside_dir, fsync_path, publish_dir, remove_dir_leftovers
    from annotator.clouds import write_paper_sample

    sel = select_labels(store, annotator=annotator, round=round, include_models=True, statuses=PLANE_STATUSES)
    by_frame: dict[str, dict[str, object]] = {}
    for (fid, rid), ds in sel.sources.items():
        by_frame.setdefault(fid, {})[rid] = ds[0].plane
    notes = []
    frames = []
    for fid in store.frame_ids():
        if fid not in by_frame:
            continue
        if not store.frame_info(fid).has_cloud:
            notes.append(f"{fid}: no cloud (planes-only sample)")
            continue
        frames.append(fid)
    names = safe_names(frames)
    out = Path(os.path.realpath(out))
    _check_export_dir(out)
    remove_dir_leftovers(out)
    mode = _umask_mode()
    tmp = aside_dir(out)
    try:
        for fid in frames:
            rois = by_frame[fid]
            planes = [rois[r.roi_id] for r in store.rois(fid) if r.roi_id in rois]
            try:
                write_paper_sample(tmp, names[fid], store.load_frame(fid), planes)
            except ValueError as exc:
                raise StoreError(f"frame {fid!r}: cannot write it in the paper layout: {exc}") from exc
        mapping = {names[f]: f for f in frames}
        (tmp / FRAME_IDS_FILE).write_text(json.dumps(mapping, indent=1, ensure_ascii=False) + "\n", encoding="utf-8")
        for f in sorted(tmp.iterdir()):
            os.chmod(f, mode)
            fsync_path(f)
        os.chmod(tmp, out.stat().st_mode & 0o7777 if out.is_dir() else mode | ((mode & 0o444) >> 2))
        publish_dir(tmp, out)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return PaperExport(out, mapping, notes)
