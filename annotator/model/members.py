"""An ensemble run (``annotator train --members K``): K networks, each trained as a run of its own.

Member k is trained exactly as ``annotator train --seed SEED+k`` would train it, in
``RUN/members/k``; the run's ``best.pt`` / ``last.pt`` then hold the K networks as one
:class:`annotator.model.network.PlaneNet` with ``members`` K, whose prediction is the mean of
theirs (docs/model.md, "Members").
"""

from __future__ import annotations

import csv
import io
import json
import os
from dataclasses import replace
from pathlib import Path

import numpy as np

from annotator.model.train import LOG_FIELDS, TrainConfig, TrainError, load_checkpoint, train

__all__ = ["train_members"]


def train_members(trainset, out, cfg: TrainConfig, resume: bool = False, overwrite: bool = False,
                  progress: bool = True) -> dict:
    """An ensemble run (``members`` K > 1): member k is trained as a run of its own with seed
    ``cfg.seed + k`` in ``OUT/members/k`` (the same weights, bit for bit, as ``annotator train
    --seed`` that seed), then ``OUT/best.pt`` / ``last.pt`` hold the ensemble of the members'
    best / last weights; ``OUT/log.csv`` is their logs, one ``member`` column more."""
    import torch

    out = Path(out)
    k_all = cfg.net.members
    if cfg.init_from:
        raise TrainError("--init-from with --members > 1 is not supported: fine-tune a run of one network")
    if (out / "last.pt").exists() and not (resume or overwrite):
        raise TrainError(f"{out} already holds a run; pass --resume to continue it or --overwrite")
    one = replace(cfg, net=replace(cfg.net, members=1))
    subs = [train(trainset, out / "members" / str(k), replace(one, seed=cfg.seed + k), resume=resume,
                  overwrite=overwrite, progress=progress) for k in range(k_all)]
    if int(os.environ.get("RANK", "0")) == 0:
        from annotator.atomic import atomic_write

        for which in ("best", "last"):
            parts = [load_checkpoint(out / "members" / str(k) / f"{which}.pt") for k in range(k_all)]
            meta = dict(parts[0]["meta"], config=cfg.as_dict(), members=[f"members/{k}" for k in range(k_all)])
            d = {"model": {f"parts.{k}.{name}": t for k, ck in enumerate(parts) for name, t in ck["model"].items()},
                 "net": dict(parts[0]["net"], members=k_all), "epoch": min(ck["epoch"] for ck in parts),
                 "member_epochs": [ck["epoch"] for ck in parts], "meta": meta, "crop": parts[0]["crop"],
                 "radius_m": parts[0]["radius_m"], "n_points": parts[0]["n_points"]}
            tmp = out / f"{which}.pt.tmp"
            torch.save(d, tmp)
            tmp.replace(out / f"{which}.pt")
        with atomic_write(out / "config.json", "w", encoding="utf-8") as fh:
            fh.write(json.dumps(meta, indent=2))
        buf = io.StringIO()
        w = csv.writer(buf)
        w.writerow(["member", *LOG_FIELDS])
        for k in range(k_all):
            with open(out / "members" / str(k) / "log.csv", newline="") as src:
                w.writerows([str(k), *row] for row in list(csv.reader(src))[1:])
        with atomic_write(out / "log.csv", "wb") as fh:
            fh.write(buf.getvalue().encode("utf-8"))
    return {"param_checksum": float(sum(r["param_checksum"] for r in subs)), "out": str(out), "epochs": cfg.epochs,
            "n_train": subs[0]["n_train"], "n_val": subs[0]["n_val"], "members": k_all,
            "best_val_loss": float(np.mean([r["best_val_loss"] for r in subs])),
            "seconds_per_epoch": float(np.mean([r["seconds_per_epoch"] for r in subs])),
            "seconds_total": float(sum(r["seconds_total"] for r in subs))}
