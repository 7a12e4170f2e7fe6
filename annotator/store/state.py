"""The in-memory state of a store: what a checkpoint holds plus the journal replayed onto it.

Records are plain dicts as they appear in the journal (``"k"`` = kind); :meth:`StoreState.apply`
is the one place that gives each kind its meaning, used by replay and by live writes alike.
"""

from __future__ import annotations

from annotator.store.records import (
    Demonstration,
    FrameInfo,
    Prediction,
    Reference,
    Roi,
    demo_from_dict,
    info_from_dict,
    pred_from_dict,
    ref_from_dict,
    roi_from_dict,
)

__all__ = ["StoreState"]


class StoreState:
    def __init__(self) -> None:
        self.frames: dict[str, dict] = {}  # frame_id -> frame record (journal form), insertion order
        self.infos: dict[str, FrameInfo] = {}
        self.rois: dict[tuple[str, str], Roi] = {}
        self.rois_of: dict[str, dict[str, Roi]] = {}  # frame_id -> roi_id -> Roi (the same ROIs, by frame)
        self.refs: dict[tuple[str, str], Reference] = {}
        self.demos: list[Demonstration] = []  # every version, in append order
        self.demo_uids: set[str] = set()
        self.by_key: dict[tuple[str, str, str, int], list[int]] = {}  # key -> indices into demos
        self.preds: dict[str, dict[tuple[str, str], Prediction]] = {}  # model -> (frame, roi) -> latest

    def apply(self, rec: dict) -> None:
        kind = rec.get("k")
        if kind == "batch":
            for r in rec["records"]:
                self.apply(r)
        elif kind == "demo":
            self.add_demo(demo_from_dict(rec))
        elif kind == "frame":
            fid = rec["frame_id"]
            self.frames[fid] = rec
            self.infos[fid] = info_from_dict(rec)
        elif kind == "roi":
            roi = roi_from_dict(rec)
            self.rois[(roi.frame_id, roi.roi_id)] = roi
            self.rois_of.setdefault(roi.frame_id, {})[roi.roi_id] = roi
        elif kind == "roi_del":
            self.rois.pop((rec["frame_id"], rec["roi_id"]), None)
            self.rois_of.get(rec["frame_id"], {}).pop(rec["roi_id"], None)
        elif kind == "ref":
            ref = ref_from_dict(rec)
            self.refs[(ref.frame_id, ref.roi_id)] = ref
        elif kind == "pred":
            self.add_pred(pred_from_dict(rec))
        else:
            raise ValueError(f"unknown record kind {kind!r}")

    def add_demo(self, d: Demonstration) -> None:
        if d.uid in self.demo_uids:  # replay after a checkpoint that already holds it
            return
        self.demo_uids.add(d.uid)
        self.by_key.setdefault(d.key, []).append(len(self.demos))
        self.demos.append(d)

    def add_pred(self, p: Prediction) -> None:
        self.preds.setdefault(p.model_id, {})[(p.frame_id, p.roi_id)] = p

    def latest(self, key: tuple[str, str, str, int]) -> Demonstration | None:
        idx = self.by_key.get(key)
        return self.demos[idx[-1]] if idx else None
