"""A detector run on validation data: its ears found in synthetic stores, its peaks on ear-free frames.

    python benchmarks/detect_val.py RUN [RUN ...] --stores S.h5 [S.h5 ...] [--empty E.h5 ...] [--json]

- ``--stores``: synthetic stores (their generated ears, ``--rois references``; partly visible
  ears neither count nor cost), counted as ``annotator evaluate-detector`` does, per store and
  over all: recall / precision within 3 cm at the detector's threshold 0.5 (``--threshold``);
- ``--empty``: stores whose every organized frame holds no ear (real frames of other scenes,
  docs/detector.md "Real frames without ears"): per frame the best peak's score, and the number
  of peaks scoring at least the threshold (the proposals ``serve --detect`` would show).

Used to choose a recipe on validation data only (never the issue's test animals or the frames of
``../shared/data/kinect_frames``).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO))


def _empty(run: str, path: str, threshold: float) -> dict:
    from annotator.model.detector import Detector
    from annotator.store import LabelStore

    det = Detector(run, threshold=0.05)
    best, n_prop = {}, 0
    with LabelStore(path, readonly=True) as store:
        for fid in store.frame_ids():
            info = store.frame_info(fid)
            if not info.has_cloud or info.shape is None:
                continue
            dets = det.detect(store.load_frame(fid), f"frame {fid}")
            best[fid] = max((d.score for d in dets), default=0.0)
            n_prop += sum(d.score >= threshold for d in dets)
    return {"store": path, "frames": len(best), "proposals": int(n_prop),
            "frames_with_proposals": int(sum(s >= threshold for s in best.values())), "best": best}


def main(argv: list[str] | None = None) -> int:
    from annotator.model.detect_eval import evaluate_detector
    from annotator.model.detector import DEFAULT_THRESHOLD

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--stores", nargs="*", default=[])
    ap.add_argument("--empty", nargs="*", default=[])
    ap.add_argument("--threshold", type=float, default=DEFAULT_THRESHOLD,
                    help="the heat-map score a peak needs (default %(default)s, the detector's)")
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args(argv)
    out = []
    for run in a.runs:
        per = [evaluate_detector(run, s, rois="references", threshold=a.threshold) for s in a.stores]
        ears, tp, fp = (sum(r[k] for r in per) for k in ("n_ears", "true_positives", "false_positives"))
        res = {"run": run, "stores": [{"store": s, **{k: r[k] for k in ("n_ears", "true_positives", "false_positives",
                                                                        "recall", "precision")}}
                                      for s, r in zip(a.stores, per)],
               "ears": ears, "found": tp, "false": fp, "recall": tp / ears if ears else float("nan"),
               "precision": tp / (tp + fp) if tp + fp else float("nan"), "threshold": a.threshold,
               "empty": [_empty(run, e, a.threshold) for e in a.empty]}
        out.append(res)
        if not a.json:
            sets = ", ".join(f"{Path(s['store']).stem} {s['recall']:.3f}/{s['precision']:.3f}" for s in res["stores"])
            print(f"{run}: {res['recall']:.3f} / {res['precision']:.3f} ({tp} of {ears} found, {fp} false) [{sets}]")
            for e in res["empty"]:
                top = sorted(e["best"].items(), key=lambda kv: -kv[1])[:4]
                print(f"  {Path(e['store']).stem}: {e['proposals']} proposals >= {a.threshold:g} on "
                      f"{e['frames_with_proposals']} of {e['frames']} frames; best peaks "
                      + ", ".join(f"{k} {v:.2f}" for k, v in top))
    if a.json:
        print(json.dumps(out, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
