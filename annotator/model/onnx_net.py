"""The fused network in ONNX: :func:`export_onnx` writes it, :class:`OrtPlaneNet` runs the file
with ONNX Runtime (``annotator predict --backend onnx``), :func:`fused_module` is the plain
``nn.Module`` the export traces. The same numbers as :class:`annotator.model.infer.FusedPlaneNet`
(tested)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from annotator.model.crop import DEFAULT_N_POINTS
from annotator.model.infer import FusedPlaneNet, InferenceError, unit_normal_row

__all__ = ["OrtPlaneNet", "export_onnx", "fused_module"]


def fused_module(fused: FusedPlaneNet):
    """A plain torch ``nn.Module`` (D, n, 3) -> (1, 6) raw with ``fused``'s weights (for ONNX):
    D = ``p0_draws`` samples of one crop (1 for a network without P0 draws)."""
    import torch
    from torch import nn

    if fused.parts is not None:
        subs = [fused_module(p) for p in fused.parts]

        class _E(nn.Module):
            def __init__(self) -> None:
                super().__init__()
                self.subs = nn.ModuleList(subs)

            def forward(self, x):
                return torch.stack([sub(x) for sub in self.subs]).mean(dim=0)

        return _E().eval()

    class _M(nn.Module):
        def __init__(self) -> None:
            super().__init__()
            self.arch = fused.arch
            self.f = nn.ModuleList()
            self.fc = nn.ModuleList()
            for f_layers, fc_layers in fused.branches:
                self.f.append(nn.ModuleList([_lin(w, b) for w, b in (f_layers or [])]))
                self.fc.append(nn.ModuleList([_lin(w, b) for w, b in fc_layers]))
            self.vote = fused.vote is not None
            self.mirror = fused.copies == 2
            self.o = nn.ModuleList([nn.Identity() if o is None else _lin(*o) for o in fused.out])
            if self.vote:
                wl, bl, wc, wo, bo = fused.vote
                self.v_point = _lin(wl, bl)
                self.v_ctx = _lin(wc, np.zeros(wc.shape[1], np.float32))
                self.v_out = _lin(wo, bo)

        def p0(self, x, h, local):
            if not self.vote:
                return self.o[0](h)
            o = self.v_out(torch.relu(self.v_point(local) + self.v_ctx(h)))
            w = torch.softmax(o[:, 0], dim=0)
            return (w[None, :] @ (x + o[:, 1:]))

        def forward(self, x):
            outs = [self.pair(x[j]) for j in range(x.shape[0])]
            p0 = torch.stack([o[:, :3] for o in outs]).mean(dim=0)
            return torch.cat([p0, outs[0][:, 3:]], dim=1)

        def pair(self, x):
            if not self.mirror:
                return self.one(x)
            m = torch.tensor(fused._mirror.tolist() * 2)
            return 0.5 * (self.one(x) + self.one(x * m[:3]) * m)

        def one(self, x):
            outs, g, local = [], None, None
            for k in range(2):
                if len(self.f[k]):
                    h = x
                    for lin in self.f[k]:
                        h = torch.relu(lin(h))
                    local = h
                    g = h.amax(dim=0, keepdim=True)
                h = g
                for lin in self.fc[k]:
                    h = torch.relu(lin(h))
                if self.arch == "late":
                    return torch.cat([self.p0(x, h, local), self.o[1](h)], dim=1)
                outs.append(self.p0(x, h, local) if k == 0 else self.o[1](h))
            return torch.cat(outs, dim=1)

    def _lin(w, b):
        lin = nn.Linear(w.shape[0], w.shape[1])
        with torch.no_grad():
            lin.weight.copy_(torch.from_numpy(w.T.copy()))
            lin.bias.copy_(torch.from_numpy(b))
        return lin

    return _M().eval()


def export_onnx(model, path: str | Path, n_points: int = DEFAULT_N_POINTS) -> Path:
    """Write the fused network as ONNX: input ``points`` (D, n, 3) f32 metres (D: the network's
    ``p0_draws``), output ``plane`` (1, 6) ``[P0 m, nz unnormalised]``."""
    import torch

    path = Path(path)
    mod = fused_module(FusedPlaneNet(model, n_points))
    x = torch.zeros(model.config.p0_draws, n_points, 3)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        torch.onnx.export(mod, (x,), str(path), input_names=["points"], output_names=["plane"],
                          opset_version=17, dynamo=False)
    except OSError as exc:
        raise InferenceError(f"{path}: cannot write the ONNX file ({exc})") from exc
    return path


class OrtPlaneNet:
    """ONNX Runtime session of an :func:`export_onnx` file, same interface as FusedPlaneNet."""

    def __init__(self, path: str | Path, threads: int = 0) -> None:
        import os

        import onnxruntime as ort

        opts = ort.SessionOptions()
        opts.intra_op_num_threads = threads if threads > 0 else max(1, min(2, os.cpu_count() or 1))
        opts.inter_op_num_threads = 1
        opts.graph_optimization_level = ort.GraphOptimizationLevel.ORT_ENABLE_ALL
        self.session = ort.InferenceSession(str(path), opts, providers=["CPUExecutionProvider"])
        shape = self.session.get_inputs()[0].shape
        self.p0_draws, self.n_points = int(shape[0]), int(shape[1])
        self._x = np.zeros((self.p0_draws, self.n_points, 3), dtype=np.float32)

    def forward_raw(self, points: np.ndarray) -> np.ndarray:
        """(n_points, 3), or (D, n_points, 3) with D the file's ``p0_draws``, -> (6,) raw."""
        pts = np.asarray(points, dtype=np.float32)
        if pts.size != self._x.size:
            raise InferenceError(f"points of shape {pts.shape}: this ONNX network takes {self._x.shape}")
        self._x[:] = pts.reshape(self._x.shape)
        return self.session.run(None, {"points": self._x})[0][0]

    def predict(self, points: np.ndarray) -> np.ndarray:
        return unit_normal_row(self.forward_raw(points))
