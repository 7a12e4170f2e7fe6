"""Training the detector's 3D second stage (:mod:`annotator.model.detect_refine`): candidates
from augmented training frames, then the PointNet on them. See that module for what it learns."""

from __future__ import annotations

import math
import sys
import time

import numpy as np
import torch
from torch import nn

from annotator.model.detect_refine import MIN_POINTS, POSITIVE_M, RADIUS_M, RefineConfig, RefineNet, crop_points

__all__ = ["train_refiner"]

_POOL_MARGIN_M = 0.03


def _candidates(peaks: list[np.ndarray], ears: np.ndarray, ignore: np.ndarray, valid: np.ndarray,
                rng: np.random.Generator) -> list[tuple[np.ndarray, np.ndarray | None]]:
    """[(candidate centre, target ear centre or None for a negative)] of one augmented frame."""
    cands = list(peaks)
    for e in ears:
        ray = e / max(np.linalg.norm(e), 1e-6)
        for _ in range(3):
            cands.append(e + ray * rng.uniform(-0.07, 0.07) + rng.normal(0, 0.015, 3))
    if len(valid):
        cands += [valid[k].astype(np.float64) for k in rng.integers(0, len(valid), 2)]
    out = []
    for c in cands:
        de = np.linalg.norm(ears - c, axis=1) if len(ears) else np.zeros(0)
        if len(de) and de.min() <= POSITIVE_M:
            out.append((c, ears[int(np.argmin(de))]))
        elif len(ignore) and np.linalg.norm(ignore - c, axis=1).min() <= POSITIVE_M:
            continue
        else:
            out.append((c, None))
    return out


def _bank(frames, heat_model, cfg: RefineConfig, clutter: float, progress: bool):
    """The training candidates: (centres (N, 3), targets (N, 3) NaN for negatives, pools of
    points (list of (m, 3) float32 within ``RADIUS_M`` + margin of each centre))."""
    from annotator.model.detect_augment import augment_sample
    from annotator.model.detector import decode_peaks, heat_output

    rng = np.random.default_rng([cfg.seed, 11])
    centres, targets, pools = [], [], []
    r = RADIUS_M + _POOL_MARGIN_M
    n = len(frames.grids)
    t0 = time.perf_counter()
    for a in range(cfg.augmentations):
        for i in range(n):
            ears, ep, ip = frames.items[i]
            g, col, e, _, _ = augment_sample(frames.grids[i], frames.colors[i], frames.intr[i], ears, ep, ip, rng,
                                               True, None, clutter)
            ign = _ignored_centres(frames.ignore[i], e, ears)
            out = heat_output(heat_model, g, col)
            peaks = [d.center for d in decode_peaks(out, g, 1, heat_model.config.center, 0.1)]
            valid = g.reshape(-1, 3)
            valid = valid[np.all(np.isfinite(valid), axis=1)]
            for c0, t in _candidates(peaks, e, ign, valid, rng):
                d = valid - c0.astype(np.float32)
                pool = valid[np.einsum("ij,ij->i", d, d) <= r * r]
                if len(pool) < MIN_POINTS:
                    continue
                centres.append(c0)
                targets.append(np.full(3, np.nan) if t is None else t)
                pools.append(pool)
        if progress:
            print(f"train-detector refiner: candidates {a + 1}/{cfg.augmentations}: {len(centres)} "
                  f"({time.perf_counter() - t0:.0f} s)", file=sys.stderr, flush=True)
    return np.array(centres), np.array(targets), pools


def _ignored_centres(ignore0: np.ndarray, ears_aug: np.ndarray, ears0: np.ndarray) -> np.ndarray:
    """The ignored ROIs' centres (m, 3) in an augmented frame: the augmentation scales the scene
    by k and may mirror x, the map its ears went through (recovered from them); none where the
    frame has no ear to recover it from."""
    if not len(ignore0) or not len(ears0):
        return np.zeros((0, 3))
    k = float(np.median(ears_aug[:, 2] / ears0[:, 2]))
    flip = np.abs(ears_aug[:, 0] + k * ears0[:, 0]).sum() < np.abs(ears_aug[:, 0] - k * ears0[:, 0]).sum()
    ign = np.asarray(ignore0, dtype=np.float64) * k
    if flip:
        ign[:, 0] *= -1
    return ign


def train_refiner(frames, heat_model, cfg: RefineConfig | None = None, clutter: float = 0.7,
                  progress: bool = True) -> tuple[RefineNet, dict]:
    """A trained :class:`RefineNet` (eval mode) and a summary, from the detector's training
    ``frames`` (:class:`annotator.model.detect_train._Frames`) and its trained heat-map network."""
    cfg = cfg or RefineConfig()
    t_start = time.perf_counter()
    heat_model.eval()
    centres, targets, pools = _bank(frames, heat_model, cfg, clutter, progress)
    pos = np.isfinite(targets[:, 0])
    torch.manual_seed(cfg.seed)
    model = RefineNet(tuple(cfg.widths), cfg.fc)
    opt = torch.optim.AdamW(model.parameters(), lr=cfg.lr, weight_decay=cfg.weight_decay)
    rng = np.random.default_rng([cfg.seed, 12])
    n = len(centres)
    steps = max(1, n // cfg.batch_size)
    total = cfg.epochs * steps
    bce = nn.BCEWithLogitsLoss()
    it = 0
    for epoch in range(cfg.epochs):
        perm = rng.permutation(n)
        sums = np.zeros(3)
        for b in range(steps):
            idx = perm[b * cfg.batch_size:(b + 1) * cfg.batch_size]
            xs, ts, ys = [], [], []
            for i in idx:
                c = centres[i] + rng.normal(0, cfg.jitter_m, 3)
                x = crop_points(pools[i], c, rng)
                if x is None:
                    continue
                xs.append(x)
                ts.append((targets[i] - c) / RADIUS_M if pos[i] else np.zeros(3))
                ys.append(float(pos[i]))
            if len(xs) < 2:
                continue
            for g in opt.param_groups:
                g["lr"] = cfg.lr * (0.02 + 0.98 * 0.5 * (1 + math.cos(math.pi * it / total)))
            logit, cen = model(torch.from_numpy(np.stack(xs)))
            y = torch.tensor(ys)
            t = torch.tensor(np.array(ts), dtype=torch.float32)
            lc = bce(logit, y)
            d = torch.sqrt(((cen - t) ** 2).sum(1) + 1e-8)
            lr_ = (d * y).sum() / y.sum().clamp_min(1.0)
            loss = lc + cfg.center_weight * lr_
            opt.zero_grad(set_to_none=True)
            loss.backward()
            opt.step()
            sums += [float(loss.detach()), float(lc.detach()), float(lr_.detach())]
            it += 1
        if progress and (epoch % 5 == 4 or epoch == cfg.epochs - 1):
            print(f"train-detector refiner epoch {epoch + 1}/{cfg.epochs}: loss {sums[0] / steps:.4f} "
                  f"(ear {sums[1] / steps:.4f}, centre {sums[2] / steps * RADIUS_M * 1000:.1f} mm)",
                  file=sys.stderr, flush=True)
    model.eval()
    return model, {"candidates": int(n), "positives": int(pos.sum()), "seconds": time.perf_counter() - t_start,
                   "config": cfg.as_dict()}
