"""Training: seeded, deterministic on CPU, best-on-validation checkpoint, CSV log, loss curve.

A run directory holds ``last.pt`` (model, optimiser, epoch, history: what ``--resume`` needs),
``best.pt`` (the weights with the lowest validation loss; without a val split, the last
epoch's), ``log.csv`` (one row per epoch), ``loss.png`` and ``config.json``. The run inherits the
training set's crop spec (:class:`annotator.model.crop.CropSpec`): ``config.json`` and every
checkpoint store it as ``crop``, and prediction crops with it.

Checkpoints hold tensors and plain data only (the configs as dicts) and are read with
``torch.load(..., weights_only=True)``: a checkpoint that holds anything else (which could run
code when unpickled) is refused with a TrainError.

Progress: a tqdm bar on a terminal; where stderr is not a terminal (a log file, CI), one line
per epoch instead.

Distributed: started under ``torchrun`` (WORLD_SIZE > 1) the model is wrapped in
DistributedDataParallel (``gloo`` on CPU, ``nccl`` on CUDA); each rank takes an interleaved
shard of the same seeded epoch permutation, gradients are averaged, rank 0 writes the files.
"""

from __future__ import annotations

import csv
import json
import math
import os
import sys
import time
from dataclasses import dataclass, field, fields, replace
from pathlib import Path

import numpy as np

from annotator.errors import AnnotatorError
from annotator.model.loss import NZ_LOSSES, P0_LOSSES, plane_loss
from annotator.model.netconfig import NetConfig

__all__ = ["TrainConfig", "TrainError", "train", "load_model", "load_checkpoint", "checkpoint_crop_spec",
           "crop_spec_of", "run_crop_spec", "plane_loss", "set_threads"]


class TrainError(AnnotatorError):
    """Training cannot start or continue (bad run directory, no training samples, ...)."""


@dataclass
class TrainConfig:
    """Training settings; the defaults are the recommended recipe (see docs/model.md).

    ``net``: the network's shape, by default :meth:`NetConfig.recipe`; a run sets its input
    ``scale`` to the training set's crop radius and keeps its mirror mean only with ``mirror``
    (:meth:`net_dict`)."""

    net: NetConfig = field(default_factory=NetConfig.recipe)
    epochs: int = 150
    batch_size: int = 16
    lr: float = 1e-3
    weight_decay: float = 1e-4
    warmup_epochs: int = 5
    nz_weight: float = 1.0
    p0_loss: str = "l1"
    nz_loss: str = "angle"
    jitter_m: float = 0.02
    p0_jitter_m: float = 0.01
    mirror: bool = True
    mirror_pairs: bool = False
    normal_pairs: bool | None = None
    resample: bool = True
    seed: int = 0
    device: str = "cpu"
    threads: int = 0
    init_from: str = ""
    teacher: str = ""
    teacher_weight: float = 0.5

    def validate(self) -> None:
        """TrainError naming the first setting out of range (before anything is written)."""
        checks = [("epochs", self.epochs >= 1, "at least 1"), ("batch_size", self.batch_size >= 1, "at least 1"),
                  ("lr", math.isfinite(self.lr) and self.lr >= 0, "a non-negative number"),
                  ("weight_decay", math.isfinite(self.weight_decay) and self.weight_decay >= 0,
                   "a non-negative number"),
                  ("warmup_epochs", self.warmup_epochs >= 0, "0 or more"),
                  ("nz_weight", math.isfinite(self.nz_weight) and self.nz_weight >= 0, "a non-negative number"),
                  ("jitter", math.isfinite(self.jitter_m) and self.jitter_m >= 0, "a non-negative number of metres"),
                  ("p0_jitter", math.isfinite(self.p0_jitter_m) and self.p0_jitter_m >= 0,
                   "a non-negative number of metres"),
                  ("threads", self.threads >= 0, "0 (automatic) or more"),
                  ("teacher_weight", math.isfinite(self.teacher_weight) and 0 <= self.teacher_weight <= 1,
                   "between 0 and 1"),
                  ("p0_loss", self.p0_loss in P0_LOSSES, " or ".join(P0_LOSSES)),
                  ("nz_loss", self.nz_loss in NZ_LOSSES, " or ".join(NZ_LOSSES)),
                  ("normal_pairs", not (self.normal_pairs and (self.mirror_pairs or self.net.arch != "full")),
                   "off with --mirror-pairs (which pairs both networks) and with an arch other than full")]
        for name, ok, want in checks:
            if not ok:
                value = getattr(self, f"{name}_m" if name.endswith("jitter") else name)
                raise TrainError(f"--{name.replace('_', '-')} must be {want}, got {value}")

    def pairs_normal(self) -> bool:
        """Whether the normal network trains on mirror pairs: ``normal_pairs``, or where it is
        None (the recipe) for the full arch with mirror augmentation and without ``mirror_pairs``
        (pairs make the normal mirror-equivariant, which only data seen mirrored supports)."""
        if self.normal_pairs is None:
            return self.net.arch == "full" and self.mirror and not self.mirror_pairs
        return bool(self.normal_pairs)

    def net_dict(self, scale: float) -> dict:
        """The network a run builds, as :meth:`NetConfig.as_dict`: ``net`` at input ``scale`` (m)."""
        # the mean with the mirrored pass needs a network trained on mirrored crops
        return replace(self.net, scale=scale, mirror_mean=self.net.mirror_mean and self.mirror).as_dict()

    def as_dict(self) -> dict:
        """Plain data, flat, as a run's ``config.json`` holds it: the network's fields (but its
        scale, which the training set gives) then the training settings."""
        net = self.net.as_dict()
        del net["scale"]
        out = {**net, **{f.name: getattr(self, f.name) for f in fields(self) if f.name != "net"}}
        out["normal_pairs"] = self.pairs_normal()  # what the run did
        return out


def set_threads(threads: int = 0, default: int = 2) -> int:
    """torch intra-op threads: ``threads`` or, for 0, min(default, cpu count). Returns the number.

    Training defaults to 1 thread: on a shared 2-core machine a second thread mostly spins
    (batch norm measured 5x slower with 2 threads under load)."""
    import torch

    n = threads if threads > 0 else max(1, min(default, os.cpu_count() or 1))
    torch.set_num_threads(n)
    return n


def _lr_factor(epoch: int, cfg: TrainConfig) -> float:
    if epoch < cfg.warmup_epochs:
        return (epoch + 1) / (cfg.warmup_epochs + 1)
    t = (epoch - cfg.warmup_epochs) / max(1, cfg.epochs - cfg.warmup_epochs)
    return 0.02 + 0.98 * 0.5 * (1 + math.cos(math.pi * min(1.0, t)))


def load_checkpoint(path: str | Path, device: str = "cpu") -> dict:
    """A checkpoint dict read with ``weights_only=True`` (tensors and plain data only: nothing in
    the file can run code); TrainError naming the file where it is unreadable or holds more."""
    import pickle

    import torch

    path = Path(path)
    try:
        ckpt = torch.load(path, map_location=device, weights_only=True)
    except pickle.UnpicklingError as exc:
        import re

        m = re.search(r"GLOBAL (\S+)", str(exc))  # torch names the refused global, e.g. posix.system
        what = f" (it refers to {m.group(1)})" if m else ""
        raise TrainError(
            f"{path}: refused: the checkpoint holds objects other than tensors and plain data{what}, which "
            "could run code when loaded; only checkpoints written by `annotator train` are read") from exc
    except Exception as exc:  # noqa: BLE001 - corrupt, truncated or foreign file
        raise TrainError(f"{path}: cannot read the checkpoint ({type(exc).__name__}: {exc})") from exc
    if not isinstance(ckpt, dict) or "net" not in ckpt or "model" not in ckpt:
        raise TrainError(f"{path}: not an annotator checkpoint (no 'net' and 'model' entries)")
    return ckpt


def _checkpoint_path(run: Path, which: str = "best") -> Path:
    if run.is_file() and run.suffix != ".pt":
        raise TrainError(f"{run}: not a run directory or a .pt checkpoint")
    path = run if run.suffix == ".pt" else run / f"{which}.pt"
    if not path.is_file() and which == "best" and run.is_dir():
        path = run / "last.pt"
    if not path.is_file():
        raise TrainError(f"{path}: no checkpoint (train a model with `annotator train` first)")
    return path


def load_model(run: str | Path, which: str = "best", device: str = "cpu"):
    """(PlaneNet in eval mode, checkpoint dict) from a run directory or a ``.pt`` file."""
    from annotator.model.network import build_network

    path = _checkpoint_path(Path(run), which)
    ckpt = load_checkpoint(path, device)
    try:
        model = build_network(ckpt["net"])
        model.load_state_dict(ckpt["model"])
    except (TypeError, ValueError, RuntimeError, KeyError) as exc:
        raise TrainError(f"{path}: the checkpoint's network does not load ({exc})") from exc
    model.to(device).eval()
    return model, ckpt


def checkpoint_crop_spec(ckpt: dict, where: str | Path = "checkpoint"):
    """The CropSpec a checkpoint was trained with (runs older than the ``crop`` entry: its
    ``radius_m`` / ``n_points``, random sampling)."""
    from annotator.model.crop import DEFAULT_N_POINTS, DEFAULT_RADIUS_M, CropError, CropSpec

    d = ckpt.get("crop") or {"radius_m": ckpt.get("radius_m", DEFAULT_RADIUS_M),
                             "n_points": ckpt.get("n_points", DEFAULT_N_POINTS)}
    try:
        return CropSpec.from_dict(d, where=str(where))
    except CropError as exc:
        raise TrainError(str(exc)) from exc


def run_crop_spec(run: str | Path):
    """The CropSpec of a trained run (directory: its config.json, no weights read; ``.pt``: the
    checkpoint)."""
    from annotator.model.crop import CropError, CropSpec

    run = Path(run)
    cfg = run / "config.json"
    if run.is_dir() and cfg.is_file():
        try:
            crop = json.loads(cfg.read_text()).get("crop")
        except (OSError, ValueError, AttributeError) as exc:
            raise TrainError(f"{cfg}: unreadable run config ({exc})") from exc
        if crop is not None:
            try:
                return CropSpec.from_dict(crop, where=str(cfg))
            except CropError as exc:
                raise TrainError(str(exc)) from exc
    path = _checkpoint_path(run)
    return checkpoint_crop_spec(load_checkpoint(path), path)


def crop_spec_of(path: str | Path):
    """The CropSpec of a training set (``.h5``, from its attributes) or of a trained run (a run
    directory or its ``.pt``, as trained). For the labeling app: draw ``crop_spec_of(p).radius_m``.

    Reads no weights; raises an AnnotatorError naming the file where it holds no spec.
    """
    path = Path(path)
    if path.is_dir() or path.suffix == ".pt":
        return run_crop_spec(path)
    from annotator.model.trainset import read_crop_spec

    return read_crop_spec(path)

def _check_same_network(theirs, ours, what: str) -> None:
    """TrainError naming the differences when two NetConfigs do not share one weight layout."""
    keys = ("arch", "mlp", "fc", "p0_head", "members")
    a, b = theirs.as_dict(), ours.as_dict()
    diff = [f"{k} {a[k]} there, {b[k]} here" for k in keys if a[k] != b[k]]
    if diff:
        raise TrainError(f"{what}: a different network ({', '.join(diff)}); "
                         "train with the same --arch/--width/--fc/--p0-head")


def _evaluate_loss(model, ts, idx, cfg, scale, device) -> tuple[float, float, float]:
    """(loss, position MAE m, angle MAE deg) on the fixed exported samples ``idx``."""
    import torch

    from annotator.geometry import compare_planes, summarize_errors
    from annotator.model.network import decode

    model.eval()
    losses, preds = [], []
    with torch.inference_mode():
        for s in range(0, len(idx), 64):
            b = idx[s: s + 64]
            pts, lab = ts.batch(b)
            raw = model(torch.from_numpy(pts).to(device))
            t = torch.from_numpy(lab).to(device)
            losses.append(float(plane_loss(raw, t, scale, cfg.nz_weight, cfg.p0_loss, cfg.nz_loss)) * len(b))
            preds.append(decode(raw, scale).cpu().numpy())
    model.train()
    pred = np.concatenate(preds)
    summ = summarize_errors(*compare_planes(pred, ts.labels(idx)))
    return sum(losses) / len(idx), summ.position_mae_m, summ.angle_mae_deg


LOG_FIELDS = ["epoch", "train_loss", "val_loss", "val_position_mae_m", "val_angle_mae_deg", "lr", "seconds"]


def train(trainset: str | Path, out: str | Path, cfg: TrainConfig | None = None, resume: bool = False,
          overwrite: bool = False, progress: bool = True) -> dict:
    """Train on the ``train`` split of ``trainset``, validate on ``val``; returns a summary dict."""
    import torch
    import torch.distributed as dist
    from tqdm import tqdm

    from annotator.model.data import Augment, load_trainset
    from annotator.model.network import build_network, decode, mirror_pair_mean

    cfg = cfg or TrainConfig()
    cfg.validate()
    if cfg.net.members > 1:
        raise TrainError("an ensemble (members > 1) is trained by annotator.model.members.train_members, "
                         "one run per member")
    world = int(os.environ.get("WORLD_SIZE", "1"))
    rank = int(os.environ.get("RANK", "0"))
    distributed = world > 1
    device = cfg.device
    try:
        torch.device(device)
    except (RuntimeError, TypeError) as exc:
        raise TrainError(f"--device {device!r} is not a torch device (cpu, cuda or cuda:N)") from exc
    if device.startswith("cuda"):
        if not torch.cuda.is_available():
            raise TrainError("--device cuda asked for, but torch sees no CUDA device")
        if distributed:
            local = int(os.environ.get("LOCAL_RANK", "0"))
            device = f"cuda:{local}"
            torch.cuda.set_device(local)
    if distributed and not dist.is_initialized():
        dist.init_process_group("nccl" if device.startswith("cuda") else "gloo")
    set_threads(cfg.threads, default=1)
    torch.manual_seed(cfg.seed)
    if not device.startswith("cuda"):
        torch.use_deterministic_algorithms(True)

    ts = load_trainset(trainset)
    tr = ts.indices("train")
    va = ts.indices("val")
    if len(tr) < 2:
        raise TrainError(f"{trainset}: the train split has {len(tr)} samples; need at least 2")
    out = Path(out)
    last_path = out / "last.pt"
    scale = float(ts.radius_m)
    try:
        net = cfg.net_dict(scale)
        model = build_network(net).to(device)
    except ValueError as exc:  # a bad width, head or dropout from the command line
        raise TrainError(f"network settings: {exc}") from exc
    teacher = None
    if cfg.teacher:
        with torch.random.fork_rng(devices=[]):  # building it draws initial weights: not from the run's stream
            teacher, _ = load_model(cfg.teacher, device=device)
        if not math.isclose(teacher.config.scale, scale, rel_tol=1e-6):
            raise TrainError(f"--teacher {cfg.teacher}: its crops have a radius of {teacher.config.scale} m, "
                             f"the training set's {scale} m")
        teacher.requires_grad_(False)
    if cfg.init_from:
        init, _ = load_model(cfg.init_from, device=device)
        _check_same_network(init.config, model.config, f"--init-from {cfg.init_from}")
        model.load_state_dict(init.state_dict())
    if rank == 0:
        if last_path.exists() and not (resume or overwrite):
            raise TrainError(f"{out} already holds a run; pass --resume to continue it or --overwrite")
        try:
            out.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise TrainError(f"{out}: cannot create the run directory ({exc})") from exc
    opt = torch.optim.AdamW(model.parameters(), lr=cfg.lr, weight_decay=cfg.weight_decay)
    start, history, best_val = 0, [], math.inf
    if resume and last_path.exists():
        ck = load_checkpoint(last_path, device)
        _check_same_network(NetConfig.from_dict(ck["net"]), model.config, f"--resume {out}")
        model.load_state_dict(ck["model"])
        opt.load_state_dict(ck["optimizer"])
        start, history, best_val = ck["epoch"] + 1, ck["history"], ck["best_val"]
    ddp = model
    if distributed:
        from torch.nn.parallel import DistributedDataParallel

        ddp = DistributedDataParallel(model, device_ids=[device] if device.startswith("cuda") else None)
    aug = Augment(jitter_m=min(cfg.jitter_m, ts.jitter_m), mirror=cfg.mirror, resample=cfg.resample)
    if not (aug.jitter_m > 0 or aug.mirror or aug.resample):
        aug = None  # no augmentation: train on the exported fixed samples
    # the full arch's P0 network gets its own crops, jittered less (docs/model.md: P0 is more
    # precise on crops centred like the test crops; the normal gains from the wider jitter)
    aug_p = None
    if aug is not None and cfg.net.arch == "full" and cfg.p0_jitter_m != cfg.jitter_m:
        aug_p = Augment(jitter_m=min(cfg.p0_jitter_m, ts.jitter_m), mirror=cfg.mirror, resample=cfg.resample)
    per_rank = max(2, cfg.batch_size // world)
    crop = ts.spec.as_dict()  # the run inherits the set's crop spec
    meta = {"config": cfg.as_dict(), "trainset": str(trainset),
            "crop": crop, "n_train": int(len(tr)), "n_val": int(len(va)), "world_size": world}
    if rank == 0:
        from annotator.atomic import atomic_write

        with atomic_write(out / "config.json", "w", encoding="utf-8") as fh:
            fh.write(json.dumps(meta, indent=2))
        if start == 0:
            with open(out / "log.csv", "w", newline="") as fh:
                csv.writer(fh).writerow(LOG_FIELDS)

    def save(path: Path, epoch: int, full: bool) -> None:
        d = {"model": model.state_dict(), "net": net, "epoch": epoch, "meta": meta, "crop": crop,
             "radius_m": ts.radius_m, "n_points": ts.n_points}
        if full:
            d.update(optimizer=opt.state_dict(), history=history, best_val=best_val)
        tmp = path.with_name(path.name + ".tmp")
        torch.save(d, tmp)
        tmp.replace(path)

    show = progress and rank == 0
    lines = show and not sys.stderr.isatty()  # a log file or CI: one line per epoch, no bar
    bar = tqdm(range(start, cfg.epochs), desc="train", unit="epoch", disable=not show or lines,
               initial=start, total=cfg.epochs)
    model.train()
    for epoch in bar:
        t0 = time.perf_counter()
        for g in opt.param_groups:
            g["lr"] = cfg.lr * _lr_factor(epoch, cfg)
        perm = np.random.default_rng([cfg.seed, epoch]).permutation(tr)
        n_batches = len(perm) // (per_rank * world)
        if n_batches == 0:
            n_batches = 1
        rng = np.random.default_rng([cfg.seed, epoch, rank, 7])
        # the P0 crops' stream is seeded alike, so that each branch trains exactly as it would
        # in a run with its jitter for both
        rng_p = np.random.default_rng([cfg.seed, epoch, rank, 7])
        tot, cnt = 0.0, 0
        for b in range(n_batches):
            chunk = perm[b * per_rank * world: (b + 1) * per_rank * world]
            mine = chunk[rank::world]
            if len(mine) < 2:
                mine = perm[rank: rank + 2] if len(perm) >= rank + 2 else perm[:2]
            pts, lab = ts.batch(mine, rng, aug)
            x = torch.from_numpy(pts).to(device)
            xp = None
            if aug_p is not None:
                pts_p, lab_p = ts.batch(mine, rng_p, aug_p)
                xp = torch.from_numpy(pts_p).to(device)
                lab = np.concatenate([lab_p[:, :3], lab[:, 3:]], axis=1)
            if cfg.mirror_pairs:  # the loss on the mean of each crop's and its mirror's prediction
                raw = mirror_pair_mean(ddp, x, xp)
            elif cfg.pairs_normal():  # the same for the normal network only (full arch)
                raw = ddp(x, p0_points=xp, normal_pairs=True)
            else:
                raw = ddp(x) if xp is None else ddp(x, p0_points=xp)
            loss = plane_loss(raw, torch.from_numpy(lab).to(device), scale, cfg.nz_weight, cfg.p0_loss, cfg.nz_loss)
            if teacher is not None:  # distillation: the teacher's plane for the same crops as a second target
                with torch.no_grad():
                    if xp is None:
                        t_raw = teacher(x)
                    elif teacher.config.arch == "full":
                        t_raw = teacher(x, p0_points=xp)
                    else:  # one shared network: its P0 from the P0 crops, its normal from the others
                        t_raw = torch.cat([teacher(xp)[:, :3], teacher(x)[:, 3:]], dim=1)
                    taught = decode(t_raw, scale)
                w = cfg.teacher_weight
                loss = (1 - w) * loss + w * plane_loss(raw, taught, scale, cfg.nz_weight, cfg.p0_loss, cfg.nz_loss)
            opt.zero_grad(set_to_none=True)
            loss.backward()
            opt.step()
            tot += float(loss.detach()) * len(mine)
            cnt += len(mine)
        train_loss = tot / max(cnt, 1)
        if rank == 0:
            if len(va):
                vl, vp, vang = _evaluate_loss(model, ts, va, cfg, scale, device)
            else:
                vl, vp, vang = math.nan, math.nan, math.nan
            row = {"epoch": epoch, "train_loss": train_loss, "val_loss": vl, "val_position_mae_m": vp,
                   "val_angle_mae_deg": vang, "lr": opt.param_groups[0]["lr"], "seconds": time.perf_counter() - t0}
            history.append(row)
            with open(out / "log.csv", "a", newline="") as fh:
                csv.writer(fh).writerow([row[k] for k in LOG_FIELDS])
            if len(va) and vl < best_val:
                best_val = vl
                save(out / "best.pt", epoch, full=False)
            save(last_path, epoch, full=True)
            post = {"loss": f"{train_loss:.4f}"}
            if len(va):
                post.update(val=f"{vl:.4f}", pos=f"{vp * 1000:.1f}mm", ang=f"{vang:.1f}°")
            if lines:
                print(f"train epoch {epoch + 1}/{cfg.epochs}: " + " ".join(f"{k} {v}" for k, v in post.items())
                      + f" ({row['seconds']:.1f} s)", file=sys.stderr, flush=True)
            else:
                bar.set_postfix(post)
    if rank == 0:
        if not len(va):
            save(out / "best.pt", cfg.epochs - 1, full=False)
        if history:
            from annotator.figures import loss_curve_figure

            loss_curve_figure(history, out / "loss.png")
    if distributed:
        dist.barrier()
    secs = [h["seconds"] for h in history]
    with torch.no_grad():
        checksum = float(sum(p.double().sum() for p in model.parameters()))
    return {"param_checksum": checksum, "out": str(out), "epochs": cfg.epochs, "n_train": int(len(tr)), "n_val": int(len(va)),
            "best_val_loss": best_val, "seconds_per_epoch": float(np.mean(secs)) if secs else math.nan,
            "seconds_total": float(np.sum(secs)) if secs else 0.0}
