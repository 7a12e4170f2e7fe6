"""PointNet regression of a cutting plane, without the spatial transformer (paper Fig. 11).

Input: (B, n, 3) float32 points in metres in the crop frame (see :mod:`annotator.model.crop`).
Output: (B, 6) ``[P0 (m, crop frame), nz]``; nz is unnormalised during training and normalised
by :meth:`PlaneNet.predict`. Inside, points are divided by ``scale`` (default the crop radius,
0.15 m) so that the network sees unit-sized inputs and P0 comes out as ``scale * head``.

The shape (:class:`annotator.model.netconfig.NetConfig`): variants (paper Table 3):
- ``full``: two separate networks (point MLP + max pool + FC) for P0 and for nz;
- ``early``: one shared point feature (point MLP + max pool), split into two FC heads after it;
- ``late``: shared point feature and FC layers, split only at the final linear outputs.

P0 heads (``p0_head``):
- ``fc`` (the paper's): a linear output from the P0 branch's last FC layer;
- ``vote``: every point votes. From its per-point feature (the P0 branch's last point layer,
  before the pool) plus the branch's FC output as context, a small per-point layer (``VOTE_WIDTH``
  channels, ReLU) gives a weight logit and an offset; P0 = sum_i softmax(logit)_i (x_i + offset_i).
  A global max-pool feature says *what* is there but only coarsely *where*; the vote ties P0 to
  the points: 21–43 % lower position error than ``fc`` on the synthetic paper-sized set and on
  the real ears (docs/model.md). Initialised to P0 = the centroid of the points.

Mirror mean (``mirror_mean``): in eval mode the prediction is the mean of the crop's and of its
x-mirrored crop's (mirrored back; :func:`annotator.model.data.mirror`), which makes the
prediction exactly mirror-equivariant. Training (train mode) sees one crop at a time, mirrored
half of the time by the augmentation. On the real ears this lowers the position error by
0.26 mm (docs/model.md); it costs a second pass, which inference runs as one batch.

P0 draws (``p0_draws`` D): in eval mode a crop may come as D random samples of its points,
(B, D, n, 3); P0 is then the mean of the D samples' P0 (each with its mirror mean) and nz is
the first sample's. Two samples lower the real ears' position error by 0.07-0.10 mm in
expectation, four by 0.11-0.15 mm (docs/model.md); the normal gains nothing, so fast inference
(:class:`annotator.model.infer.FusedPlaneNet`) runs only the P0 network on the other samples.

Members (``members`` K > 1): an ensemble of K networks of the shape above, each trained on
its own as a run of its own seed (:func:`annotator.model.members.train_members`); the prediction is the
mean of theirs (each with its own mirror mean where ``mirror_mean``).
"""

from __future__ import annotations

from dataclasses import replace

import torch
from torch import nn

from annotator.model.data import MIRROR
from annotator.model.netconfig import NetConfig

__all__ = ["VOTE_WIDTH", "PlaneNet", "Vote", "build_network", "decode", "mirror_pair_mean"]

VOTE_WIDTH = 64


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
    """Shared per-point MLP then channel-wise max pool: (B, 3, n) -> (B, C), or with
    ``per_point`` also the (B, C, n) features before the pool."""

    def __init__(self, widths: tuple[int, ...]) -> None:
        super().__init__()
        self.mlp = _point_mlp(widths)

    def forward(self, x: torch.Tensor, per_point: bool = False):
        h = self.mlp(x)
        return (h.amax(dim=2), h) if per_point else h.amax(dim=2)


class Vote(nn.Module):
    """P0 as a softmax-weighted mean of per-point votes x_i + offset_i (units of ``scale``)."""

    def __init__(self, c_point: int, c_context: int) -> None:
        super().__init__()
        self.point = nn.Conv1d(c_point, VOTE_WIDTH, 1)
        self.context = nn.Linear(c_context, VOTE_WIDTH, bias=False)
        self.out = nn.Conv1d(VOTE_WIDTH, 4, 1)  # weight logit, offset xyz
        nn.init.zeros_(self.out.weight)
        nn.init.zeros_(self.out.bias)

    def forward(self, x: torch.Tensor, local: torch.Tensor, context: torch.Tensor) -> torch.Tensor:
        """x (B, 3, n) scaled points, local (B, C, n), context (B, F) -> (B, 3) P0 / scale."""
        h = torch.relu(self.point(local) + self.context(context)[:, :, None])
        o = self.out(h)
        w = torch.softmax(o[:, 0], dim=1)
        return torch.einsum("bn,bcn->bc", w, x + o[:, 1:])


class PlaneNet(nn.Module):
    """PointNet plane regressor; see the module docstring for the variants."""

    def __init__(self, config: NetConfig | None = None) -> None:
        super().__init__()
        self.config = cfg = config or NetConfig()
        if cfg.members > 1:
            one = replace(cfg, members=1)
            self.parts = nn.ModuleList([PlaneNet(one) for _ in range(cfg.members)])
            return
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
        if cfg.p0_head == "vote":
            # out_p was built and is dropped so that every other layer draws the same initial
            # weights under either head (a like-for-like comparison for one seed)
            del self.out_p
            self.vote_p = Vote(c, f)

    def _p0(self, x: torch.Tensor, local: torch.Tensor, h: torch.Tensor) -> torch.Tensor:
        return self.vote_p(x, local, h) if self.config.p0_head == "vote" else self.out_p(h)

    def forward(self, points: torch.Tensor, p0_points: torch.Tensor | None = None,
                normal_pairs: bool = False) -> torch.Tensor:
        """(B, n, 3) metres -> (B, 6) ``[P0 / scale, nz]`` (raw, unnormalised); in eval mode also
        (B, D, n, 3), D samples of each crop (see P0 draws in the module docstring).

        ``p0_points``: other crops of the same samples for the P0 branch (``full`` only; training
        gives the two branches differently jittered crops, see :class:`annotator.model.train.TrainConfig`).
        ``normal_pairs`` (``full`` only): the normal network's output is the mean of its outputs
        for the crops and for their mirrors (mirrored back); the P0 network sees the crops alone."""
        if points.dim() == 4:
            if self.training or p0_points is not None or normal_pairs:
                raise ValueError("samples of a crop, (B, D, n, 3), are for inference (eval mode) only")
            b, d = points.shape[:2]
            out = self(points.reshape(b * d, *points.shape[2:])).view(b, d, -1)
            return torch.cat([out[:, :, :3].mean(dim=1), out[:, 0, 3:]], dim=1)
        if (p0_points is not None or normal_pairs) and self.config.arch != "full":
            raise ValueError(f"separate P0 crops need the full arch (two networks), not {self.config.arch!r}")
        if normal_pairs:
            m = points.new_tensor(MIRROR)
            x = (points / self.config.scale).transpose(1, 2)
            p = self._full_p0(x, p0_points)
            fc, drop = (self.fc_n[:-1], self.fc_n[-1]) if isinstance(self.fc_n[-1], nn.Dropout) else (self.fc_n, None)
            h = fc(self.feat_n(torch.cat([x, x * m[:, None]])))
            b = points.shape[0]
            if drop is not None:
                # the crops' masks from the shared generator, as many draws as without the pairs,
                # so the P0 network's masks (and weights) stay the same; the mirrors' own masks
                # from a generator seeded by its state, which is then put back
                ones = h.new_ones(b, h.shape[1])
                mask = drop(ones)
                with torch.random.fork_rng(devices=[h.device.index or 0] if h.is_cuda else []):
                    torch.manual_seed(int(torch.randint(0, 2 ** 62, (1,))))
                    mask_m = drop(ones)
                h = h * torch.cat([mask, mask_m])
            n2 = self.out_n(h)
            return torch.cat([p, 0.5 * (n2[:b] + n2[b:] * m)], dim=1)
        if self.config.members > 1:
            return self._ensemble(points, p0_points)
        if self.training or not self.config.mirror_mean:
            return self._forward(points, p0_points)
        return mirror_pair_mean(self._forward, points, p0_points)

    def set_inference(self, mirror_mean: bool | None = None, p0_draws: int | None = None) -> "PlaneNet":
        """Change how eval mode predicts (``None``: as it is), in an ensemble's members too."""
        changes = {k: v for k, v in (("mirror_mean", mirror_mean), ("p0_draws", p0_draws)) if v is not None}
        self.config = replace(self.config, **changes)
        for part in getattr(self, "parts", []):
            part.set_inference(mirror_mean, p0_draws)
        return self

    def _ensemble(self, points: torch.Tensor, p0_points: torch.Tensor | None) -> torch.Tensor:
        """The mean of the members' raw outputs (each trains as a network of its own)."""
        return torch.stack([part(points, p0_points) for part in self.parts]).mean(dim=0)

    def _full_p0(self, x: torch.Tensor, p0_points: torch.Tensor | None) -> torch.Tensor:
        """The full arch's P0 network on the scaled crops ``x`` (B, 3, n), or on ``p0_points``."""
        xp = x if p0_points is None else (p0_points / self.config.scale).transpose(1, 2)
        g, local = self.feat_p(xp, per_point=True)
        return self._p0(xp, local, self.fc_p(g))

    def _forward(self, points: torch.Tensor, p0_points: torch.Tensor | None = None) -> torch.Tensor:
        x = (points / self.config.scale).transpose(1, 2)
        arch = self.config.arch
        if arch == "full":
            p = self._full_p0(x, p0_points)
            n = self.out_n(self.fc_n(self.feat_n(x)))
        elif arch == "early":
            g, local = self.feat(x, per_point=True)
            p = self._p0(x, local, self.fc_p(g))
            n = self.out_n(self.fc_n(g))
        else:
            g, local = self.feat(x, per_point=True)
            h = self.fc(g)
            p = self._p0(x, local, h)
            n = self.out_n(h)
        return torch.cat([p, n], dim=1)

    @torch.inference_mode()
    def predict(self, points: torch.Tensor) -> torch.Tensor:
        """(B, n, 3) or (B, D, n, 3) metres -> (B, 6) ``[P0 m, unit nz]`` in the crop frame (eval mode)."""
        was = self.training
        self.eval()
        out = self(points)
        self.train(was)
        return decode(out, self.config.scale)


def mirror_pair_mean(net, points: torch.Tensor, p0_points: torch.Tensor | None = None) -> torch.Tensor:
    """The mean of ``net``'s raw outputs (B, 6) on the crops ``points`` (B, n, 3) (and the P0
    network's ``p0_points``) and on their x mirrors, mirrored back: one batch of 2 B crops."""
    b = points.shape[0]
    m = points.new_tensor(MIRROR)
    both = None if p0_points is None else torch.cat([p0_points, p0_points * m])
    out = net(torch.cat([points, points * m]), both)
    return 0.5 * (out[:b] + out[b:] * m.repeat(2))


def decode(raw: torch.Tensor, scale: float) -> torch.Tensor:
    """Raw network output -> ``[P0 m, unit nz]``."""
    p = raw[:, :3] * scale
    n = raw[:, 3:]
    n = n / n.norm(dim=1, keepdim=True).clamp_min(1e-12)
    return torch.cat([p, n], dim=1)


def build_network(config: NetConfig | dict | None = None) -> PlaneNet:
    """A PlaneNet from a NetConfig or its ``as_dict()``."""
    if isinstance(config, dict):
        config = NetConfig.from_dict(config)
    return PlaneNet(config)
