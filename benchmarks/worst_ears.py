"""The hardest ears of the real-ear cross-validation, and a picture of them beside their demonstrations.

    python benchmarks/worst_ears.py [--work runs/cv_real_ears] [--n 4] [--out docs/img/worst_ears.png] [--json]

Reads what benchmarks/cv_real_ears.py left in WORK (the fold sets WORK/foldK.h5, the runs
WORK/seedS/foldK and their per-ear errors WORK/seedS/foldK/test.csv), ranks the ears by their
angle error averaged over the seeds, and for the ``--n`` worst draws the crop with the
demonstrated and the (first seed's) predicted plane (:func:`annotator.figures.plane_views_figure`).
For every ear it also lists what might explain the error: the points in the crop sphere, how far
the demonstrated normal is from the mean of its fold's training normals (an unusual cut), and
how far it is from the optical axis; it prints these for the worst ears against all ears.
"""

from __future__ import annotations

import argparse
import csv
import json
import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parent.parent


def in_sphere(ts, i: int) -> int:
    """Valid points within the crop radius of sample ``i``'s crop centre (its pool is relative to it)."""
    pool = ts.pool_points[ts.pool_start[i]: ts.pool_start[i] + ts.pool_count[i]]
    return int((np.linalg.norm(pool, axis=1) <= ts.radius_m).sum())


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--work", type=Path, default=REPO / "runs" / "cv_real_ears")
    ap.add_argument("--n", type=int, default=4)
    ap.add_argument("--out", type=Path, default=REPO / "docs" / "img" / "worst_ears.png")
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()

    from matplotlib.backends.backend_agg import FigureCanvasAgg

    from annotator.figures import plane_views_figure
    from annotator.geometry import angle_errors_deg
    from annotator.model.data import load_trainset
    from annotator.model.evaluate import predict_trainset
    from annotator.model.train import load_model

    seeds = sorted(p for p in a.work.glob("seed*") if p.is_dir())
    if not seeds:
        raise SystemExit(f"{a.work}: no seedS/ runs; run benchmarks/cv_real_ears.py first")
    ears: dict[tuple, dict] = {}
    for sd in seeds:
        for per in sorted(sd.glob("fold*/test.csv")):
            fold = int(per.parent.name[4:])
            for r in csv.DictReader(per.open()):
                e = ears.setdefault((fold, r["frame_id"], r["roi"]), {"angle": [], "position": [], "along": [], "in_plane": []})
                e["angle"].append(float(r["angle_deg"]))
                e["position"].append(float(r["position_m"]))
                e["along"].append(float(r["along_nz_m"]))
                e["in_plane"].append(float(r["in_plane_m"]))
    rows = []
    sets: dict[int, object] = {}
    for (fold, fid, roi), e in ears.items():
        ts = sets.setdefault(fold, load_trainset(a.work / f"fold{fold}.h5"))
        i = int(np.flatnonzero((ts.frame_id == fid) & (ts.roi == roi))[0])
        tr = ts.indices("train")
        mean_nz = ts.nz[tr].mean(0)
        rows.append({"fold": fold, "frame_id": fid, "roi": roi, "index": i,
                     "angle_deg": float(np.mean(e["angle"])), "position_m": float(np.mean(e["position"])),
                     "along_nz_m": float(np.mean(e["along"])), "in_plane_m": float(np.mean(e["in_plane"])),
                     "points_in_sphere": in_sphere(ts, i),
                     "resampled": bool(ts.resampled[i]),
                     "nz_from_fold_mean_deg": float(angle_errors_deg(ts.nz[i][None], mean_nz[None])[0]),
                     "nz_from_optical_axis_deg": float(np.degrees(np.arccos(min(1.0, abs(float(ts.nz[i][2]))))))})
    rows.sort(key=lambda r: -r["angle_deg"])
    worst = rows[: a.n]
    crops = []
    model_seed = seeds[0]
    for r in worst:
        ts = sets[r["fold"]]
        model, _ = load_model(model_seed / f"fold{r['fold']}")
        i = np.array([r["index"]])
        pred = predict_trainset(model, ts, i)[0]
        demo = ts.labels(i)[0]
        crops.append((f"{r['frame_id']} (fold {r['fold']}, {r['angle_deg']:.1f}°, {r['position_m'] * 1000:.1f} mm)",
                      ts.points[r["index"]], demo, pred))
    a.out.parent.mkdir(parents=True, exist_ok=True)
    FigureCanvasAgg(plane_views_figure(crops)).print_png(str(a.out))
    keys = ("angle_deg", "position_m", "along_nz_m", "in_plane_m", "points_in_sphere", "nz_from_fold_mean_deg",
            "nz_from_optical_axis_deg")
    summary = {"worst": {k: float(np.mean([r[k] for r in worst])) for k in keys},
               "all": {k: float(np.mean([r[k] for r in rows])) for k in keys}}
    for r in rows:
        del r["index"]
    if a.json:
        print(json.dumps({"ears": rows, "summary": summary, "figure": str(a.out)}, indent=2))
        return 0
    print(f"{'frame':<28} {'fold':>4} {'angle':>6} {'pos mm':>7} {'along':>6} {'in-pl':>6} {'pts':>5} {'from mean':>9} {'from axis':>9}")
    for r in worst:
        print(f"{r['frame_id']:<28} {r['fold']:>4} {r['angle_deg']:>6.2f} {r['position_m'] * 1000:>7.1f} "
              f"{r['along_nz_m'] * 1000:>6.1f} {r['in_plane_m'] * 1000:>6.1f} {r['points_in_sphere']:>5} "
              f"{r['nz_from_fold_mean_deg']:>8.1f}° {r['nz_from_optical_axis_deg']:>8.1f}°")
    for name, s in summary.items():
        print(f"mean of {name:<5} ({a.n if name == 'worst' else len(rows)} ears): angle {s['angle_deg']:.2f}°, "
              f"position {s['position_m'] * 1000:.1f} mm (along nz {s['along_nz_m'] * 1000:.1f}, in the plane "
              f"{s['in_plane_m'] * 1000:.1f}), {s['points_in_sphere']:.0f} points, normal {s['nz_from_fold_mean_deg']:.1f}° "
              f"from the fold's mean, {s['nz_from_optical_axis_deg']:.1f}° from the optical axis")
    print(f"figure: {a.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
