"""Training-set size study (paper Fig. 14): error against the number of training samples."""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np

__all__ = ["size_study", "subset_trainset"]


def subset_trainset(src: str | Path, dst: str | Path, fraction: float, seed: int = 0) -> int:
    """Copy a training set keeping ``fraction`` of the train split's groups (other splits whole).

    Returns the number of train samples kept. Whole groups are kept or dropped.
    """
    import h5py

    with h5py.File(src, "r") as f:
        split = np.array([s.decode() if isinstance(s, bytes) else s for s in f["split"][()]])
        group = np.array([s.decode() if isinstance(s, bytes) else s for s in f["group"][()]])
        train_groups = sorted(set(group[split == "train"]))
        rng = np.random.default_rng(seed)
        k = max(1, int(round(fraction * len(train_groups))))
        keep_groups = set(rng.permutation(train_groups)[:k].tolist())
        keep = np.flatnonzero((split != "train") | np.isin(group, list(keep_groups)))
        start, count = f["pool/start"][()], f["pool/count"][()]
        pool = f["pool/points"][()]
        with h5py.File(dst, "w") as g:
            g.attrs.update(dict(f.attrs))
            for key in f:
                if key == "pool":
                    continue
                g.create_dataset(key, data=f[key][()][keep], dtype=f[key].dtype)
            parts = [pool[start[i]: start[i] + count[i]] for i in keep]
            cnt = np.array([len(p) for p in parts], dtype=np.int64)
            g["pool/points"] = np.concatenate(parts)
            g["pool/count"] = cnt
            g["pool/start"] = np.concatenate([[0], np.cumsum(cnt)[:-1]]).astype(np.int64)
        return int(np.sum(split[keep] == "train"))


def size_study(trainset: str | Path, out: str | Path, fractions=(0.125, 0.25, 0.5, 1.0), arch: str = "full",
               epochs: int = 150, eval_split: str = "test", seed: int = 0) -> list[dict]:
    """Train one run per fraction, evaluate on ``eval_split``; write CSV + PNG; return rows."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from annotator.model.evaluate import evaluate
    from annotator.model.train import TrainConfig, train

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    rows = []
    for fr in sorted(fractions):
        sub = out / f"trainset_{fr:g}.h5"
        n = subset_trainset(trainset, sub, fr, seed)
        run = out / f"run_{fr:g}"
        train(sub, run, TrainConfig(arch=arch, epochs=epochs, seed=seed), overwrite=True)
        res = evaluate(run, sub, [eval_split])[eval_split]
        rows.append({"fraction": fr, "n_train": n, **res})
    with open(out / "size_study.csv", "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    fig, (a, b) = plt.subplots(1, 2, figsize=(9, 3.5))
    n = [r["n_train"] for r in rows]
    a.errorbar(n, [r["position_mae_m"] for r in rows], [r["position_std_m"] for r in rows], marker="o")
    a.set_xlabel("training samples")
    a.set_ylabel("position error (m)")
    b.errorbar(n, [r["angle_mae_deg"] for r in rows], [r["angle_std_deg"] for r in rows], marker="o")
    b.set_xlabel("training samples")
    b.set_ylabel("angle error (°)")
    for ax in (a, b):
        ax.set_xscale("log")
    fig.tight_layout()
    fig.savefig(out / "size_study.png", dpi=100)
    plt.close(fig)
    return rows
