"""Fast single-ear inference: batch norm folded into the layers, preallocated buffers.

:class:`FusedPlaneNet` computes exactly what ``PlaneNet.predict`` computes in eval mode (up to
float rounding), with each Conv1d/Linear + BatchNorm pair folded into one affine layer, the
input scale folded into the first layer and the output scale into the P0 output, dropout
removed, and every intermediate tensor allocated once for a fixed point count.
:mod:`annotator.model.onnx_net` exports it to ONNX and runs that file with ONNX Runtime.

:class:`EarPredictor` is the whole per-ear path of the robot: sphere crop of an organized frame
(only the pixel window the sphere can project into is examined), bounding-box centring,
random sampling, forward, and the plane mapped back to the camera frame.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from annotator.errors import AnnotatorError
from annotator.model.crop import DEFAULT_N_POINTS

__all__ = ["PRECISIONS", "FusedPlaneNet", "EarPredictor", "InferenceError", "fuse_affine", "native_bfloat16",
           "resolve_precision", "unit_normal_row"]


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


def unit_normal_row(raw: np.ndarray) -> np.ndarray:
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

        # with mirror_mean the crop and its x mirror go through as one (2 n)-point batch; with
        # p0_draws D the P0 branch takes D such pairs (copy j = draw j // c, mirrored if j odd),
        # the normal branch the first
        self.copies = c = 2 if getattr(cfg, "mirror_mean", False) else 1
        self.p0_draws = d = int(getattr(cfg, "p0_draws", 1))
        self._x = torch.zeros(c * d * n_points, 3)
        self._xp = self._x if dt == torch.float32 else torch.zeros(c * d * n_points, 3, dtype=dt)
        self._buf = []  # outputs of addmm; oneDNN's fused op allocates its own
        for k, (f_layers, fc_layers) in enumerate(self._t):
            m = c * d if k == 0 else c
            self._buf.append((
                [torch.empty(m * n_points, w.shape[1], dtype=dt) for w, _ in f_layers]
                if f_layers is not None and self._lin is None else None,
                [torch.empty(c * d, w.shape[1]) for w, _ in fc_layers],
            ))
        if self.vote is not None:
            wl, bl, wc, wo, bo = self.vote
            self._vote_t = (P(wl), P(bl), T(wc), P(wo), P(bo))
            if self._lin is not None:
                self._vote_lin = (self._vote_t[0].T.contiguous(), self._vote_t[3].T.contiguous())
            v = self.vote[0].shape[1]
            self._vote_buf = (torch.empty(c * d, v),) + ((torch.empty(c * d * n_points, v, dtype=dt),
                                                            torch.empty(c * d * n_points, 4, dtype=dt))
                                                           if self._lin is None else (None, None))
        self._res = torch.empty(c * d, 6)
        from annotator.model.data import MIRROR

        self._mirror = torch.tensor(MIRROR)

    def forward_raw(self, points: np.ndarray) -> np.ndarray:
        """(n_points, 3) float32 metres, crop frame, or (D, n_points, 3), D <= ``p0_draws``
        samples of the crop -> (6,) ``[P0 m, nz (unnormalised)]``: P0 the mean over the samples,
        nz the first sample's (the P0 network alone sees the others)."""
        import torch

        if self.parts is not None:
            return self._members_raw(points)
        n, c = self.n_points, self.copies
        pts = np.asarray(points, dtype=np.float32)
        draws = 1 if pts.ndim == 2 else pts.shape[0]
        if pts.shape[-2:] != (n, 3) or pts.ndim not in (2, 3) or draws > self.p0_draws:
            raise InferenceError(f"points of shape {pts.shape}: want ({n}, 3) or (D, {n}, 3) with D <= {self.p0_draws}")
        pts = pts.reshape(draws, n, 3)
        with torch.inference_mode():
            for j in range(draws):
                x = self._x[j * c * n: j * c * n + n]
                x.copy_(torch.from_numpy(pts[j]))
                if c == 2:
                    torch.mul(x, self._mirror, out=self._x[j * c * n + n: (j + 1) * c * n])
            cp = c * draws  # copies through the P0 branch
            if self._xp is not self._x:
                self._xp[:cp * n].copy_(self._x[:cp * n])
            g = local = None
            for k, ((f_layers, fc_layers), (f_buf, fc_buf)) in enumerate(zip(self._t, self._buf)):
                m = cp if k == 0 else c  # copies through this branch
                if f_layers is not None:
                    h = self._xp[:m * n]
                    if self._lin is not None:
                        for w, b in self._t_lin[k]:
                            h = self._lin(h, w, b, "relu", [], "")
                    else:
                        for (w, b), o in zip(f_layers, f_buf):
                            torch.addmm(b, h, w, out=o[:m * n])
                            h = o[:m * n].relu_()
                    local = h
                    g = h.view(m, n, -1).amax(dim=1).float()
                h = g[:m]
                for (w, b), o in zip(fc_layers, fc_buf):
                    torch.addmm(b, h, w, out=o[:m])
                    h = o[:m].relu_()
                if k == 0 or self.arch == "late":
                    self._p0_into(h, local, m)
                if k == 1 or self.arch == "late":
                    w, b = self._out_t[1]
                    torch.addmm(b, h[:c], w, out=self._res[:c, 3:])
                if self.arch == "late":
                    break
            if cp == 1:
                return self._res[0].numpy().copy()
            r = self._res[:cp].numpy().astype(np.float64)
            if c == 2:
                r[1::2, [0, 3]] *= -1  # the mirrored copies' x, mirrored back
            return np.concatenate([r[:, :3].mean(axis=0), r[:c, 3:].mean(axis=0)]).astype(np.float32)

    def _members_raw(self, points: np.ndarray) -> np.ndarray:
        r = np.mean([part.forward_raw(points).astype(np.float64) for part in self.parts], axis=0)
        return r.astype(np.float32)

    def _p0_into(self, h, local, m: int) -> None:
        """P0 (metres) of the first ``m`` copies from the P0 branch's FC output ``h`` (m, F) and
        point features ``local`` (m n, C)."""
        import torch

        if self.vote is None:
            w, b = self._out_t[0]
            torch.addmm(b, h, w, out=self._res[:m, :3])
            return
        n = self.n_points
        wl, bl, wc, wo, bo = self._vote_t
        ctx, hid, o = self._vote_buf
        ctx = ctx[:m]
        torch.mm(h, wc, out=ctx)
        if self._lin is not None:
            wl_t, wo_t = self._vote_lin
            hid = self._lin(local, wl_t, bl, "none", [], "")
            hid.view(m, n, -1).add_(ctx.to(hid.dtype)[:, None, :]).relu_()
            o = self._lin(hid, wo_t, bo, "none", [], "")
        else:
            hid, o = hid[:m * n], o[:m * n]
            torch.mm(local, wl, out=hid)
            hid.view(m, n, -1).add_((ctx.to(hid.dtype) + bl)[:, None, :]).relu_()
            torch.addmm(bo, hid, wo, out=o)
        o = o.float() if o.dtype != torch.float32 else o
        o3 = o.view(m, n, 4)
        wgt = torch.softmax(o3[:, :, 0], dim=1)
        o[:, 1:] += self._x[:m * n]
        self._res[:m, :3].copy_(torch.bmm(wgt[:, None, :], o3[:, :, 1:])[:, 0])

    def predict(self, points: np.ndarray) -> np.ndarray:
        """(n_points, 3) or (D, n_points, 3) -> (6,) ``[P0 m, unit nz]`` float64 in the crop frame."""
        return unit_normal_row(self.forward_raw(points))


class EarPredictor:
    """Crop + centre + sample + forward for one ear of a frame; planes in the camera frame.

    ``net``: a FusedPlaneNet or OrtPlaneNet. ``spec``: the run's crop spec (what it was trained
    on; :func:`annotator.model.predict.make_predictor` passes it). The crop is
    :func:`annotator.model.crop.make_crop` on the pixel window the sphere can project into, as
    many samples of it as the network's ``p0_draws`` (one without a network).
    """

    def __init__(self, net, spec=None, seed: int = 0) -> None:
        from annotator.model.crop import CropSpec

        self.net = net
        self.spec = CropSpec() if spec is None else spec
        self.radius, self.n = self.spec.radius_m, self.spec.n_points
        self.rng = np.random.default_rng(seed)
        self.draws = int(getattr(net, "p0_draws", 1))
        self._pts = np.empty((self.n, 3) if self.draws == 1 else (self.draws, self.n, 3), dtype=np.float32)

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
        """(points (n,3) (or (D, n, 3), D = ``draws``) crop frame, offset (3,) camera frame,
        resampled); CropError naming
        ``what`` where the sphere holds too few valid points."""
        c = self._center(center)
        return self.crop_window(self._window(frame, c), c, what)

    def crop_window(self, window: np.ndarray, center, what: str = "crop") -> tuple[np.ndarray, np.ndarray, bool]:
        """:meth:`crop` from the points :meth:`window` gave (the same crop, the same draws)."""
        from annotator.model.crop import make_crop

        crop = make_crop(window, self._center(center), self.spec, self.rng, what, out=self._pts, draws=self.draws)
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
