"""The ear-centre detector's network: input features of an organized frame and a small fully
convolutional heat-map network (CenterNet-style), in torch.

Input grid: the frame's pixels subsampled by ``sub`` (every 2nd row and column by default: a
512x424 Kinect V2 frame becomes 256x212). :func:`features` turns that grid's points (metres,
camera frame) and colours into ``N_FEATURES`` channels that do not depend on where the camera
stands: valid mask, depth ((z - 1.5 m) / 0.5 m, clipped), depth against the local mean depth
(about 20x20 cells, in 5 cm units: what sticks out), the unit surface normal facing the camera (3,
from central differences; 0 across depth steps over 5 cm) and RGB - 0.5 (without colour: as black,
-0.5, which is how training sees its colourless samples).

Output: ``N_OUT`` = 4 maps at half the input grid (4 frame pixels per cell by default): the ear
centre heat-map logit, the sub-cell offset (u, v) of the centre, and its depth behind the
nearest surface around it (``center="front"``; the median valid point around it for
``"median"``, the first detectors') (in ``DZ_SCALE_M`` units: an ear's centroid is not on its curved
surface). See :mod:`annotator.model.detector` for decoding.

No normalisation layers by default (``norm="none"``): with batch norm, the statistics of the
augmented training windows are not those of a clean frame, and a detector's eval-mode scores
fell far below its train-mode ones (measured on a tiny toy run: 0.15 against 0.99 at the same
peak, for one seed in three); ``"bn"`` (folded into the convolutions at inference) and ``"gn"``
remain for comparison.
"""

from __future__ import annotations

from dataclasses import dataclass

import torch
from torch import nn
from torch.nn import functional as F

__all__ = ["CENTERS", "DZ_SCALE_M", "N_FEATURES", "N_OUT", "OUT_STRIDE", "CenterNet", "DetectorConfig", "features", "fuse_bn"]

N_FEATURES = 9
N_OUT = 4
#: Output cells per input grid cell (the network's stride on the subsampled grid).
OUT_STRIDE = 2
#: Unit of the depth-offset output (m).
DZ_SCALE_M = 0.05
#: The depth offset's reference point (:func:`annotator.model.detector.center_from_window`).
CENTERS = ("front", "median")
_LOCAL_BLOCK = 4
_STEP_M = 0.05


@dataclass(frozen=True)
class DetectorConfig:
    """Network shape: ``widths`` of the three encoder stages; ``sub``: input subsampling."""

    widths: tuple[int, int, int] = (16, 32, 64)
    sub: int = 2
    norm: str = "none"
    center: str = "median"

    def __post_init__(self) -> None:
        w = tuple(int(v) for v in self.widths)
        if len(w) != 3 or min(w) < 1:
            raise ValueError(f"detector widths must be 3 positive numbers, got {self.widths}")
        if int(self.sub) not in (1, 2, 3, 4):
            raise ValueError(f"detector input subsampling must be 1 to 4, got {self.sub}")
        object.__setattr__(self, "widths", w)
        object.__setattr__(self, "sub", int(self.sub))
        if self.center not in CENTERS:
            raise ValueError(f"detector centre reference must be one of {', '.join(CENTERS)}, got {self.center!r}")

    def as_dict(self) -> dict:
        return {"widths": list(self.widths), "sub": self.sub, "norm": self.norm, "center": self.center}

    @classmethod
    def from_dict(cls, d: dict) -> "DetectorConfig":
        # a checkpoint without "center" predates the front-cluster reference: its depth offsets are
        # from the window's median
        return cls(tuple(d["widths"]), int(d.get("sub", 2)), str(d.get("norm", "none")), str(d.get("center", "median")))


def features(points: torch.Tensor, colors: torch.Tensor | None = None) -> torch.Tensor:
    """(B, H, W, 3) float32 points (m, NaN = no return) and (B, H, W, 3) float colours in [0, 1]
    (or None) -> (B, N_FEATURES, H, W) float32 (see the module docstring).

    Written with plain elementwise ops: torch's ``norm`` / ``cross`` over the channel axis and a
    15x15 ``avg_pool2d`` measured 10-50x slower here than these."""
    valid = torch.isfinite(points).all(dim=-1)
    p = torch.nan_to_num(points.permute(0, 3, 1, 2).contiguous(), nan=0.0, posinf=0.0, neginf=0.0)
    vm = valid[:, None].to(points.dtype)
    p = p * vm
    z = p[:, 2:3]
    zc = ((z - 1.5) / 0.5).clamp(-3.0, 3.0) * vm
    zl = ((z - _local_mean(z, vm)) / _STEP_M).clamp(-3.0, 3.0) * vm
    du = F.pad(p[:, :, :, 2:] - p[:, :, :, :-2], (1, 1, 0, 0))
    dv = F.pad(p[:, :, 2:, :] - p[:, :, :-2, :], (0, 0, 1, 1))
    ok_u = F.pad(vm[:, :, :, 2:] * vm[:, :, :, :-2], (1, 1, 0, 0))
    ok_v = F.pad(vm[:, :, 2:, :] * vm[:, :, :-2, :], (0, 0, 1, 1))
    ok = ok_u * ok_v * (du[:, 2:3].abs() < _STEP_M) * (dv[:, 2:3].abs() < _STEP_M)
    a0, a1, a2 = du[:, 0:1], du[:, 1:2], du[:, 2:3]
    b0, b1, b2 = dv[:, 0:1], dv[:, 1:2], dv[:, 2:3]
    n = torch.cat([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0], dim=1)
    n = n * torch.rsqrt((n * n).sum(dim=1, keepdim=True).clamp_min(1e-20))
    facing = ((n * p).sum(dim=1, keepdim=True) > 0).to(n.dtype)
    n = n * (1.0 - 2.0 * facing) * ok
    if colors is None:  # as black: training feeds its colourless samples as zeros (detect_train._batch)
        rgb = -0.5 * vm.expand_as(p)
    else:
        rgb = (colors.permute(0, 3, 1, 2) - 0.5) * vm
    return torch.cat([vm, zc, zl, n, rgb], dim=1)


def _local_mean(z: torch.Tensor, vm: torch.Tensor) -> torch.Tensor:
    """The mean valid depth about each cell (blocks of _LOCAL_BLOCK cells, then a 5x5 mean of
    blocks: about _LOCAL_BLOCK x 5 cells across), at the input's size."""
    k = _LOCAL_BLOCK
    h, w = z.shape[-2:]
    zs = F.avg_pool2d(z * vm, k, k, ceil_mode=True)
    vs = F.avg_pool2d(vm, k, k, ceil_mode=True)
    zs = F.avg_pool2d(zs, 5, 1, 2, count_include_pad=False)
    vs = F.avg_pool2d(vs, 5, 1, 2, count_include_pad=False)
    m = zs / vs.clamp_min(1e-6)
    return F.interpolate(m, scale_factor=k, mode="nearest")[..., :h, :w]


def _block(cin: int, cout: int, stride: int = 1, norm: str = "bn") -> nn.Sequential:
    if norm == "none":
        return nn.Sequential(nn.Conv2d(cin, cout, 3, stride, 1), nn.ReLU(inplace=True))
    n = nn.BatchNorm2d(cout) if norm == "bn" else nn.GroupNorm(4, cout)
    return nn.Sequential(nn.Conv2d(cin, cout, 3, stride, 1, bias=False), n, nn.ReLU(inplace=True))


class CenterNet(nn.Module):
    """Encoder (strides 2, 4, 8 on the input grid) and a two-step decoder back to stride 2
    (nearest upsampling + lateral 1x1 convolutions); a 3x3 + 1x1 head gives the N_OUT maps."""

    def __init__(self, config: DetectorConfig = DetectorConfig()) -> None:
        super().__init__()
        self.config = config
        a, b, c = config.widths
        nm = config.norm
        self.e1 = nn.Sequential(_block(N_FEATURES, a, 2, nm), _block(a, a, 1, nm))
        self.e2 = nn.Sequential(_block(a, b, 2, nm), _block(b, b, 1, nm))
        self.e3 = nn.Sequential(_block(b, c, 2, nm), _block(c, c, 1, nm), _block(c, c, 1, nm))
        self.lat3 = nn.Conv2d(c, b, 1)
        self.d2 = _block(b, b, 1, nm)
        self.lat2 = nn.Conv2d(b, a, 1)
        self.d1 = _block(a, a, 1, nm)
        self.head = nn.Sequential(nn.Conv2d(a, a, 3, 1, 1), nn.ReLU(inplace=True), nn.Conv2d(a, N_OUT, 1))
        with torch.no_grad():  # CenterNet's prior: a heat of 0.1 everywhere at the start
            self.head[-1].bias.zero_()
            self.head[-1].bias[0] = -2.19

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        x1 = self.e1(x)
        x2 = self.e2(x1)
        x3 = self.e3(x2)
        y = self.d2(F.interpolate(self.lat3(x3), size=x2.shape[-2:], mode="nearest") + x2)
        y = self.d1(F.interpolate(self.lat2(y), size=x1.shape[-2:], mode="nearest") + x1)
        return self.head(y)


def fuse_bn(model: CenterNet) -> CenterNet:
    """The eval-mode network with every Conv + BatchNorm folded into one biased Conv (in place;
    the same outputs up to float rounding, one pass less over each feature map)."""
    model.eval()
    for seq in model.modules():
        if not isinstance(seq, nn.Sequential):
            continue
        mods = list(seq)
        for i in range(len(mods) - 1):
            conv, bn = mods[i], mods[i + 1]
            if not (isinstance(conv, nn.Conv2d) and isinstance(bn, nn.BatchNorm2d)):
                continue
            with torch.no_grad():
                g = bn.weight / (bn.running_var + bn.eps).sqrt()
                fused = nn.Conv2d(conv.in_channels, conv.out_channels, conv.kernel_size, conv.stride, conv.padding,
                                  bias=True)
                fused.weight.copy_(conv.weight * g[:, None, None, None])
                b = conv.bias if conv.bias is not None else torch.zeros_like(bn.running_mean)
                fused.bias.copy_((b - bn.running_mean) * g + bn.bias)
            seq[i] = fused
            seq[i + 1] = nn.Identity()
    return model
