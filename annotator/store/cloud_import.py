"""Import of clouds into a label store (``annotator import``): :func:`import_clouds`.

Files of any format (``annotator.clouds.read_path``) become frames, with the planes of
paper-layout samples as demonstrations; all or nothing per file, same clouds skipped. Also the
report of an import (:class:`ImportReport`, shared with :mod:`annotator.store.plane_rows`) and
the store it opens on first use (so a refused import creates nothing).

Units: positions in metres in the camera frame of their frame.
"""

from __future__ import annotations

import contextlib
import json
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterable, Literal, Optional

import numpy as np

from annotator.errors import AnnotatorError, StoreError
from annotator.store.paper_export import FRAME_IDS_FILE
from annotator.store.provenance import import_provenance

__all__ = ["ImportReport", "ImportedFile", "import_clouds", "roi_center"]


def _show(path: object) -> str:
    """A path as printable text (a non-UTF-8 file name shows its bytes escaped, never raises)."""
    return os.fsencode(str(path)).decode("utf-8", "backslashreplace")


# ---------------------------------------------------------------- reports


@dataclass
class ImportedFile:
    """One file that went in: the frames it added and how many labels (demonstrations/predictions)."""

    path: Path
    frame_ids: list[str]
    n_labels: int
    what: str = "demonstrations"


@dataclass
class ImportReport:
    """What an import did: files imported, frames skipped (same cloud already there), files
    refused with the reason. Nothing of a refused file is in the store."""

    store: Path
    kind: Literal["clouds", "planes"] = "clouds"
    imported: list[ImportedFile] = field(default_factory=list)
    skipped: list[tuple[Path, str]] = field(default_factory=list)
    refused: list[tuple[Path, str]] = field(default_factory=list)
    created: bool = False

    @property
    def ok(self) -> bool:
        return not self.refused

    @property
    def n_frames(self) -> int:
        return sum(len(f.frame_ids) for f in self.imported)

    @property
    def n_labels(self) -> int:
        return sum(f.n_labels for f in self.imported)

    @property
    def frame_ids(self) -> list[str]:
        return [fid for f in self.imported for fid in f.frame_ids]

    def lines(self) -> list[str]:
        """The report as the CLI prints it."""
        out = []
        if self.kind == "planes":
            for f in self.imported:
                out.append(f"imported {_show(f.path)}: {f.n_labels} {f.what} as frames {_span(f.frame_ids)}")
            out += [f"refused {_show(p)}: {why}" for p, why in self.refused]
            return out
        where = _show(self.store) if self.imported or self.skipped or self.created else f"{_show(self.store)} (not created)"
        out.append(f"imported {len(self.imported)} files: {self.n_frames} frames, {self.n_labels} demonstrations into {where}")
        if self.skipped:
            out.append(f"skipped {len(self.skipped)} frames already in the store with the same cloud")
        if self.refused:
            out.append(f"refused {len(self.refused)} files:")
            out += [f"  {_show(p)}: {why}" for p, why in self.refused]
        return out

    def __str__(self) -> str:
        return "\n".join(self.lines())


def _span(fids: list[str]) -> str:
    if not fids:
        return "(none)"
    if len(fids) == 1:
        return fids[0]
    prefix = fids[0].rsplit("/", 1)[0]
    return f"{prefix}/{fids[0].rsplit('/', 1)[-1]}..{fids[-1].rsplit('/', 1)[-1]}"


# ---------------------------------------------------------------- opening the store


class _LazyStore:
    """The store at ``target``, opened on first use (so a refused import creates nothing), or an
    open LabelStore passed in. A store this object created and that received nothing is removed
    again on close; an existing store is never removed."""

    def __init__(self, target: object) -> None:
        from annotator.store.label_store import LabelStore

        self.given = target if isinstance(target, LabelStore) else None
        self.path = Path(target.path) if self.given is not None else Path(target)
        self.store = self.given
        self.created = False
        self.wrote = False
        self._before: set[str] = set()
        if self.store is None and self.path.exists():
            self.store = LabelStore(self.path)
        elif self.store is None and not self.path.absolute().parent.is_dir():
            raise StoreError(f"{self.path}: directory {self.path.absolute().parent} does not exist")

    def get(self):
        from annotator.store.label_store import LabelStore

        if self.store is None:
            parent = self.path.absolute().parent
            self._before = {p.name for p in parent.iterdir()} if parent.is_dir() else set()
            self.store = LabelStore(self.path)
            self.created = True
        return self.store

    def close(self) -> None:
        if self.store is None or self.given is not None:
            return
        self.store.close()
        if self.created and not self.wrote:
            self._remove_new()

    def _remove_new(self) -> None:
        from annotator.store.layout import StorePaths

        sp = StorePaths(self.path)
        prefixes = (sp.label.name, sp.frames.name)
        for p in sp.label.parent.iterdir():
            if p.name in self._before or not p.name.startswith(prefixes):
                continue
            if p.is_dir() and not p.is_symlink():
                if not any(p.iterdir()):
                    p.rmdir()
            else:
                p.unlink(missing_ok=True)


# ---------------------------------------------------------------- import clouds


def _read_frame_id_map(directory: Path) -> dict[str, str]:
    """A paper-layout directory's ``frame_ids.json`` (written by :func:`export_paper`), or {}."""
    f = directory / FRAME_IDS_FILE
    if not f.is_file():
        return {}
    try:
        doc = json.loads(f.read_text(encoding="utf-8"))
    except (OSError, ValueError) as exc:
        raise AnnotatorError(f"{f}: cannot read the file-name -> frame-id map: {exc}") from exc
    if not isinstance(doc, dict) or not all(isinstance(k, str) and isinstance(v, str) for k, v in doc.items()):
        raise AnnotatorError(f"{f}: expected a JSON object {{file name: frame id}}")
    return doc


def _expand(path: Path) -> list[tuple[Path, dict[str, str]]]:
    """A paper-layout directory becomes its NAME.ply files (in read_paper_dir's order), so each
    sample is all or nothing; each comes with the directory's name -> frame-id map. Any other
    directory (not a bag) becomes the cloud files in it, one import each."""
    from annotator.clouds.paper import paper_plys
    from annotator.clouds.readers import detect_format

    if path.is_dir():
        try:
            fmt = detect_format(path)
        except AnnotatorError:
            return [(path, {})]
        if fmt == "paper":
            plys = paper_plys(path)
            if plys:
                names = _read_frame_id_map(path)
                return [(p, names) for p in plys]
            clouds = _cloud_files(path)
            if clouds:  # a directory of clouds (PCD, PLY, depth PNG ...), not a paper layout
                return [(p, {}) for p in clouds]
    return [(path, {})]


def _cloud_files(folder: Path) -> list[Path]:
    """The cloud files directly in ``folder`` (by suffix, sorted), without the colour images
    that go with a depth PNG (they are read with it)."""
    from annotator.clouds.depth import find_color_image
    from annotator.clouds.readers import detect_format

    files = []
    for p in sorted(folder.iterdir()):
        try:
            if p.is_file() and detect_format(p) != "bag":
                files.append(p)
        except AnnotatorError:
            continue
    colours = {find_color_image(p) for p in files if p.suffix.lower() == ".png"}
    return [p for p in files if p not in colours]


def roi_center(points: np.ndarray) -> list[float]:
    """Bounding-box centre of the finite points (m); the origin when there are none."""
    valid = points[np.all(np.isfinite(points), axis=1)]
    if not len(valid):
        return [0.0, 0.0, 0.0]
    return ((valid.min(axis=0).astype(np.float64) + valid.max(axis=0)) / 2.0).tolist()


def import_clouds(
    paths: Iterable[str | os.PathLike],
    store: object,
    *,
    annotator: Optional[str] = None,
    round: int = 1,
    group: str = "",
    split: str = "",
    format: Optional[str] = None,
    intrinsics: object = None,
    planes: bool = True,
) -> ImportReport:
    """Import clouds into a label store, all or nothing per file; returns what was done.

    ``store``: a path (created when the first file is accepted: a fully refused import leaves
    no store behind) or an open LabelStore. Each cloud becomes a frame named after its file
    (bag: BAG/TOPIC/INDEX; a paper-layout export's ``frame_ids.json`` restores the original
    ids); the planes of a paper-layout sample become ROIs roi0, roi1, ... (centred on the
    cloud's bounding box) with one demonstration each by ``annotator`` in ``round``. A frame id
    already in the store with the same cloud is skipped, with another cloud refused.
    ``intrinsics``: for depth PNGs without NAME.intrinsics.json (as ``read_cloud`` takes them).
    ``planes=False``: the ROIs of a paper-layout sample without its planes (clouds to label
    afresh, e.g. blind to the shipped labels); no ``annotator`` is needed then.
    """
    from annotator.clouds.readers import iter_path
    from annotator.store.layout import frame_digest

    paths = [Path(p) for p in paths]
    if not paths:
        raise AnnotatorError("name the files or directories to import")
    lazy = _LazyStore(store)
    rep = ImportReport(store=lazy.path, kind="clouds")
    try:
        for path, names in [q for p in paths for q in _expand(p)]:
            try:
                # One frame at a time (a bag's frames are decoded as they are stored: memory holds
                # one frame, not the bag), all of the file's frames in one batch: all or nothing.
                seen, todo, n_planes = 0, [], 0
                with contextlib.ExitStack() as batch:
                    for it in iter_path(path, format, intrinsics=intrinsics):
                        seen += 1
                        if it.planes and planes and not annotator:
                            raise AnnotatorError(f"has {len(it.planes)} demonstrated planes: name who made them with "
                                                 "--annotator NAME")
                        fid = names.get(it.name, it.name)
                        s = lazy.store
                        if s is not None and s.has_frame(fid):
                            if s.frame_info(fid).digest == frame_digest(it.frame):
                                rep.skipped.append((path, fid))
                                continue
                            raise AnnotatorError(f"frame id {fid!r} is already in the store with a different cloud")
                        if not todo:
                            s = lazy.get()
                            batch.enter_context(s.batch())
                        s.add_frame(it.frame, fid, group=group, split=split)
                        center = roi_center(it.frame.points)
                        for k, plane in enumerate(it.planes):
                            s.add_roi(fid, f"roi{k}", center)
                            if planes:
                                s.add_demonstration(fid, f"roi{k}", plane.p0, plane.nz, annotator, round,
                                                    provenance=import_provenance(path.name))
                        todo.append(fid)
                        n_planes += len(it.planes) if planes else 0
                        del it
                if not seen:
                    raise AnnotatorError("no clouds in it")
                if not todo:
                    continue
                lazy.wrote = True
                rep.imported.append(ImportedFile(path, todo, n_planes))
            except AnnotatorError as exc:
                rep.refused.append((path, str(exc)))
            except UnicodeError as exc:
                rep.refused.append((path, f"the name is not valid UTF-8 ({exc.reason}), so it cannot be a frame id: "
                                          "rename the file"))
    finally:
        lazy.close()
    rep.created = lazy.created and lazy.wrote
    return rep
