"""Drive a labeling session from Python, as the browser does: open a frame, click the cloud, drag
the tool, save, undo.

    python examples/04_label_from_python.py [OUT_DIR]

Works on a copy of the bundled synthetic sample (datasets/sample, never changed) in OUT_DIR
(default: a temporary folder, removed at the end). The rules are the ones the desktop app and the
VR page use (``annotator.labeling``: no viser, no browser): a label is written only for a plane
the labeler placed or moved, undoing a save appends the previous version to the store's history,
and closing the session autosaves what is still unsaved.
"""

from __future__ import annotations

import shutil
import sys
import tempfile
from pathlib import Path

import numpy as np

from annotator.labeling import LabelingSession, LabelingWorkspace, SessionState
from annotator.labeling.session import CLICK_SPACINGS
from annotator.store import LabelStore, Status

REPO = Path(__file__).resolve().parent.parent


def said(st: SessionState) -> str:
    """What the call said: each message's kind and parameters (a front end words them)."""
    def fmt(v: object) -> str:
        return f"{v:.3g}" if isinstance(v, float) else str(v)

    return "; ".join(f"{m.kind.value} (" + ", ".join(f"{k}={fmt(v)}" for k, v in m.params.items()) + ")"
                     for m in st.messages) or "nothing"


def main(out: Path) -> None:
    out.mkdir(parents=True, exist_ok=True)
    work = out / "sample"
    shutil.copytree(REPO / "datasets" / "sample", work, dirs_exist_ok=True)
    store = work / "sample.h5"

    ws = LabelingWorkspace(store, round=1, prefetch=False)  # the store side, one per process
    s = LabelingSession(ws, "alice", source="script")       # one labeler (one per browser / headset)
    try:
        # 1. open the first frame alice has not labelled: the tool waits at a starting pose
        st = s.open(s.first_index())
        roi = st.roi(st.selected)
        print(f"opened frame {st.index + 1} of {st.n_frames} ({st.frame_id}): {len(st.frame.points)} points, "
              f"ROIs {[r.roi_id for r in st.rois]}, selected {st.selected} at {np.round(roi.center, 3).tolist()} m; "
              f"tool placed: {st.tool_placed}")
        assert not st.tool_placed and not st.dirty

        # 2. a click: a ray from the sensor through the cloud point nearest the ROI centre
        pts = st.frame.points.astype(np.float64)
        target = pts[np.argmin(np.linalg.norm(pts - roi.center, axis=1))]
        origin = np.zeros(3)
        st = s.click(origin, target - origin)
        print(f"click through {np.round(target, 4).tolist()}: P0 now {np.round(st.tool_p0, 4).tolist()} m "
              f"(placed {st.tool_placed}, unsaved {st.dirty}); said: {said(st)}")
        assert st.tool_placed and st.dirty
        ray = (target - origin) / np.linalg.norm(target - origin)
        off_ray = np.linalg.norm(np.cross(st.tool_p0 - origin, ray))  # m from the ray: within the click tolerance
        assert off_ray <= CLICK_SPACINGS * st.frame.spacing, off_ray
        clicked = st.tool_p0.copy()
        # a ray that passes the cloud by (aimed half a metre right of it) moves nothing, and says
        # how far it missed
        lo, hi = st.frame.bounds
        st = s.click(origin, np.array([hi[0] + 0.5, target[1], target[2]]) - origin)
        print(f"a click beside the cloud: P0 unchanged {np.allclose(st.tool_p0, clicked)}; said: {said(st)}")
        assert np.allclose(st.tool_p0, clicked)

        # 3. a drag: two moves and the release are one undo step
        tilt = st.tool_nz + np.array([0.2, 0.0, 0.0])
        s.move_tool(clicked + [0.002, 0.0, 0.0], tilt)
        st = s.move_tool(clicked + [0.004, 0.0, 0.0], tilt, end=True)
        moved_p0, moved_nz = st.tool_p0.copy(), st.tool_nz.copy()
        print(f"drag: P0 {np.round(moved_p0, 4).tolist()} m, nz {np.round(moved_nz, 3).tolist()} (unit)")
        assert np.isclose(np.linalg.norm(moved_nz), 1.0)

        # 4. save: one demonstration appended to the store, durable on return
        st = s.save()
        d = ws.label(st.frame_id, st.selected, "alice")
        print(f"save: {said(st)}; the store holds {d.status} by {d.annotator} (provenance {d.provenance!r})")
        assert d.status == Status.OK and np.allclose(d.p0, moved_p0) and not st.dirty

        # 5. undo the save: the previous version (none: a "deleted" one) is appended again; the
        #    plane is unsaved again, so a second undo would take back the drag itself
        st = s.undo()
        d = ws.label(st.frame_id, st.selected, "alice")
        print(f"undo: {said(st)}; the store's latest is now {d.status}; the plane is unsaved: {st.dirty}")
        assert d.status == Status.DELETED and st.dirty and np.allclose(st.tool_p0, moved_p0)
        fid, rid = st.frame_id, st.selected
    finally:
        s.close()  # like a closed browser: autosaves what is still unsaved
        ws.close()

    with LabelStore(store, readonly=True) as check:
        versions = check.history(fid, rid, "alice", 1)
    print(f"alice's versions of {fid}/{rid}: " + ", ".join(f"{v.status} ({v.provenance})" for v in versions))
    assert [v.status for v in versions] == [Status.OK, Status.DELETED, Status.OK]  # save, undo, autosave on close
    assert np.allclose(versions[-1].p0, moved_p0)


if __name__ == "__main__":
    if len(sys.argv) > 1:
        main(Path(sys.argv[1]))
    else:
        with tempfile.TemporaryDirectory() as tmp:
            main(Path(tmp))
