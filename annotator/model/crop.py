"""The crop: one spec, one crop centre, one sphere crop re-centred on its bounding box, sampling.

All coordinates are metres in the camera frame of the cloud unless said otherwise. A *crop* is
the set of valid points within ``spec.radius_m`` of a crop centre (the detector's guess of where
the ear is); its points are then expressed relative to the crop's own bounding-box centre, the
*offset*, which is kept so that a plane predicted in the crop frame maps back to the camera
frame by adding the offset to P0 (nz is unchanged: the crop frame is only translated).

:class:`CropSpec` (radius, points, sampling) is written once here: ``annotator export`` records
it in the training-set file's attributes, ``annotator train`` reads it from the set and stores
it in the run, and ``predict`` crops with the run's spec;
:func:`annotator.model.train.crop_spec_of` reads it back from a training set or a run (for the
labeling app's crop sphere). This module imports nothing else of the model package.

Crops with fewer points than the network wants are **resampled with replacement and flagged**
(``Crop.resampled``); crops with fewer than ``min_points`` (default 32) valid points are refused
with :class:`CropError`, since no cut can be inferred from such a crop.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from annotator.errors import AnnotatorError

__all__ = [
    "DEFAULT_MIN_POINTS",
    "DEFAULT_N_POINTS",
    "DEFAULT_RADIUS_M",
    "MAX_N_POINTS",
    "MAX_RADIUS_M",
    "SAMPLINGS",
    "Crop",
    "CropError",
    "CropSpec",
    "bbox_center",
    "crop_center",
    "crop_sphere",
    "finite_center",
    "frame_center",
    "farthest_point_sample",
    "make_crop",
    "sample_crop",
    "sample_indices",
    "sphere_points",
]

DEFAULT_RADIUS_M = 0.15
DEFAULT_N_POINTS = 1024
DEFAULT_MIN_POINTS = 32
#: The largest crop spec accepted (from a training set, a run's config or checkpoint): more
#: points than any crop of a Kinect ear holds, a sphere wider than a pig's head; a spec beyond
#: them is a damaged or foreign file (a run asking for 2e8 points allocated 2.5 GB, then failed).
MAX_N_POINTS = 1 << 16
MAX_RADIUS_M = 1.0
SAMPLINGS = ("random", "fps")


class CropError(AnnotatorError):
    """A crop that cannot be used (too few valid points within the sphere) or a bad crop spec."""


@dataclass(frozen=True)
class CropSpec:
    """What the model sees: a sphere of ``radius_m`` metres, ``n_points`` points sampled from it
    by ``sampling`` (``random``: the paper; ``fps``: farthest-point). Validated on creation."""

    radius_m: float = DEFAULT_RADIUS_M
    n_points: int = DEFAULT_N_POINTS
    sampling: str = "random"

    def __post_init__(self) -> None:
        try:
            r, n = float(self.radius_m), int(self.n_points)
        except (TypeError, ValueError) as exc:
            raise CropError(f"crop spec: radius and points must be numbers ({exc})") from exc
        if not (math.isfinite(r) and 0 < r <= MAX_RADIUS_M):
            raise CropError(f"crop radius must be a positive number of metres up to {MAX_RADIUS_M:g}, got {self.radius_m}")
        if n < 1 or n != self.n_points or n > MAX_N_POINTS:
            raise CropError(f"points per crop must be a positive whole number up to {MAX_N_POINTS}, got {self.n_points}")
        if self.sampling not in SAMPLINGS:
            raise CropError(f"unknown sampling {self.sampling!r} (random or fps)")
        object.__setattr__(self, "radius_m", r)
        object.__setattr__(self, "n_points", n)

    def as_dict(self) -> dict:
        """Plain data (the training-set attributes and the run's config use these keys)."""
        return {"radius_m": self.radius_m, "n_points": self.n_points, "sampling": self.sampling}

    @classmethod
    def from_dict(cls, d, where: str = "crop spec") -> "CropSpec":
        """The inverse of :meth:`as_dict`; ``sampling`` defaults to random (files older than it).
        CropError naming ``where`` for a missing or bad field."""
        for key in ("radius_m", "n_points"):
            if key not in d:
                raise CropError(f"{where}: missing {key!r}")
        s = d.get("sampling", "random")
        s = s.decode() if isinstance(s, bytes) else str(s)
        try:
            return cls(float(d["radius_m"]), int(d["n_points"]), s)
        except (CropError, TypeError, ValueError) as exc:
            raise CropError(f"{where}: {exc}") from exc


@dataclass(frozen=True)
class Crop:
    """One centred, sampled crop.

    ``points`` (n,3) float32 in the crop frame (camera frame minus ``offset``), or (D, n, 3) for
    D > 1 samples of the sphere's points (``draws``, for a network's ``p0_draws``); ``offset`` (3,)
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
    # column by column: numpy's axis-0 reduction of an (N, 3) array is ~10x slower
    lo = np.array([p[:, k].min() for k in range(3)], dtype=np.float64)
    hi = np.array([p[:, k].max() for k in range(3)], dtype=np.float64)
    return 0.5 * (lo + hi)


def finite_center(roi) -> np.ndarray | None:
    """An ROI's own centre (3,) float64 where it has a finite one, else None. ``roi``: an ROI
    record (its ``.center``), a (3,) centre, or None."""
    c = getattr(roi, "center", roi)
    if c is None:
        return None
    c = np.asarray(c, dtype=np.float64).reshape(-1)
    return c if c.shape == (3,) and np.all(np.isfinite(c)) else None


def frame_center(frame) -> np.ndarray:
    """The fallback crop centre of a frame: the bounding-box centre (3,) float64 of its valid
    points (how the real-ear crops were made); NaN (3,) where it has none. ``frame``: a Frame or
    (N,3) points (NaN rows = invalid)."""
    pts = np.asarray(getattr(frame, "points", frame), dtype=np.float32).reshape(-1, 3)
    valid = pts[np.all(np.isfinite(pts), axis=1)]
    return bbox_center(valid) if len(valid) else np.full(3, np.nan)


def crop_center(frame, roi=None, fallback: np.ndarray | None = None) -> np.ndarray:
    """The crop centre (3,) float64, camera frame, m, of one ROI of a frame: the ROI's own centre
    where finite (:func:`finite_center`), else the frame's fallback (:func:`frame_center`; pass
    ``fallback`` where it is already computed). NaN (3,) where neither exists, which
    :func:`make_crop` refuses."""
    c = finite_center(roi)
    if c is not None:
        return c
    return frame_center(frame) if fallback is None else np.asarray(fallback, dtype=np.float64)


def sphere_points(points: np.ndarray, center: np.ndarray, radius: float) -> np.ndarray:
    """The finite points of (N,3) ``points`` within ``radius`` m of ``center``, as (M,3) float32.

    NaN rows (invalid pixels of an organized frame) are dropped.
    """
    p = np.asarray(points, dtype=np.float32).reshape(-1, 3)
    c = np.asarray(center, dtype=np.float32).reshape(3)
    d = p - c
    d2 = d[:, 0] * d[:, 0] + d[:, 1] * d[:, 1] + d[:, 2] * d[:, 2]
    keep = d2 <= np.float32(radius * radius)  # NaN compares False: invalid points drop out
    return np.compress(keep, p, axis=0)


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
    raise CropError(f"unknown sampling method {method!r} (random or fps)")


def make_crop(points: np.ndarray, center: np.ndarray, spec: CropSpec | None = None,
              rng: np.random.Generator | None = None, what: str = "crop",
              min_points: int = DEFAULT_MIN_POINTS, out: np.ndarray | None = None, draws: int = 1) -> Crop:
    """Crop a sphere of ``spec.radius_m`` around ``center``, centre it on its bounding box, sample
    ``spec.n_points`` by ``spec.sampling`` (``draws`` times, each sample drawn on its own):
    :func:`crop_sphere` then :func:`sample_crop`.

    ``out``: an optional (n,3) (or (draws, n, 3)) float32 buffer for the points (reused by fast
    inference).
    Raises CropError (naming ``what``) for a non-finite centre or fewer than ``min_points``
    valid points inside.
    """
    spec = CropSpec() if spec is None else spec
    c, inside = crop_sphere(points, center, spec, what, min_points)
    return sample_crop(inside, c, spec, rng, out, draws)


def crop_sphere(points: np.ndarray, center: np.ndarray, spec: CropSpec | None = None, what: str = "crop",
                min_points: int = DEFAULT_MIN_POINTS) -> tuple[np.ndarray, np.ndarray]:
    """The first half of :func:`make_crop`, which needs the whole cloud: (the centre (3,) float64,
    the finite points (M,3) float32 within ``spec.radius_m`` of it, in cloud order). Draws no
    random numbers, so it can run apart from the sampling (export's worker processes do).
    CropError (naming ``what``) for a non-finite centre or fewer than ``min_points`` points."""
    spec = CropSpec() if spec is None else spec
    c = np.asarray(center, dtype=np.float64).reshape(-1)
    if c.shape != (3,) or not np.all(np.isfinite(c)):
        raise CropError(f"{what}: crop centre is not 3 finite numbers: {c.tolist()}")
    inside = sphere_points(points, c, spec.radius_m)
    if len(inside) < min_points:
        raise CropError(
            f"{what}: only {len(inside)} valid points within {spec.radius_m:g} m of the crop centre "
            f"{np.round(c, 4).tolist()} (need at least {min_points})"
        )
    return c, inside


def sample_crop(inside: np.ndarray, center: np.ndarray, spec: CropSpec | None = None,
                rng: np.random.Generator | None = None, out: np.ndarray | None = None, draws: int = 1) -> Crop:
    """The second half of :func:`make_crop`: the sphere's points ``inside`` (from
    :func:`crop_sphere`) centred on their bounding box and sampled with ``rng`` (``draws``
    samples, the first the one a single draw gives)."""
    spec = CropSpec() if spec is None else spec
    rng = np.random.default_rng() if rng is None else rng
    c = np.asarray(center, dtype=np.float64).reshape(3)
    offset = bbox_center(inside)
    n = spec.n_points
    if out is None:
        out = np.empty((n, 3) if draws == 1 else (draws, n, 3), dtype=np.float32)
    resampled = False
    for sample in out.reshape(draws, n, 3):
        idx, resampled = sample_indices(len(inside), n, rng, spec.sampling, inside)
        np.subtract(inside[idx], offset.astype(np.float32), out=sample)
    return Crop(out, offset, c, len(inside), resampled)
