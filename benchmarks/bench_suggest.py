"""Model in the loop: how far the tool moves from its start to the final label, default start vs
the model's suggestion, and how well the suggestion's uncertainty ranks its real error.

    python benchmarks/bench_suggest.py [--work runs/suggest] [--json]      # the start-up batch speed (make bench)
    python benchmarks/bench_suggest.py --study [--epochs 150] [--animals 50] [--only real|synth] [--json]

Without ``--study``: the start-up batch (every ROI of a store: model load, frame reads, crops, 8
forward passes per ROI) on a small synthetic store of full 512x424 frames; exits 1 above
50 ms per ROI. With ``--study`` (30+ minutes where the models must be trained):

Two sets, both through the CLI (``nice``):
- **real**: 5-fold CV of ``../shared/data/real_ears`` (folds by group, as
  ``benchmarks/cv_real_ears.py`` makes them; that script trains the folds in
  WORK/cv_real_ears_eEPOCHS, with ``-- --epochs EPOCHS``, where they are missing). Every ear is a test
  ear of exactly one fold and gets its suggestion from that fold's model; the final label is the
  expert's.
- **synth**: ``annotator synth --preset none --n-animals ANIMALS --annotator sim-expert`` (one
  simulated annotator, round 1, the default noise); ``export --val-fraction 0 --test-fraction
  0.3`` (by animal); ``train --epochs EPOCHS`` (WORK/synth/run_eEPOCHS); the test ears' final
  label is sim-expert's; the error is also scored against the generator's reference planes.

Starts: **default** = the labeling app's (``LabelingSession._default_nz``: P0 at the ROI centre,
nz from the cloud's centroid out through it); **suggested** = :func:`annotator.model.suggest.suggest`
with each test-time-augmentation mix of ``MIXES``. The move to the final label is
:func:`annotator.geometry.compare_planes` (P0 distance m, angle between the normals deg).
Uncertainty vs error: Spearman rank correlation (position spread vs position error, angle spread
vs angle error, :attr:`Suggestion.uncertainty` vs the error in the same units: m / 0.009 + deg /
5.38) and the share of the 10 % largest errors found among the 20 % most uncertain ears (20 % by
chance), with 90 % bootstrap intervals of the Spearman correlations. An alternative signal is
scored beside the spread: the *implied angle* arccos |raw nz| (the network regresses nz with an
MSE loss, so its raw normal is the mean of the normals it finds plausible and comes out shorter
where they disagree), mean over the augmentations, alone (``implied``: position spread / 0.009 +
implied / 5.38) and added to the angle spread (``spread+implied``). Times: the start-up batch
(model load + every ROI of the store, default mix) per ROI.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

from _common import annotator_cli as run, with_machine  # benchmarks/ is the script's folder, first on sys.path

from annotator.model.suggest import DEFAULT_TTA, HUMAN_ANGLE_DEG, HUMAN_POSITION_M, TTA, aggregate, augmented_predictions, suggest

REPO = Path(__file__).resolve().parent.parent

MIXES = {
    "single (no TTA)": TTA(mirror=False, samples=1),
    "resample x8": TTA(mirror=False, samples=8, jitter_m=0.0),
    "mirror x2": TTA(mirror=True, samples=1),
    "mirror + resample x4": TTA(mirror=True, samples=4, jitter_m=0.0),
    "jitter 10 mm x8": TTA(mirror=False, samples=8, jitter_m=0.01),
    "mirror + jitter 10 mm x4": TTA(mirror=True, samples=4, jitter_m=0.01),
    "mirror + jitter 20 mm x4 (default)": TTA(mirror=True, samples=4, jitter_m=0.02),
    "mirror + jitter 10 mm x8": TTA(mirror=True, samples=8, jitter_m=0.01),
}
DEFAULT_MIX = "mirror + jitter 20 mm x4 (default)"
assert MIXES[DEFAULT_MIX] == DEFAULT_TTA


def ranks(x: np.ndarray) -> np.ndarray:
    """Ranks 0..n-1 with ties given their mean rank."""
    x = np.asarray(x, dtype=np.float64)
    order = np.argsort(x, kind="mergesort")
    r = np.empty(len(x))
    r[order] = np.arange(len(x))
    for v in np.unique(x):
        tie = x == v
        if tie.sum() > 1:
            r[tie] = r[tie].mean()
    return r


def spearman(a: np.ndarray, b: np.ndarray) -> float:
    ra, rb = ranks(a), ranks(b)
    if ra.std() == 0 or rb.std() == 0:
        return math.nan
    return float(np.corrcoef(ra, rb)[0, 1])


def top_capture(unc: np.ndarray, err: np.ndarray, top_err: float = 0.10, top_unc: float = 0.20) -> float:
    """Share of the ``top_err`` largest errors that are among the ``top_unc`` most uncertain."""
    n = len(err)
    if np.ptp(unc) == 0:  # no ranking (one prediction per ear: zero spread everywhere)
        return math.nan
    k_err, k_unc = max(1, int(round(top_err * n))), max(1, int(round(top_unc * n)))
    worst = set(np.argsort(-err, kind="mergesort")[:k_err].tolist())
    unsure = set(np.argsort(-unc, kind="mergesort")[:k_unc].tolist())
    return len(worst & unsure) / k_err


def default_starts(store_path: Path, keys: list[tuple[str, str]]) -> dict:
    """The labeling app's start per ROI: (P0 = ROI centre, nz from the cloud centroid out through
    it; the centroid of the valid points, as PreparedFrame computes it)."""
    from annotator.labeling.workspace import default_normal
    from annotator.store import LabelStore

    out = {}
    with LabelStore(store_path, readonly=True) as s:
        for fid in sorted({f for f, _ in keys}):
            f = s.load_frame(fid)
            cen = f.points[f.valid].astype(np.float32).mean(axis=0).astype(np.float64)
            for r in s.rois(fid):
                if (fid, r.roi_id) in keys:
                    c = np.asarray(r.center, dtype=np.float64)
                    out[(fid, r.roi_id)] = np.r_[c, default_normal(c, cen)]
    return out


def final_labels(store_path: Path, annotator: str) -> dict:
    from annotator.store import LabelStore, Status

    with LabelStore(store_path, readonly=True) as s:
        return {(d.frame_id, d.roi_id): np.r_[d.p0, d.nz] for d in s.demonstrations(annotator=annotator, round=1)
                if d.status == Status.OK}


def test_keys(trainset: Path) -> list[tuple[str, str]]:
    from annotator.model.data import load_trainset

    ts = load_trainset(trainset)
    idx = ts.indices("test")
    return [(str(ts.frame_id[i]), str(ts.roi[i])) for i in idx]


def interval(a: np.ndarray, b: np.ndarray, n: int = 1000, seed: int = 0) -> list[float]:
    """90 % bootstrap interval of spearman(a, b) (ears resampled with replacement)."""
    if math.isnan(spearman(a, b)):
        return [math.nan, math.nan]
    rng = np.random.default_rng(seed)
    v = [spearman(a[i], b[i]) for i in (rng.integers(0, len(a), len(a)) for _ in range(n))]
    return [float(np.nanpercentile(v, 5)), float(np.nanpercentile(v, 95))]


def score(keys, starts: dict, final: dict, sugs: dict) -> dict:
    """Move (start -> final) for the default start and the suggestions, and uncertainty vs error."""
    from annotator.geometry import compare_planes, summarize_errors

    keys = [k for k in keys if k in sugs and k in final]
    fin = np.array([final[k] for k in keys])
    d_pos, d_ang = compare_planes(np.array([starts[k] for k in keys]), fin)
    s_plane = np.array([np.r_[sugs[k].p0, sugs[k].nz] for k in keys])
    e_pos, e_ang = compare_planes(s_plane, fin)
    sm = np.array([sugs[k].spread_m for k in keys])
    sd = np.array([sugs[k].spread_deg for k in keys])
    u = np.array([sugs[k].uncertainty for k in keys])
    e = e_pos / HUMAN_POSITION_M + e_ang / HUMAN_ANGLE_DEG
    return {
        "n": len(keys),
        "default_start": summarize_errors(d_pos, d_ang).as_dict(),
        "suggested_start": summarize_errors(e_pos, e_ang).as_dict(),
        "mean_spread_m": float(sm.mean()), "mean_spread_deg": float(sd.mean()),
        "spearman_position": spearman(sm, e_pos), "spearman_angle": spearman(sd, e_ang),
        "spearman_combined": spearman(u, e), "spearman_combined_90": interval(u, e),
        "top10_in_top20_combined": top_capture(u, e),
        "top10_in_top20_position": top_capture(sm, e_pos), "top10_in_top20_angle": top_capture(sd, e_ang),
    }


def implied_scores(runs_keys, store: Path, final: dict) -> dict:
    """The implied-angle signals (module docstring) with the default mix, against ``final``."""
    from annotator.geometry import compare_planes

    keys, rows = [], {}
    for r, ks in runs_keys:
        rows.update(augmented_predictions(r, store, ks, tta=DEFAULT_TTA, unit=False))
        keys += [k for k in ks if k in final]
    keys = [k for k in keys if k in rows]
    agg = [aggregate(rows[k]) for k in keys]
    ep, ea = compare_planes(np.array([np.r_[a[0], a[1]] for a in agg]), np.array([final[k] for k in keys]))
    e = ep / HUMAN_POSITION_M + ea / HUMAN_ANGLE_DEG
    sm, sd = np.array([a[2] for a in agg]), np.array([a[3] for a in agg])
    imp = np.array([np.degrees(np.arccos(np.clip(np.linalg.norm(rows[k][:, 3:], axis=1), 0, 1))).mean() for k in keys])
    out = {"mean_implied_deg": float(imp.mean()), "spearman_implied_vs_angle": spearman(imp, ea)}
    for name, u in (("spread", sm / HUMAN_POSITION_M + sd / HUMAN_ANGLE_DEG),
                    ("implied", sm / HUMAN_POSITION_M + imp / HUMAN_ANGLE_DEG),
                    ("spread+implied", sm / HUMAN_POSITION_M + (sd + imp) / HUMAN_ANGLE_DEG)):
        out[name] = {"spearman_combined": spearman(u, e), "spearman_combined_90": interval(u, e),
                     "top10_in_top20_combined": top_capture(u, e)}
    return out


def timed_batch(run_dir: Path, store: Path) -> dict:
    """The start-up batch: suggest() for every ROI of the store (default mix), wall time, after a
    first call for one ROI (which imports torch); the same with one prediction per ROI (no TTA),
    and what reading the frames alone takes."""
    from annotator.store import LabelStore

    out = {"store": str(store), "run": str(run_dir)}
    with LabelStore(store, readonly=True) as s:
        r0 = s.rois()[0]
    t0 = time.perf_counter()
    suggest(run_dir, store, [(r0.frame_id, r0.roi_id)])  # imports torch: once per process, not per batch
    out["first_call_seconds"] = time.perf_counter() - t0
    for name, tta in (("default", DEFAULT_TTA), ("single", TTA(mirror=False, samples=1))):
        t0 = time.perf_counter()
        sugs = suggest(run_dir, store, tta=tta)
        secs = time.perf_counter() - t0
        out[name] = {"rois": len(sugs), "seconds": secs, "ms_per_roi": 1000 * secs / max(1, len(sugs))}
    t0 = time.perf_counter()
    with LabelStore(store, readonly=True) as s:
        for fid in s.frame_ids():
            s.load_frame(fid)
    out["read_frames_seconds"] = time.perf_counter() - t0
    return out


def forward_speed(run_dir: Path, crops: int = 64) -> dict:
    """ms per crop through the network: the fused batch-1 network (suggest's batch=1) on 1 and 2
    torch threads, and the plain network on batches of 8 and 64 crops on 1 thread."""
    import torch

    from annotator.model.infer import FusedPlaneNet
    from annotator.model.train import checkpoint_crop_spec, load_model

    model, ck = load_model(run_dir)
    n = checkpoint_crop_spec(ck, run_dir).n_points
    x = np.random.default_rng(0).normal(scale=0.05, size=(crops, n, 3)).astype(np.float32)
    out = {}
    for th in (1, 2):
        f = FusedPlaneNet(model, n, th)
        f.forward_raw(x[0])
        t0 = time.perf_counter()
        for i in range(crops):
            f.forward_raw(x[i])
        out[f"fused_batch1_{th}threads_ms"] = 1000 * (time.perf_counter() - t0) / crops
    torch.set_num_threads(1)
    with torch.inference_mode():
        for b in (8, 64):
            model(torch.from_numpy(x[:b]))
            t0 = time.perf_counter()
            for i in range(0, crops, b):
                model(torch.from_numpy(x[i:i + b]))
            out[f"plain_batch{b}_1thread_ms"] = 1000 * (time.perf_counter() - t0) / crops
    return out


def real_ears(a) -> dict:
    work = a.work / f"cv_real_ears_e{a.epochs}"
    runs = [work / f"fold{k}" for k in range(5)]
    if not all((r / "best.pt").is_file() for r in runs):
        cmd = [sys.executable, str(REPO / "benchmarks" / "cv_real_ears.py"), "--work", str(work), "--json", "--",
               "--epochs", str(a.epochs)]
        print("$ " + " ".join(cmd), file=sys.stderr, flush=True)
        subprocess.run(cmd, check=False, stdout=subprocess.DEVNULL)
    store = work / "real_ears.h5"
    final = final_labels(store, "expert")
    folds = [(r, test_keys(work / f"fold{k}.h5")) for k, r in enumerate(runs)]
    all_keys = [k for _, ks in folds for k in ks]
    starts = default_starts(store, set(all_keys))
    res = {}
    for name, tta in MIXES.items():
        sugs = {}
        for r, ks in folds:
            sugs.update(suggest(r, store, ks, tta=tta))
        res[name] = score(all_keys, starts, final, sugs)
        print(f"real {name}: {fmt(res[name])}", file=sys.stderr, flush=True)
    return {"set": "real_ears 5-fold CV", "epochs": a.epochs, "mixes": res,
            "implied": implied_scores(folds, store, final), "batch": timed_batch(runs[0], store),
            "forward_ms_per_crop": forward_speed(runs[0])}


def synth(a) -> dict:
    work = a.work / "synth"
    work.mkdir(parents=True, exist_ok=True)
    store, ts, out = work / "synth.h5", work / "split.h5", work / f"run_e{a.epochs}"
    if not store.exists():
        run(["synth", "--preset", "none", "--n-animals", str(a.animals), "--seed", "16", "--annotator", "sim-expert",
             "--out", str(store), "--no-progress"])
    if not ts.exists():
        run(["export", str(store), "--out", str(ts), "--val-fraction", "0", "--test-fraction", "0.3"])
    if not (out / "best.pt").is_file():
        run(["train", str(ts), "--out", str(out), "--overwrite", "--epochs", str(a.epochs)])
    from annotator.store import LabelStore

    keys = test_keys(ts)
    final = final_labels(store, "sim-expert")
    with LabelStore(store, readonly=True) as s:
        refs = {(r.frame_id, r.roi_id): np.r_[r.p0, r.nz] for r in s.references()}
    starts = default_starts(store, set(keys))
    res, vs_ref = {}, {}
    for name, tta in MIXES.items():
        sugs = suggest(out, store, keys, tta=tta)
        res[name] = score(keys, starts, final, sugs)
        vs_ref[name] = score(keys, starts, refs, sugs)
        print(f"synth {name}: {fmt(res[name])}", file=sys.stderr, flush=True)
    return {"set": f"synthetic, {a.animals} animals (annotator synth --preset none --seed 16), test 30 % of the animals",
            "epochs": a.epochs, "mixes": res, "mixes_vs_reference": vs_ref,
            "implied": implied_scores([(out, keys)], store, final), "batch": timed_batch(out, store)}


def fmt(r: dict) -> str:
    d, s = r["default_start"], r["suggested_start"]
    return (f"n {r['n']}  default {d['position_mae_m'] * 1000:.1f} mm / {d['angle_mae_deg']:.1f}°  "
            f"suggested {s['position_mae_m'] * 1000:.1f} mm / {s['angle_mae_deg']:.1f}°  "
            f"spread {r['mean_spread_m'] * 1000:.1f} mm / {r['mean_spread_deg']:.1f}°  "
            f"rho pos {r['spearman_position']:.2f} ang {r['spearman_angle']:.2f} comb {r['spearman_combined']:.2f}  "
            f"[{r['spearman_combined_90'][0]:.2f}, {r['spearman_combined_90'][1]:.2f}]  "
            f"top10%-in-top20% {r['top10_in_top20_combined']:.2f}")


SPEED_TARGET_MS = 50.0  # per ROI in the start-up batch: a 1,000-ROI store in under a minute


def speed(a) -> dict:
    """The start-up batch on full 512x424 frames, quick enough for ``make bench``: a small synthetic
    store (10 animals), a network of the default shape trained for 1 epoch (the time does not
    depend on the weights)."""
    work = a.work / "speed"
    work.mkdir(parents=True, exist_ok=True)
    store, ts, out = work / "synth10.h5", work / "all.h5", work / "run_e1"
    if not store.exists():
        run(["synth", "--preset", "none", "--n-animals", "10", "--seed", "16", "--out", str(store), "--no-progress"])
    if not ts.exists():
        run(["export", str(store), "--labels", "references", "--out", str(ts), "--split", "train"])
    if not (out / "best.pt").is_file():
        run(["train", str(ts), "--out", str(out), "--overwrite", "--epochs", "1"])
    b = timed_batch(out, store)
    return {"set": "speed: 10 synthetic animals (20 full 512x424 frames)", "batch": b,
            "forward_ms_per_crop": forward_speed(out), "target_ms_per_roi": SPEED_TARGET_MS,
            "pass": b["default"]["ms_per_roi"] <= SPEED_TARGET_MS}


def print_batch(part: dict) -> None:
    b = part["batch"]
    for name in ("default", "single"):
        print(f"  start-up batch ({name}): {b[name]['rois']} ROIs in {b[name]['seconds']:.2f} s = "
              f"{b[name]['ms_per_roi']:.1f} ms per ROI")
    print(f"  reading the frames alone: {b['read_frames_seconds']:.2f} s; the first call (one ROI, imports torch): "
          f"{b['first_call_seconds']:.2f} s")
    if "forward_ms_per_crop" in part:
        print("  forward, ms per crop: " + ", ".join(f"{k} {v:.2f}" for k, v in part["forward_ms_per_crop"].items()))


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--work", type=Path, default=REPO / "runs" / "suggest")
    ap.add_argument("--study", action="store_true",
                    help="the full study (trains 5 CV folds and a synthetic model where missing: 30+ minutes); "
                         "without it only the start-up batch speed (a minute)")
    ap.add_argument("--epochs", type=int, default=150, help="training epochs of the study (the default recipe's 150)")
    ap.add_argument("--animals", type=int, default=50, help="animals of the study's synthetic set")
    ap.add_argument("--only", choices=("real", "synth"), default=None, help="only one set of the study")
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()
    a.work.mkdir(parents=True, exist_ok=True)
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    if not a.study:
        part = speed(a)
        if a.json:
            print(json.dumps(part, indent=2))
        else:
            print(part["set"])
            print_batch(part)
            print("PASS" if part["pass"] else f"FAIL: target {SPEED_TARGET_MS:g} ms per ROI")
        return 0 if part["pass"] else 1
    out = {}
    if a.only in (None, "real"):
        out["real"] = real_ears(a)
    if a.only in (None, "synth"):
        out["synth"] = synth(a)
    if a.json:
        print(json.dumps(out, indent=2))
    else:
        for part in out.values():
            print(part["set"], f"(training {part['epochs']} epochs)")
            for name, r in part["mixes"].items():
                print(f"  {name:38s} {fmt(r)}")
            for name, r in part.get("mixes_vs_reference", {}).items():
                print(f"  vs reference: {name:24s} {fmt(r)}")
            for name in ("spread", "implied", "spread+implied"):
                r = part["implied"][name]
                print(f"  signal {name:16s} rho comb {r['spearman_combined']:.2f} [{r['spearman_combined_90'][0]:.2f}, "
                      f"{r['spearman_combined_90'][1]:.2f}] top10%-in-top20% {r['top10_in_top20_combined']:.2f}")
            print_batch(part)
    return 0


if __name__ == "__main__":
    sys.exit(with_machine(main))
