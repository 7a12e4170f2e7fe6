"""Import into and export out of a label store: the Python API under ``annotator import``,
``import-planes``, ``export-labels`` and the label choice of ``annotator export``.

- :func:`import_clouds`: files of any format (``annotator.clouds.read_path``) -> frames, with the
  planes of paper-layout samples as demonstrations; all or nothing per file, same clouds skipped.
- :func:`read_plane_rows` / :func:`import_planes`: (N,6) ``[P0, nz]`` rows (.npy/.csv) -> labels.
- :func:`select_labels`: which demonstration each training sample uses, refusing to mix
  annotators or rounds silently and leaving a model's accepted predictions out by default.
- :func:`label_rows`, :func:`write_rows` (JSON/CSV) and :func:`export_paper` (``NAME.ply`` +
  ``NAME.json``): every file written atomically with the usual umask mode.

Units: P0 and positions in metres, nz unit normals, both in the camera frame of their frame.
"""

from __future__ import annotations

import contextlib
import csv
import hashlib
import io
import json
import os
import re
import shutil
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterable, Literal, Optional, Sequence, Union

import numpy as np

from annotator.errors import AnnotatorError, StoreError
from annotator.geometry import DEFAULT_ROB

__all__ = [
    "FRAME_IDS_FILE",
    "ImportReport",
    "ImportedFile",
    "LabelConflictError",
    "PaperExport",
    "Selection",
    "csv_text",
    "default_key",
    "export_paper",
    "import_clouds",
    "import_planes",
    "is_model_provenance",
    "label_rows",
    "provenance_kind",
    "read_plane_rows",
    "roi_center",
    "rows_text",
    "safe_names",
    "select_labels",
    "write_rows",
]

PathLike = Union[str, os.PathLike]

#: In a paper-layout export: the JSON map ``{file name: frame id}`` of every sample written.
FRAME_IDS_FILE = "frame_ids.json"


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
        from annotator.store import LabelStore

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
        from annotator.store import LabelStore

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
    paths: Iterable[PathLike],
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
                                                    provenance=f"import:{path.name}")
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


# ---------------------------------------------------------------- import plane rows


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


def read_plane_rows(path: PathLike) -> np.ndarray:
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


def default_key(path: PathLike) -> str:
    """``head_test_demonstrated.npy`` -> ``head_test``: the demonstrated and predicted files of
    one set share their frame ids."""
    return re.sub(r"_(demonstrated|predicted|pred|labels?|gt)$", "", Path(path).stem)


def import_planes(
    files: Iterable[PathLike],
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
    from annotator.store import PredictionIn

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
                                                provenance=f"import-planes:{path.name}#{i}")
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


# ---------------------------------------------------------------- which labels: select_labels


def is_model_provenance(provenance: str) -> bool:
    """True for a model's plane a person accepted as it was: a reviewed prediction
    (``model:ID``) or a suggestion accepted in the labeling app (``suggest:NAME accepted``). A
    person's correction (``model:ID corrected``) or an adjusted suggestion
    (``suggest:NAME adjusted``) is a human demonstration."""
    if provenance.startswith("suggest:"):
        return provenance.endswith(" accepted")
    return provenance.startswith("model:") and not provenance.endswith(" corrected")


def provenance_kind(provenance: str) -> str:
    """The kind of a demonstration's provenance: ``model`` (an accepted prediction, not human),
    ``model corrected`` (a person's correction of one), ``suggest accepted`` / ``suggest
    adjusted`` (a model suggestion in the labeling app, taken as it was / moved before saving),
    else the part before ``:`` or `` (``
    (``import``, ``import-planes``, ``cli``, ``annotator serve``, ``synthetic``), ``unrecorded``
    when empty."""
    if provenance.startswith("model:"):
        return "model corrected" if provenance.endswith(" corrected") else "model"
    if provenance.startswith("suggest:"):
        return "suggest accepted" if provenance.endswith(" accepted") else "suggest adjusted"
    head = re.split(r":| \(", provenance, maxsplit=1)[0].strip()
    return head or "unrecorded"


class LabelConflictError(StoreError):
    """Several annotators or rounds labelled the same ROIs and nothing chose between them.
    ``table``: the per-(annotator, round, provenance kind) counts of the candidate labels."""

    def __init__(self, message: str, table: list[dict]) -> None:
        self.table = table
        super().__init__(message)


_Key = tuple[str, str]


@dataclass
class Selection:
    """The label chosen per (frame, ROI) and where each came from.

    ``planes``: (frame_id, roi_id) -> (p0 (3,) m, nz (3,) unit); ``sources``: the same keys ->
    the demonstrations behind it (several with ``mean_rounds``); ``excluded``: the model
    predictions left out (``include_models`` False).
    """

    planes: dict[_Key, tuple[np.ndarray, np.ndarray]]
    sources: dict[_Key, tuple]
    excluded: list = field(default_factory=list)
    mean_rounds: bool = False

    def __len__(self) -> int:
        return len(self.planes)

    def counts(self, keys: Optional[Iterable[_Key]] = None) -> list[dict]:
        """Rows ``{annotator, round, kind, samples}``: how many of the samples (all, or those of
        ``keys``) use a label of that annotator, round and provenance kind."""
        want = set(self.sources) if keys is None else set(keys)
        return _count([d for k, ds in self.sources.items() if k in want for d in ds])

    def table(self, keys: Optional[Iterable[_Key]] = None) -> str:
        """:meth:`counts` as an aligned text table (plus the excluded model labels)."""
        text = _format_table(self.counts(keys), "samples")
        if self.excluded:
            text += (f"\n(left out: {len(self.excluded)} accepted model predictions (provenance model:*); "
                     f"--include-models uses them)")
        return text


def _count(demos: Iterable) -> list[dict]:
    n: dict[tuple[str, int, str], int] = {}
    for d in demos:
        k = (d.annotator, int(d.round), provenance_kind(d.provenance))
        n[k] = n.get(k, 0) + 1
    return [{"annotator": a, "round": r, "kind": kind, "samples": c} for (a, r, kind), c in sorted(n.items())]


def _format_table(rows: list[dict], count: str = "samples") -> str:
    head = ("annotator", "round", "provenance kind", count)
    body = [(str(r["annotator"]), str(r["round"]), str(r["kind"]), str(r[count])) for r in rows]
    w = [max(len(x[i]) for x in [head, *body]) for i in range(4)]
    return "\n".join(f"  {a:<{w[0]}}  {b:>{w[1]}}  {c:<{w[2]}}  {d:>{w[3]}}" for a, b, c, d in [head, *body])


def _mean_plane(ds: Sequence) -> tuple[np.ndarray, np.ndarray]:
    p = np.mean(np.stack([np.asarray(d.p0, float) for d in ds]), axis=0)
    n = np.stack([np.asarray(d.nz, float) for d in ds])
    m = (n / np.linalg.norm(n, axis=1, keepdims=True)).sum(axis=0)
    return p, m / np.linalg.norm(m)


def select_labels(
    store,
    *,
    annotator: Optional[str] = None,
    round: Optional[int] = None,
    mean_rounds: bool = False,
    include_models: bool = False,
    statuses: Sequence[str] = ("ok",),
) -> Selection:
    """Choose one label per (frame, ROI) from an open LabelStore's latest demonstrations.

    Candidates: the latest version per (frame, ROI, annotator, round) with a plane and a status
    in ``statuses``, of ``annotator`` / ``round`` where given. A model's accepted prediction
    (provenance ``model:ID``) is left out unless ``include_models``; a person's correction of
    one counts as human. Where several candidates remain for one ROI, ``mean_rounds`` averages
    them (mean P0, normalised mean nz); otherwise it raises :class:`LabelConflictError` with the
    table of who labelled what. Never picks one silently.
    """
    grouped: dict[_Key, list] = {}
    excluded = []
    for d in store.demonstrations(annotator=annotator, round=round, latest=True):
        if d.status not in statuses or not d.has_plane:
            continue
        if not include_models and is_model_provenance(d.provenance):
            excluded.append(d)
            continue
        grouped.setdefault((d.frame_id, d.roi_id), []).append(d)
    clash = sorted(k for k, ds in grouped.items() if len(ds) > 1)
    if clash and not mean_rounds:
        rows = _count(d for ds in grouped.values() for d in ds)
        in_clash: dict[tuple, int] = {}
        for k in clash:
            for d in grouped[k]:
                t = (d.annotator, int(d.round), provenance_kind(d.provenance))
                in_clash[t] = in_clash.get(t, 0) + 1
        for r in rows:
            r["labels"] = r.pop("samples")
            r["shared ROIs"] = in_clash.get((r["annotator"], r["round"], r["kind"]), 0)
        fid, rid = clash[0]
        who = ", ".join(f"{d.annotator} round {d.round}" for d in grouped[clash[0]])
        raise LabelConflictError(
            f"{getattr(store, 'path', 'store')}: {len(clash)} of {len(grouped)} ROIs were labelled by several "
            f"annotators/rounds (e.g. {fid}/{rid}: {who}) and nothing says which to use: choose with "
            f"--annotator NAME and/or --round K, or average them with --mean-rounds. Who labelled what:\n"
            + _conflict_table(rows)
            + (f"\n(left out: {len(excluded)} accepted model predictions (provenance model:*))" if excluded else ""),
            rows,
        )
    planes = {}
    for k, ds in grouped.items():
        if len(ds) > 1:
            planes[k] = _mean_plane(ds)
        else:
            planes[k] = (np.asarray(ds[0].p0, float), np.asarray(ds[0].nz, float))
    return Selection(planes, {k: tuple(ds) for k, ds in grouped.items()}, excluded, mean_rounds)


def _conflict_table(rows: list[dict]) -> str:
    head = ("annotator", "round", "provenance kind", "labels", "shared ROIs")
    body = [(str(r["annotator"]), str(r["round"]), str(r["kind"]), str(r["labels"]), str(r["shared ROIs"])) for r in rows]
    w = [max(len(x[i]) for x in [head, *body]) for i in range(5)]
    return "\n".join(f"  {a:<{w[0]}}  {b:>{w[1]}}  {c:<{w[2]}}  {d:>{w[3]}}  {e:>{w[4]}}"
                     for a, b, c, d, e in [head, *body])


# ---------------------------------------------------------------- export rows (JSON / CSV)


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


def label_rows(
    store,
    *,
    annotator: Optional[str] = None,
    round: Optional[int] = None,
    model_id: Optional[str] = None,
    rob: Sequence[float] = DEFAULT_ROB,
    all_versions: bool = False,
) -> list[dict]:
    """Rows (dicts) of an open store's latest demonstrations (every version with
    ``all_versions``, deleted included), or of ``model_id``'s predictions, each with the 6-DoF
    tool pose (position = P0 m, quaternion w x y z from nz and the cell vector ``rob``). A
    malformed ``rob`` raises GeometryError before any row."""
    from annotator.geometry import roll_defined

    roll_defined(np.array([0.0, 0.0, 1.0]), rob)  # validates rob (finite, non-zero)
    rows = []
    if model_id is not None:
        if model_id not in store.model_ids():
            raise StoreError(f"no predictions of model {model_id!r}; models: {', '.join(store.model_ids()) or 'none'}")
        for p in store.predictions(model_id):
            rows.append({"frame_id": p.frame_id, "roi_id": p.roi_id, "model_id": p.model_id,
                         "p0": p.p0.tolist(), "nz": p.nz.tolist(),
                         "inference_ms": None if np.isnan(p.inference_ms) else p.inference_ms,
                         "crop_center": None if not np.all(np.isfinite(p.crop_center)) else p.crop_center.tolist(),
                         "created_at": p.created_at, **_pose_fields(p.p0, p.nz, rob)})
        return rows
    for d in store.demonstrations(annotator=annotator, round=round, latest=not all_versions, include_deleted=all_versions):
        rows.append({"frame_id": d.frame_id, "roi_id": d.roi_id, "annotator": d.annotator, "round": d.round,
                     "status": d.status, "p0": d.p0.tolist() if d.has_plane else None,
                     "nz": d.nz.tolist() if d.has_plane else None, "comment": d.comment, "created_at": d.created_at,
                     "tool_version": d.tool_version, "provenance": d.provenance, "uid": d.uid,
                     **_pose_fields(d.p0, d.nz, rob)})
    return rows


_FORMULA_START = ("=", "+", "-", "@", "\t", "\r")


def _cell(text: str) -> str:
    """A text cell a spreadsheet will not run: one starting with = + - @ (or tab / CR) gets a
    leading apostrophe (OWASP's advice against CSV formula injection)."""
    return "'" + text if text.startswith(_FORMULA_START) else text


def csv_text(rows: list[dict]) -> str:
    """Rows of :func:`label_rows` as CSV: vectors flattened to ``p0_x``..., quaternion to
    ``qw qx qy qz``, floats written exactly (repr), text cells neutralised (:func:`_cell`)."""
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
            elif isinstance(v, str):
                f[k] = _cell(v)
            else:
                f[k] = "" if v is None else v
        flat.append(f)
    fields = list(dict.fromkeys(k for f in flat for k in f))
    w = csv.DictWriter(out, fieldnames=fields, lineterminator="\n")
    w.writeheader()
    w.writerows(flat)
    return out.getvalue()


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


def _write_text(path: Path, text: str) -> None:
    from annotator.atomic import atomic_write

    with atomic_write(path, "w", encoding="utf-8") as fh:  # a re-export never leaves half a file
        os.fchmod(fh.fileno(), _umask_mode())
        fh.write(text)


def write_rows(rows: list[dict], out: PathLike, format: Literal["json", "csv"] = "json") -> Path:
    """Write :func:`label_rows` rows as JSON or CSV, atomically, with the umask's file mode."""
    if format not in ("json", "csv"):
        raise AnnotatorError(f"unknown export format {format!r} (json or csv)")
    out = Path(out)
    _write_text(out, rows_text(rows, format))
    return out


def rows_text(rows: list[dict], format: Literal["json", "csv"] = "json") -> str:
    """:func:`label_rows` rows as JSON (indented, one object per row) or CSV text."""
    return json.dumps(rows, indent=1) + "\n" if format == "json" else csv_text(rows)


# ---------------------------------------------------------------- export the paper layout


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


def export_paper(store, out: PathLike, *, annotator: Optional[str] = None, round: Optional[int] = None) -> PaperExport:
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

    sel = select_labels(store, annotator=annotator, round=round, include_models=True, statuses=("ok", "unsure"))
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
