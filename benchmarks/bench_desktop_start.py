"""Two desktop figures of issue 23, measured with the labeling session itself (no browser):

- clicks: rays from a camera ``--behind`` metres (default 8) behind the sensor of the real
  640x480 Kinect frame ``kinect_frames/office1.pcd``, each through one of ``--clicks`` random
  cloud points: how many are taken (P0 placed), how far P0 lies from the ray (must be within 3
  point spacings), and the click's time (server-side, ``LabelingSession.click``);
- start pose: leave one out over every real ear (``real_ears``): with all the other ears
  labeled by the expert, the angle between the tool's starting nz and the expert's, and the
  distance of the starting P0 from the expert's (median, p90, max).

    .venv/bin/python benchmarks/bench_desktop_start.py [--clicks 1000] [--behind 8] [--json]

Exits 1 if a click is refused or the median start angle exceeds 25 deg.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from _common import with_machine  # benchmarks/ is the script's folder, first on sys.path

ROOT = Path(__file__).resolve().parent.parent
START_TARGET_DEG = 25.0


def shared_data() -> Path:
    return Path(os.environ.get("ANNOTATOR_SHARED_DATA", ROOT.parent / "shared" / "data")).resolve()


def clicks(tmp: Path, n: int, behind: float) -> dict:
    from annotator.labeling.session import LabelingSession
    from annotator.labeling.workspace import LabelingWorkspace
    from annotator.clouds import read_path
    from annotator.store import LabelStore

    frame = read_path(shared_data() / "kinect_frames" / "office1.pcd")[0].frame
    path = tmp / "office.h5"
    with LabelStore(path) as s:
        fid = s.add_frame(frame)
        s.add_roi(fid, "roi0", center=(0.0, 0.0, 2.0))
    w = LabelingWorkspace(path, prefetch=False)
    try:
        sess = LabelingSession(w, "bench")
        sess.open(0)
        pts = sess.frame.points.astype(np.float64)
        tol = sess.frame.spacing * 3.0
        origin = np.array([0.0, 0.0, -behind])
        taken, off, ms = 0, [], []
        for i in np.random.default_rng(0).choice(len(pts), size=min(n, len(pts)), replace=False):
            t = time.perf_counter()
            st = sess.click(origin, pts[i] - origin)
            ms.append((time.perf_counter() - t) * 1000)
            if st.tool_placed:
                taken += 1
                u = (pts[i] - origin) / np.linalg.norm(pts[i] - origin)
                rel = st.tool_p0 - origin
                off.append(float(np.linalg.norm(rel - (rel @ u) * u)))
            sess.undo()  # the next click starts from an unplaced tool again
        ranges = np.linalg.norm(pts - origin, axis=1)
        return {"frame": "office1.pcd", "shape": list(frame.shape), "behind_m": behind, "clicks": len(ms), "taken": taken,
                "range_m": [round(float(ranges.min()), 2), round(float(ranges.max()), 2)],
                "tolerance_mm": round(tol * 1000, 1), "max_off_ray_mm": round(max(off) * 1000, 2) if off else None,
                "click_ms_median": round(float(np.median(ms)), 2), "click_ms_p90": round(float(np.percentile(ms, 90)), 2)}
    finally:
        w.close()


def start_pose(tmp: Path) -> dict:
    from annotator.labeling.session import LabelingSession
    from annotator.labeling.workspace import LabelingWorkspace
    from annotator.store.cloud_import import import_clouds
    from annotator.store.status import Status

    plys = sorted((shared_data() / "real_ears").glob("ear_*.ply"))
    path = tmp / "ears.h5"
    with contextlib.redirect_stdout(sys.stderr):
        import_clouds(plys, path, annotator="expert")
    w = LabelingWorkspace(path, prefetch=False)
    try:
        s = LabelingSession(w, "alice")
        deg, mm = [], []
        for i, fid in enumerate(w.order):
            (d,) = [x for x in w.store.demonstrations(frame_id=fid) if x.status == Status.OK]
            w.write(fid, d.roi_id, None, None, Status.DELETED, "", "bench", "expert")  # this ear unlabeled
            st = s.open(i)
            deg.append(float(np.degrees(np.arccos(np.clip(st.tool_nz @ np.asarray(d.nz), -1.0, 1.0)))))
            mm.append(float(np.linalg.norm(st.tool_p0 - np.asarray(d.p0))) * 1000)
            w.write(fid, d.roi_id, d.p0, d.nz, Status.OK, "", "bench", "expert")  # and labeled again
        return {"ears": len(deg), "deg_median": round(float(np.median(deg)), 1), "deg_p90": round(float(np.percentile(deg, 90)), 1),
                "deg_max": round(max(deg), 1), "mm_median": round(float(np.median(mm)), 1), "mm_max": round(max(mm), 1)}
    finally:
        w.close()


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--clicks", type=int, default=1000)
    ap.add_argument("--behind", type=float, default=8.0, help="metres the camera stands behind the sensor")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        res = {"clicks": clicks(Path(tmp), args.clicks, args.behind), "start": start_pose(Path(tmp))}
    c, s = res["clicks"], res["start"]
    if args.json:
        print(json.dumps(res, indent=2))
    else:
        print(f"clicks from {c['behind_m']:g} m behind the sensor of {c['frame']} ({c['shape'][1]}x{c['shape'][0]}, points "
              f"{c['range_m'][0]}-{c['range_m'][1]} m away): {c['taken']} of {c['clicks']} taken, P0 at most "
              f"{c['max_off_ray_mm']} mm off the ray (tolerance {c['tolerance_mm']} mm); click median {c['click_ms_median']} ms, "
              f"p90 {c['click_ms_p90']} ms")
        print(f"start pose on {s['ears']} real ears, the others labeled: nz median {s['deg_median']} deg, p90 {s['deg_p90']}, "
              f"max {s['deg_max']} from the expert's; P0 median {s['mm_median']} mm, max {s['mm_max']} mm")
    return 0 if c["taken"] == c["clicks"] and s["deg_median"] <= START_TARGET_DEG else 1


if __name__ == "__main__":
    sys.exit(with_machine(main))
