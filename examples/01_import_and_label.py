"""Import a few clouds into a new label store, add a label from a script, read it back.

    python examples/01_import_and_label.py [OUT_DIR]

Uses three real pig-ear crops from ../shared/data/real_ears (NAME.ply + NAME.json, the expert's
planes become round-1 demonstrations by "expert"; ANNOTATOR_SHARED_DATA overrides the data
folder), or, where that is absent, three frames of the bundled synthetic sample written out as
PLY files. Writes OUT_DIR/ears.h5 (default: a temporary folder, removed at the end).
"""

from __future__ import annotations

import os
import sys
import tempfile
from pathlib import Path

import numpy as np

from annotator.clouds import write_ply
from annotator.store import LabelStore, Status
from annotator.store import import_clouds, select_labels

REPO = Path(__file__).resolve().parent.parent


def clouds_to_import(work: Path, n: int = 3) -> tuple[list[Path], str | None, dict]:
    """(files to import, who made their planes, {frame id: an ear's centre (m)} for clouds
    without planes): real ears where present, else frames of the synthetic sample."""
    shared = Path(os.environ.get("ANNOTATOR_SHARED_DATA", REPO.parent / "shared" / "data"))
    ears = sorted((shared / "real_ears").glob("*.ply"))[:n]
    if ears:
        return ears, "expert", {}
    with LabelStore(REPO / "datasets" / "sample" / "sample.h5", readonly=True) as sample:
        fids = sample.frame_ids()[:n]
        files = [write_ply(work / f"{fid}.ply", sample.load_frame(fid)) for fid in fids]
        centers = {fid: sample.rois(fid)[0].center for fid in fids}
    return files, None, centers


def main(out: Path) -> None:
    out.mkdir(parents=True, exist_ok=True)
    files, who, centers = clouds_to_import(out)
    store = out / "ears.h5"

    # 1. import: all or nothing per file; the report says what went in and what was refused
    rep = import_clouds(files, store, annotator=who)
    print(rep)
    assert rep.ok, rep.refused

    with LabelStore(store) as s:
        # 2. a scripted label: P0 on the cloud point nearest the ROI centre, nz towards the camera
        fid = rep.frame_ids[0]
        if not s.rois(fid):  # plain clouds come without ROIs: add one on an ear
            s.add_roi(fid, "roi0", centers[fid])
        roi = s.rois(fid)[0]
        pts = s.load_frame(fid).points
        pts = pts[np.all(np.isfinite(pts), axis=1)]
        p0 = pts[np.argmin(np.linalg.norm(pts - roi.center, axis=1))]
        s.add_demonstration(fid, roi.roi_id, p0, (0.0, 0.0, -1.0), annotator="alice", round=1,
                            comment="scripted", provenance="examples/01")

        # 3. read it back: the latest version of alice's label, and the labels per source
        d = s.latest(fid, roi.roi_id, "alice", 1)
        print(f"{d.frame_id}/{d.roi_id} by {d.annotator} round {d.round}: P0 {np.round(d.p0, 4).tolist()} m, "
              f"nz {d.nz.tolist()}, status {d.status}")
        assert np.allclose(d.p0, p0) and d.status == Status.OK
        sel = select_labels(s, annotator="alice")
        print("alice's labels (samples per annotator, round, provenance kind):")
        print(sel.table())
        if who:
            print(f"{who}'s labels:")
            print(select_labels(s, annotator=who).table())


if __name__ == "__main__":
    if len(sys.argv) > 1:
        main(Path(sys.argv[1]))
    else:
        with tempfile.TemporaryDirectory() as tmp:
            main(Path(tmp))
