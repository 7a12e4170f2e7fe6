"""The detector on a store: detect the ears of its frames, write them as ROIs, propose them.

- :func:`detect_store`: every organized frame (or ``frames``) through a
  :class:`~annotator.model.detector.Detector`; unorganized frames are skipped and named in
  :attr:`DetectReport.skipped` (a store of only unorganized frames is a DetectError).
- :func:`write_detections`: adds detections as ROIs ``det1``, ``det2``, ... with provenance
  ``model:NAME`` (the provenance the store already uses for a model's work). An existing ROI is
  never touched: a detection within ``SAME_EAR_M`` (3 cm) of one (or of one just written) is the
  same ear and adds nothing, so writing twice adds nothing the second time.
- :func:`proposals`: the detections of the frames without ROIs, keyed ``(frame_id, roi_id)``
  like the labeling app's suggestions, for ``annotator serve --detect``.

Positions are metres in each frame's camera frame.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterable

import numpy as np

from annotator.model.detector import DEFAULT_THRESHOLD, SAME_EAR_M, DetectError, Detection, Detector
from annotator.store.provenance import model_provenance

__all__ = ["DetectReport", "Proposal", "detect_store", "new_roi_id", "proposals", "skip_notice", "write_detections"]


@dataclass(frozen=True)
class Proposal:
    """A detector's proposed ROI for the labeling app: ``center`` (3,) m, ``score``, ``model``."""

    center: np.ndarray
    score: float
    model: str


@dataclass
class DetectReport:
    """What a detection pass found: ``detections`` frame -> [Detection] (frames in store order),
    ``skipped`` unorganized frames, ``ms`` per frame (detection wall time), ``name`` the run's."""

    name: str
    detections: dict[str, list[Detection]] = field(default_factory=dict)
    skipped: list[str] = field(default_factory=list)
    ms: dict[str, float] = field(default_factory=dict)

    def rows(self) -> list[dict]:
        """``{"frame", "center", "score"}`` per detection (``annotator detect --json``)."""
        return [d.as_dict(fid) for fid, ds in self.detections.items() for d in ds]


def skip_notice(skipped: list[str]) -> str:
    """The one line that names the unorganized frames a detection pass skipped."""
    more = f" and {len(skipped) - 8} more" if len(skipped) > 8 else ""
    return (f"annotator: skipped {len(skipped)} unorganized frame{'s' if len(skipped) != 1 else ''} "
            f"(the detector needs a pixel grid): {', '.join(skipped[:8])}{more}")


def _frames(store, frames: Iterable[str] | None) -> tuple[list[str], list[str]]:
    """(organized frames with a cloud, unorganized ones) of ``frames`` (default: all)."""
    ids = store.frame_ids() if frames is None else list(frames)
    known = set(store.frame_ids())
    missing = [f for f in ids if f not in known]
    if missing:
        raise DetectError(f"{store.path}: no frame {missing[0]!r}")
    ok, skipped = [], []
    for fid in ids:
        info = store.frame_info(fid)
        if not info.has_cloud:
            continue
        (ok if info.shape is not None else skipped).append(fid)
    if not ok:
        what = f"{len(skipped)} unorganized" if skipped else "no frame with a cloud"
        raise DetectError(f"{store.path}: no organized frame to detect ears in ({what}; the detector needs "
                          "a pixel grid: Kinect frames, depth images, organized PCDs or bags)")
    return ok, skipped


def detect_store(detector: Detector, store, frames: Iterable[str] | None = None, *,
                 only_without_rois: bool = False) -> DetectReport:
    """Detect the ears of the organized frames of an open store (``frames``: these only;
    ``only_without_rois``: only frames that have no ROI yet)."""
    ok, skipped = _frames(store, frames)
    if only_without_rois:
        have = {r.frame_id for r in store.rois()}
        ok = [f for f in ok if f not in have]
    rep = DetectReport(detector.name, skipped=skipped)
    for fid in ok:
        frame = store.load_frame(fid)
        t0 = time.perf_counter()
        rep.detections[fid] = detector.detect(frame, f"frame {fid}")
        rep.ms[fid] = (time.perf_counter() - t0) * 1000.0
    return rep


def new_roi_id(taken: set[str]) -> str:
    """The first of ``det1``, ``det2``, ... not in ``taken``."""
    k = 1
    while f"det{k}" in taken:
        k += 1
    return f"det{k}"


def write_detections(store, report: DetectReport) -> list[tuple[str, str, np.ndarray]]:
    """Add ``report``'s detections as ROIs with provenance ``model:NAME`` (one batch: all or
    nothing); returns (frame_id, roi_id, centre) of the ROIs added (see the module docstring)."""
    added = []
    with store.batch():
        for fid, dets in report.detections.items():
            existing = store.rois(fid)
            taken = {r.roi_id for r in existing}
            centers = [np.asarray(r.center, float) for r in existing if np.all(np.isfinite(r.center))]
            for d in dets:
                if any(np.linalg.norm(d.center - c) < SAME_EAR_M for c in centers):
                    continue
                rid = new_roi_id(taken)
                store.add_roi(fid, rid, center=tuple(float(v) for v in d.center), provenance=model_provenance(report.name))
                taken.add(rid)
                centers.append(d.center)
                added.append((fid, rid, d.center))
    return added


def proposals(run: str | Path, store, threshold: float = DEFAULT_THRESHOLD,
              threads: int = 1) -> tuple[dict[tuple[str, str], Proposal], DetectReport]:
    """``(frame_id, roi_id) -> Proposal`` for every organized frame of ``store`` (open) without
    ROIs, and the pass's report (its skipped frames and times)."""
    det = Detector(run, threads=threads, threshold=threshold)
    rep = detect_store(det, store, only_without_rois=True)
    out = {}
    for fid, dets in rep.detections.items():
        taken: set[str] = set()
        for d in dets:
            rid = new_roi_id(taken)
            taken.add(rid)
            out[(fid, rid)] = Proposal(np.asarray(d.center, float), float(d.score), det.name)
    return out, rep
