"""Evaluation of a trained run on a training set: the paper's Table 2 per split.

The table itself is built and printed by :func:`annotator.figures.summary_table` (the one
Table-2 builder): ``summary_table(evaluate(run, trainset)).text(position_digits=4)``.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from annotator.errors import AnnotatorError
from annotator.store.provenance import SUGGEST_ACCEPTED


class EvaluateError(AnnotatorError):
    """Evaluation cannot proceed (a split the training set lacks, a bad --tta)."""

__all__ = ["EvaluateError", "evaluate", "evaluate_samples", "predict_trainset"]


def predict_trainset(model, ts, idx: np.ndarray, device: str = "cpu", tta: int = 0,
                     seed: int = 0) -> np.ndarray:
    """(k, 6) ``[P0 crop frame, unit nz]`` predictions for the fixed samples ``idx``.

    A network with ``p0_draws`` D > 1 sees each crop as its fixed sample and D - 1 fresh samples
    of the crop's points (drawn with ``seed``), as inference samples a crop D times.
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
            if model.config.p0_draws > 1:
                rng = np.random.default_rng((seed, s))
                same = Augment(jitter_m=0.0, mirror=False, resample=True)
                pts = np.stack([pts] + [ts.batch(b, rng, same)[0] for _ in range(model.config.p0_draws - 1)], axis=1)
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


def _warn_accepted_suggestions(trainset: str | Path) -> None:
    """Warn when the set trains and scores on planes accepted unchanged from a model's
    suggestions (only an export with --include-models has them): against those, a model's error
    says how often it agrees with itself, not with a person."""
    import json
    import warnings

    from annotator.model.trainset import read_trainset

    counts = json.loads(str(read_trainset(trainset)[1].get("label_counts", "[]")) or "[]")
    n = sum(int(r.get("samples", 0)) for r in counts if r.get("kind") == SUGGEST_ACCEPTED)
    if n:
        warnings.warn(
            f"{trainset}: {n} samples are model suggestions accepted unchanged (exported with --include-models); "
            "a model scored against its own suggestions looks better than it is: export without them to measure",
            stacklevel=3,
        )


def evaluate_samples(run: str | Path, trainset: str | Path, splits: list[str] | None = None, which: str = "best",
                     device: str = "cpu", tta: int = 0, p0_draws: int = 0) -> list[dict]:
    """One row per sample of the chosen splits: ``frame_id, roi, split, position_m, along_nz_m,
    in_plane_m, angle_deg`` (the P0 error split along the labelled normal and in the plane by
    :func:`annotator.geometry.position_components_m`). ``p0_draws`` > 0: instead of the run's
    (:attr:`annotator.model.netconfig.NetConfig.p0_draws`)."""
    from annotator.geometry import compare_planes, position_components_m
    from annotator.model.data import load_trainset
    from annotator.model.train import load_model, set_threads

    if tta < 0 or p0_draws < 0:
        raise EvaluateError(f"--tta and --p0-draws must be 0 or more, got {tta} and {p0_draws}")
    set_threads(0)
    model, _ = load_model(run, which, device)
    if p0_draws:
        model.set_inference(p0_draws=p0_draws)
    ts = load_trainset(trainset)
    missing = [sp for sp in splits or [] if sp not in ts.splits()]
    if missing:
        raise EvaluateError(f"{trainset}: no split {', '.join(map(repr, missing))} "
                            f"(the set has {', '.join(ts.splits())})")
    _warn_accepted_suggestions(trainset)
    rows: list[dict] = []
    for sp in splits or ts.splits():
        idx = ts.indices(sp)
        pred, lab = predict_trainset(model, ts, idx, device, tta), ts.labels(idx)
        pos, ang = compare_planes(pred, lab)
        along, in_plane = position_components_m(pred[:, :3], lab[:, :3], lab[:, 3:])
        rows += [{"frame_id": str(ts.frame_id[i]), "roi": str(ts.roi[i]), "split": sp, "position_m": float(pos[j]),
                  "along_nz_m": float(along[j]), "in_plane_m": float(in_plane[j]), "angle_deg": float(ang[j])}
                 for j, i in enumerate(idx)]
    return rows


def evaluate(run: str | Path, trainset: str | Path, splits: list[str] | None = None, which: str = "best",
             device: str = "cpu", tta: int = 0, samples: list[dict] | None = None,
             p0_draws: int = 0) -> dict[str, dict]:
    """Per split: ``n, position_mae_m, position_std_m, angle_mae_deg, angle_std_deg`` (from
    ``samples``, the rows of :func:`evaluate_samples`, where given)."""
    from annotator.geometry import summarize_errors

    rows = samples if samples is not None else evaluate_samples(run, trainset, splits, which, device, tta, p0_draws)
    order = splits or list(dict.fromkeys(r["split"] for r in rows))  # the rows come in the set's split order
    return {sp: summarize_errors([r["position_m"] for r in rows if r["split"] == sp],
                                 [r["angle_deg"] for r in rows if r["split"] == sp]).as_dict() for sp in order}
