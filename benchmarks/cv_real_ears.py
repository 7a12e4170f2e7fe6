"""5-fold cross-validation on the 70 real ears, all through the CLI, with the default recipe.

    python benchmarks/cv_real_ears.py [--work runs/cv_real_ears] [--folds 5] [--json] [-- EXTRA TRAIN ARGS]

Steps (each an ``annotator`` command, run with ``nice``):
  annotator import ../shared/data/real_ears --store WORK/real_ears.h5 --annotator expert
  annotator export WORK/real_ears.h5 --out WORK/foldK.h5 --folds 5 --fold K      (K = 0..4)
  annotator train WORK/foldK.h5 --out WORK/foldK                                  (timed)
  annotator evaluate WORK/foldK WORK/foldK.h5 --json --split test
Prints one row per fold, the pooled test error over all 70 ears (n-weighted means; the pooled
std from the folds' means and stds) and the mean-plane baseline; exits 1 when the pooled error
misses 0.015 m / 8 degrees or a fold's training took more than 20 minutes.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parent.parent
from _common import annotator_cli as run


def pooled(rows: list[dict]) -> dict:
    n = sum(r["n"] for r in rows)
    out = {"n": n}
    for key in ("position", "angle"):
        unit = "m" if key == "position" else "deg"
        mae = sum(r["n"] * r[f"{key}_mae_{unit}"] for r in rows) / n
        sq = sum(r["n"] * (r[f"{key}_std_{unit}"] ** 2 + r[f"{key}_mae_{unit}"] ** 2) for r in rows) / n
        out[f"{key}_mae_{unit}"] = mae
        out[f"{key}_std_{unit}"] = math.sqrt(max(sq - mae * mae, 0.0))
    return out


def mean_baseline(trainsets: list[Path]) -> dict:
    """Predict each fold's mean train plane for its test ears (the "no learning" floor)."""
    from annotator.geometry import compare_planes, summarize_errors
    from annotator.model.data import load_trainset

    pos, ang = [], []
    for p in trainsets:
        ts = load_trainset(p)
        tr, te = ts.indices("train"), ts.indices("test")
        # labels in the camera frame (the crop frames differ per ear)
        cam = ts.labels(np.arange(len(ts))).astype(np.float64)
        cam[:, :3] += ts.offset
        m = cam[tr].mean(0)
        m[3:] /= np.linalg.norm(m[3:])
        a, b = compare_planes(np.tile(m, (len(te), 1)), cam[te])
        pos.append(a)
        ang.append(b)
    return summarize_errors(np.concatenate(pos), np.concatenate(ang)).as_dict()


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--work", type=Path, default=REPO / "runs" / "cv_real_ears")
    ap.add_argument("--data", type=Path, default=Path(os.environ.get("ANNOTATOR_SHARED_DATA", REPO.parent / "shared" / "data")) / "real_ears")
    ap.add_argument("--folds", type=int, default=5)
    ap.add_argument("--only", type=int, nargs="*", default=None, help="run only these folds")
    ap.add_argument("--json", action="store_true")
    ap.add_argument("train_args", nargs="*", help="extra `annotator train` arguments (after --)")
    a = ap.parse_args()
    a.work.mkdir(parents=True, exist_ok=True)
    store = a.work / "real_ears.h5"
    if not store.exists():
        run(["import", str(a.data), "--store", str(store), "--annotator", "expert"])
    rows, trainsets = [], []
    for k in range(a.folds):
        if a.only is not None and k not in a.only:
            continue
        ts = a.work / f"fold{k}.h5"
        out = a.work / f"fold{k}"
        run(["export", str(store), "--out", str(ts), "--folds", str(a.folds), "--fold", str(k)])
        t0 = time.perf_counter()
        run(["train", str(ts), "--out", str(out), "--overwrite", *a.train_args])
        secs = time.perf_counter() - t0
        res = json.loads(run(["evaluate", str(out), str(ts), "--json", "--split", "test"], capture=True))["test"]
        rows.append({"fold": k, "train_seconds": secs, **res})
        trainsets.append(ts)
        print(f"fold {k}: {res['n']} test ears, {res['position_mae_m']:.4f} ({res['position_std_m']:.4f}) m, "
              f"{res['angle_mae_deg']:.2f} ({res['angle_std_deg']:.2f})°, training {secs / 60:.1f} min", file=sys.stderr)
    total = pooled(rows)
    base = mean_baseline(trainsets)
    ok = total["position_mae_m"] <= 0.015 and total["angle_mae_deg"] <= 8.0 and all(r["train_seconds"] <= 1200 for r in rows)
    result = {"folds": rows, "pooled": total, "mean_plane_baseline": base, "train_args": a.train_args,
              "target": {"position_mae_m": 0.015, "angle_mae_deg": 8.0, "train_seconds": 1200}, "pass": ok}
    if a.json:
        print(json.dumps(result, indent=2))
    else:
        print(f"{'fold':>5} {'n':>4} {'position m':>18} {'angle deg':>16} {'train min':>10}")
        for r in rows:
            print(f"{r['fold']:>5} {r['n']:>4} {r['position_mae_m']:>9.4f} ({r['position_std_m']:.4f})"
                  f" {r['angle_mae_deg']:>7.2f} ({r['angle_std_deg']:.2f}) {r['train_seconds'] / 60:>10.1f}")
        print(f"{'all':>5} {total['n']:>4} {total['position_mae_m']:>9.4f} ({total['position_std_m']:.4f})"
              f" {total['angle_mae_deg']:>7.2f} ({total['angle_std_deg']:.2f})")
        print(f"{'mean':>5} {base['n']:>4} {base['position_mae_m']:>9.4f} ({base['position_std_m']:.4f})"
              f" {base['angle_mae_deg']:>7.2f} ({base['angle_std_deg']:.2f})   (predicting the mean train plane)")
        print("PASS" if ok else "FAIL: target 0.015 m / 8 deg, 20 min per fold")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
