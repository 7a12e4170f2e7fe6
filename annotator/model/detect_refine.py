"""The detector's 3D second stage: each heat-map peak's centre refined and checked on the cloud.

The heat-map network finds an ear's pixel well, but its 3D centre (the window's median moved by
a learnt depth offset) lies 3-6 cm too deep where the ear's points and the head's mix in the
window (docs/detector.md). This stage looks at the points themselves: a small PointNet
(:class:`RefineNet`) on the frame's points within ``RADIUS_M`` of a candidate centre (relative to
it, in units of the radius, ``N_POINTS`` of them) gives

- the ear's centre, as the plane model's P0 comes out (a softmax-weighted mean of per-point
  votes x_i + offset_i), applied ``STEPS`` times, each on the points about the last centre;
- an ear logit: whether an ear's centre lies within ``POSITIVE_M`` of the candidate.

Training (:func:`annotator.model.detect_refine_train.train_refiner`) runs after the heat-map
network's, on the same training frames, augmented as that network's samples are
(:func:`annotator.model.detect_augment.augment_sample`: scale, flip, clutter, noise), with candidates from three sources on each augmented frame: the
heat-map network's own peaks (score >= 0.1: its real errors and its false peaks), each ear's
centre moved along its viewing ray by up to +-7 cm and across by ~1.5 cm, and random points of
the frame. A candidate within ``POSITIVE_M`` of an ear is a positive whose target is that ear's
centre; one near an ignored ROI only (a partly visible ear) is left out; any other is a negative.

Plain numpy for the points; positions in metres in the camera frame.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np
import torch
from torch import nn

__all__ = ["MIN_POINTS", "N_POINTS", "POSITIVE_M", "RADIUS_M", "STEPS", "RefineConfig", "RefineNet", "crop_points",
           "refine"]

RADIUS_M = 0.12
N_POINTS = 256
POSITIVE_M = 0.07
STEPS = 2
MIN_POINTS = 16


@dataclass
class RefineConfig:
    """Training settings of the second stage (docs/detector.md)."""

    augmentations: int = 6
    epochs: int = 20
    batch_size: int = 32
    lr: float = 2e-3
    weight_decay: float = 1e-4
    jitter_m: float = 0.01
    center_weight: float = 1.0
    widths: tuple[int, ...] = (32, 64, 128)
    fc: int = 64
    seed: int = 0

    def as_dict(self) -> dict:
        d = asdict(self)
        d["widths"] = list(self.widths)
        return d


class RefineNet(nn.Module):
    """PointNet: (B, n, 3) points relative to the candidate, in units of ``RADIUS_M`` ->
    ((B,) ear logit, (B, 3) centre in the same units)."""

    def __init__(self, widths: tuple[int, ...] = (32, 64, 128), fc: int = 64) -> None:
        super().__init__()
        from annotator.model.network import Vote

        layers: list[nn.Module] = []
        c = 3
        for w in widths:
            layers += [nn.Conv1d(c, w, 1), nn.ReLU(inplace=True)]
            c = w
        self.mlp = nn.Sequential(*layers)
        self.fc = nn.Sequential(nn.Linear(c, fc), nn.ReLU(inplace=True))
        self.cls = nn.Linear(fc, 1)
        self.vote = Vote(c, fc)

    def forward(self, x: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        xt = x.transpose(1, 2)
        h = self.mlp(xt)
        f = self.fc(h.amax(dim=2))
        return self.cls(f)[:, 0], self.vote(xt, h, f)


def crop_points(points: np.ndarray, center: np.ndarray, rng: np.random.Generator,
                radius: float = RADIUS_M, n: int = N_POINTS) -> np.ndarray | None:
    """(n, 3) float32: ``n`` of ``points`` (M, 3) within ``radius`` of ``center`` (drawn with
    ``rng``, with repetition where fewer), relative to it, in units of ``radius``; None where
    fewer than 16 lie there."""
    d = points - np.asarray(center, dtype=np.float32)
    inside = d[np.einsum("ij,ij->i", d, d) <= radius * radius]
    if len(inside) < MIN_POINTS:
        return None
    sel = rng.choice(len(inside), n, replace=len(inside) < n)
    return (inside[sel] / radius).astype(np.float32)


@torch.inference_mode()
def refine(model: RefineNet, points: np.ndarray, centers: list[np.ndarray], steps: int = STEPS,
           seed: int = 0) -> list[tuple[np.ndarray, float] | None]:
    """Each of ``centers`` (3,) m refined on the valid ``points`` (M, 3) of its frame:
    (centre (3,) m, ear probability) or None where too few points lie about it. Deterministic:
    the points are drawn with a generator seeded by ``seed``."""
    rng = np.random.default_rng(seed)
    cur = [np.asarray(c, dtype=np.float64) for c in centers]
    out: list = [None] * len(cur)
    alive = list(range(len(cur)))
    for _ in range(max(1, steps)):
        crops, keep = [], []
        for i in alive:
            x = crop_points(points, cur[i], rng)
            if x is not None:
                crops.append(x)
                keep.append(i)
        if not crops:
            break
        logit, c = model(torch.from_numpy(np.stack(crops)))
        prob = torch.sigmoid(logit).numpy()
        c = c.numpy().astype(np.float64) * RADIUS_M
        for k, i in enumerate(keep):
            cur[i] = cur[i] + c[k]
            out[i] = (cur[i].copy(), float(prob[k]))
        alive = keep
    return out
