"""5-fold cross-validation on the 70 real ears, all through the CLI, with the default recipe.

    python benchmarks/cv_real_ears.py [--work runs/cv_real_ears] [--folds 5] [--seeds 0 1] [--jobs 2]
                                      [--split-seed 0] [--points N] [--radius M] [--json] [-- EXTRA TRAIN ARGS]

Steps (each an ``annotator`` command, run with ``nice``):
  annotator import ../shared/data/real_ears --store WORK/real_ears.h5 --annotator expert
  annotator export WORK/real_ears.h5 --out WORK/foldK.h5 --folds 5 --fold K --seed A   (K = 0..4)
  annotator train WORK/foldK.h5 --out WORK/seedS/foldK --seed S                   (timed; --jobs at a time)
  annotator evaluate WORK/seedS/foldK WORK/foldK.h5 --json --split test --per-sample WORK/seedS/foldK/test.csv
Prints one row per fold and seed, each seed's pooled test error over all 70 ears (n-weighted
means; the pooled std from the folds' means and stds), the spread over folds and seeds, what
the position error consists of (along nz: the distance of the predicted P0 from the labelled
plane; in the plane), the hardest ears, and the mean-plane baseline. Exits 1 when a seed's
pooled error misses 0.0065 m / 4.5 degrees or a fold's training took more than 10 minutes.
``--split-seed A`` is the fold assignment (export's ``--seed``: which ears go to which fold, and
the points sampled per crop); repeated CV runs several assignments, each in its own ``--work``.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import os
import sys
import time
from concurrent.futures import ThreadPoolExecutor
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


TARGET = {"position_mae_m": 0.0065, "angle_mae_deg": 4.5, "train_seconds": 600}


def read_samples(path: Path) -> list[dict]:
    with open(path, newline="") as fh:
        return [{k: (v if k in ("frame_id", "roi", "split") else float(v)) for k, v in r.items()}
                for r in csv.DictReader(fh)]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--work", type=Path, default=REPO / "runs" / "cv_real_ears")
    ap.add_argument("--data", type=Path, default=Path(os.environ.get("ANNOTATOR_SHARED_DATA", REPO.parent / "shared" / "data")) / "real_ears")
    ap.add_argument("--folds", type=int, default=5)
    ap.add_argument("--only", type=int, nargs="*", default=None, help="run only these folds")
    ap.add_argument("--seeds", type=int, nargs="+", default=[0, 1], help="training seeds (default 0 1)")
    ap.add_argument("--jobs", type=int, default=2, help="trainings at a time (each one thread)")
    ap.add_argument("--split-seed", type=int, default=0, help="the fold assignment (export --seed); one --work each")
    ap.add_argument("--points", type=int, default=None, help="export --points: points per crop (default: the crop spec's)")
    ap.add_argument("--radius", type=float, default=None, help="export --radius: crop radius in m (default: the crop spec's)")
    ap.add_argument("--worst", type=int, default=8, help="list this many hardest ears")
    ap.add_argument("--json", action="store_true")
    ap.add_argument("train_args", nargs="*",
                    help="extra `annotator train` arguments (after --); {fold} in one is the fold's number")
    a = ap.parse_args()
    a.work.mkdir(parents=True, exist_ok=True)
    store = a.work / "real_ears.h5"
    if not store.exists():
        run(["import", str(a.data), "--store", str(store), "--annotator", "expert"])
    folds = [k for k in range(a.folds) if a.only is None or k in a.only]
    trainsets = {}
    for k in folds:
        trainsets[k] = a.work / f"fold{k}.h5"
        run(["export", str(store), "--out", str(trainsets[k]), "--folds", str(a.folds), "--fold", str(k),
             "--seed", str(a.split_seed), *(["--points", str(a.points)] if a.points else []),
             *(["--radius", str(a.radius)] if a.radius else [])])

    def job(seed_fold: tuple[int, int]) -> dict:
        seed, k = seed_fold
        out = a.work / f"seed{seed}" / f"fold{k}"
        t0 = time.perf_counter()
        run(["train", str(trainsets[k]), "--out", str(out), "--overwrite", "--seed", str(seed),
             *(x.replace("{fold}", str(k)) for x in a.train_args)])
        secs = time.perf_counter() - t0
        per = out / "test.csv"
        res = json.loads(run(["evaluate", str(out), str(trainsets[k]), "--json", "--split", "test",
                              "--per-sample", str(per)], capture=True))["test"]
        print(f"seed {seed} fold {k}: {res['n']} test ears, {res['position_mae_m']:.4f} ({res['position_std_m']:.4f}) m, "
              f"{res['angle_mae_deg']:.2f} ({res['angle_std_deg']:.2f})°, training {secs / 60:.1f} min", file=sys.stderr)
        return {"seed": seed, "fold": k, "train_seconds": secs, **res, "samples": read_samples(per)}

    with ThreadPoolExecutor(max(1, a.jobs)) as pool:
        rows = list(pool.map(job, [(s, k) for s in a.seeds for k in folds]))
    seeds = []
    for s in a.seeds:
        mine = [r for r in rows if r["seed"] == s]
        samples = [x for r in mine for x in r["samples"]]
        seeds.append({"seed": s, **pooled(mine),
                      "along_nz_mae_m": float(np.mean([x["along_nz_m"] for x in samples])),
                      "in_plane_mae_m": float(np.mean([x["in_plane_m"] for x in samples])),
                      "fold_std_position_m": float(np.std([r["position_mae_m"] for r in mine])),
                      "fold_std_angle_deg": float(np.std([r["angle_mae_deg"] for r in mine]))})
    over = {f"{key}_mae_{u}": float(np.mean([p[f"{key}_mae_{u}"] for p in seeds])) for key, u in (("position", "m"), ("angle", "deg"))}
    over.update({f"seed_spread_{key}": float(np.ptp([p[f"{key}_mae_{u}"] for p in seeds]))
                 for key, u in (("position", "m"), ("angle", "deg"))})
    # the hardest ears: mean over seeds of each ear's errors
    ears: dict[tuple, list] = {}
    for r in rows:
        for x in r["samples"]:
            ears.setdefault((r["fold"], x["frame_id"], x["roi"]), []).append(x)
    worst = sorted(({"fold": k, "frame_id": f, "roi": roi, "position_m": float(np.mean([x["position_m"] for x in xs])),
                     "angle_deg": float(np.mean([x["angle_deg"] for x in xs]))} for (k, f, roi), xs in ears.items()),
                   key=lambda e: -e["angle_deg"])[: a.worst]
    base = mean_baseline(list(trainsets.values()))
    ok = all(p["position_mae_m"] <= TARGET["position_mae_m"] and p["angle_mae_deg"] <= TARGET["angle_mae_deg"] for p in seeds) \
        and all(r["train_seconds"] <= TARGET["train_seconds"] for r in rows)
    for r in rows:
        del r["samples"]
    result = {"folds": rows, "seeds": seeds, "over_seeds": over, "hardest_ears": worst, "mean_plane_baseline": base,
              "train_args": a.train_args, "split_seed": a.split_seed, "target": TARGET, "pass": ok}
    if a.json:
        print(json.dumps(result, indent=2))
        return 0 if ok else 1
    print(f"{'seed':>4} {'fold':>5} {'n':>4} {'position m':>18} {'angle deg':>16} {'train min':>10}")
    for r in rows:
        print(f"{r['seed']:>4} {r['fold']:>5} {r['n']:>4} {r['position_mae_m']:>9.4f} ({r['position_std_m']:.4f})"
              f" {r['angle_mae_deg']:>7.2f} ({r['angle_std_deg']:.2f}) {r['train_seconds'] / 60:>10.1f}")
    for p in seeds:
        print(f"{p['seed']:>4} {'all':>5} {p['n']:>4} {p['position_mae_m']:>9.4f} ({p['position_std_m']:.4f})"
              f" {p['angle_mae_deg']:>7.2f} ({p['angle_std_deg']:.2f})   over folds: std {p['fold_std_position_m']:.4f} m,"
              f" {p['fold_std_angle_deg']:.2f}°; along nz {p['along_nz_mae_m']:.4f} m, in the plane {p['in_plane_mae_m']:.4f} m")
    print(f"{'':>4} {'mean':>5} {'':>4} {over['position_mae_m']:>9.4f} {'':>8} {over['angle_mae_deg']:>7.2f}"
          f"   over {len(seeds)} seeds (spread {over['seed_spread_position']:.4f} m, {over['seed_spread_angle']:.2f}°)")
    print(f"{'':>4} {'plane':>5} {base['n']:>4} {base['position_mae_m']:>9.4f} ({base['position_std_m']:.4f})"
          f" {base['angle_mae_deg']:>7.2f} ({base['angle_std_deg']:.2f})   (predicting the mean train plane)")
    print("hardest ears (mean over seeds): " + ", ".join(f"{e['frame_id']} {e['angle_deg']:.1f}° {e['position_m'] * 1000:.1f} mm" for e in worst))
    print("PASS" if ok else f"FAIL: target {TARGET['position_mae_m']} m / {TARGET['angle_mae_deg']} deg for every seed, "
          f"{TARGET['train_seconds'] // 60} min per fold")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
