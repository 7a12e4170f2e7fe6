"""A training set in memory, and load-time augmentation.

The file layout and its reading/writing live in :mod:`annotator.model.trainset`;
:func:`load_trainset` reads through it.

Augmentation (training only, at load time, new every epoch): the crop centre moves by a random
offset uniform in a ball of ``jitter_m`` (a detector's error), the sphere is cropped again from
the pool, re-centred on its bounding box, resampled; then with probability 1/2 the crop is
**mirrored in the crop frame's x axis** (camera x, the image's horizontal): points x -> -x,
P0 x -> -x, and nz x -> -nz x. A reflection maps the plane {p : (p - P0) . nz = 0} onto
{p : (p - M P0) . (M nz) = 0} for M = diag(-1, 1, 1), so the mirrored label is exactly the
mirrored plane; depth (z) and gravity (y) are kept, so a mirrored left ear looks like a right
ear seen by the same camera.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from annotator.model.crop import DEFAULT_MIN_POINTS, CropSpec, bbox_center, sample_indices, sphere_points
from annotator.model.trainset import TrainSetError, read_trainset

__all__ = ["MIRROR", "MIRROR_AXIS", "TrainSet", "TrainSetError", "load_trainset", "mirror", "Augment"]

MIRROR_AXIS = 0  # x
MIRROR = (-1.0, 1.0, 1.0)  # the reflection's diagonal: x -> -x


def mirror(points: np.ndarray, p0: np.ndarray, nz: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Mirror a crop and its label in the crop frame's x axis (see the module docstring).

    ``points`` (..., n, 3), ``p0`` (..., 3), ``nz`` (..., 3); returns new arrays.
    """
    sign = np.array(MIRROR, dtype=np.float32)
    return points * sign, p0 * sign, nz * sign


@dataclass
class Augment:
    """Load-time augmentation settings (training only)."""

    jitter_m: float = 0.02
    mirror: bool = True
    resample: bool = True


@dataclass
class TrainSet:
    """A training set in memory (see :mod:`annotator.model.trainset` for the arrays)."""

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
    spec: CropSpec
    jitter_m: float

    @property
    def radius_m(self) -> float:
        return self.spec.radius_m

    @property
    def n_points(self) -> int:
        return self.spec.n_points

    def __len__(self) -> int:
        return len(self.p0)

    def indices(self, split: str) -> np.ndarray:
        return np.flatnonzero(self.split == split)

    def splits(self) -> list[str]:
        """The split names present, in the one table order (:func:`annotator.compare.split_order`)."""
        from annotator.compare import split_order

        return split_order(self.split.tolist())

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
        for k, i in enumerate(idx):
            pool = self.pool_points[self.pool_start[i]: self.pool_start[i] + self.pool_count[i]]
            p0_c = (self.p0[i] + self.offset[i] - self.crop_center[i]).astype(np.float32)  # rel. centre
            j = np.zeros(3, dtype=np.float32)
            if augment.jitter_m > 0:
                v = rng.normal(size=3)
                v *= augment.jitter_m * rng.random() ** (1 / 3) / max(np.linalg.norm(v), 1e-12)
                j = v.astype(np.float32)
            inside = sphere_points(pool, j, self.radius_m)
            if len(inside) < DEFAULT_MIN_POINTS:  # jitter moved off the object: no jitter
                inside = sphere_points(pool, np.zeros(3), self.radius_m)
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
            pts[k] = crop
            lab[k, :3] = p0
            lab[k, 3:] = nz
        return pts, lab


def load_trainset(path: str | Path) -> TrainSet:
    """Read a training set (written by :func:`annotator.model.trainset.write_trainset`)."""
    a, attrs, spec = read_trainset(path)
    return TrainSet(
        path=str(path),
        points=a["points"].astype(np.float32),
        p0=a["p0"].astype(np.float32),
        nz=a["nz"].astype(np.float32),
        offset=a["offset"].astype(np.float64),
        crop_center=a["crop_center"].astype(np.float64),
        frame_id=a["frame_id"],
        roi=a["roi"],
        group=a["group"],
        split=a["split"],
        resampled=a["resampled"].astype(bool),
        pool_points=a["pool/points"].astype(np.float32),
        pool_start=a["pool/start"].astype(np.int64),
        pool_count=a["pool/count"].astype(np.int64),
        spec=spec,
        jitter_m=float(attrs.get("jitter_m", 0.0)),
    )
