"""Training-set size study (paper Fig. 14): error against the number of training samples."""

from __future__ import annotations

import csv
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from annotator.model.train import TrainConfig

__all__ = ["size_study", "subset_trainset"]


def subset_trainset(src: str | Path, dst: str | Path, fraction: float, seed: int = 0) -> int:
    """Copy a training set keeping ``fraction`` of the train split's groups (other splits whole),
    written atomically through :mod:`annotator.model.trainset`.

    Returns the number of train samples kept. Whole groups are kept or dropped.
    """
    from annotator.model import trainset

    if not 0 < fraction <= 1:
        raise trainset.TrainSetError(f"a subset fraction must be in (0, 1], got {fraction}")
    arrays, _, _ = trainset.read_trainset(src)
    split = np.asarray(arrays["split"]).astype(str)
    group = np.asarray(arrays["group"]).astype(str)
    train_groups = sorted(set(group[split == "train"]))
    rng = np.random.default_rng(seed)
    k = max(1, int(round(fraction * len(train_groups))))
    keep_groups = set(rng.permutation(train_groups)[:k].tolist())
    keep = np.flatnonzero((split != "train") | np.isin(group, list(keep_groups)))
    trainset.subset_trainset(src, dst, keep)
    return int(np.sum(split[keep] == "train"))


def size_study(trainset: str | Path, out: str | Path, fractions=(0.125, 0.25, 0.5, 1.0),
               cfg: TrainConfig | None = None, eval_split: str = "test") -> list[dict]:
    """Train one run per fraction with ``cfg`` (default the recipe; its seed also draws the
    subsets), evaluate on ``eval_split``; write CSV + PNG; return rows."""
    from annotator.figures import size_study_figure
    from annotator.model.evaluate import evaluate
    from annotator.model.train import TrainConfig, train

    cfg = TrainConfig() if cfg is None else cfg
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    rows = []
    for fr in sorted(fractions):
        sub = out / f"trainset_{fr:g}.h5"
        n = subset_trainset(trainset, sub, fr, cfg.seed)
        run = out / f"run_{fr:g}"
        train(sub, run, cfg, overwrite=True)
        res = evaluate(run, sub, [eval_split])[eval_split]
        rows.append({"fraction": fr, "n_train": n, **res})
    from annotator.atomic import atomic_write

    with atomic_write(out / "size_study.csv", "w", encoding="utf-8") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]), lineterminator="\r\n")
        w.writeheader()
        w.writerows(rows)
    size_study_figure(rows, out / "size_study.png")
    return rows
