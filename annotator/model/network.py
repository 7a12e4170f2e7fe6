"""PointNet regression of a cutting plane, without the spatial transformer (paper Fig. 11).

Input: (B, n, 3) float32 points in metres in the crop frame (see :mod:`annotator.model.crop`).
Output: (B, 6) ``[P0 (m, crop frame), nz]``; nz is unnormalised during training and normalised
by :meth:`PlaneNet.predict`. Inside, points are divided by ``scale`` (default the crop radius,
0.15 m) so that the network sees unit-sized inputs and P0 comes out as ``scale * head``.

Variants (paper Table 3):
- ``full``: two separate networks (point MLP + max pool + FC) for P0 and for nz;
- ``early``: one shared point feature (point MLP + max pool), split into two FC heads after it;
- ``late``: shared point feature and FC layers, split only at the final linear outputs.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import torch
from torch import nn

__all__ = ["ARCHS", "NetConfig", "PlaneNet", "build_network", "decode"]

ARCHS = ("full", "early", "late")


@dataclass
class NetConfig:
    """Network shape. ``mlp``: per-point layer widths; ``fc``: fully connected widths."""

    arch: str = "full"
    mlp: tuple[int, ...] = (64, 64, 64, 128, 1024)
    fc: tuple[int, ...] = (512, 256)
    dropout: float = 0.3
    scale: float = 0.15

    def __post_init__(self) -> None:
        if self.arch not in ARCHS:
            raise ValueError(f"unknown arch {self.arch!r}; choose one of {', '.join(ARCHS)}")
        self.mlp = tuple(int(w) for w in self.mlp)
        self.fc = tuple(int(w) for w in self.fc)
        if not self.mlp or not self.fc or min(self.mlp + self.fc) < 1:
            raise ValueError("mlp and fc need at least one positive width each")

    def as_dict(self) -> dict:
        d = asdict(self)
        d["mlp"], d["fc"] = list(self.mlp), list(self.fc)
        return d


def _point_mlp(widths: tuple[int, ...]) -> nn.Sequential:
    layers: list[nn.Module] = []
    c_in = 3
    for w in widths:
        layers += [nn.Conv1d(c_in, w, 1), nn.BatchNorm1d(w), nn.ReLU(inplace=True)]
        c_in = w
    return nn.Sequential(*layers)


def _fc(c_in: int, widths: tuple[int, ...], dropout: float) -> nn.Sequential:
    layers: list[nn.Module] = []
    for i, w in enumerate(widths):
        layers += [nn.Linear(c_in, w), nn.BatchNorm1d(w), nn.ReLU(inplace=True)]
        if i == len(widths) - 1 and dropout > 0:
            layers.append(nn.Dropout(dropout))
        c_in = w
    return nn.Sequential(*layers)


class _Feature(nn.Module):
    """Shared per-point MLP then channel-wise max pool: (B, 3, n) -> (B, C)."""

    def __init__(self, widths: tuple[int, ...]) -> None:
        super().__init__()
        self.mlp = _point_mlp(widths)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.mlp(x).amax(dim=2)


class PlaneNet(nn.Module):
    """PointNet plane regressor; see the module docstring for the variants."""

    def __init__(self, config: NetConfig | None = None) -> None:
        super().__init__()
        self.config = cfg = config or NetConfig()
        c = cfg.mlp[-1]
        f = cfg.fc[-1]
        if cfg.arch == "full":
            self.feat_p = _Feature(cfg.mlp)
            self.feat_n = _Feature(cfg.mlp)
            self.fc_p = _fc(c, cfg.fc, cfg.dropout)
            self.fc_n = _fc(c, cfg.fc, cfg.dropout)
            self.out_p = nn.Linear(f, 3)
            self.out_n = nn.Linear(f, 3)
        elif cfg.arch == "early":
            self.feat = _Feature(cfg.mlp)
            self.fc_p = _fc(c, cfg.fc, cfg.dropout)
            self.fc_n = _fc(c, cfg.fc, cfg.dropout)
            self.out_p = nn.Linear(f, 3)
            self.out_n = nn.Linear(f, 3)
        else:
            self.feat = _Feature(cfg.mlp)
            self.fc = _fc(c, cfg.fc, cfg.dropout)
            self.out_p = nn.Linear(f, 3)
            self.out_n = nn.Linear(f, 3)

    def forward(self, points: torch.Tensor) -> torch.Tensor:
        """(B, n, 3) metres -> (B, 6) ``[P0 / scale, nz]`` (raw, unnormalised)."""
        x = (points / self.config.scale).transpose(1, 2)
        arch = self.config.arch
        if arch == "full":
            p = self.out_p(self.fc_p(self.feat_p(x)))
            n = self.out_n(self.fc_n(self.feat_n(x)))
        elif arch == "early":
            g = self.feat(x)
            p = self.out_p(self.fc_p(g))
            n = self.out_n(self.fc_n(g))
        else:
            h = self.fc(self.feat(x))
            p = self.out_p(h)
            n = self.out_n(h)
        return torch.cat([p, n], dim=1)

    @torch.inference_mode()
    def predict(self, points: torch.Tensor) -> torch.Tensor:
        """(B, n, 3) metres -> (B, 6) ``[P0 m, unit nz]`` in the crop frame (eval mode)."""
        was = self.training
        self.eval()
        out = self(points)
        self.train(was)
        return decode(out, self.config.scale)


def decode(raw: torch.Tensor, scale: float) -> torch.Tensor:
    """Raw network output -> ``[P0 m, unit nz]``."""
    p = raw[:, :3] * scale
    n = raw[:, 3:]
    n = n / n.norm(dim=1, keepdim=True).clamp_min(1e-12)
    return torch.cat([p, n], dim=1)


def build_network(config: NetConfig | dict | None = None) -> PlaneNet:
    """A PlaneNet from a NetConfig or its ``as_dict()``."""
    if isinstance(config, dict):
        config = NetConfig(**{k: (tuple(v) if isinstance(v, list) else v) for k, v in config.items()})
    return PlaneNet(config)
