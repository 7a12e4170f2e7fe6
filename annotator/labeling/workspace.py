"""The store side of labeling, shared by every labeling session of one server process: the
store and its lock, the frame order (seeded shuffle in blind rounds), the ROI index and the
per-annotator label indices, and the frame cache. The rules of what is saved live in
:mod:`annotator.labeling.session`; this module only reads and appends.
"""

from __future__ import annotations

import bisect
import collections
import threading
from pathlib import Path
from typing import Any

import numpy as np

from annotator.errors import AnnotatorError, StoreError
from annotator.labeling.frames import FrameCache
from annotator.model.crop import DEFAULT_RADIUS_M
from annotator.store.provenance import model_provenance
from annotator.store.status import DECIDED, PLANE_STATUSES, Status

__all__ = ["LabelingWorkspace", "default_normal", "frame_order"]


def default_normal(center: np.ndarray, centroid: np.ndarray) -> np.ndarray:
    """The starting normal (3,) of an unlabelled ROI at ``center`` while no label says better:
    from the cloud's ``centroid`` out through the ROI (an ear sticks out of the head, and its
    cut plane faces roughly that way); -z (towards the sensor) where the two coincide."""
    v = np.asarray(center, dtype=np.float64) - np.asarray(centroid, dtype=np.float64)
    n = float(np.linalg.norm(v))
    return v / n if n > 1e-3 else np.array([0.0, 0.0, -1.0])


def frame_order(frame_ids: list[str], round: int, seed: int) -> list[str]:
    """Round 1: the store's order. Round >= 2: a shuffle seeded by ``seed`` and the round, so a
    second pass does not replay the first one's sequence."""
    ids = list(frame_ids)
    if round <= 1:
        return ids
    rng = np.random.default_rng([int(seed), int(round)])
    return [ids[i] for i in rng.permutation(len(ids))]


class LabelingWorkspace:
    """The store side shared by every session of one server: the store and its lock, the frame
    order, the ROI index and per-annotator label indices, and the frame cache (:attr:`frames`).

    ``crop_radius_m`` is the crop radius drawn and checked (the training set's; 0.15 m default).
    ``suggestions`` (round 1 only): a model's starting plane per (frame, ROI), shown on ROIs the
    labeler has not labelled; ``order="uncertainty"`` opens the most uncertain frames first.
    ``proposals`` (any round: they carry no plane): a detector's ROIs per (frame, ROI id), shown
    as ROIs of their frames but not in the store until a labeler makes one real
    (:meth:`make_real`: accepting it, placing the tool on it, saving it or any label written to
    it) or dismisses it; one within 3 cm of a real ROI is that ROI's ear and is not shown.
    """

    def __init__(
        self,
        store_path: str | Path,
        *,
        round: int = 1,
        seed: int = 0,
        crop_radius_m: float = DEFAULT_RADIUS_M,
        cache_frames: int = 8,
        prefetch: bool = True,
        suggestions: dict[tuple[str, str], Any] | None = None,
        order: str = "store",
        proposals: dict[tuple[str, str], Any] | None = None,
    ) -> None:
        from annotator.store import LabelStore

        if int(round) < 1:
            raise AnnotatorError(f"--round must be >= 1, got {round}")
        if suggestions is not None and int(round) >= 2:
            raise AnnotatorError(
                f"round {round} is blind: model suggestions would anchor the second labeler and bias the "
                "inter-rater figure; label round 1 with --suggest, or leave it out"
            )
        if order not in ("store", "uncertainty"):
            raise AnnotatorError(f"--order must be 'store' or 'uncertainty', got {order!r}")
        if order == "uncertainty" and not suggestions:
            raise AnnotatorError("--order uncertainty needs the model's suggestions (--suggest RUN)")
        #: (frame_id, roi_id) -> a model's starting plane (annotator.model.suggest.Suggestion).
        self.suggestions = dict(suggestions or {})
        #: (frame_id, roi_id) -> a detector's proposal (annotator.model.detect_store.Proposal).
        self.proposals = dict(proposals or {})
        self.store_path = Path(store_path)
        if not self.store_path.exists():
            raise AnnotatorError(f"{self.store_path}: no such store (create one with `annotator import` or `make sample`)")
        self.round = int(round)
        self.seed = int(seed)
        if not 0.0 < float(crop_radius_m) <= 1.0:
            raise AnnotatorError(f"--crop-radius must be in (0, 1] m, got {crop_radius_m}")
        self.crop_radius_m = float(crop_radius_m)
        self.lock = threading.RLock()  # every store access
        self.store = LabelStore(self.store_path)
        try:
            with self.lock:
                ids = [fid for fid in self.store.frame_ids() if self.store.frame_info(fid).has_cloud]
                self._rois: dict[str, dict[str, np.ndarray]] = {}
                self._labels: dict[str, dict[str, dict[str, Any]]] = {}
                self._reindex()
            if not ids:
                raise AnnotatorError(f"{self.store_path}: no frame with a point cloud to label")
            self.order = frame_order(ids, self.round, self.seed)
            if order == "uncertainty":
                from annotator.model.suggest import order_by_uncertainty

                self.order = order_by_uncertainty(self.order, self.suggestions)
            self.index_of = {fid: i for i, fid in enumerate(self.order)}
            #: The prepared frames (an LRU cache with a prefetch thread).
            self.frames = FrameCache(self._read_frame, cache_frames, prefetch=prefetch, thread_name="annotator-prefetch")
        except BaseException:
            self.store.close()
            raise
        #: Names bound to tokens (``--token NAME=SECRET``): only their own browsers label under them.
        self.reserved_names: frozenset[str] = frozenset()
        self.closed = False

    def readable(self, index: int, step: int = 1) -> tuple[int, Any, list[tuple[str, str]]]:
        """(index, prepared frame, skipped): frame ``index`` of the order, or, when its cloud
        cannot be read (a damaged or missing frame file), the next readable one towards ``step``
        (wrapping), with (frame id, why) of each frame skipped."""
        notes: list[tuple[str, str]] = []
        n = len(self.order)
        for k in range(n):
            i = (index + k * (1 if step >= 0 else -1)) % n
            try:
                return i, self.frames.prepared(self.order[i]), notes
            except AnnotatorError as exc:
                notes.append((self.order[i], str(exc)))
        raise AnnotatorError(f"no frame of {self.store_path} can be read: {'; '.join(w for _, w in notes[:3])}")

    def outside_crop(self, frame_id: str, roi_id: str, p0: Any) -> float | None:
        """How far (m) ``p0`` lies from its ROI's centre when that is outside the crop sphere
        (the model never sees a cut there, so no label may be saved there); None when inside."""
        center = self.rois(frame_id).get(roi_id)
        if center is None:
            return None
        far = float(np.linalg.norm(np.asarray(p0, dtype=np.float64) - center))
        return far if far > self.crop_radius_m + 1e-9 else None

    # ---- the store's state (shared by all sessions) -----------------------------------------
    def _reindex(self) -> None:
        rois: dict[str, dict[str, np.ndarray]] = collections.defaultdict(dict)
        for roi in self.store.rois():
            rois[roi.frame_id][roi.roi_id] = np.asarray(roi.center, dtype=np.float64)
        from annotator.model.detector import SAME_EAR_M

        for (fid, rid), p in list(self.proposals.items()):
            real = rois.get(fid, {})
            if rid in real:  # made real here, or the id taken meanwhile: no longer a proposal
                del self.proposals[(fid, rid)]
            elif all(np.linalg.norm(c - p.center) >= SAME_EAR_M for c in real.values()):
                rois[fid][rid] = np.asarray(p.center, dtype=np.float64)
        self._rois = rois
        self._labels = {}
        self._status: dict[str, _StatusIndex] = {}
        self._mean_planes: dict[str | None, tuple[np.ndarray, np.ndarray] | None] = {}

    def refresh(self) -> None:
        """Pick up what other processes (another ``serve`` on this store) wrote."""
        with self.lock:
            if self.store.refresh():
                self._reindex()

    def _labels_of(self, annotator: str) -> dict[str, dict[str, Any]]:
        """frame -> roi -> latest demonstration (any status) of ``annotator`` in this round only:
        nothing of another annotator or round is ever read into a session."""
        index = self._labels.get(annotator)
        if index is None:
            index = collections.defaultdict(dict)
            for d in self.store.demonstrations(annotator=annotator, round=self.round, latest=True, include_deleted=True):
                index[d.frame_id][d.roi_id] = d
            self._labels[annotator] = index
        return index

    def mean_plane(self, annotator: str) -> tuple[np.ndarray, np.ndarray] | None:
        """The mean demonstrated plane of the store's decided labels (ok / unsure with a plane),
        in the sensor frame: (P0 minus its ROI centre, averaged (3,) m; the mean unit nz (3,)),
        or None while there is none. Round 1 averages every annotator's labels (any round);
        a blind round only ``annotator``'s own of this round, so nothing of another labeler or
        round reaches a blind session. Cached until the next write or refresh."""
        scope = None if self.round <= 1 else annotator
        with self.lock:
            if scope not in self._mean_planes:
                if scope is None:
                    labels = self.store.demonstrations(latest=True)
                else:
                    labels = [d for rois in self._labels_of(annotator).values() for d in rois.values()]
                offsets, normals = [], []
                for d in labels:
                    center = self._rois.get(d.frame_id, {}).get(d.roi_id)
                    if d.status in PLANE_STATUSES and d.has_plane and center is not None:
                        offsets.append(np.asarray(d.p0, dtype=np.float64) - center)
                        normals.append(np.asarray(d.nz, dtype=np.float64))
                mean = None
                if normals:
                    n = np.sum(normals, axis=0)
                    if np.linalg.norm(n) > 1e-9:
                        mean = (np.mean(offsets, axis=0), n / np.linalg.norm(n))
                self._mean_planes[scope] = mean
            return self._mean_planes[scope]

    def start_plane(self, center: np.ndarray, centroid: np.ndarray, annotator: str) -> tuple[np.ndarray, np.ndarray]:
        """Where the tool starts on an ROI at ``center`` that ``annotator`` has not labelled:
        :meth:`mean_plane` moved to this ROI (its centre plus the mean offset), or, while there
        is no label to average, the ROI centre with :func:`default_normal`."""
        c = np.asarray(center, dtype=np.float64).reshape(3)
        mean = self.mean_plane(annotator)
        if mean is None:
            return c.copy(), default_normal(c, centroid)
        return c + mean[0], mean[1].copy()

    def rois(self, fid: str) -> dict[str, np.ndarray]:
        with self.lock:
            return dict(self._rois.get(fid, {}))

    def label(self, fid: str, roi_id: str, annotator: str) -> Any | None:
        """The latest label of ``annotator`` in this round (maybe status deleted), or None."""
        with self.lock:
            return self._labels_of(annotator).get(fid, {}).get(roi_id)

    def _compute_statuses(self, fid: str, annotator: str) -> dict[str, str]:
        labels = self._labels_of(annotator).get(fid, {})
        out = {}
        for r in self._rois.get(fid, {}):
            d = labels.get(r)
            out[r] = d.status if d is not None and d.status in DECIDED else Status.UNLABELED
        return out

    def _index(self, annotator: str) -> "_StatusIndex":
        """``annotator``'s statuses of every frame of the order, built once (one pass over the
        store's labels and ROIs) and kept up to date by :meth:`_changed`, so that the progress,
        the frame list and "next unlabeled" cost the same on 40 frames as on 10,000."""
        idx = self._status.get(annotator)
        if idx is None:
            idx = self._status[annotator] = _StatusIndex({f: self._compute_statuses(f, annotator) for f in self.order})
        return idx

    def _changed(self, fid: str) -> None:
        """Frame ``fid``'s ROIs or labels changed: its statuses are recomputed for every index."""
        for annotator, idx in self._status.items():
            if fid in idx.statuses:
                idx.update(fid, self._compute_statuses(fid, annotator))

    def statuses(self, fid: str, annotator: str) -> dict[str, str]:
        """roi -> "ok" / "unsure" / "skip" / "unlabeled" for ``annotator`` this round."""
        with self.lock:
            st = self._index(annotator).statuses.get(fid)
            return dict(st) if st is not None else self._compute_statuses(fid, annotator)

    def is_labeled(self, fid: str, annotator: str) -> bool:
        """Every ROI of the frame has a decision (ok / unsure / skip) by ``annotator``."""
        return _labeled(self.statuses(fid, annotator))

    def progress(self, annotator: str) -> tuple[int, int]:
        """(frames labeled, frames) for ``annotator`` in this round."""
        with self.lock:
            return self._index(annotator).labeled, len(self.order)

    def matching(self, annotator: str, statuses: tuple[str, ...] | None = None) -> "range | list[int]":
        """Indices into :attr:`order` of the frames with an ROI whose status for ``annotator`` is
        one of ``statuses`` (a frame without ROIs counts as unlabeled), ascending; every frame
        for None. Cached until a label or ROI changes."""
        if statuses is None:
            return range(len(self.order))
        with self.lock:
            return self._index(annotator).matching(tuple(sorted(set(statuses))), self.order)

    def next_matching(self, annotator: str, statuses: tuple[str, ...], after: int) -> int | None:
        """The first index of :meth:`matching` after ``after``, wrapping (``after`` itself last);
        None where no frame matches."""
        idx = self.matching(annotator, statuses)
        if not len(idx):
            return None
        j = bisect.bisect_right(idx, after)
        return idx[j] if j < len(idx) else idx[0]

    def frame_rows(self, annotator: str) -> list[tuple[int, str, dict[str, str]]]:
        """The frame list: (index, frame id, roi -> status) in the session order."""
        with self.lock:
            return [(i, fid, self.statuses(fid, annotator)) for i, fid in enumerate(self.order)]

    def proposal(self, fid: str, roi_id: str) -> Any | None:
        """The detector's proposal shown as ROI ``roi_id`` of ``fid`` (not in the store yet), or None."""
        with self.lock:
            p = self.proposals.get((fid, roi_id))
            return p if p is not None and roi_id in self._rois.get(fid, {}) else None

    def make_real(self, fid: str, roi_id: str) -> bool:
        """Add proposal ``roi_id`` to the store as an ROI (provenance ``model:NAME``); False where
        it is no proposal (a real ROI, or one another process added meanwhile)."""
        with self.lock:
            self.refresh()
            p = self.proposal(fid, roi_id)
            if p is None:
                return False
            self.store.add_roi(fid, roi_id, center=tuple(float(c) for c in p.center), provenance=model_provenance(p.model))
            del self.proposals[(fid, roi_id)]
            return True

    def write(
        self, fid: str, roi_id: str, p0: Any, nz: Any, status: str, comment: str, provenance: str, annotator: str
    ) -> Any:
        """Append a demonstration (durable on return) and index it (a proposal becomes real first)."""
        with self.lock:
            self.make_real(fid, roi_id)
            demo = self.store.add_demonstration(
                fid, roi_id,
                None if p0 is None else np.asarray(p0, dtype=np.float64),
                None if nz is None else np.asarray(nz, dtype=np.float64),
                annotator=annotator, round=self.round, status=status, comment=comment, provenance=provenance,
            )
            self._labels_of(annotator)[fid][roi_id] = demo
            self._changed(fid)
            self._mean_planes.clear()
            return demo

    def add_roi(self, fid: str, center: np.ndarray) -> str:
        with self.lock:
            existing = set(self._rois.get(fid, {})) | {r.roi_id for r in self.store.rois(fid)}
            k = 0  # roi0, roi1, ... as `annotator import` names them
            while f"roi{k}" in existing:
                k += 1
            roi = self.store.add_roi(fid, f"roi{k}", center=tuple(float(c) for c in center))
            self._rois[fid][roi.roi_id] = np.asarray(roi.center, dtype=np.float64)
            self._changed(fid)
            return roi.roi_id

    def restore_roi(self, fid: str, roi_id: str, center: np.ndarray) -> None:
        """Add back an ROI removed by :meth:`delete_empty_roi` (undo): same id, same centre."""
        with self.lock:
            roi = self.store.add_roi(fid, roi_id, center=tuple(float(c) for c in center))
            self._rois[fid][roi.roi_id] = np.asarray(roi.center, dtype=np.float64)
            self._changed(fid)  # the status index counts it again

    def delete_empty_roi(self, fid: str, roi_id: str) -> bool:
        """Remove an ROI without live labels (the store refuses otherwise: then False); a
        proposal is dismissed."""
        with self.lock:
            if self.proposals.pop((fid, roi_id), None) is not None:
                self._rois[fid].pop(roi_id, None)
                return True
            try:
                self.store.delete_roi(fid, roi_id)
            except StoreError:
                return False
            self._rois[fid].pop(roi_id, None)
            for index in self._labels.values():
                index.get(fid, {}).pop(roi_id, None)
            self._changed(fid)
            return True

    def history(self, fid: str, roi_id: str, annotator: str) -> list[Any]:
        with self.lock:
            return list(self.store.history(fid, roi_id, annotator, self.round))

    def _read_frame(self, fid: str) -> Any:
        with self.lock:
            return self.store.load_frame(fid)

    def close(self) -> None:
        if self.closed:
            return
        self.closed = True
        self.frames.close()
        with self.lock:
            self.store.close()


def _labeled(st: dict[str, str]) -> bool:
    return bool(st) and all(s != Status.UNLABELED for s in st.values())


def _matches(st: dict[str, str], want: tuple[str, ...]) -> bool:
    return (not st and Status.UNLABELED in want) or any(s in want for s in st.values())


class _StatusIndex:
    """One annotator's statuses per frame (frame -> roi -> status), the count of labeled
    frames, and the frame lists of each status filter (rebuilt on first use after a change)."""

    def __init__(self, statuses: dict[str, dict[str, str]]) -> None:
        self.statuses = statuses
        self.labeled = sum(_labeled(st) for st in statuses.values())
        self._lists: dict[tuple[str, ...], list[int]] = {}

    def update(self, fid: str, st: dict[str, str]) -> None:
        self.labeled += _labeled(st) - _labeled(self.statuses[fid])
        self.statuses[fid] = st
        self._lists.clear()

    def matching(self, want: tuple[str, ...], order: list[str]) -> list[int]:
        out = self._lists.get(want)
        if out is None:
            sts = self.statuses
            out = self._lists[want] = [i for i, f in enumerate(order) if _matches(sts[f], want)]
        return out

