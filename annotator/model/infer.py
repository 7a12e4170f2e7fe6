"""Fast single-ear inference: batch norm folded into the layers, preallocated buffers.

:class:`FusedPlaneNet` computes exactly what ``PlaneNet.predict`` computes in eval mode (up to
float rounding), with each Conv1d/Linear + BatchNorm pair folded into one affine layer, the
input scale folded into the first layer and the output scale into the P0 output, dropout
removed, and every intermediate tensor allocated once for a fixed point count. Its
:meth:`as_module` gives a plain ``nn.Module`` for ONNX export (:func:`export_onnx`);
:class:`OrtPlaneNet` runs that file with ONNX Runtime.

:class:`EarPredictor` is the whole per-ear path of the robot: sphere crop of an organized frame
(only the pixel window the sphere can project into is examined), bounding-box centring,
random sampling, forward, and the plane mapped back to the camera frame.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from annotator.errors import AnnotatorError
from annotator.model.crop import DEFAULT_N_POINTS

__all__ = ["PRECISIONS", "FusedPlaneNet", "OrtPlaneNet", "EarPredictor", "InferenceError", "export_onnx", "fuse_affine",
           "native_bfloat16", "resolve_precision"]


class InferenceError(AnnotatorError):
    """An inference file cannot be written or read (ONNX export / ONNX Runtime session)."""


def fuse_affine(layer, bn=None) -> tuple[np.ndarray, np.ndarray]:
    """(W (in, out), b (out,)) float32 of a Conv1d(k=1)/Linear followed by an eval BatchNorm."""
    w = layer.weight.detach().double().reshape(layer.weight.shape[0], -1)  # (out, in)
    b = layer.bias.detach().double() if layer.bias is not None else w.new_zeros(w.shape[0])
    if bn is not None:
        g = bn.weight.detach().double() / (bn.running_var.detach().double() + bn.eps).sqrt()
        w = w * g[:, None]
        b = (b - bn.running_mean.detach().double()) * g + bn.bias.detach().double()
    return w.T.contiguous().float().numpy(), b.float().numpy()


def _seq_pairs(seq) -> list[tuple]:
    from torch import nn

    mods = list(seq)
    pairs = []
    for i, m in enumerate(mods):
        if isinstance(m, (nn.Conv1d, nn.Linear)):
            bn = mods[i + 1] if i + 1 < len(mods) and isinstance(mods[i + 1], nn.BatchNorm1d) else None
            pairs.append((m, bn))
    return pairs


def _unit_normal(raw: np.ndarray) -> np.ndarray:
    """(6,) raw ``[P0 m, nz]`` -> float64 ``[P0 m, unit nz]``."""
    r = raw.astype(np.float64)
    r[3:] /= max(np.linalg.norm(r[3:]), 1e-12)
    return r


PRECISIONS = ("auto", "float32", "bfloat16")


def native_bfloat16() -> bool:
    """Whether this CPU multiplies bfloat16 matrices in hardware (AVX512-BF16 or AMX), where the
    fused network's per-point layers run ~4x faster in bfloat16 (docs/model.md)."""
    try:
        import torch

        return bool(torch.ops.mkldnn._is_mkldnn_bf16_supported())
    except (AttributeError, RuntimeError):
        return False


def resolve_precision(precision: str) -> str:
    """``auto`` -> ``bfloat16`` where :func:`native_bfloat16`, else ``float32``; InferenceError
    for a name not in :data:`PRECISIONS`."""
    if precision not in PRECISIONS:
        raise InferenceError(f"unknown precision {precision!r}; choose one of {', '.join(PRECISIONS)}")
    if precision == "auto":
        return "bfloat16" if native_bfloat16() else "float32"
    return precision


_LINEAR_RELU = None  # probed once: torch.ops.mkldnn._linear_pointwise, or False where it fails


def _linear_relu():
    """oneDNN's fused linear + ReLU (``torch.ops.mkldnn._linear_pointwise``, weight (out, in))
    where it runs and is right, else None. On the AMD EPYC here it takes half the time of
    ``addmm`` + ``relu_`` for the per-point layers in float32 (docs/model.md)."""
    global _LINEAR_RELU
    if _LINEAR_RELU is None:
        import torch

        try:
            op = torch.ops.mkldnn._linear_pointwise
            x = torch.tensor([[1.0, -2.0, 3.0], [0.5, 0.0, -1.0]])
            w = torch.tensor([[1.0, 1.0, 1.0], [-1.0, 0.0, 2.0]])
            b = torch.tensor([0.5, -1.0])
            ok = all(torch.allclose(op(x.to(dt), w.to(dt), b.to(dt), "relu", [], "").float(),
                                    torch.relu(x @ w.T + b), atol=1e-2) for dt in (torch.float32, torch.bfloat16))
            _LINEAR_RELU = op if ok else False
        except (AttributeError, RuntimeError, TypeError):
            _LINEAR_RELU = False
    return _LINEAR_RELU or None


class FusedPlaneNet:
    """Inference-only PlaneNet for batch 1 and a fixed point count ``n_points``."""

    def __init__(self, model, n_points: int = DEFAULT_N_POINTS, threads: int = 0, precision: str = "float32") -> None:
        import torch

        from annotator.model.train import set_threads

        set_threads(threads)
        cfg = model.config
        self.arch, self.n_points, self.scale = cfg.arch, n_points, float(cfg.scale)
        self.precision = resolve_precision(precision)
        self.parts = None
        if cfg.members > 1:  # an ensemble: the mean of the members' raw outputs
            for part in model.parts:
                part.config.mirror_mean = cfg.mirror_mean
            self.parts = [FusedPlaneNet(part, n_points, threads, self.precision) for part in model.parts]
            return

        def feat(f):
            layers = [fuse_affine(c, b) for c, b in _seq_pairs(f.mlp)]
            w0, b0 = layers[0]
            layers[0] = (w0 / self.scale, b0)
            return layers

        def fc(seq):
            return [fuse_affine(c, b) for c, b in _seq_pairs(seq)]

        if cfg.arch == "full":
            self.branches = [(feat(model.feat_p), fc(model.fc_p)), (feat(model.feat_n), fc(model.fc_n))]
        elif cfg.arch == "early":
            f = feat(model.feat)
            self.branches = [(f, fc(model.fc_p)), (None, fc(model.fc_n))]
        else:
            self.branches = [(feat(model.feat), fc(model.fc)), (None, [])]
        wn, bn = fuse_affine(model.out_n)
        p_out = None  # the FC head's P0 layer (W, b); None for the vote head
        if cfg.p0_head == "vote":
            v = model.vote_p
            wl, bl = fuse_affine(v.point)
            wc = v.context.weight.detach().T.contiguous().numpy()
            wo, bo = fuse_affine(v.out)
            wo[:, 1:] *= self.scale  # offsets in metres: P0 = sum w (x + scale * offset)
            bo[1:] *= self.scale
            self.vote = (wl, bl, wc, wo, bo)
        else:
            self.vote = None
            wp, bp = fuse_affine(model.out_p)
            p_out = (wp * self.scale, bp * self.scale)
        self.out = [p_out, (wn, bn)]
        T = lambda a: torch.from_numpy(np.ascontiguousarray(a))  # noqa: E731
        # the per-point layers (nearly all the arithmetic) in ``precision``; the FC layers, the
        # vote's softmax and weighted sum and the outputs in float32
        self._dt = dt = getattr(torch, self.precision)
        P = lambda a: T(a).to(dt)  # noqa: E731
        self._t = []
        for f_layers, fc_layers in self.branches:
            self._t.append((
                [(P(w), P(b)) for w, b in f_layers] if f_layers is not None else None,
                [(T(w), T(b)) for w, b in fc_layers],
            ))
        self._out_t = [None if o is None else (T(o[0]), T(o[1])) for o in self.out]
        self._lin = _linear_relu()
        if self._lin is not None:  # its weights (out, in)
            self._t_lin = [None if f is None else [(w.T.contiguous(), b) for w, b in f] for f, _ in self._t]

        # with mirror_mean the crop and its x mirror go through as one (2 n)-point batch
        self.copies = c = 2 if getattr(cfg, "mirror_mean", False) else 1
        self._x = torch.zeros(c * n_points, 3)
        self._xp = self._x if dt == torch.float32 else torch.zeros(c * n_points, 3, dtype=dt)
        self._buf = []
        for f_layers, fc_layers in self._t:
            self._buf.append((
                [torch.empty(c * n_points, w.shape[1], dtype=dt) for w, _ in f_layers] if f_layers is not None else None,
                [torch.empty(c, w.shape[1]) for w, _ in fc_layers],
            ))
        if self.vote is not None:
            wl, bl, wc, wo, bo = self.vote
            self._vote_t = (P(wl), P(bl), T(wc), P(wo), P(bo))
            if self._lin is not None:
                self._vote_lin = (self._vote_t[0].T.contiguous(), self._vote_t[3].T.contiguous())
            v = self.vote[0].shape[1]
            self._vote_buf = (torch.empty(c, v), torch.empty(c * n_points, v, dtype=dt),
                              torch.empty(c * n_points, 4, dtype=dt))
        self._res = torch.empty(c, 6)
        from annotator.model.data import MIRROR

        self._mirror = torch.tensor(MIRROR)

    def forward_raw(self, points: np.ndarray) -> np.ndarray:
        """(n_points, 3) float32 metres, crop frame -> (6,) ``[P0 m, nz (unnormalised)]``."""
        import torch

        if self.parts is not None:
            return self._members_raw(points)
        n, c = self.n_points, self.copies
        with torch.inference_mode():
            self._x[:n].copy_(torch.from_numpy(np.asarray(points, dtype=np.float32)))
            if c == 2:
                torch.mul(self._x[:n], self._mirror, out=self._x[n:])
            if self._xp is not self._x:
                self._xp.copy_(self._x)
            g = local = None
            for k, ((f_layers, fc_layers), (f_buf, fc_buf)) in enumerate(zip(self._t, self._buf)):
                if f_layers is not None:
                    h = self._xp
                    if self._lin is not None:
                        for w, b in self._t_lin[k]:
                            h = self._lin(h, w, b, "relu", [], "")
                    else:
                        for (w, b), o in zip(f_layers, f_buf):
                            torch.addmm(b, h, w, out=o)
                            o.relu_()
                            h = o
                    local = h
                    g = h.view(c, n, -1).amax(dim=1).float()
                h = g
                for (w, b), o in zip(fc_layers, fc_buf):
                    torch.addmm(b, h, w, out=o)
                    o.relu_()
                    h = o
                if k == 0 or self.arch == "late":
                    self._p0_into(h, local)
                if k == 1 or self.arch == "late":
                    w, b = self._out_t[1]
                    torch.addmm(b, h, w, out=self._res[:, 3:])
                if self.arch == "late":
                    break
            if c == 1:
                return self._res[0].numpy().copy()
            r = self._res.numpy().astype(np.float64)
            r[1, [0, 3]] *= -1
            return (0.5 * (r[0] + r[1])).astype(np.float32)

    def _members_raw(self, points: np.ndarray) -> np.ndarray:
        r = np.mean([part.forward_raw(points).astype(np.float64) for part in self.parts], axis=0)
        return r.astype(np.float32)

    def _p0_into(self, h, local) -> None:
        """P0 (metres) from the P0 branch's FC output ``h`` (c, F) and point features ``local``."""
        import torch

        if self.vote is None:
            w, b = self._out_t[0]
            torch.addmm(b, h, w, out=self._res[:, :3])
            return
        n, c = self.n_points, self.copies
        wl, bl, wc, wo, bo = self._vote_t
        ctx, hid, o = self._vote_buf
        torch.mm(h, wc, out=ctx)
        if self._lin is not None:
            wl_t, wo_t = self._vote_lin
            hid = self._lin(local, wl_t, bl, "none", [], "")
            hid.view(c, n, -1).add_(ctx.to(hid.dtype)[:, None, :]).relu_()
            o = self._lin(hid, wo_t, bo, "none", [], "")
        else:
            torch.mm(local, wl, out=hid)
            hid.view(c, n, -1).add_((ctx.to(hid.dtype) + bl)[:, None, :]).relu_()
            torch.addmm(bo, hid, wo, out=o)
        o = o.float() if o.dtype != torch.float32 else o
        o3 = o.view(c, n, 4)
        wgt = torch.softmax(o3[:, :, 0], dim=1)
        o[:, 1:] += self._x
        self._res[:, :3].copy_(torch.bmm(wgt[:, None, :], o3[:, :, 1:])[:, 0])

    def predict(self, points: np.ndarray) -> np.ndarray:
        """(n_points, 3) -> (6,) ``[P0 m, unit nz]`` float64 in the crop frame."""
        return _unit_normal(self.forward_raw(points))

    def as_module(self):
        """A plain torch ``nn.Module`` (1, n, 3) -> (1, 6) raw with the fused weights (for ONNX)."""
        import torch
        from torch import nn

        fused = self
        if self.parts is not None:
            subs = [p.as_module() for p in self.parts]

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
                x = x[0]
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
    """Write the fused network as ONNX: input ``points`` (1, n, 3) f32 metres, output ``plane``
    (1, 6) ``[P0 m, nz unnormalised]``."""
    import torch

    path = Path(path)
    mod = FusedPlaneNet(model, n_points).as_module()
    x = torch.zeros(1, n_points, 3)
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
        self.n_points = int(shape[1])
        self._x = np.zeros((1, self.n_points, 3), dtype=np.float32)

    def forward_raw(self, points: np.ndarray) -> np.ndarray:
        self._x[0] = points
        return self.session.run(None, {"points": self._x})[0][0]

    def predict(self, points: np.ndarray) -> np.ndarray:
        return _unit_normal(self.forward_raw(points))


class EarPredictor:
    """Crop + centre + sample + forward for one ear of a frame; planes in the camera frame.

    ``net``: a FusedPlaneNet or OrtPlaneNet. ``spec``: the run's crop spec (what it was trained
    on; :func:`annotator.model.predict.make_predictor` passes it). The crop is
    :func:`annotator.model.crop.make_crop` on the pixel window the sphere can project into.
    """

    def __init__(self, net, spec=None, seed: int = 0) -> None:
        from annotator.model.crop import CropSpec

        self.net = net
        self.spec = CropSpec() if spec is None else spec
        self.radius, self.n = self.spec.radius_m, self.spec.n_points
        self.rng = np.random.default_rng(seed)
        self._pts = np.empty((self.n, 3), dtype=np.float32)

    def _span(self, f: float, c: float, x: float, z: float, n: int) -> tuple[int, int]:
        """Pixel range [lo, hi) along one image axis (focal ``f``, principal point ``c``, ``n``
        pixels) of the rays that meet the sphere at lateral ``x``, depth ``z`` (m; z > radius).

        The extremes of x/z over the sphere are the slopes k of its tangent planes x = k z:
        (z^2 - r^2) k^2 - 2 x z k + x^2 - r^2 = 0; a pixel of margin covers float rounding."""
        a = z * z - self.radius ** 2
        s = self.radius * np.sqrt(x * x + a)
        lo, hi = f * (x * z - s) / a + c, f * (x * z + s) / a + c
        return max(0, int(np.floor(lo)) - 1), min(n, int(np.ceil(hi)) + 2)

    def _window(self, frame, center: np.ndarray) -> np.ndarray:
        """The frame's points (k,3) whose pixels can hold points of the sphere (all if unknown).

        Frame points are in the camera frame whatever the extrinsics (camera-to-world) say."""
        pts = frame.points
        intr = getattr(frame, "intrinsics", None)
        shape = getattr(frame, "shape", None)
        if intr is None or shape is None or not np.all(np.isfinite(center)):
            return pts.reshape(-1, 3)
        z = center[2]
        if z - self.radius <= 0.05:
            return pts.reshape(-1, 3)
        h, w = shape
        u0, u1 = self._span(intr.fx, intr.cx, center[0], z, w)
        v0, v1 = self._span(intr.fy, intr.cy, center[1], z, h)
        if u0 >= u1 or v0 >= v1:
            return pts[:0].reshape(-1, 3)
        return pts.reshape(h, w, 3)[v0:v1, u0:u1].reshape(-1, 3)

    @staticmethod
    def _center(center) -> np.ndarray:
        c = np.asarray(center, dtype=np.float64).reshape(-1)
        return c if c.shape == (3,) else np.full(3, np.nan)

    def window(self, frame, center) -> np.ndarray:
        """The points (k,3) of ``frame`` that :meth:`crop` examines for a sphere at ``center``:
        all a crop needs of the frame (``annotator predict --workers`` reads frames elsewhere)."""
        return self._window(frame, self._center(center))

    def crop(self, frame, center, what: str = "crop") -> tuple[np.ndarray, np.ndarray, bool]:
        """(points (n,3) crop frame, offset (3,) camera frame, resampled); CropError naming
        ``what`` where the sphere holds too few valid points."""
        c = self._center(center)
        return self.crop_window(self._window(frame, c), c, what)

    def crop_window(self, window: np.ndarray, center, what: str = "crop") -> tuple[np.ndarray, np.ndarray, bool]:
        """:meth:`crop` from the points :meth:`window` gave (the same crop, the same draws)."""
        from annotator.model.crop import make_crop

        crop = make_crop(window, self._center(center), self.spec, self.rng, what, out=self._pts)
        return crop.points, crop.offset, crop.resampled

    def predict_window(self, window: np.ndarray, center, what: str = "crop") -> tuple[np.ndarray, np.ndarray, bool]:
        """:meth:`predict` from the points :meth:`window` gave."""
        pts, off, resampled = self.crop_window(window, center, what)
        r = self.net.predict(pts)
        return r[:3] + off, r[3:], resampled

    def predict(self, frame, center, what: str = "crop") -> tuple[np.ndarray, np.ndarray, bool]:
        """(P0 (3,) camera frame m, unit nz (3,), resampled) for the ear around ``center``."""
        pts, off, resampled = self.crop(frame, center, what)
        r = self.net.predict(pts)
        return r[:3] + off, r[3:], resampled
