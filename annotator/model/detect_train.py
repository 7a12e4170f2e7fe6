"""Training the ear-centre detector from a store's own ROIs (``annotator train-detector``).

**What it learns from** (:func:`select_frames`). ``rois``:

- ``labeled`` (default): ROIs with a decided label (status ok or unsure; of ``annotator`` /
  ``round`` where given) are ears; a person looked at them;
- ``references``: ROIs with a reference plane (the synthetic generator's ears);
- ``all``: every ROI, except those a detector proposed (provenance ``model:*``) that nobody
  labelled.

A frame with at least one such ear is a training frame; everywhere else on it counts as
background, except around its other ROIs (not decided, skipped, a detector's), which are left
out of the loss (neither ear nor background). Frames without ROIs are background only when
named in ``negatives`` (marked as having no ear): an unlabelled frame may hold ears nobody
marked. Unorganized frames (no pixel grid) are skipped with a notice naming them.

**Targets** (CenterNet): per ear, a Gaussian bump on the heat-map at its centre's pixel
(sigma 1.5 cells at 1.5 m, scaled with the apparent size), the sub-cell offset and the depth
offset (behind the nearest surface around the centre's pixel:
:func:`annotator.model.detector.center_from_window`, as decoded) at its peak cell. Loss: the
penalty-reduced focal loss on the heat-map plus L1 on the offsets, per ear.

**Augmentation**, drawn per sample: the scene moved away or closer (points x k, k 0.8-1.25 log-
uniform, the image shrunk by 1/k) and an extra image zoom (0.9-1.1), a shift (up to 12 % of
each side), a horizontal flip (x mirrored), depth noise along each pixel's ray (sigma 0-4 mm),
dropped pixels (0-5 %), a cut-out rectangle away from the ears, brightness / contrast / colour
gains, and no colour at all (20 % of the samples, so the detector also works without colour).

The sample is made by :func:`annotator.model.detect_augment.augment_sample`.

**Clutter** (:mod:`annotator.model.detect_clutter`): 7 samples in 10 (``clutter``) get random objects (walls,
boxes, spheres, cylinders, some skin-coloured) drawn in, never in front of an ear: a store of
heads on a belt alone teaches that anything sticking out is an ear.

**Cost**: each sample is a 128x160 window of the input grid (around an ear 3 times in 4), and the
batches are made by ``workers`` forked processes (default 1: the second core of a 2-core
machine) while the step runs; the batches are the same either way (each is seeded by (seed,
epoch, step)), so a run is deterministic on CPU for one seed. One torch thread by default.

The weights saved are the mean of the weights at the end of each of the last ``average``
(a quarter) of the epochs (stochastic weight averaging; not with batch norm, whose statistics
would not match them).

Then the 3D second stage (``refine``, :mod:`annotator.model.detect_refine_train`) is trained on
the same frames with the trained heat-map network's peaks; ``heat_from`` keeps another run's
heat-map network and trains only that stage.

The run holds ``detector.pt`` (both networks), ``config.json``, ``log.csv`` and ``loss.png``.
"""

from __future__ import annotations

import csv
import json
import math
import sys
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

from annotator.errors import AnnotatorError
from annotator.model.detector import DetectError, organized_grid, pinhole
from annotator.store.provenance import is_model_made
from annotator.store.status import PLANE_STATUSES

__all__ = ["ROI_SOURCES", "DetectTrainConfig", "FrameTargets", "select_frames", "train_detector"]

ROI_SOURCES = ("labeled", "references", "all")
_SIGMA_CELLS = 1.5
_MAX_DZ = 3.0  # depth-offset targets beyond 3 units (15 cm) are left out
_LOG_FIELDS = ["epoch", "loss", "heat_loss", "offset_loss", "lr", "seconds"]


@dataclass
class DetectTrainConfig:
    """Training settings; the defaults are the recipe measured in docs/detector.md."""

    epochs: int = 150
    batch_size: int = 8
    lr: float = 3e-3
    weight_decay: float = 1e-4
    warmup_epochs: int = 3
    widths: tuple[int, int, int] = (16, 32, 64)
    sub: int = 2
    norm: str = "none"
    center: str = "median"
    reg_radius: int = 1
    offset_weight: float = 1.0
    augment: bool = True
    crop: tuple[int, int] = (128, 160)
    workers: int = 1
    average: float = 0.25
    clutter: float = 0.7
    refine: bool = True
    refine_epochs: int = 20
    seed: int = 0
    threads: int = 0
    name: str = ""
    extra: dict = field(default_factory=dict)

    def validate(self) -> None:
        for key, ok, want in (("epochs", self.epochs >= 1, "at least 1"), ("batch_size", self.batch_size >= 1, "at least 1"),
                              ("lr", math.isfinite(self.lr) and self.lr > 0, "a positive number"),
                              ("threads", self.threads >= 0, "0 (automatic) or more")):
            if not ok:
                raise DetectError(f"--{key.replace('_', '-')} must be {want}, got {getattr(self, key)}")


@dataclass
class FrameTargets:
    """One training frame: ``ears`` (k, 3) and ``ignore`` (m, 3) centres, m camera frame;
    ``ear_ids`` the ROI ids of the ears."""

    frame_id: str
    ears: np.ndarray
    ignore: np.ndarray
    ear_ids: tuple[str, ...] = ()


def select_frames(store, rois: str = "labeled", annotator: str | None = None, round: int | None = None,
                  negatives: tuple[str, ...] = ()) -> tuple[list[FrameTargets], list[str]]:
    """(training frames, ids of the unorganized frames skipped); see the module docstring."""
    if rois not in ROI_SOURCES:
        raise DetectError(f"unknown --rois {rois!r} ({', '.join(ROI_SOURCES)})")
    if rois != "labeled" and (annotator is not None or round is not None):
        raise DetectError("--annotator/--round select labels: they go with --rois labeled")
    known = set(store.frame_ids())
    bad = [f for f in negatives if f not in known]
    if bad:
        raise DetectError(f"--negatives: no frame {bad[0]!r} in {store.path}")
    if rois == "labeled":
        ok = {(d.frame_id, d.roi_id) for d in store.demonstrations(annotator=annotator, round=round)
              if d.status in PLANE_STATUSES}
    elif rois == "references":
        ok = {(r.frame_id, r.roi_id) for r in store.references()}
    else:
        decided = {(d.frame_id, d.roi_id) for d in store.demonstrations() if d.status in PLANE_STATUSES}
        ok = {(r.frame_id, r.roi_id) for r in store.rois()
              if not is_model_made(r.provenance) or (r.frame_id, r.roi_id) in decided}
    by_frame: dict[str, list] = {}
    for r in store.rois():
        by_frame.setdefault(r.frame_id, []).append(r)
    out, skipped, neg = [], [], set(negatives)
    for fid in store.frame_ids():
        info = store.frame_info(fid)
        rs = by_frame.get(fid, [])
        ear_rois = [r for r in rs if (fid, r.roi_id) in ok and np.all(np.isfinite(r.center))]
        ears = [r.center for r in ear_rois]
        if not ears and not (fid in neg and not rs):
            continue
        if not info.has_cloud or info.shape is None:
            skipped.append(fid)
            continue
        ign = [r.center for r in rs if (fid, r.roi_id) not in ok and np.all(np.isfinite(r.center))]
        out.append(FrameTargets(fid, np.array(ears, float).reshape(-1, 3), np.array(ign, float).reshape(-1, 3),
                                tuple(r.roi_id for r in ear_rois)))
    return out, skipped


class _Frames:
    """The training frames in memory on the detector's input grid, with their ears' pixels."""

    def __init__(self, store, targets: list[FrameTargets], sub: int) -> None:
        self.grids, self.colors, self.items, self.intr, self.ignore = [], [], [], [], []
        for t in targets:
            self.ignore.append(t.ignore.copy())
            frame = store.load_frame(t.frame_id)
            pts, cols = organized_grid(frame, f"frame {t.frame_id}")
            fx, fy, cx, cy = pinhole(frame)
            self.intr.append((fx / sub, fy / sub, cx / sub, cy / sub))
            self.grids.append(np.ascontiguousarray(pts[::sub, ::sub]))
            self.colors.append(None if cols is None else np.ascontiguousarray(cols[::sub, ::sub]))

            def pix(c: np.ndarray) -> np.ndarray:  # (k, 3) -> (k, 3): u, v on the grid, z
                c = c.reshape(-1, 3)
                z = np.maximum(c[:, 2], 1e-3)
                return np.stack([(fx * c[:, 0] / z + cx) / sub, (fy * c[:, 1] / z + cy) / sub, c[:, 2]], axis=1)

            self.items.append((t.ears.copy(), pix(t.ears), pix(t.ignore)))


def _targets(grid, ears, ep, ip, ho: int, wo: int, center: str = "median", reg_radius: int = 1):
    """Heat-map (ho, wo), loss weight (ho, wo), and per ear the offset and depth targets
    (row, col, du, dv, dz, weight) of the cells within ``reg_radius`` of its peak cell: decoded
    from any of them, the offset leads to the same pixel and so the same depth reference; the
    weight falls off as a Gaussian of 1 cell from the centre (1 at the centre's own position)."""
    from annotator.model.detect_net import DZ_SCALE_M, OUT_STRIDE
    from annotator.model.detector import center_from_window

    heat = np.zeros((ho, wo), np.float32)
    weight = np.ones((ho, wo), np.float32)
    yy, xx = np.mgrid[0:ho, 0:wo].astype(np.float32)
    regs = []
    for c, (u, v, z) in zip(ears, ep):
        cu, cv = u / OUT_STRIDE, v / OUT_STRIDE
        i, j = int(round(cv)), int(round(cu))
        s = np.clip(_SIGMA_CELLS * z * 1.5 / max(c[2], 0.3), 0.8, 4.0)
        if not (0 <= i < ho and 0 <= j < wo):  # outside the window: its visible part is no background
            weight[(xx - cu) ** 2 + (yy - cv) ** 2 <= (3 * s) ** 2] = 0.0
            continue
        heat = np.maximum(heat, np.exp(-((xx - cu) ** 2 + (yy - cv) ** 2) / (2 * s * s)))
        heat[i, j] = 1.0
        m = center_from_window(grid, u, v, how=center)
        dz = np.nan if m is None else (c[2] - m[2]) / DZ_SCALE_M
        if abs(dz) > _MAX_DZ:  # the reference lies on something else (the belt behind): no target
            dz = np.nan
        for di in range(-reg_radius, reg_radius + 1):
            for dj in range(-reg_radius, reg_radius + 1):
                a, b = i + di, j + dj
                if 0 <= a < ho and 0 <= b < wo:
                    w = math.exp(-((a - cv) ** 2 + (b - cu) ** 2) / 2.0)
                    regs.append((a, b, float(cu - b), float(cv - a), float(dz), w))
    for u, v, z in ip:
        cu, cv = u / OUT_STRIDE, v / OUT_STRIDE
        r = 3.0 * np.clip(_SIGMA_CELLS * z, 0.8, 4.0)
        weight[(xx - cu) ** 2 + (yy - cv) ** 2 <= r * r] = 0.0
    return heat, weight, regs


def _loss(out, heat, weight, regs, offset_weight: float):
    """(total, heat part, offset part): the focal loss and the L1 offsets (the weighted mean
    over the regression cells of every ear)."""
    import torch

    p = torch.sigmoid(out[:, 0]).clamp(1e-4, 1 - 1e-4)
    pos = heat.eq(1.0).float()
    neg_w = (1 - heat) ** 4 * weight
    lh = -(pos * (1 - p) ** 2 * torch.log(p) + (1 - pos) * neg_w * p ** 2 * torch.log(1 - p)).sum()
    n = max(1.0, float(pos.sum()))
    rows = [(b, *r) for b, rs in enumerate(regs) for r in rs]
    if rows:
        t = torch.tensor(rows, dtype=out.dtype)
        bi, ii, jj = (t[:, k].long() for k in range(3))
        w = t[:, 6]
        sel = out[bi, 1:4, ii, jj]
        dz_ok = torch.isfinite(t[:, 5])
        l1 = (sel[:, 0] - t[:, 3]).abs() + (sel[:, 1] - t[:, 4]).abs()
        l1 = l1 + torch.where(dz_ok, (sel[:, 2] - torch.nan_to_num(t[:, 5])).abs(), torch.zeros_like(l1))
        lo = (w * l1).sum() / w.sum()
    else:
        lo = out.new_zeros(())
    lh = lh / n
    return lh + offset_weight * lo, lh, lo


def _batch(frames: _Frames, idx, rng, cfg: DetectTrainConfig):
    """(features (B, N_FEATURES, h, w), heat (B, ho, wo), weight (B, ho, wo), per-ear targets)."""
    import torch

    from annotator.model.detect_augment import augment_sample
    from annotator.model.detect_net import OUT_STRIDE, features

    grids, cols, heats, weights, regs = [], [], [], [], []
    for i in idx:
        ears, ep, ip = frames.items[i]
        g, c, e, ep2, ip2 = augment_sample(frames.grids[i], frames.colors[i], frames.intr[i], ears, ep, ip, rng, cfg.augment,
                                     tuple(cfg.crop) if cfg.crop else None, cfg.clutter)
        h, w = g.shape[:2]
        ho, wo = -(-h // OUT_STRIDE), -(-w // OUT_STRIDE)
        hm, wt, rg = _targets(g, e, ep2, ip2, ho, wo, cfg.center, cfg.reg_radius)
        grids.append(g)
        cols.append(np.zeros_like(g) if c is None else c)
        heats.append(hm)
        weights.append(wt)
        regs.append(rg)
    t = lambda a: torch.from_numpy(np.stack(a))  # noqa: E731
    return features(t(grids), t(cols)), t(heats), t(weights), regs


class _Steps:
    """Step ``it`` -> its batch: the frames of epoch ``it // steps`` in a permutation seeded by
    (seed, epoch), augmented with a generator seeded by (seed, epoch, step): the same batches
    whether made here or in a worker process (a torch Dataset, one batch per item)."""

    def __init__(self, frames: _Frames, cfg: DetectTrainConfig, steps: int) -> None:
        self.frames, self.cfg, self.steps = frames, cfg, steps

    def __len__(self) -> int:
        return self.cfg.epochs * self.steps

    def __getitem__(self, it: int):
        epoch, b = divmod(int(it), self.steps)
        n, bs = len(self.frames.grids), self.cfg.batch_size
        perm = np.random.default_rng([self.cfg.seed, epoch]).permutation(n)
        idx = perm[b * bs:(b + 1) * bs]
        if len(idx) < 2 and n >= 2:  # a last batch of one: make it two
            idx = np.concatenate([idx, perm[:2 - len(idx)]])
        return _batch(self.frames, idx, np.random.default_rng([self.cfg.seed, epoch, b]), self.cfg)


def _loader(frames: _Frames, cfg: DetectTrainConfig, steps: int):
    """The batches in order; with ``cfg.workers`` made by that many forked processes ahead of
    the training step (augmentation costs about as much as the step itself)."""
    if cfg.workers <= 0:
        ds = _Steps(frames, cfg, steps)
        return (ds[i] for i in range(len(ds)))
    import multiprocessing

    from torch.utils.data import DataLoader

    return DataLoader(_Steps(frames, cfg, steps), batch_size=None, shuffle=False, num_workers=cfg.workers,
                      multiprocessing_context=multiprocessing.get_context("fork"), prefetch_factor=4)


def train_detector(store_path: str | Path, out: str | Path, cfg: DetectTrainConfig | None = None, *,
                   rois: str = "labeled", annotator: str | None = None, round: int | None = None,
                   negatives: tuple[str, ...] = (), overwrite: bool = False, progress: bool = True,
                   heat_from: str | Path | None = None) -> dict:
    """Train a detector on ``store_path``'s ROIs (see the module docstring) into run ``out``.

    ``heat_from``: a detector run whose heat-map network to keep as it is (its sub-sampling and
    centre reference too); only the second stage is trained (``cfg.refine``)."""
    import torch

    from annotator.atomic import atomic_write
    from annotator.model.detect_net import DetectorConfig
    from annotator.model.train import set_threads
    from annotator.store import LabelStore

    cfg = cfg or DetectTrainConfig()
    cfg.validate()
    out = Path(out)
    if (out / "detector.pt").exists() and not overwrite:
        raise DetectError(f"{out} already holds a detector; pass --overwrite to replace it")
    if not Path(store_path).exists():
        raise DetectError(f"{store_path}: no such store")
    base = None
    if heat_from is not None:
        from annotator.model.detector import load_detector

        if not cfg.refine:
            raise DetectError("--heat-from keeps a run's heat-map network and trains the second stage: not with --no-refine")
        base = load_detector(heat_from)
    net_cfg = base[0].config if base else DetectorConfig(cfg.widths, cfg.sub, cfg.norm, cfg.center)
    with LabelStore(store_path, readonly=True) as store:
        targets, skipped = select_frames(store, rois, annotator, round, negatives)
        if skipped:
            print(f"annotator: {len(skipped)} unorganized frames skipped (the detector needs a pixel grid): "
                  f"{', '.join(skipped[:10])}{' ...' if len(skipped) > 10 else ''}", file=sys.stderr)
        if not targets:
            hint = (" (a store without labels: --rois references or --rois all learns from its ROIs as they are)"
                    if rois == "labeled" else "")
            raise DetectError(f"{store_path}: no organized frame with an ROI to learn from (--rois {rois}){hint}")
        frames = _Frames(store, targets, net_cfg.sub)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise DetectError(f"{out}: cannot create the run directory ({exc})") from exc
    set_threads(cfg.threads, default=1)
    torch.manual_seed(cfg.seed)
    torch.use_deterministic_algorithms(True)
    n = len(targets)
    name = cfg.name or out.resolve().name
    meta = {"config": {**asdict(cfg), "widths": list(cfg.widths)}, "store": str(store_path), "rois": rois,
            "annotator": annotator, "round": round, "negatives": list(negatives), "n_frames": n,
            "n_ears": int(sum(len(t.ears) for t in targets)), "n_negative_frames": int(sum(len(t.ears) == 0 for t in targets)),
            "skipped_unorganized": skipped}
    if base is not None:  # what the kept heat-map network was trained on, and how
        meta["heat_from"] = {"run": str(heat_from), "name": base[1].get("name"), "meta": base[1].get("meta")}
    with atomic_write(out / "config.json", "w", encoding="utf-8") as fh:
        fh.write(json.dumps({**meta, "net": net_cfg.as_dict(), "name": name}, indent=2))
    t_start, cpu_start = time.perf_counter(), time.process_time()
    if base is None:
        model, history = _train_heat(frames, net_cfg, cfg, progress)
    else:
        model, history = base[0], list(base[1].get("history", []))
    model.eval()
    ck = {"kind": "detector", "net": net_cfg.as_dict(), "model": model.state_dict(), "name": name, "meta": meta,
          "history": history}
    if cfg.refine:
        from annotator.model.detect_refine import RefineConfig
        from annotator.model.detect_refine_train import train_refiner

        rcfg = RefineConfig(epochs=cfg.refine_epochs, seed=cfg.seed)
        refiner, info = train_refiner(frames, model, rcfg, cfg.clutter, progress)
        ck["refiner"] = {"net": {"widths": list(rcfg.widths), "fc": rcfg.fc}, "model": refiner.state_dict(),
                         "meta": info}
    seconds, cpu = time.perf_counter() - t_start, time.process_time() - cpu_start
    tmp = out / "detector.pt.tmp"
    torch.save(ck, tmp)
    tmp.replace(out / "detector.pt")
    with open(out / "log.csv", "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(_LOG_FIELDS)
        for h in history:
            w.writerow([h[k] for k in _LOG_FIELDS])
    try:
        from annotator.figures import detector_loss_figure

        if history:
            detector_loss_figure(history, out / "loss.png")
    except ImportError:  # pragma: no cover - matplotlib is a dependency; the run stands without the plot
        pass
    return {"out": str(out), "name": name, "epochs": cfg.epochs if base is None else 0, "n_frames": n,
            "n_ears": meta["n_ears"], "n_negative_frames": meta["n_negative_frames"], "skipped": skipped,
            "seconds": seconds, "cpu_seconds": cpu}


def _train_heat(frames: _Frames, net_cfg, cfg: DetectTrainConfig, progress: bool):
    """(the trained heat-map network, its per-epoch history)."""
    import torch

    from annotator.model.detect_net import CenterNet

    model = CenterNet(net_cfg)
    opt = torch.optim.AdamW(model.parameters(), lr=cfg.lr, weight_decay=cfg.weight_decay)
    steps = max(1, math.ceil(len(frames.grids) / cfg.batch_size))
    history = []
    lines = progress and not sys.stderr.isatty()
    model.train()
    warm = cfg.warmup_epochs * steps
    avg_from = cfg.epochs if cfg.norm == "bn" else min(cfg.epochs - 1, int(cfg.epochs * (1 - cfg.average)))
    avg = [torch.zeros_like(p) for p in model.parameters()]
    t0, sums = time.perf_counter(), np.zeros(3)
    for it, (feats, heat, weight, regs) in enumerate(_loader(frames, cfg, steps)):
        epoch, b = divmod(it, steps)
        frac = (it + 1) / (warm + 1) if it < warm else 0.02 + 0.98 * 0.5 * (
            1 + math.cos(math.pi * (it - warm) / max(1, cfg.epochs * steps - warm)))
        for g in opt.param_groups:
            g["lr"] = cfg.lr * frac
        loss, lh, lo = _loss(model(feats), heat, weight, regs, cfg.offset_weight)
        opt.zero_grad(set_to_none=True)
        loss.backward()
        opt.step()
        sums += [float(loss.detach()), float(lh.detach()), float(lo.detach())]
        if b < steps - 1:
            continue
        row = {"epoch": epoch, "loss": float(sums[0] / steps), "heat_loss": float(sums[1] / steps),
               "offset_loss": float(sums[2] / steps), "lr": float(opt.param_groups[0]["lr"]),
               "seconds": time.perf_counter() - t0}
        history.append(row)
        t0, sums = time.perf_counter(), np.zeros(3)
        if epoch >= avg_from:  # the mean of the last epochs' weights (stochastic weight averaging)
            k = epoch - avg_from
            with torch.no_grad():
                for a, p in zip(avg, model.parameters()):
                    a.mul_(k / (k + 1)).add_(p.detach(), alpha=1 / (k + 1))
        if progress and (lines or epoch == cfg.epochs - 1 or epoch % 10 == 0):
            print(f"train-detector epoch {epoch + 1}/{cfg.epochs}: loss {row['loss']:.4f} "
                  f"(heat {row['heat_loss']:.4f}, offsets {row['offset_loss']:.4f}; {row['seconds']:.1f} s)",
                  file=sys.stderr, flush=True)
    if avg_from < cfg.epochs:
        with torch.no_grad():
            for a, p in zip(avg, model.parameters()):
                p.copy_(a)
    return model.eval(), history
