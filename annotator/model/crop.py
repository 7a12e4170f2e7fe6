"""Sphere crops of a cloud around a crop centre, re-centred on their bounding box, and sampling.

All coordinates are metres in the camera frame of the cloud unless said otherwise. A *crop* is
the set of valid points within ``radius`` of a crop centre (the detector's guess of where the
ear is); its points are then expressed relative to the crop's own bounding-box centre, the
*offset*, which is kept so that a plane predicted in the crop frame maps back to the camera
frame by adding the offset to P0 (nz is unchanged: the crop frame is only translated).

Crops with fewer points than the network wants are **resampled with replacement and flagged**
(``Crop.resampled``); crops with fewer than ``min_points`` (default 32) valid points are refused
with :class:`CropError`, since no cut can be inferred from such a crop.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from annotator.errors import AnnotatorError

__all__ = [
    "DEFAULT_MIN_POINTS",
    "DEFAULT_N_POINTS",
    "DEFAULT_RADIUS_M",
    "Crop",
    "CropError",
    "bbox_center",
    "farthest_point_sample",
    "make_crop",
    "sample_indices",
    "sphere_points",
]

DEFAULT_RADIUS_M = 0.15
DEFAULT_N_POINTS = 1024
DEFAULT_MIN_POINTS = 32


class CropError(AnnotatorError):
    """A crop that cannot be used (too few valid points within the sphere)."""


@dataclass(frozen=True)
class Crop:
    """One centred, sampled crop.

    ``points`` (n,3) float32 in the crop frame (camera frame minus ``offset``); ``offset`` (3,)
    float64 camera-frame bounding-box centre of the sphere's points; ``center`` (3,) the sphere
    centre used; ``n_in_sphere`` valid points inside the sphere; ``resampled`` True where fewer
    than n points were available and some were drawn twice.
    """

    points: np.ndarray
    offset: np.ndarray
    center: np.ndarray
    n_in_sphere: int
    resampled: bool


def bbox_center(points: np.ndarray) -> np.ndarray:
    """Centre (3,) float64 of the axis-aligned bounding box of (N,3) finite points."""
    p = np.asarray(points)
    lo = p.min(axis=0).astype(np.float64)
    hi = p.max(axis=0).astype(np.float64)
    return 0.5 * (lo + hi)


def sphere_points(points: np.ndarray, center: np.ndarray, radius: float) -> np.ndarray:
    """The finite points of (N,3) ``points`` within ``radius`` m of ``center``, as (M,3) float32.

    NaN rows (invalid pixels of an organized frame) are dropped.
    """
    p = np.asarray(points, dtype=np.float32).reshape(-1, 3)
    c = np.asarray(center, dtype=np.float32).reshape(3)
    d = p - c
    d2 = np.einsum("ij,ij->i", d, d)
    keep = d2 <= np.float32(radius * radius)  # NaN compares False: invalid points drop out
    return p[keep]


def farthest_point_sample(points: np.ndarray, n: int, rng: np.random.Generator) -> np.ndarray:
    """Indices (n,) of a farthest-point sample of (M,3) points, M >= n, random first point."""
    p = np.asarray(points, dtype=np.float32)
    m = len(p)
    idx = np.empty(n, dtype=np.int64)
    idx[0] = int(rng.integers(m))
    dist = np.full(m, np.inf, dtype=np.float32)
    for k in range(1, n):
        d = p - p[idx[k - 1]]
        np.minimum(dist, np.einsum("ij,ij->i", d, d), out=dist)
        idx[k] = int(np.argmax(dist))
    return idx


def sample_indices(m: int, n: int, rng: np.random.Generator, method: str = "random",
                   points: np.ndarray | None = None) -> tuple[np.ndarray, bool]:
    """Indices (n,) into m points and whether any were drawn twice (m < n).

    ``random``: uniform without replacement (the paper); with replacement only for the missing
    ``n - m``, after every point once. ``fps``: farthest-point sampling (needs ``points``).
    """
    if m <= 0:
        raise CropError("cannot sample from an empty crop")
    if m < n:
        extra = rng.integers(0, m, size=n - m)
        return np.concatenate([rng.permutation(m), extra]), True
    if method == "random":
        return rng.choice(m, size=n, replace=False), False
    if method == "fps":
        if points is None:
            raise ValueError("fps sampling needs the points")
        return farthest_point_sample(points, n, rng), False
    raise ValueError(f"unknown sampling method {method!r} (random or fps)")


def make_crop(points: np.ndarray, center: np.ndarray, radius: float = DEFAULT_RADIUS_M,
              n_points: int = DEFAULT_N_POINTS, rng: np.random.Generator | None = None,
              method: str = "random", min_points: int = DEFAULT_MIN_POINTS,
              what: str = "crop") -> Crop:
    """Crop a sphere of ``radius`` m around ``center``, centre it on its bounding box, sample.

    Raises CropError (naming ``what``) when fewer than ``min_points`` valid points lie inside.
    """
    rng = np.random.default_rng() if rng is None else rng
    c = np.asarray(center, dtype=np.float64).reshape(3)
    if not np.all(np.isfinite(c)):
        raise CropError(f"{what}: crop centre is not finite: {c.tolist()}")
    inside = sphere_points(points, c, radius)
    if len(inside) < min_points:
        raise CropError(
            f"{what}: only {len(inside)} valid points within {radius:g} m of the crop centre "
            f"{np.round(c, 4).tolist()} (need at least {min_points})"
        )
    offset = bbox_center(inside)
    idx, resampled = sample_indices(len(inside), n_points, rng, method, inside)
    out = (inside[idx] - offset.astype(np.float32)).astype(np.float32)
    return Crop(out, offset, c, len(inside), resampled)
