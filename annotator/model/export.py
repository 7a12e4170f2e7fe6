"""Label store -> training set (HDF5, layout and writer in :mod:`annotator.model.trainset`).

Each sample is one labelled ROI of one frame. Its **crop centre** is the ROI's centre (the
detector's or labeller's guess of where the ear is; it carries no knowledge of P0); where the
ROI has no finite centre it is the bounding-box centre of the frame's valid points (how the
real-ear crops were made: their P0 sits ~3.5 cm from it): :func:`annotator.model.crop.crop_center`. Training adds a random detector-like
offset to the crop centre at load time, so the network never learns "P0 = crop centre".

Splits never separate a group (``FrameInfo.group``, the animal / scene; a frame without a
group is its own group), so both ears and both camera views of an animal land in one split.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from annotator.errors import AnnotatorError
from annotator.model.crop import (
    DEFAULT_MIN_POINTS,
    CropError,
    CropSpec,
    crop_center,
    crop_sphere,
    finite_center,
    frame_center,
    sample_crop,
    sphere_points,
)
from annotator.model.trainset import TrainSetError, write_trainset
from annotator.store.selection import Selection, select_labels

__all__ = [
    "BuiltSet",
    "ExportError",
    "ExportReport",
    "SampleSource",
    "assign_splits",
    "build_trainset",
    "collect_sources",
    "export_store",
]


class ExportError(AnnotatorError):
    """The export cannot proceed (no labels, bad split settings, unwritable output)."""


@dataclass
class SampleSource:
    """One labelled ROI: camera-frame ``points`` (N,3, NaN allowed), crop centre and label."""

    frame_id: str
    roi_id: str
    group: str
    split: str
    points: np.ndarray
    crop_center: np.ndarray
    p0: np.ndarray
    nz: np.ndarray


@dataclass
class ExportReport:
    """What an export wrote: sample counts per split, samples refused and why."""

    path: str
    n_samples: int
    per_split: dict[str, int]
    n_resampled: int
    refused: list[str] = field(default_factory=list)
    sources: str = ""  # the table of samples per (annotator, round, provenance kind)

    def __str__(self) -> str:
        parts = ", ".join(f"{k} {v}" for k, v in self.per_split.items())
        s = f"wrote {self.n_samples} samples to {self.path} ({parts}); {self.n_resampled} resampled with replacement"
        if self.refused:
            s += f"; refused {len(self.refused)}: " + "; ".join(self.refused[:5])
        if self.sources:
            s += "\nlabels used (samples per annotator, round, provenance kind):\n" + self.sources
        return s


@dataclass
class BuiltSet:
    """The samples of :func:`build_trainset` (per-sample lists, see
    :func:`annotator.model.trainset.write_trainset`), their crop spec and file attributes."""

    samples: dict[str, list]
    spec: CropSpec
    attrs: dict

    def __len__(self) -> int:
        return len(self.samples["p0"])

    def write(self, path: str | Path, label_source: str = "") -> Path:
        """Write the training set to ``path`` atomically; ExportError when nothing or unwritable."""
        try:
            return write_trainset(path, self.samples, self.spec, {**self.attrs, "label_source": label_source})
        except TrainSetError as exc:
            raise ExportError(str(exc)) from exc


def _unit_hash(text: str, seed: int) -> float:
    h = hashlib.sha256(f"{seed}:{text}".encode()).digest()
    return int.from_bytes(h[:8], "little") / 2.0**64


def assign_splits(groups: list[str], fractions: tuple[float, float, float] = (0.7, 0.15, 0.15),
                  seed: int = 0, folds: int = 0, fold: int = 0) -> dict[str, str]:
    """Group -> split name, never separating a group.

    ``fractions`` (train, val, test) of the groups, by a seeded permutation of the sorted
    unique groups. With ``folds`` K > 1: K-fold cross-validation, fold ``fold`` (0-based) is
    ``test`` and the rest ``train`` (no val); the folds partition the groups.
    """
    uniq = sorted(set(groups))
    order = sorted(uniq, key=lambda g: _unit_hash(g, seed))
    out: dict[str, str] = {}
    if folds and folds > 1:
        if not 0 <= fold < folds:
            raise ExportError(f"--fold must be in 0..{folds - 1}, got {fold}")
        if folds > len(order):
            raise ExportError(f"cannot make {folds} folds from {len(order)} groups")
        for k, g in enumerate(order):
            out[g] = "test" if k % folds == fold else "train"
        return out
    f = np.asarray(fractions, dtype=float)
    if f.shape != (3,) or np.any(f < 0) or f.sum() <= 0:
        raise ExportError(f"split fractions must be 3 non-negative numbers, got {fractions}")
    f = f / f.sum()
    n = len(order)
    n_val = int(round(f[1] * n))
    n_test = int(round(f[2] * n))
    n_train = n - n_val - n_test
    for k, g in enumerate(order):
        out[g] = "train" if k < n_train else ("val" if k < n_train + n_val else "test")
    return out


def _check_jitter(jitter_m: float) -> None:
    if not (np.isfinite(jitter_m) and jitter_m >= 0):
        raise ExportError(f"--jitter must be a non-negative number of metres, got {jitter_m}")


def _sphere(points: np.ndarray, center: np.ndarray, spec: CropSpec, jitter_m: float, what: str,
            min_points: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """What a sample needs of its frame: (crop centre (3,) float64, the crop sphere's points
    (:func:`annotator.model.crop.crop_sphere`), the pool: the points within radius + jitter,
    relative to the centre, float32). CropError naming ``what`` for a crop too sparse."""
    c, inside = crop_sphere(points, center, spec, what, min_points)
    pool = sphere_points(points, c, spec.radius_m + jitter_m) - c.astype(np.float32)
    return c, inside, pool.astype(np.float32)


def _sample(inside: np.ndarray, c: np.ndarray, pool: np.ndarray, spec: CropSpec, rng: np.random.Generator,
            frame_id: str, roi_id: str, group: str, split: str, p0, nz) -> dict:
    """One sample's fields (:class:`annotator.model.trainset.TrainSetWriter.add`): the crop
    centred and sampled with ``rng`` (the only random draws of an export, in sample order)."""
    crop = sample_crop(inside, c, spec, rng)
    nz = np.asarray(nz, dtype=np.float64)
    return {"points": crop.points, "p0": np.asarray(p0, dtype=np.float64) - crop.offset, "nz": nz / np.linalg.norm(nz),
            "offset": crop.offset, "crop_center": crop.center, "frame_id": frame_id, "roi": roi_id, "group": group,
            "split": split, "n_in_sphere": crop.n_in_sphere, "resampled": crop.resampled, "pool": pool}


def build_trainset(sources: list[SampleSource], spec: CropSpec | None = None, jitter_m: float = 0.03,
                   seed: int = 0, min_points: int = DEFAULT_MIN_POINTS) -> tuple["BuiltSet", list[str]]:
    """Crop, centre and sample every source with ``spec`` (default :class:`CropSpec`); returns
    (a :class:`BuiltSet`, refusals). Holds every sample in memory: :func:`export_store`
    streams a store instead, with the same samples."""
    spec = CropSpec() if spec is None else spec
    _check_jitter(jitter_m)
    rng = np.random.default_rng(seed)
    cols: dict[str, list] = {k: [] for k in ("points", "p0", "nz", "offset", "crop_center", "frame_id", "roi",
                                             "group", "split", "n_in_sphere", "resampled", "pool")}
    refused: list[str] = []
    for s in sources:
        try:
            c, inside, pool = _sphere(s.points, s.crop_center, spec, jitter_m, f"frame {s.frame_id} roi {s.roi_id}",
                                      min_points)
        except CropError as exc:
            refused.append(str(exc))
            continue
        for k, v in _sample(inside, c, pool, spec, rng, s.frame_id, s.roi_id, s.group, s.split, s.p0, s.nz).items():
            cols[k].append(v)
    return BuiltSet(cols, spec, {"jitter_m": float(jitter_m), "seed": int(seed)}), refused


@dataclass
class _FramePlan:
    """One frame's share of an export: its group and split, and per labelled ROI (roi_id, the
    ROI's own finite centre or None, p0, nz), in sample order."""

    frame_id: str
    group: str
    split: str
    rois: list[tuple[str, np.ndarray | None, np.ndarray, np.ndarray]]


def _plan(store, labels: str, annotator: str | None, round: int | None, mean_rounds: bool, split: str,
          fractions: tuple[float, float, float], folds: int, fold: int, seed: int, use_store_splits: bool,
          include_models: bool, selection: Selection | None) -> list[_FramePlan]:
    """The frames with a cloud and their labelled ROIs, sorted, with leakage-free splits (see
    :func:`collect_sources`); reads no cloud."""
    planes: dict[tuple[str, str], tuple[np.ndarray, np.ndarray]] = {}
    if labels == "references":
        for r in store.references():
            planes[(r.frame_id, r.roi_id)] = (np.asarray(r.p0, float), np.asarray(r.nz, float))
    elif labels == "demonstrations":
        if selection is None:
            selection = select_labels(store, annotator=annotator, round=round, mean_rounds=mean_rounds,
                                      include_models=include_models)
        planes = dict(selection.planes)
    else:
        raise ExportError(f"unknown label source {labels!r} (demonstrations or references)")
    if not planes:
        who = f" by annotator {annotator!r}" if annotator else ""
        rnd = f" in round {round}" if round is not None else ""
        left = (f" ({len(selection.excluded)} accepted model predictions left out; --include-models uses them)"
                if selection is not None and selection.excluded else "")
        raise ExportError(f"{store.path if hasattr(store, 'path') else 'store'}: no {labels}{who}{rnd} to export{left}")

    by_frame: dict[str, list[tuple[str, tuple[np.ndarray, np.ndarray]]]] = {}
    for (f, roi), plane in sorted(planes.items()):
        by_frame.setdefault(f, []).append((roi, plane))
    frames = list(by_frame)  # sorted
    infos = {f: store.frame_info(f) for f in frames}
    groups = {f: (infos[f].group or f"frame:{f}") for f in frames}
    auto = assign_splits(list(groups.values()), fractions, seed, folds, fold)
    out: list[_FramePlan] = []
    for f in frames:
        info = infos[f]
        if not info.has_cloud:
            continue
        if split:
            sp = split
        elif folds and folds > 1:
            sp = auto[groups[f]]
        elif use_store_splits and info.split:
            sp = info.split
        else:
            sp = auto[groups[f]]
        rois = {r.roi_id: r for r in store.rois(f)}
        out.append(_FramePlan(f, groups[f], sp, [(roi, finite_center(rois.get(roi)), p0, nz)
                                                 for roi, (p0, nz) in by_frame[f]]))
    return out


def _centers(pts: np.ndarray, plan: _FramePlan) -> list[np.ndarray]:
    """Each ROI's crop centre: its own, else the frame's fallback (computed once, where needed)."""
    fallback = None
    out = []
    for _, own, _, _ in plan.rois:
        if own is None and fallback is None:
            fallback = frame_center(pts)
        out.append(crop_center(pts, own, fallback))
    return out


def collect_sources(store, labels: str = "demonstrations", annotator: str | None = None,
                    round: int | None = None, mean_rounds: bool = False, split: str = "",
                    fractions: tuple[float, float, float] = (0.7, 0.15, 0.15), folds: int = 0,
                    fold: int = 0, seed: int = 0, use_store_splits: bool = True,
                    include_models: bool = False, selection: Selection | None = None) -> list[SampleSource]:
    """The labelled ROIs of an open LabelStore as SampleSources, with leakage-free splits.
    Every source holds its frame's whole cloud: for small stores and tests; :func:`export_store`
    streams instead.

    ``labels``: ``demonstrations`` (status ok, chosen by
    :func:`annotator.store.selection.select_labels` (or ``selection``): ``annotator``/``round``
    filter; where several annotators or rounds labelled one ROI, ``mean_rounds`` averages them,
    else it refuses with the table of who labelled what; accepted model predictions only with
    ``include_models``) or ``references`` (generator ground truth).
    Splits: ``split`` if given (every sample); else with ``folds`` the CV fold; else the store's
    frame split where set (``use_store_splits``) and ``fractions`` by group elsewhere.
    """
    sources: list[SampleSource] = []
    for plan in _plan(store, labels, annotator, round, mean_rounds, split, fractions, folds, fold, seed,
                      use_store_splits, include_models, selection):
        pts = np.asarray(store.load_frame(plan.frame_id).points, dtype=np.float32).reshape(-1, 3)
        for (roi, _, p0, nz), c in zip(plan.rois, _centers(pts, plan)):
            sources.append(SampleSource(plan.frame_id, roi, plan.group, plan.split, pts, c, p0, nz))
    return sources


def _frame_spheres(store, job: tuple) -> list[tuple]:
    """One frame's crops (runs in a worker process where ``--workers`` > 1): per ROI of the plan
    (roi_id, centre, sphere points, pool, None), or (roi_id, None, None, None, the refusal).
    Only these leave the process; the frame is dropped here."""
    plan, spec, jitter_m, min_points = job
    pts = np.asarray(store.load_frame(plan.frame_id).points, dtype=np.float32).reshape(-1, 3)
    out = []
    for (roi, _, _, _), c in zip(plan.rois, _centers(pts, plan)):
        try:
            out.append((roi, *_sphere(pts, c, spec, jitter_m, f"frame {plan.frame_id} roi {roi}", min_points), None))
        except CropError as exc:
            out.append((roi, None, None, None, str(exc)))
    return out


def export_store(store_path: str | Path, out: str | Path, labels: str = "demonstrations",
                 annotator: str | None = None, round: int | None = None, mean_rounds: bool = False,
                 split: str = "", fractions: tuple[float, float, float] = (0.7, 0.15, 0.15),
                 folds: int = 0, fold: int = 0, spec: CropSpec | None = None, jitter_m: float = 0.03,
                 seed: int = 0, min_points: int = DEFAULT_MIN_POINTS, include_models: bool = False,
                 workers: int = 1) -> ExportReport:
    """Export a store's labelled ROIs to a training set cropped by ``spec`` (default
    :class:`CropSpec`, recorded in the file); see :func:`collect_sources` for the labels and
    splits. The samples per (annotator, round, provenance kind) go into the file attribute
    ``label_counts`` (JSON) and the report.

    Streams: each frame is read, its ROIs cropped, and the frame dropped before the next one
    (the crops spool to disk until the file is written), so memory does not grow with the
    number of frames. ``workers`` > 1 reads and crops frames in that many processes; the
    sampling stays here, in sample order, so the file is the same for any ``workers``, and
    the same as :func:`build_trainset` of :func:`collect_sources` writes.
    """
    from annotator.model._parallel import map_frames
    from annotator.model.trainset import TrainSetWriter
    from annotator.store import LabelStore

    spec = CropSpec() if spec is None else spec
    _check_jitter(jitter_m)  # bad settings first, before the labels are chosen
    if int(workers) < 1:
        raise ExportError(f"--workers must be at least 1, got {workers}")
    rng = np.random.default_rng(seed)
    refused: list[str] = []
    written: list[tuple[str, str]] = []
    per: dict[str, int] = {}
    n_resampled = 0
    with LabelStore(str(store_path), readonly=True) as store:
        sel = None if labels == "references" else select_labels(
            store, annotator=annotator, round=round, mean_rounds=mean_rounds, include_models=include_models)
        plans = _plan(store, labels, annotator, round, mean_rounds, split, fractions, folds, fold, seed, True,
                      include_models, sel)
        try:
            writer = TrainSetWriter(out, spec)
        except TrainSetError as exc:
            raise ExportError(str(exc)) from exc
        with writer:
            jobs = ((plan, spec, float(jitter_m), int(min_points)) for plan in plans)
            for plan, spheres in zip(plans, map_frames(store, _frame_spheres, jobs, workers)):
                for (roi, _, p0, nz), (_, c, inside, pool, why) in zip(plan.rois, spheres):
                    if why is not None:
                        refused.append(why)
                        continue
                    row = _sample(inside, c, pool, spec, rng, plan.frame_id, roi, plan.group, plan.split, p0, nz)
                    writer.add(**row)
                    written.append((plan.frame_id, roi))
                    per[plan.split] = per.get(plan.split, 0) + 1
                    n_resampled += bool(row["resampled"])
            src = labels if labels == "references" else (f"demonstrations annotator={annotator} round={round} "
                                                         f"mean={mean_rounds} include_models={include_models}")
            counts = sel.counts(written) if sel is not None else [
                {"annotator": "", "round": 0, "kind": "reference", "samples": len(written)}]
            attrs = {"jitter_m": float(jitter_m), "seed": int(seed), "label_counts": json.dumps(counts),
                     "label_source": f"{Path(store_path).name}: {src}"}
            try:
                writer.commit(attrs)
            except TrainSetError as exc:
                raise ExportError(str(exc)) from exc
    return ExportReport(str(out), len(written), per, n_resampled, refused, sel.table(written) if sel is not None else "")
