"""Kinect V2 rendering: z-buffer splatting of dense surface samples and a time-of-flight noise model.

Everything here is in the camera frame (metres; x right, y down, z forward) at the Kinect V2's
512x424 depth resolution. A render is made in two steps:

1. :func:`rasterize`: every surface sample is projected to its nearest pixel and the nearest
   sample per pixel wins (back faces of closed surfaces culled; sheets are two-sided); analytic
   planes (the conveyor belt) are ray cast per pixel. Gives the ideal depth, the surface's
   incidence angle, the part label and the shaded colour per pixel.
2. :func:`apply_tof_noise`: what a time-of-flight camera makes of it (see :class:`KinectNoise`):
   missing returns at grazing angles, flying pixels along depth edges, range-dependent depth
   noise, the range limits and the sensor's 1 mm depth quantisation.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from annotator.clouds.camera import CameraIntrinsics
from annotator.synth.shapes import Surface

__all__ = ["KinectNoise", "BeltPlane", "Raster", "rasterize", "apply_tof_noise"]


@dataclass(frozen=True)
class KinectNoise:
    """Time-of-flight noise model (distances in metres, angles in degrees).

    - depth noise: Gaussian along the ray, ``sigma(z) = sigma_1m * (z / 1 m) ** range_exponent``
      (Kinect V2: about 1.5 mm at 1 m, growing about quadratically with range), divided by
      ``cos(incidence) ** incidence_exponent`` (less light returns from oblique surfaces;
      cos clipped at 0.2);
    - missing returns at grazing incidence: the probability of no return rises linearly from 0 at
      ``grazing_start_deg`` to 1 at ``grazing_end_deg`` (angle between the ray and the surface normal);
    - flying pixels: a pixel whose 3x3 neighbourhood spans more than ``edge_threshold_m`` in depth
      becomes, with probability ``flying_prob``, a mix ``z_near + a (z_far - z_near)``, a ~ U(0, 1),
      of the near and far surfaces (the two phases mixed in one pixel); edge pixels next to a pixel
      with no return are dropped with probability ``edge_dropout``;
    - returns only between ``min_range`` and ``max_range``; depth quantised to ``quantization_m``
      (the sensor reports whole millimetres; 0 = off);
    - colour: Gaussian noise of ``color_sigma`` (0..255 units) per channel.
    """

    sigma_1m: float = 0.0015
    range_exponent: float = 2.0
    incidence_exponent: float = 0.5
    grazing_start_deg: float = 70.0
    grazing_end_deg: float = 86.0
    flying_prob: float = 0.5
    edge_threshold_m: float = 0.03
    edge_dropout: float = 0.3
    min_range: float = 0.5
    max_range: float = 4.5
    quantization_m: float = 0.001
    color_sigma: float = 3.0

    def sigma(self, z: np.ndarray | float, cos_incidence: np.ndarray | float = 1.0) -> np.ndarray | float:
        """Depth noise standard deviation (m) at range ``z`` (m) and incidence cosine ``cos_incidence``."""
        c = np.clip(cos_incidence, 0.2, 1.0)
        return self.sigma_1m * np.abs(z) ** self.range_exponent / c ** self.incidence_exponent


#: A model without any noise (for ground-truth renders and tests).
NO_NOISE = KinectNoise(sigma_1m=0.0, grazing_start_deg=90.0, grazing_end_deg=91.0, flying_prob=0.0,
                       edge_dropout=0.0, quantization_m=0.0, color_sigma=0.0)
__all__.append("NO_NOISE")


@dataclass(frozen=True)
class BeltPlane:
    """A bounded plane (camera frame): points ``origin + s u + t v`` with |s| <= half_u,
    |t| <= half_v; ``albedo`` RGB 0..1 with a stripe every ``stripe_m`` along u (modular belt)."""

    origin: np.ndarray
    u: np.ndarray
    v: np.ndarray
    half_u: float
    half_v: float
    albedo: tuple[float, float, float]
    label: int
    stripe_m: float = 0.05


@dataclass
class Raster:
    """Ideal (noise-free) render, (H,W) images: ``depth`` m (NaN = nothing), ``cos_incidence``,
    ``labels`` int16 (0 = nothing), ``colors`` float RGB 0..1, ``sample`` index of the winning
    surface sample (-1 = none or a plane)."""

    depth: np.ndarray
    cos_incidence: np.ndarray
    labels: np.ndarray
    colors: np.ndarray
    sample: np.ndarray


def _project(points: np.ndarray, intr: CameraIntrinsics) -> tuple[np.ndarray, np.ndarray]:
    z = points[:, 2]
    ok = z > 1e-3
    zs = np.where(ok, z, 1.0)
    u = np.rint(intr.fx * points[:, 0] / zs + intr.cx)
    v = np.rint(intr.fy * points[:, 1] / zs + intr.cy)
    ok &= (u >= 0) & (u < intr.width) & (v >= 0) & (v < intr.height)
    flat = np.where(ok, v * intr.width + u, -1).astype(np.int64)
    return flat, ok


def zbuffer(points: np.ndarray, intr: CameraIntrinsics) -> tuple[np.ndarray, np.ndarray]:
    """Nearest sample per pixel: ((H*W,) depth, inf where empty; (H*W,) winning index, -1 where empty)."""
    n_pix = intr.width * intr.height
    flat, ok = _project(points, intr)
    idx = np.flatnonzero(ok)
    flat = flat[idx]
    z = points[idx, 2]
    zbuf = np.full(n_pix, np.inf)
    np.minimum.at(zbuf, flat, z)
    win = z == zbuf[flat]
    winner = np.full(n_pix, -1, dtype=np.int64)
    winner[flat[win]] = idx[win]
    return zbuf, winner


def _fill_bleed_through(depth: np.ndarray, winner: np.ndarray, w: int, h: int, gap: float = 0.02) -> None:
    """Splatting leaves pin-holes where a farther surface shows through a nearer one. A pixel
    with at least 6 of its 8 neighbours nearer by more than ``gap`` takes the nearest
    neighbour's sample (in place)."""
    d = depth.reshape(h, w)
    wn = winner.reshape(h, w)
    pad = np.pad(d, 1, constant_values=np.inf)
    padw = np.pad(wn, 1, constant_values=-1)
    nearer = np.zeros((h, w), np.int8)
    best = np.full((h, w), np.inf)
    best_w = np.full((h, w), -1, np.int64)
    for dv in (-1, 0, 1):
        for du in (-1, 0, 1):
            if dv == 0 and du == 0:
                continue
            nd = pad[1 + dv:1 + dv + h, 1 + du:1 + du + w]
            nearer += nd < d - gap
            better = nd < best
            best = np.where(better, nd, best)
            best_w = np.where(better, padw[1 + dv:1 + dv + h, 1 + du:1 + du + w], best_w)
    fix = (nearer >= 6) & np.isfinite(best)
    d[fix] = best[fix]
    wn[fix] = best_w[fix]


def rasterize(surface: Surface, intr: CameraIntrinsics, light_dir: np.ndarray,
              planes: tuple[BeltPlane, ...] = (), ambient: float = 0.35) -> Raster:
    """Ideal render of camera-frame ``surface`` samples plus analytic ``planes``.

    Back faces of closed parts (``two_sided`` False) are culled, sheet normals are flipped to
    face the camera. Colour = albedo * (ambient + (1 - ambient) * max(0, n . light_dir)), with
    ``light_dir`` the unit direction towards the light in the camera frame.
    """
    w, h = intr.width, intr.height
    pts = surface.points
    nrm = surface.normals
    facing = np.einsum("ij,ij->i", nrm, pts) < 0
    keep = facing | surface.two_sided
    idx_keep = np.flatnonzero(keep)
    zbuf, winner_local = zbuffer(pts[idx_keep], intr)
    winner = np.full_like(winner_local, -1)
    winner[winner_local >= 0] = idx_keep[winner_local[winner_local >= 0]]
    _fill_bleed_through(zbuf, winner, w, h)

    labels = np.zeros(w * h, np.int16)
    colors = np.zeros((w * h, 3))
    cosi = np.zeros(w * h)
    hit = winner >= 0
    widx = winner[hit]
    p = pts[widx]
    n = nrm[widx]
    ray = p / np.linalg.norm(p, axis=1, keepdims=True)
    cn = np.einsum("ij,ij->i", n, ray)
    n = np.where(cn[:, None] > 0, -n, n)  # face the camera
    cosi[hit] = np.abs(cn)
    shade = ambient + (1 - ambient) * np.clip(n @ light_dir, 0.0, None)
    colors[hit] = surface.colors[widx] * shade[:, None]
    labels[hit] = surface.labels[widx]
    depth = zbuf

    if planes:
        # ray of pixel (u, v): r = (rx, ry, 1), so the hit's depth z is the ray parameter t
        rx = ((np.arange(w, dtype=np.float64) - intr.cx) / intr.fx)[None, :]
        ry = ((np.arange(h, dtype=np.float64) - intr.cy) / intr.fy)[:, None]
        rnorm = np.sqrt(rx * rx + ry * ry + 1.0)
        depth2 = depth.reshape(h, w)
        for pl in planes:
            pn = np.cross(pl.u, pl.v)
            pn /= np.linalg.norm(pn)
            denom = rx * pn[0] + ry * pn[1] + pn[2]
            with np.errstate(divide="ignore", invalid="ignore"):
                t = float(pl.origin @ pn) / denom
            su = t * (rx * pl.u[0] + ry * pl.u[1] + pl.u[2]) - float(pl.origin @ pl.u)
            tv = t * (rx * pl.v[0] + ry * pl.v[1] + pl.v[2]) - float(pl.origin @ pl.v)
            on = ((t > 0) & (np.abs(su) <= pl.half_u) & (np.abs(tv) <= pl.half_v) & (t < depth2)).reshape(-1)
            depth[on] = t.reshape(-1)[on]
            labels[on] = pl.label
            winner[on] = -1
            cosi[on] = (np.abs(denom) / rnorm).reshape(-1)[on]
            stripe = 0.85 + 0.15 * (np.floor(su.reshape(-1)[on] / pl.stripe_m) % 2)
            lam = ambient + (1 - ambient) * max(0.0, float((pn if pn @ light_dir > 0 else -pn) @ light_dir))
            colors[on] = np.asarray(pl.albedo)[None, :] * (stripe * lam)[:, None]
    depth = np.where(np.isfinite(depth), depth, np.nan)
    return Raster(depth=depth.reshape(h, w), cos_incidence=cosi.reshape(h, w), labels=labels.reshape(h, w),
                  colors=colors.reshape(h, w, 3), sample=winner.reshape(h, w))


def _neighbour_range(depth: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Per pixel over its 3x3 neighbourhood: (min depth, max depth, any neighbour without a return)."""
    h, w = depth.shape
    pad = np.pad(depth, 1, constant_values=np.nan)
    lo = depth.copy()
    hi = depth.copy()
    missing = np.zeros((h, w), bool)
    for dv in (-1, 0, 1):
        for du in (-1, 0, 1):
            if dv == 0 and du == 0:
                continue
            nd = pad[1 + dv:1 + dv + h, 1 + du:1 + du + w]
            lo = np.fmin(lo, nd)
            hi = np.fmax(hi, nd)
            missing |= np.isnan(nd)
    return lo, hi, missing


def apply_tof_noise(raster: Raster, noise: KinectNoise, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Noisy Kinect V2 measurement of an ideal render.

    Returns ((H,W) float32 depth in metres, NaN = no return; (H,W,3) uint8 colour, black where
    no return; (H,W) bool, True where the pixel became a flying pixel). Random draws are made
    for the pixels with a return only (deterministic for a given render and generator state).
    """
    depth = raster.depth.astype(np.float64).copy()
    h, w = depth.shape
    flat = depth.reshape(-1)
    idx = np.flatnonzero(np.isfinite(flat))
    # missing returns at grazing incidence
    cosi = raster.cos_incidence.reshape(-1)[idx]
    ang = np.degrees(np.arccos(np.clip(cosi, 0.0, 1.0)))
    span = max(noise.grazing_end_deg - noise.grazing_start_deg, 1e-6)
    p_miss = np.clip((ang - noise.grazing_start_deg) / span, 0.0, 1.0)
    flat[idx[rng.random(idx.size) < p_miss]] = np.nan
    # flying pixels along depth edges
    lo, hi, missing = _neighbour_range(depth)
    lo, hi, missing = lo.reshape(-1)[idx], hi.reshape(-1)[idx], missing.reshape(-1)[idx]
    z = flat[idx]
    ok = np.isfinite(z)
    u_fly, alpha, u_drop = rng.random((3, idx.size))
    fly = ok & (hi - lo > noise.edge_threshold_m) & (u_fly < noise.flying_prob)
    z = np.where(fly, lo + alpha * (hi - lo), z)
    z[ok & missing & (u_drop < noise.edge_dropout)] = np.nan
    # depth noise, range limits, quantisation
    z = z + rng.standard_normal(idx.size) * noise.sigma(np.nan_to_num(z), cosi)
    z[~((z >= noise.min_range) & (z <= noise.max_range))] = np.nan
    if noise.quantization_m > 0:
        # whole sensor units, converted as the store and depth PNG readers do: float32(units) / float32(units per m)
        per_m = np.float32(1.0 / noise.quantization_m)
        with np.errstate(invalid="ignore"):
            z32 = (np.round(z * float(per_m)).astype(np.float32) / per_m).astype(np.float32)
    else:
        z32 = z.astype(np.float32)
    depth32 = np.full(h * w, np.nan, np.float32)
    depth32[idx] = z32
    good = np.isfinite(z32)
    col = np.zeros((h * w, 3), np.uint8)
    c = raster.colors.reshape(-1, 3)[idx[good]] * 255.0 + noise.color_sigma * rng.standard_normal((int(good.sum()), 3))
    col[idx[good]] = np.clip(np.rint(c), 0, 255).astype(np.uint8)
    flying = np.zeros(h * w, bool)
    flying[idx[good & fly]] = True
    return depth32.reshape(h, w), col.reshape(h, w, 3), flying.reshape(h, w)
