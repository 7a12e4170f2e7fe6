"""The training-set file (HDF5) and load-time augmentation.

Layout of a training set (``annotator export``), loadable with plain h5py/numpy; N samples,
n points each (default 1024); "crop frame" = camera frame minus ``offset`` (translation only):

==================  ===============  =========================================================
``points``          (N, n, 3) f4     the sampled crop, crop frame, metres
``p0``              (N, 3) f4        label P0, crop frame, metres
``nz``              (N, 3) f4        label unit normal (same in both frames)
``offset``          (N, 3) f8        camera-frame position of the crop-frame origin (the
                                     bounding-box centre of the sphere's points)
``crop_center``     (N, 3) f8        camera-frame centre of the crop sphere
``frame_id``        (N,) str         store frame id
``roi``             (N,) str         store ROI id
``group``           (N,) str         animal / scene group (splits never separate a group)
``split``           (N,) str         ``train`` / ``val`` / ``test`` / any ``--split`` name
``n_in_sphere``     (N,) i4          valid points inside the sphere
``resampled``       (N,) bool        fewer than n points: some drawn twice (with replacement)
``pool/points``     (M, 3) f4        every valid point within ``radius + jitter_m`` of the crop
                                     centre, relative to ``crop_center``, for all samples
``pool/start``,     (N,) i8          sample i owns ``pool/points[start[i]:start[i]+count[i]]``
``pool/count``
==================  ===============  =========================================================

File attributes: ``format`` ("annotator-trainset"), ``version``, ``radius_m``, ``n_points``,
``jitter_m``, ``sampling``, ``label_source``, ``mirror_axis`` ("x").

Augmentation (training only, at load time, new every epoch): the crop centre moves by a random
offset uniform in a ball of ``jitter_m`` (a detector's error), the sphere is cropped again from
the pool, re-centred on its bounding box, resampled; then with probability 1/2 the crop is
**mirrored in the crop frame's x axis** (camera x, the image's horizontal): points x -> -x,
P0 x -> -x, and nz x -> -nz x. A reflection maps the plane {p : (p - P0) . nz = 0} onto
{p : (p - M P0) . (M nz) = 0} for M = diag(-1, 1, 1), so the mirrored label is exactly the
mirrored plane; depth (z) and gravity (y) are kept, so a mirrored left ear looks like a right
ear seen by the same camera. Optionally (``rotate_deg``) the crop and its label are also
rotated by a random angle about the crop frame's z axis (the camera's optical axis).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from annotator.errors import AnnotatorError
from annotator.model.crop import DEFAULT_MIN_POINTS, bbox_center, sample_indices

__all__ = ["FORMAT", "MIRROR_AXIS", "TrainSet", "TrainSetError", "load_trainset", "mirror", "Augment"]

FORMAT = "annotator-trainset"
VERSION = 1
MIRROR_AXIS = 0  # x


class TrainSetError(AnnotatorError):
    """A training-set file that is missing, unreadable or not in the documented layout."""


def mirror(points: np.ndarray, p0: np.ndarray, nz: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Mirror a crop and its label in the crop frame's x axis (see the module docstring).

    ``points`` (..., n, 3), ``p0`` (..., 3), ``nz`` (..., 3); returns new arrays.
    """
    sign = np.array([-1.0, 1.0, 1.0], dtype=np.float32)
    return points * sign, p0 * sign, nz * sign


def rotate_z(points: np.ndarray, p0: np.ndarray, nz: np.ndarray, deg: float):
    """Rotate a crop and its label by ``deg`` about the crop frame's z axis (the optical axis)."""
    a = np.radians(deg)
    c, s = np.cos(a), np.sin(a)
    r = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]], dtype=np.float32)
    return points @ r.T, p0 @ r.T, nz @ r.T


@dataclass
class Augment:
    """Load-time augmentation settings (training only)."""

    jitter_m: float = 0.02
    mirror: bool = True
    resample: bool = True
    rotate_deg: float = 0.0


@dataclass
class TrainSet:
    """A training set in memory (see the module docstring for the arrays)."""

    path: str
    points: np.ndarray
    p0: np.ndarray
    nz: np.ndarray
    offset: np.ndarray
    crop_center: np.ndarray
    frame_id: np.ndarray
    roi: np.ndarray
    group: np.ndarray
    split: np.ndarray
    resampled: np.ndarray
    pool_points: np.ndarray
    pool_start: np.ndarray
    pool_count: np.ndarray
    radius_m: float
    n_points: int
    jitter_m: float

    def __len__(self) -> int:
        return len(self.p0)

    def indices(self, split: str) -> np.ndarray:
        return np.flatnonzero(self.split == split)

    def splits(self) -> list[str]:
        order = {"train": 0, "val": 1, "test": 2}
        return sorted(set(self.split.tolist()), key=lambda s: (order.get(s, 3), s))

    def labels(self, idx: np.ndarray) -> np.ndarray:
        """(k, 6) ``[P0 crop frame, nz]`` float32."""
        return np.concatenate([self.p0[idx], self.nz[idx]], axis=1).astype(np.float32)

    def batch(self, idx: np.ndarray, rng: np.random.Generator | None = None,
              augment: Augment | None = None) -> tuple[np.ndarray, np.ndarray]:
        """Points (k, n, 3) f4 and labels (k, 6) f4 for samples ``idx``.

        Without ``augment`` (or ``rng``): the exported fixed samples. With it: a fresh crop per
        sample from the pool (jittered centre, resampled, mirrored half of the time).
        """
        idx = np.asarray(idx, dtype=np.int64)
        if augment is None or rng is None:
            return self.points[idx], self.labels(idx)
        n = self.points.shape[1]
        pts = np.empty((len(idx), n, 3), dtype=np.float32)
        lab = np.empty((len(idx), 6), dtype=np.float32)
        r2 = np.float32(self.radius_m ** 2)
        for k, i in enumerate(idx):
            pool = self.pool_points[self.pool_start[i]: self.pool_start[i] + self.pool_count[i]]
            p0_c = (self.p0[i] + self.offset[i] - self.crop_center[i]).astype(np.float32)  # rel. centre
            j = np.zeros(3, dtype=np.float32)
            if augment.jitter_m > 0:
                v = rng.normal(size=3)
                v *= augment.jitter_m * rng.random() ** (1 / 3) / max(np.linalg.norm(v), 1e-12)
                j = v.astype(np.float32)
            d = pool - j
            inside = pool[np.einsum("ij,ij->i", d, d) <= r2]
            if len(inside) < DEFAULT_MIN_POINTS:  # jitter moved off the object: no jitter
                inside = pool[np.einsum("ij,ij->i", pool, pool) <= r2]
            off = bbox_center(inside).astype(np.float32)
            if augment.resample or len(inside) < n:
                sel = sample_indices(len(inside), n, rng)[0]
            else:
                sel = slice(n)
            crop = inside[sel] - off
            p0 = p0_c - off
            nz = self.nz[i].astype(np.float32)
            if augment.mirror and rng.random() < 0.5:
                crop, p0, nz = mirror(crop, p0, nz)
            if augment.rotate_deg > 0:
                crop, p0, nz = rotate_z(crop, p0, nz, float(rng.uniform(-1, 1) * augment.rotate_deg))
            pts[k] = crop
            lab[k, :3] = p0
            lab[k, 3:] = nz
        return pts, lab


def _str(ds) -> np.ndarray:
    return np.array([s.decode() if isinstance(s, bytes) else str(s) for s in ds[()]], dtype=object)


def load_trainset(path: str | Path) -> TrainSet:
    """Read a training set written by :func:`annotator.model.export.write_trainset`."""
    import h5py

    path = Path(path)
    if not path.is_file():
        raise TrainSetError(f"{path}: no such training-set file")
    try:
        f = h5py.File(path, "r")
    except OSError as exc:
        raise TrainSetError(f"{path}: not an HDF5 file ({exc})") from exc
    with f:
        if f.attrs.get("format") != FORMAT:
            raise TrainSetError(f"{path}: not an annotator training set (attribute format != {FORMAT!r})")
        need = ["points", "p0", "nz", "offset", "crop_center", "frame_id", "roi", "group", "split",
                "resampled", "pool/points", "pool/start", "pool/count"]
        for key in need:
            if key not in f:
                raise TrainSetError(f"{path}: missing dataset {key!r}")
        for key in ("radius_m", "n_points"):
            if key not in f.attrs:
                raise TrainSetError(f"{path}: missing attribute {key!r}")
        ts = TrainSet(
            path=str(path),
            points=f["points"][()].astype(np.float32),
            p0=f["p0"][()].astype(np.float32),
            nz=f["nz"][()].astype(np.float32),
            offset=f["offset"][()].astype(np.float64),
            crop_center=f["crop_center"][()].astype(np.float64),
            frame_id=_str(f["frame_id"]),
            roi=_str(f["roi"]),
            group=_str(f["group"]),
            split=_str(f["split"]),
            resampled=f["resampled"][()].astype(bool),
            pool_points=f["pool/points"][()].astype(np.float32),
            pool_start=f["pool/start"][()].astype(np.int64),
            pool_count=f["pool/count"][()].astype(np.int64),
            radius_m=float(f.attrs["radius_m"]),
            n_points=int(f.attrs["n_points"]),
            jitter_m=float(f.attrs.get("jitter_m", 0.0)),
        )
    n = len(ts.p0)
    if ts.points.ndim != 3 or ts.points.shape[0] != n or ts.points.shape[2] != 3:
        raise TrainSetError(f"{path}: points must be (N, n, 3) with N = {n}, got {ts.points.shape}")
    if n == 0:
        raise TrainSetError(f"{path}: the training set has no samples")
    return ts
