"""Synthetic paper-sized set (Table 1 sizes): training time per epoch, and learning through
human-level label noise.

    python benchmarks/study_synth_paper.py [--work runs/synth_paper] [--fraction 0.25] [--epochs 15]
                                           [--threads 2] [--json]

Steps (CLI, with nice):
  annotator synth --preset paper --annotator sim-expert --round 1 --out WORK/paper.h5
      (simulated demonstrations with the default human-level noise: two such annotators
       disagree by ~0.009 m / 5.4 degrees, the paper's inter-rater error)
  annotator export WORK/paper.h5 --out WORK/demo.h5 --annotator sim-expert --round 1   (noisy labels)
  annotator export WORK/paper.h5 --out WORK/ref.h5 --labels references                  (same crops, true planes)
  [with --fraction < 1: a subset of the train animals, annotator.model.study.subset_trainset]
  annotator train WORK/demo.h5 --out WORK/noise [--epochs E] [--threads T]  -> s per epoch (log.csv)
      (the default recipe, 150 epochs: 55 min with --threads 2 on an otherwise idle 2-core CPU)
  annotator evaluate WORK/noise WORK/ref.h5 --json --split test     -> model error against the references
The training noise is the error of the demonstrations against the references on the train
split. Exits 1 when the model's test error is not below that noise (position and angle).
"""

from __future__ import annotations

import argparse
import csv
import json
import sys
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parent.parent
from _common import annotator_cli as cli


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--work", type=Path, default=REPO / "runs" / "synth_paper")
    ap.add_argument("--fraction", type=float, default=1.0, help="fraction of the train animals for the noise run")
    ap.add_argument("--epochs", type=int, default=None, help="epochs of the noise run (default: the recipe's)")
    ap.add_argument("--threads", type=int, default=None, help="torch threads for training (default: train's)")
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()

    from annotator.geometry import compare_planes, summarize_errors
    from annotator.model.data import load_trainset
    from annotator.model.study import subset_trainset

    w = a.work
    w.mkdir(parents=True, exist_ok=True)
    store = w / "paper.h5"
    if not store.exists():
        cli(["synth", "--preset", "paper", "--annotator", "sim-expert", "--round", "1", "--out", str(store), "--no-progress"])
    demo, ref = w / "demo.h5", w / "ref.h5"
    if not demo.exists():
        cli(["export", str(store), "--out", str(demo), "--annotator", "sim-expert", "--round", "1"])
    if not ref.exists():
        cli(["export", str(store), "--out", str(ref), "--labels", "references"])
    d, r = load_trainset(demo), load_trainset(ref)
    sizes = {sp: int(len(d.indices(sp))) for sp in d.splits()}
    # the noise the model is trained on: demonstrations against references (same samples)
    key = {(f, roi): i for i, (f, roi) in enumerate(zip(r.frame_id, r.roi))}
    tr = d.indices("train")
    j = np.array([key[(d.frame_id[i], d.roi[i])] for i in tr])
    cam_d = np.concatenate([d.p0[tr] + d.offset[tr], d.nz[tr]], axis=1)
    cam_r = np.concatenate([r.p0[j] + r.offset[j], r.nz[j]], axis=1)
    noise = summarize_errors(*compare_planes(cam_d, cam_r)).as_dict()

    if a.fraction < 1.0:
        sub = w / f"demo_{a.fraction:g}.h5"
        n_sub = subset_trainset(demo, sub, a.fraction, seed=0)
    else:
        sub, n_sub = demo, sizes["train"]
    t0 = time.perf_counter()
    extra = (["--epochs", str(a.epochs)] if a.epochs else []) + (["--threads", str(a.threads)] if a.threads else [])
    cli(["train", str(sub), "--out", str(w / "noise"), *extra, "--overwrite"])
    noise_train_s = time.perf_counter() - t0
    with open(w / "noise" / "log.csv") as fh:
        secs = [float(row["seconds"]) for row in csv.DictReader(fh)]
    epoch_s = float(np.mean(secs))  # includes the validation pass over the val split
    res = json.loads(cli(["evaluate", str(w / "noise"), str(ref), "--json", "--split", "test"], capture=True))["test"]
    res_demo = json.loads(cli(["evaluate", str(w / "noise"), str(demo), "--json", "--split", "test"], capture=True))["test"]
    ok = res["position_mae_m"] < noise["position_mae_m"] and res["angle_mae_deg"] < noise["angle_mae_deg"]
    out = {"sizes": sizes, "seconds_per_epoch": epoch_s, "epoch_train_samples": n_sub,
           "noise_train_vs_reference": noise, "noise_run": {"n_train": n_sub, "epochs": len(secs),
           "train_seconds": noise_train_s, "test_vs_reference": res, "test_vs_demonstrations": res_demo},
           "pass": ok}
    if a.json:
        print(json.dumps(out, indent=2))
    else:
        print(f"sizes {sizes}; {epoch_s:.1f} s per epoch on {n_sub} train samples (+ validation)")
        print(f"training noise (demonstrations vs references, train): {noise['position_mae_m']:.4f} m, {noise['angle_mae_deg']:.2f}°")
        print(f"model ({n_sub} train samples, {len(secs)} epochs, {noise_train_s / 60:.1f} min) vs references on test: "
              f"{res['position_mae_m']:.4f} ({res['position_std_m']:.4f}) m, {res['angle_mae_deg']:.2f} ({res['angle_std_deg']:.2f})°")
        print("PASS" if ok else "FAIL: model error is not below the training noise")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
