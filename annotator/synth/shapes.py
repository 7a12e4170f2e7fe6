"""Surface primitives sampled densely for z-buffer splatting.

A :class:`Surface` is a bag of oriented, coloured surface samples (metres, any one frame)
labelled by part. Closed primitives are (tapered) superquadrics, which also give a cheap
inside test so that samples buried inside another primitive can be dropped before rendering.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

__all__ = ["Surface", "Superquadric", "concat_surfaces", "rigid", "sample_plane_patch"]


@dataclass
class Surface:
    """(N,3) points, (N,3) unit normals, (N,3) float RGB in 0..1, (N,) int16 part label.

    ``two_sided`` (N,) bool marks sheet samples (ears) that are visible from both sides; the
    others are back-face culled. ``param`` (N,) float32 is a free per-sample parameter (the
    arc length from the ear base, metres, for ears; 0 elsewhere).
    """

    points: np.ndarray
    normals: np.ndarray
    colors: np.ndarray
    labels: np.ndarray
    two_sided: np.ndarray
    param: np.ndarray

    def __len__(self) -> int:
        return len(self.points)

    def select(self, keep: np.ndarray) -> "Surface":
        return Surface(self.points[keep], self.normals[keep], self.colors[keep], self.labels[keep],
                       self.two_sided[keep], self.param[keep])

    def transformed(self, rot: np.ndarray, trans: np.ndarray) -> "Surface":
        """Rigid transform x -> R x + t (normals rotated)."""
        return Surface(rigid(self.points, rot, trans), rigid(self.normals, rot), self.colors, self.labels,
                       self.two_sided, self.param)


def rigid(points: np.ndarray, rot: np.ndarray, trans: np.ndarray | None = None) -> np.ndarray:
    """(N,3) -> R p + t, in the points' dtype. Written out per column: a BLAS matmul of a tall
    (N,3) array by (3,3) is slow and contends for threads on a loaded machine."""
    r = np.asarray(rot, dtype=points.dtype)
    out = points[:, 0:1] * r[:, 0] + points[:, 1:2] * r[:, 1] + points[:, 2:3] * r[:, 2]
    if trans is not None:
        out += np.asarray(trans, dtype=points.dtype)
    return out


def concat_surfaces(parts: list[Surface]) -> Surface:
    return Surface(*(np.concatenate([getattr(p, f) for p in parts]) for f in
                     ("points", "normals", "colors", "labels", "two_sided", "param")))


def _spow(x: np.ndarray, e: float) -> np.ndarray:
    return np.sign(x) * np.abs(x) ** e


def _equal_arc(fx, fy, lo: float, hi: float, n: int, endpoint: bool, extra: np.ndarray | None = None) -> np.ndarray:
    """Parameters t in [lo, hi] spaced at equal arc length along the curve (fx(t), fy(t)):
    superquadric parameters with small exponents crowd at the corners otherwise."""
    t = np.linspace(lo, hi, 4096)
    if extra is not None:
        t = np.unique(np.concatenate([t, extra]))
    seg = np.hypot(np.diff(fx(t)), np.diff(fy(t)))
    arc = np.concatenate([[0.0], np.cumsum(seg)])
    target = np.linspace(0.0, arc[-1], n + (0 if endpoint else 1))
    if not endpoint:
        target = target[:-1]
    return np.interp(target, arc, t)


@dataclass(frozen=True)
class Superquadric:
    """Superquadric ellipsoid with semi-axes (a, b, c) along its local x, y, z, shape exponents
    ``e1`` (latitude, along z) and ``e2`` (longitude, in x-y), and a linear taper along local z
    (cross-section scale ``1 - taper * (z / c + 1) / 2``: 0 = none, 0.4 = the +z end 40% thinner).
    ``rot`` (3,3) local -> parent, ``center`` (3,) in the parent frame (metres).
    """

    a: float
    b: float
    c: float
    e1: float = 1.0
    e2: float = 1.0
    taper: float = 0.0
    rot: np.ndarray = field(default_factory=lambda: np.eye(3))
    center: np.ndarray = field(default_factory=lambda: np.zeros(3))

    def _scale(self, zl: np.ndarray) -> np.ndarray:
        return 1.0 - self.taper * (np.clip(zl / self.c, -1.0, 1.0) + 1.0) / 2.0

    def inside_mask(self, pts: np.ndarray, level: float = 1.0) -> np.ndarray:
        """(N,) bool: F < ``level`` (<= 1: inside), evaluated only within the bounding sphere."""
        pts = np.asarray(pts)
        r = float(np.sqrt(self.a ** 2 + self.b ** 2 + self.c ** 2))  # encloses even a boxy superquadric
        d = pts - self.center.astype(pts.dtype)
        near = np.flatnonzero(np.einsum("ij,ij->i", d, d) < r * r)
        out = np.zeros(len(pts), bool)
        if near.size:
            out[near] = self.inside_value(pts[near]) < level
        return out

    def inside_value(self, pts: np.ndarray) -> np.ndarray:
        """Implicit value F (< 1 inside, 1 on the surface) of (N,3) parent-frame points."""
        loc = rigid(np.asarray(pts, dtype=np.float64) - self.center, self.rot.T)
        s = self._scale(loc[:, 2])
        x = np.abs(loc[:, 0] / (self.a * s))
        y = np.abs(loc[:, 1] / (self.b * s))
        z = np.abs(loc[:, 2] / self.c)
        with np.errstate(over="ignore"):
            return (x ** (2 / self.e2) + y ** (2 / self.e2)) ** (self.e2 / self.e1) + z ** (2 / self.e1)

    def surface_point(self, direction: np.ndarray) -> np.ndarray:
        """Where the ray from the centre along the parent-frame ``direction`` leaves the surface."""
        d = np.asarray(direction, dtype=np.float64)
        d = d / np.linalg.norm(d)
        lo, hi = 0.0, 2.0 * max(self.a, self.b, self.c)
        for _ in range(40):  # bisection: F is monotonic along a ray from the centre
            mid = 0.5 * (lo + hi)
            if self.inside_value((self.center + mid * d)[None])[0] < 1.0:
                lo = mid
            else:
                hi = mid
        return self.center + lo * d

    def normal_at(self, p: np.ndarray, h: float = 1e-4) -> np.ndarray:
        """Outward unit normal (gradient of F) at parent-frame point ``p``."""
        offs = np.eye(3) * h
        g = (self.inside_value(p + offs) - self.inside_value(p - offs)) / (2 * h)
        return g / np.linalg.norm(g)

    def sample(self, spacing: float, color: tuple[float, float, float], label: int) -> Surface:
        """Samples on a (latitude, longitude) grid no coarser than ``spacing`` metres."""
        big = max(self.a, self.b, self.c)
        n_lat = max(8, int(np.ceil(np.pi * big / spacing)))
        n_lon = max(16, int(np.ceil(2 * np.pi * max(self.a, self.b) / spacing)))
        eta = _equal_arc(lambda t: big * _spow(np.cos(t), self.e1), lambda t: self.c * _spow(np.sin(t), self.e1),
                         -np.pi / 2, np.pi / 2, n_lat, endpoint=True,
                         extra=np.arcsin(_spow(np.linspace(-1.0, 1.0, 4097), 1.0 / self.e1)))
        om = _equal_arc(lambda t: self.a * _spow(np.cos(t), self.e2), lambda t: self.b * _spow(np.sin(t), self.e2),
                        -np.pi, np.pi, n_lon, endpoint=False)
        ce, se = np.cos(eta)[:, None], np.sin(eta)[:, None]
        co, so = np.cos(om)[None, :], np.sin(om)[None, :]
        zl = np.broadcast_to(self.c * _spow(se, self.e1), (n_lat, n_lon))
        s = self._scale(zl)
        xl = self.a * s * _spow(ce, self.e1) * _spow(co, self.e2)
        yl = self.b * s * _spow(ce, self.e1) * _spow(so, self.e2)
        loc = np.stack([xl, yl, zl], axis=-1)
        # normals from the grid tangents (periodic in longitude)
        d_lat = np.gradient(loc, axis=0)
        d_lon = (np.roll(loc, -1, axis=1) - np.roll(loc, 1, axis=1)) / 2
        nrm = np.cross(d_lon, d_lat)
        length = np.linalg.norm(nrm, axis=-1, keepdims=True)
        # poles: degenerate tangents; use the local position direction
        radial = loc / np.maximum(np.linalg.norm(loc, axis=-1, keepdims=True), 1e-12)
        nrm = np.where(length > 1e-12, nrm / np.maximum(length, 1e-12), radial)
        flip = np.einsum("ijk,ijk->ij", nrm, loc) < 0
        nrm[flip] *= -1
        pts = rigid(loc.reshape(-1, 3), self.rot, self.center)
        nrm = rigid(nrm.reshape(-1, 3), self.rot)
        n = len(pts)
        return Surface(pts, nrm, np.broadcast_to(np.asarray(color, dtype=np.float64), (n, 3)).copy(),
                       np.full(n, label, dtype=np.int16), np.zeros(n, bool), np.zeros(n, np.float32))


def sample_plane_patch(origin: np.ndarray, axis_u: np.ndarray, axis_v: np.ndarray, half_u: float,
                       half_v: float, spacing: float, color: tuple[float, float, float], label: int) -> Surface:
    """Samples on the rectangle ``origin + s u + t v`` (|s| <= half_u, |t| <= half_v); the
    normal is ``u x v``. Trim it afterwards with :meth:`Surface.select`."""
    u = np.asarray(axis_u, float) / np.linalg.norm(axis_u)
    v = np.asarray(axis_v, float) / np.linalg.norm(axis_v)
    s = np.arange(-half_u, half_u + 1e-12, spacing)
    t = np.arange(-half_v, half_v + 1e-12, spacing)
    ss, tt = np.meshgrid(s, t, indexing="ij")
    pts = origin + ss.reshape(-1, 1) * u + tt.reshape(-1, 1) * v
    n = len(pts)
    nrm = np.broadcast_to(np.cross(u, v), (n, 3)).copy()
    return Surface(pts, nrm, np.broadcast_to(np.asarray(color, float), (n, 3)).copy(),
                   np.full(n, label, dtype=np.int16), np.zeros(n, bool), np.zeros(n, np.float32))
