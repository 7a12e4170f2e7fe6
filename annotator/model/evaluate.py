"""Evaluation of a trained run on a training set: the paper's Table 2 per split."""

from __future__ import annotations

from pathlib import Path

import numpy as np

__all__ = ["evaluate", "predict_trainset", "format_table"]


def predict_trainset(model, ts, idx: np.ndarray, device: str = "cpu", tta: int = 0,
                     seed: int = 0) -> np.ndarray:
    """(k, 6) ``[P0 crop frame, unit nz]`` predictions for the fixed samples ``idx``.

    ``tta`` > 0 averages the predictions of that many extra resampled and mirrored versions of
    each crop (mirrored predictions are mirrored back) with the fixed sample's.
    """
    import torch

    from annotator.model.data import Augment, mirror
    from annotator.model.network import decode

    scale = model.config.scale
    model.eval()
    outs = []
    with torch.inference_mode():
        for s in range(0, len(idx), 64):
            b = idx[s: s + 64]
            pts, _ = ts.batch(b)
            acc = decode(model(torch.from_numpy(pts).to(device)), scale).cpu().numpy().astype(np.float64)
            if tta:
                rng = np.random.default_rng(seed)
                aug = Augment(jitter_m=0.0, mirror=False, resample=True)
                for k in range(tta):
                    p, _ = ts.batch(b, rng, aug)
                    flip = k % 2 == 1
                    if flip:
                        p = p * np.array([-1, 1, 1], dtype=np.float32)
                    o = decode(model(torch.from_numpy(p).to(device)), scale).cpu().numpy().astype(np.float64)
                    if flip:
                        _, o[:, :3], o[:, 3:] = mirror(np.zeros((1, 3)), o[:, :3], o[:, 3:])
                    acc = acc + o
            acc[:, 3:] /= np.linalg.norm(acc[:, 3:], axis=1, keepdims=True)
            acc[:, :3] /= 1 + tta
            outs.append(acc)
    return np.concatenate(outs) if outs else np.zeros((0, 6))


def evaluate(run: str | Path, trainset: str | Path, splits: list[str] | None = None, which: str = "best",
             device: str = "cpu", tta: int = 0) -> dict[str, dict]:
    """Per split: ``n, position_mae_m, position_std_m, angle_mae_deg, angle_std_deg``."""
    from annotator.geometry import compare_planes, summarize_errors
    from annotator.model.data import load_trainset
    from annotator.model.train import load_model, set_threads

    set_threads(0)
    model, _ = load_model(run, which, device)
    ts = load_trainset(trainset)
    result: dict[str, dict] = {}
    for sp in splits or ts.splits():
        idx = ts.indices(sp)
        pred = predict_trainset(model, ts, idx, device, tta)
        result[sp] = summarize_errors(*compare_planes(pred, ts.labels(idx))).as_dict()
    return result


def format_table(result: dict[str, dict]) -> str:
    """The paper's Table 2 layout: split, n, position MAE (std) m, angle MAE (std) deg."""
    lines = [f"{'split':<10} {'n':>6}  {'position m':>16}  {'angle deg':>16}"]
    for sp, r in result.items():
        lines.append(f"{sp:<10} {r['n']:>6}  {r['position_mae_m']:>7.4f} ({r['position_std_m']:.4f})"
                     f"  {r['angle_mae_deg']:>7.3f} ({r['angle_std_deg']:.3f})")
    return "\n".join(lines)
