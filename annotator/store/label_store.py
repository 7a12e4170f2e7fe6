"""LabelStore: the record API of the label store (see docs/store.md for the design).

Frames, ROIs, references, demonstrations and predictions: each add validates its input (a
StoreError names the field; nothing is written), then journals one record through the
durability engine (:class:`annotator.store.engine.StoreEngine`: durable on return, a flock per
write transaction, safe to share between threads); each read answers from the replayed state.
"""

from __future__ import annotations

import math
import shutil
import time
import uuid
from typing import Iterable

from annotator.atomic import commit_tmp
from annotator.clouds.frame import Frame
from annotator.errors import StoreError
from annotator.geometry import CuttingPlane
from annotator.store.engine import StoreEngine
from annotator.store.layout import SCHEMA_VERSION, frame_digest, read_cloud, write_cloud
from annotator.store.records import (
    Demonstration,
    FrameInfo,
    Prediction,
    PredictionIn,
    Reference,
    Roi,
    check_id,
    check_plane,
    check_round,
    check_status,
    check_text,
    check_vec3,
    cloudless_frame_record,
    demo_from_dict,
    demo_to_dict,
    pred_to_dict,
)
from annotator.store.status import PLANELESS_STATUSES, STATUSES, Status
from annotator._version import __version__

__all__ = ["LabelStore"]


def _tool_version() -> str:
    return __version__


class LabelStore(StoreEngine):
    """The label store at ``path`` (created if missing unless ``readonly``).

    ``readonly=True`` never writes anything (no lock file, no checkpoint, no repair).
    ``lock_timeout`` (s): how long a write waits for another process's transaction before it
    raises StoreLockedError. ``checkpoint_every``: journal records between checkpoints.
    """

    # ------------------------------------------------------------------ frames

    def _next_frame_id(self) -> str:
        n = len(self._state.frames) + 1
        while f"f{n:06d}" in self._state.frames:
            n += 1
        return f"f{n:06d}"

    def add_frame(self, frame: Frame, frame_id: str | None = None, group: str = "", split: str = "") -> str:
        """Store a frame's cloud (immutable once written). ``group``: animal/scene id for
        leakage-free splits. Returns the frame id (``f000001``... when None)."""
        if not isinstance(frame, Frame):
            raise StoreError(f"frame must be an annotator.clouds.Frame, got {type(frame).__name__}")
        if frame_id is not None:
            check_id(frame_id, "frame_id")
        check_text(group, "group")
        check_text(split, "split")
        check_text(frame.source, "frame source")
        check_text(frame.camera_id, "frame camera_id")
        for k, v in frame.metadata.items():
            check_text(str(k), "frame metadata key")
            check_text(str(v), f"frame metadata {str(k)[:40]!r}")
        with self._write():
            fid = self._next_frame_id() if frame_id is None else frame_id
            if fid in self._state.frames:
                raise StoreError(f"frame_id {fid!r} is already in the store")
            p = self.paths
            self._make_frames_dir()
            name = p.cloud_name(fid)
            added_at = time.time()
            encoding = write_cloud(p.frames / name, frame, fid, {"group": group, "split": split})
            if self._batch is not None:
                self._batch_files.append(p.frames / name)
            self._emit({
                "k": "frame", "frame_id": fid, "has_cloud": True, "cloud_file": name, "encoding": encoding,
                "n_points": frame.n_points, "n_valid": frame.n_valid, "shape": list(frame.shape) if frame.shape else None,
                "camera_id": frame.camera_id, "source": frame.source, "group": group, "split": split,
                "metadata": {str(k): str(v) for k, v in frame.metadata.items()},
                "capture_time": frame.capture_time if frame.capture_time is not None and math.isfinite(frame.capture_time) else None,
                "added_at": added_at, "digest": frame_digest(frame),
            })
            return fid

    def copy_frame_from(self, src: "LabelStore", frame_id: str) -> None:
        """Copy frame ``frame_id`` of store ``src`` as it is: its record and its cloud file byte for
        byte (verified first). Used by merge; StoreError if the id is already here."""
        with src._mutex:
            rec = dict(src._frame(frame_id))
        if rec["has_cloud"]:
            read_cloud(src.paths.frames / rec["cloud_file"])  # never copy a damaged cloud
        with self._write():
            if frame_id in self._state.frames:
                raise StoreError(f"frame_id {frame_id!r} is already in the store")
            if rec["has_cloud"]:
                p = self.paths
                self._make_frames_dir()
                name = p.cloud_name(frame_id)
                tmp = p.frames / (name + ".tmp")
                shutil.copyfile(src.paths.frames / rec["cloud_file"], tmp)
                commit_tmp(tmp, p.frames / name)
                if self._batch is not None:
                    self._batch_files.append(p.frames / name)
                rec["cloud_file"] = name
            self._emit(rec)

    def add_cloudless_frame(self, frame_id: str, source: str = "", group: str = "", split: str = "") -> str:
        """A frame without a cloud (planes-only samples, e.g. imported label arrays)."""
        check_id(frame_id, "frame_id")
        for v, n in ((source, "source"), (group, "group"), (split, "split")):
            check_text(v, n)
        with self._write():
            if frame_id in self._state.frames:
                raise StoreError(f"frame_id {frame_id!r} is already in the store")
            self._emit(cloudless_frame_record(frame_id, source, time.time(), group, split))
            return frame_id

    def frame_ids(self) -> list[str]:
        """Frame ids in insertion order."""
        with self._mutex:
            return list(self._state.frames)

    def has_frame(self, frame_id: str) -> bool:
        with self._mutex:
            return frame_id in self._state.frames

    def _frame(self, frame_id: str) -> dict:
        rec = self._state.frames.get(frame_id)
        if rec is None:
            raise StoreError(f"unknown frame_id {frame_id!r}")
        return rec

    def frame_info(self, frame_id: str) -> FrameInfo:
        with self._mutex:
            self._frame(frame_id)
            return self._state.infos[frame_id]

    def frame_infos(self) -> list[FrameInfo]:
        with self._mutex:
            return list(self._state.infos.values())

    def load_frame(self, frame_id: str) -> Frame:
        """The frame's full cloud (StoreError for a cloud-less frame)."""
        with self._mutex:
            rec = self._frame(frame_id)
            if not rec["has_cloud"]:
                raise StoreError(f"frame {frame_id!r} has no cloud (a planes-only sample)")
            path = self.paths.frames / rec["cloud_file"]
        return read_cloud(path)

    # ------------------------------------------------------------------ ROIs and references

    def _roi(self, frame_id: str, roi_id: str) -> Roi:
        self._frame(frame_id)
        roi = self._state.rois.get((frame_id, roi_id))
        if roi is None:
            raise StoreError(f"unknown roi_id {roi_id!r} on frame {frame_id!r}")
        return roi

    def add_roi(self, frame_id: str, roi_id: str, center: object = (0.0, 0.0, 0.0), provenance: str = "") -> Roi:
        """Add (or move) a region of interest; ``center`` (3,) metres in the frame's camera frame;
        ``provenance`` who placed it (``model:NAME`` for a detector's; "" for a person or an import)."""
        check_id(roi_id, "roi_id")
        c = check_vec3(center, "center")
        prov = check_text(provenance, "provenance")
        with self._write():
            self._frame(frame_id)
            rec = {"k": "roi", "frame_id": frame_id, "roi_id": roi_id, "center": c.tolist()}
            if prov:  # only then: a store without detector ROIs stays as older versions wrote it
                rec["provenance"] = prov
            self._emit(rec)
            return self._state.rois[(frame_id, roi_id)]

    def rois(self, frame_id: str | None = None) -> list[Roi]:
        with self._mutex:
            if frame_id is not None:
                self._frame(frame_id)
                return list(self._state.rois_of.get(frame_id, {}).values())  # an index: O(ROIs of the frame)
            return list(self._state.rois.values())

    def delete_roi(self, frame_id: str, roi_id: str) -> None:
        """Remove an ROI. Refused while it has labels that are not deleted (labels are kept)."""
        with self._write():
            self._roi(frame_id, roi_id)
            live = [d for d in self._latest_iter() if d.frame_id == frame_id and d.roi_id == roi_id and d.status != Status.DELETED]
            if live:
                who = sorted({f"{d.annotator} round {d.round}" for d in live})
                raise StoreError(f"roi {roi_id!r} on frame {frame_id!r} has labels ({', '.join(who)}); delete them first")
            self._emit({"k": "roi_del", "frame_id": frame_id, "roi_id": roi_id})

    def add_reference(self, frame_id: str, roi_id: str, plane: CuttingPlane) -> Reference:
        """Store the reference (ground-truth) plane of an ROI; a later one replaces it."""
        if not isinstance(plane, CuttingPlane):
            try:
                plane = CuttingPlane.from_array(plane)
            except (TypeError, ValueError) as exc:
                raise StoreError(f"reference plane: {exc}") from exc
        with self._write():
            self._roi(frame_id, roi_id)
            self._emit({"k": "ref", "frame_id": frame_id, "roi_id": roi_id, "p0": plane.p0.tolist(), "nz": plane.nz.tolist()})
            return self._state.refs[(frame_id, roi_id)]

    def references(self, frame_id: str | None = None) -> list[Reference]:
        with self._mutex:
            return [r for r in self._state.refs.values() if frame_id is None or r.frame_id == frame_id]

    # ------------------------------------------------------------------ demonstrations

    def add_demonstration(
        self,
        frame_id: str,
        roi_id: str,
        p0: object,
        nz: object,
        annotator: str,
        round: int,
        status: str = Status.OK,
        comment: str = "",
        provenance: str = "",
    ) -> Demonstration:
        """Append a version of the label (frame, roi, annotator, round); durable on return.

        ``p0`` m and ``nz`` (normalised here) in the frame's camera frame; both may be None for
        ``skip`` and ``deleted``. Bad input raises StoreError naming the field; nothing is written.
        """
        status = check_status(status)
        check_id(annotator, "annotator")
        rnd = check_round(round)
        check_text(comment, "comment")
        check_text(provenance, "provenance")
        if p0 is None and nz is None and status in PLANELESS_STATUSES:
            p0v = nzv = None
        else:
            if p0 is None or nz is None:
                raise StoreError(f"status {status!r} needs a plane: p0 and nz are required")
            plane = check_plane(p0, nz)
            p0v, nzv = plane.p0.tolist(), plane.nz.tolist()
        rec = {
            "k": "demo", "frame_id": frame_id, "roi_id": roi_id, "annotator": annotator, "round": rnd,
            "p0": p0v, "nz": nzv, "status": status, "comment": comment, "created_at": time.time(),
            "tool_version": _tool_version(), "provenance": provenance, "uid": uuid.uuid4().hex,
        }
        with self._write():
            self._roi(frame_id, roi_id)
            self._emit(rec)
            return self._state.demos[-1] if self._state.demos[-1].uid == rec["uid"] else demo_from_dict(rec)

    _copy_frame = copy_frame_from  # the old private name

    def import_demonstration(self, d: Demonstration) -> bool:
        """Add an existing version as it is, uid and times kept (merge/import); False if its uid
        is already present. StoreError for an unknown frame or ROI."""
        with self._write():
            if d.uid in self._state.demo_uids:
                return False
            self._roi(d.frame_id, d.roi_id)
            self._emit(demo_to_dict(d))
            return True

    def import_prediction(self, p: Prediction) -> None:
        """Add an existing prediction as it is (merge), keeping its created_at."""
        with self._write():
            self._roi(p.frame_id, p.roi_id)
            self._emit(pred_to_dict(p))

    _import_demonstration = import_demonstration  # the old private names
    _import_prediction = import_prediction

    def _latest_iter(self) -> Iterable[Demonstration]:
        s = self._state
        return (s.demos[idx[-1]] for idx in s.by_key.values())

    def demonstrations(
        self,
        annotator: str | None = None,
        round: int | None = None,
        latest: bool = True,
        frame_id: str | None = None,
        include_deleted: bool = False,
        roi_id: str | None = None,
    ) -> list[Demonstration]:
        """Demonstrations, filtered. ``latest``: the last version per (frame, roi, annotator,
        round), hiding labels whose latest is ``deleted`` unless ``include_deleted``;
        otherwise every version in append order."""
        with self._mutex:
            src = self._latest_iter() if latest else iter(self._state.demos)
            return [
                d for d in src
                if (annotator is None or d.annotator == annotator)
                and (round is None or d.round == round)
                and (frame_id is None or d.frame_id == frame_id)
                and (roi_id is None or d.roi_id == roi_id)
                and (include_deleted or d.status != Status.DELETED)
            ]

    def history(self, frame_id: str, roi_id: str, annotator: str, round: int) -> list[Demonstration]:
        """Every version of one label, oldest first ([] if never labelled)."""
        with self._mutex:
            s = self._state
            return [s.demos[i] for i in s.by_key.get((frame_id, roi_id, annotator, int(round)), [])]

    def latest(self, frame_id: str, roi_id: str, annotator: str, round: int) -> Demonstration | None:
        """The latest version of one label (None if never labelled; may have status deleted)."""
        with self._mutex:
            return self._state.latest((frame_id, roi_id, annotator, int(round)))

    def annotators(self) -> list[str]:
        with self._mutex:
            return sorted({k[2] for k in self._state.by_key})

    def rounds(self, annotator: str | None = None) -> list[int]:
        with self._mutex:
            return sorted({k[3] for k in self._state.by_key if annotator is None or k[2] == annotator})

    # ------------------------------------------------------------------ predictions

    def add_predictions(self, model_id: str, rows: Iterable[PredictionIn]) -> list[Prediction]:
        """Store a model's predictions, all or nothing, durable on return. A later prediction of
        the same model for the same (frame, roi) replaces the earlier one."""
        check_id(model_id, "model_id")
        recs = []
        now = time.time()
        for i, r in enumerate(rows):
            if not isinstance(r, PredictionIn):
                raise StoreError(f"predictions row {i}: expected PredictionIn, got {type(r).__name__}")
            try:
                plane = check_plane(r.p0, r.nz)
                ms = math.nan if r.inference_ms is None else float(r.inference_ms)
                if not (math.isnan(ms) or (math.isfinite(ms) and ms >= 0)):
                    raise StoreError(f"inference_ms must be >= 0, got {r.inference_ms!r}")
                cc = None if r.crop_center is None else check_vec3(r.crop_center, "crop_center").tolist()
            except (StoreError, TypeError, ValueError) as exc:
                raise StoreError(f"predictions row {i} ({r.frame_id!r}, {r.roi_id!r}): {exc}") from exc
            recs.append({
                "k": "pred", "model_id": model_id, "frame_id": r.frame_id, "roi_id": r.roi_id,
                "p0": plane.p0.tolist(), "nz": plane.nz.tolist(), "inference_ms": None if math.isnan(ms) else ms,
                "crop_center": cc, "created_at": now,
            })
        with self._write():
            for i, rec in enumerate(recs):
                try:
                    self._roi(rec["frame_id"], rec["roi_id"])
                except StoreError as exc:
                    raise StoreError(f"predictions row {i}: {exc}") from exc
            self._emit_many(recs)
            preds = self._state.preds.get(model_id, {})
            return [preds[(r["frame_id"], r["roi_id"])] for r in recs]

    def predictions(self, model_id: str) -> list[Prediction]:
        """The model's predictions ([] for a model with none)."""
        with self._mutex:
            return list(self._state.preds.get(model_id, {}).values())

    def model_ids(self) -> list[str]:
        with self._mutex:
            return list(self._state.preds)

    # ------------------------------------------------------------------ summary

    def summary(self) -> dict:
        """Counts for ``annotator info``: frames, rois, annotators and rounds, labelled/unlabelled
        ROIs per (annotator, round), statuses, models, journal state."""
        with self._mutex:
            s = self._state
            latest = [d for d in self._latest_iter()]
            n_rois = len(s.rois)
            per: dict[str, dict] = {}
            for d in latest:
                e = per.setdefault(f"{d.annotator} round {d.round}", {"annotator": d.annotator, "round": d.round,
                                                                     "labelled": 0, **dict.fromkeys(STATUSES, 0)})
                e[d.status] += 1
                if d.status != Status.DELETED:
                    e["labelled"] += 1
            for e in per.values():
                e["unlabelled"] = n_rois - e["labelled"]
            splits: dict[str, int] = {}
            for info in s.infos.values():
                splits[info.split] = splits.get(info.split, 0) + 1
            return {
                "path": str(self.path),
                "schema_version": SCHEMA_VERSION,
                "frames": len(s.frames),
                "frames_with_cloud": sum(1 for r in s.frames.values() if r["has_cloud"]),
                "splits": splits,
                "rois": n_rois,
                "rois_without_label": len(set(s.rois) - {(d.frame_id, d.roi_id) for d in latest if d.status != Status.DELETED}),
                "references": len(s.refs),
                "demonstration_versions": len(s.demos),
                "labels": per,
                "models": {m: len(v) for m, v in s.preds.items()},
                "journal_records": self._journal_records,
            }
