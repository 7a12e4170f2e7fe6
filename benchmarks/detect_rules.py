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

**3D checks** (``median``): for the true ears found with a score of at least 0.3 and for the real
frames' peaks of at least 0.1, how much of a sphere of 5 / 10 / 15 cm about the centre holds
points (the pixels of its image disc whose point lies in the sphere, over the disc's area) and how
far behind the centre the scene goes (the 95th depth percentile of the 15 cm disc's points
minus the centre's depth): candidate rules to reject a peak that is no ear (percentiles 0, 1, 5
and 50 over the ears; each real peak's own values).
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


SPHERES_M = (0.05, 0.10, 0.15)


def _support(grid: np.ndarray, d, fx: float, sub: int) -> list[float]:
    """[sphere fill at each of SPHERES_M, depth behind the centre (m)] of detection ``d``
    (frame pixels) on the ``sub``-sampled ``grid``, the frame's focal length ``fx`` pixels."""
    h, w = grid.shape[:2]
    u, v = d.u / sub, d.v / sub
    out, behind = [], float("nan")
    for r in SPHERES_M:
        rp = r * fx / sub / d.center[2]
        i0, i1 = int(max(0, np.floor(v - rp))), int(min(h, np.ceil(v + rp) + 1))
        j0, j1 = int(max(0, np.floor(u - rp))), int(min(w, np.ceil(u + rp) + 1))
        vv, uu = np.mgrid[i0:i1, j0:j1]
        p = grid[i0:i1, j0:j1][(vv - v) ** 2 + (uu - u) ** 2 <= rp * rp]
        out.append(float(np.sum(np.sum((p - d.center) ** 2, axis=1) <= r * r) / (np.pi * rp * rp)))
        z = p[np.isfinite(p[:, 2]), 2]
        behind = float(np.percentile(z, 95) - d.center[2]) if len(z) else float("nan")
    return out + [behind]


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
    from annotator.model.detector import Detector, pinhole
    from annotator.store import LabelStore

    det = Detector(a.run)
    names = list(RULES) + list(VARIANTS) + ["oracle-depth"]
    counts = {n: {} for n in names}  # rule -> store -> [ears, matched, false]
    checks = []  # _support of the true ears found with a score >= 0.3
    for path in a.stores:
        with LabelStore(path, readonly=True) as store:
            targets, _ = select_frames(store, "references")
            for t in targets:
                frame = store.load_frame(t.frame_id)
                grid, outs = _outputs(det, frame)
                fx = pinhole(frame)[0]
                low = det.threshold
                det.threshold = 0.3
                found = det.decode(outs["plain"], grid)
                det.threshold = low
                pairs, _ = match(found, t.ears, t.ignore)
                checks += [_support(grid, found[i], fx, det.config.sub) for i, _, _ in pairs]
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
    labels = [f"fill_{r * 100:g}cm" for r in SPHERES_M] + ["behind_m"]
    pct = np.nanpercentile(np.array(checks), [0, 1, 5, 50], axis=0)
    report["checks_ears"] = {"n": len(checks), **{k: dict(zip(("p0", "p1", "p5", "p50"), pct[:, c].round(3).tolist()))
                                                  for c, k in enumerate(labels)}}
    if a.kinect is not None:
        low = Detector(a.run, threshold=0.05)
        report["checks_real"] = []
        for fid, frame in _kinect_frames(a.kinect).items():
            grid, outs = _outputs(low, frame)
            for name, dets in _decodings(low, grid, outs).items():
                report["rules"][name].setdefault("real_best_score", {})[fid] = max((d.score for d in dets), default=0.0)
            fx = pinhole(frame)[0]
            report["checks_real"] += [{"frame": fid, "score": round(d.score, 3), "center": np.round(d.center, 3).tolist(),
                                       **dict(zip(labels, np.round(_support(grid, d, fx, low.config.sub), 3).tolist()))}
                                      for d in low.decode(outs["plain"], grid) if d.score >= 0.1]
    if a.json:
        print(json.dumps(report, indent=1))
        return 0
    print(f"{a.run} (threshold {det.threshold}) on {', '.join(p.name for p in a.stores)}:")
    for name, r in report["rules"].items():
        stores = " ".join(f"{k} {v['matched']}/{v['ears']} +{v['false']}" for k, v in r["per_store"].items())
        real = " ".join(f"{k} {v:.2f}" for k, v in r.get("real_best_score", {}).items())
        print(f"  {name:13s} recall {r['recall']:.3f} precision {r['precision']:.3f} ({r['matched']}/{r['ears']}, "
              f"{r['false']} false) | {stores}" + (f" | real best {real}" if real else ""))
    c = report["checks_ears"]
    print(f"3D checks, {c['n']} true ears found (score >= 0.3), percentiles 0 / 1 / 5 / 50:")
    for k in labels:
        print(f"  {k:10s} " + " / ".join(f"{c[k][q]:.2f}" for q in ("p0", "p1", "p5", "p50")))
    for r in report.get("checks_real", []):
        print(f"  real {r['frame']} peak {r['score']:.2f} at {r['center']}: " + " ".join(f"{k} {r[k]:.2f}" for k in labels))
    return 0


if __name__ == "__main__":
    sys.exit(main())
