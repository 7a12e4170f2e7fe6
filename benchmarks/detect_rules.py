"""How the detector's decoding rules fare: the 3D centre's reference, test-time variants, an oracle depth.

    python benchmarks/detect_rules.py STORE.h5 [STORE.h5 ...] [--run datasets/detector]
        [--kinect ../shared/data/kinect_frames] [--json]

For a detector run (by default the committed one) and synthetic stores (their generated ears,
``--rois references``; partly visible ears neither count nor cost, as in ``evaluate-detector``)
the network runs once per frame and per input variant, and each rule decodes the same outputs:

- **centre references** (the window's valid points around the peak's pixel -> a point, moved
  along its ray by the network's depth offset, which the committed run learnt against the
  median): ``median`` (the run's own, what ``detect`` does), ``front`` (the nearest depth
  cluster, :func:`annotator.model.detector.front_cluster`), ``p30`` (the window's 30th depth
  percentile), ``slab`` (the median of the points within 6 cm behind the window's 20th depth
  percentile: the front surface without the head behind it);
- **input variants** (with the median): ``flip`` (the heat-map averaged with that of the
  mirrored frame, mirrored back: CenterNet's flip test), ``no-colour`` (depth only);
- ``oracle-depth``: each detection's depth replaced by that of the labelled ear (or partly
  visible ear) nearest its viewing ray within 2.5 cm: what a perfect depth would give.

Prints recall / precision within 3 cm per store and over all, and with ``--kinect`` the best
peak score of each rule on the real frames there (office1.pcd, milk_cartoon_all_small_clorox.pcd,
tum_depth.png), whose target is no peak of at least the threshold.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parent.parent
LATERAL_M = 0.025


def _percentile(q: float):
    def ref(win):
        p = np.median(win, axis=0).astype(np.float64)
        return p * np.percentile(win[:, 2], q) / p[2]
    return ref


def _slab(win, depth_m: float = 0.06, q: float = 20.0):
    z = win[:, 2]
    return np.median(win[z <= np.percentile(z, q) + depth_m], axis=0)


RULES = {"median": None, "front": "front", "p30": _percentile(30.0), "slab": _slab}
VARIANTS = ("flip", "no-colour")


def _outputs(det, frame) -> tuple[np.ndarray, dict]:
    """(subsampled grid, {variant: network output}) of one frame."""
    from annotator.model.detector import organized_grid

    pts, cols = organized_grid(frame)
    s = det.config.sub
    grid, col = pts[::s, ::s], None if cols is None else cols[::s, ::s]
    plain = det.heatmap(grid, col)
    mirror = grid[:, ::-1].copy()
    mirror[..., 0] *= -1
    flipped = det.heatmap(mirror, None if col is None else col[:, ::-1].copy())
    flip = plain.copy()
    flip[0] = 0.5 * (plain[0] + flipped[0][:, ::-1])
    return grid, {"plain": plain, "flip": flip, "no-colour": det.heatmap(grid, None)}


def _oracle(dets, known: np.ndarray) -> list:
    from annotator.model.detector import Detection

    out = []
    for d in dets:
        ray = d.center / np.linalg.norm(d.center)
        if len(known):
            lateral = np.linalg.norm(np.cross(known, ray), axis=1)
            k = int(np.argmin(lateral))
            if lateral[k] < LATERAL_M:
                d = Detection(ray * float(known[k] @ ray), d.score, d.u, d.v)
        out.append(d)
    return out


def _decodings(det, grid, outs, known=None) -> dict:
    res = {name: det.decode(outs["plain"], grid, how) for name, how in RULES.items()}
    res.update({v: det.decode(outs[v], grid) for v in VARIANTS})
    if known is not None:
        res["oracle-depth"] = _oracle(res["median"], known)
    return res


def _kinect_frames(folder: Path) -> dict:
    from annotator.clouds import read_path
    from annotator.clouds.camera import TUM_RGBD

    return {"office1": read_path(folder / "office1.pcd")[0].frame,
            "milk_cartoon": read_path(folder / "milk_cartoon_all_small_clorox.pcd")[0].frame,
            "tum": read_path(folder / "tum_depth.png", intrinsics=TUM_RGBD)[0].frame}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("stores", nargs="+", type=Path)
    ap.add_argument("--run", type=Path, default=REPO / "datasets" / "detector")
    ap.add_argument("--kinect", type=Path, default=None)
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()

    from annotator.model.detect_eval import match
    from annotator.model.detect_train import select_frames
    from annotator.model.detector import Detector
    from annotator.store import LabelStore

    det = Detector(a.run)
    names = list(RULES) + list(VARIANTS) + ["oracle-depth"]
    counts = {n: {} for n in names}  # rule -> store -> [ears, matched, false]
    for path in a.stores:
        with LabelStore(path, readonly=True) as store:
            targets, _ = select_frames(store, "references")
            for t in targets:
                grid, outs = _outputs(det, store.load_frame(t.frame_id))
                known = np.concatenate([t.ears, t.ignore]) if len(t.ignore) else t.ears
                for name, dets in _decodings(det, grid, outs, known).items():
                    pairs, fp = match(dets, t.ears, t.ignore)
                    c = counts[name].setdefault(path.name, [0, 0, 0])
                    c[0] += len(t.ears)
                    c[1] += len(pairs)
                    c[2] += fp
    report = {"run": str(a.run), "threshold": det.threshold, "rules": {}}
    for name in names:
        total = np.sum(list(counts[name].values()), axis=0)
        report["rules"][name] = {"recall": total[1] / total[0], "precision": total[1] / max(1, total[1] + total[2]),
                                 "ears": int(total[0]), "matched": int(total[1]), "false": int(total[2]),
                                 "per_store": {k: {"ears": v[0], "matched": v[1], "false": v[2]} for k, v in counts[name].items()}}
    if a.kinect is not None:
        low = Detector(a.run, threshold=0.05)
        for fid, frame in _kinect_frames(a.kinect).items():
            grid, outs = _outputs(low, frame)
            for name, dets in _decodings(low, grid, outs).items():
                report["rules"][name].setdefault("real_best_score", {})[fid] = max((d.score for d in dets), default=0.0)
    if a.json:
        print(json.dumps(report, indent=1))
        return 0
    print(f"{a.run} (threshold {det.threshold}) on {', '.join(p.name for p in a.stores)}:")
    for name, r in report["rules"].items():
        stores = " ".join(f"{k} {v['matched']}/{v['ears']} +{v['false']}" for k, v in r["per_store"].items())
        real = " ".join(f"{k} {v:.2f}" for k, v in r.get("real_best_score", {}).items())
        print(f"  {name:13s} recall {r['recall']:.3f} precision {r['precision']:.3f} ({r['matched']}/{r['ears']}, "
              f"{r['false']} false) | {stores}" + (f" | real best {real}" if real else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main())
