"""The training loss: the P0 term plus the weighted normal term (``annotator train``'s
``--p0-loss`` / ``--nz-loss`` / ``--nz-weight``; docs/model.md, Training)."""

from __future__ import annotations

__all__ = ["P0_LOSSES", "NZ_LOSSES", "plane_loss"]

P0_LOSSES = ("mse", "l1")
NZ_LOSSES = ("mse", "cos", "angle")


def plane_loss(raw, target, scale: float, nz_weight: float = 1.0, p0_loss: str = "mse", nz_loss: str = "mse"):
    """P0 term plus ``nz_weight`` x normal term; ``target`` in metres.

    P0 (in units of ``scale``): ``mse`` (squared distance per coordinate) or ``l1`` (the mean
    Euclidean distance, the metric itself). Normal: ``mse`` on the raw vector, ``cos`` = 1 - cos
    of the angle to the target, ``angle`` = the angle in radians (geodesic)."""
    import torch

    d = raw[:, :3] - target[:, :3] / scale
    lp = torch.mean(d ** 2) if p0_loss == "mse" else torch.mean(torch.sqrt((d ** 2).sum(1) + 1e-8))
    if nz_loss == "mse":
        ln = torch.mean((raw[:, 3:] - target[:, 3:]) ** 2)
    else:
        n = raw[:, 3:] / raw[:, 3:].norm(dim=1, keepdim=True).clamp_min(1e-8)
        cos = (n * target[:, 3:]).sum(1)
        if nz_loss == "cos":
            ln = torch.mean(1 - cos)
        else:
            sin = torch.cross(n, target[:, 3:].expand_as(n), dim=1).norm(dim=1)
            ln = torch.mean(torch.atan2(sin + 1e-8, cos))
    return lp + nz_weight * ln
