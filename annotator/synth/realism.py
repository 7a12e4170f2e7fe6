"""Crop statistics that compare generated ear crops with the real Kinect V2 ear crops.

The paper crops a sphere of r = 0.15 m around the ear (section 2.3); the real crops in
``shared/data/real_ears`` have an extent of about 0.29 x 0.21 x 0.23 m, about 4.6 mm point
spacing and 1,084-1,937 points. :func:`crop_stats` measures the same three figures for any crop
(cropped with :func:`annotator.model.crop.sphere_points`, the crop the model's data uses).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

__all__ = ["CropStats", "crop_stats", "nearest_neighbour_distances", "read_real_crops", "summarize_crops"]


@dataclass(frozen=True)
class CropStats:
    """``extent`` (3,) bounding-box size (m) along the crop's x, y, z; ``spacing`` median
    nearest-neighbour distance (m); ``count`` points; ``p0_to_surface`` distance (m) from
    the plane's P0 to the nearest crop point."""

    extent: np.ndarray
    spacing: float
    count: int
    p0_to_surface: float


def nearest_neighbour_distances(points: np.ndarray, chunk: int = 1024) -> np.ndarray:
    """(N,) distance (m) from each point to its nearest other point (exact, O(N^2) in chunks)."""
    p = np.asarray(points, dtype=np.float64)
    sq = np.einsum("ij,ij->i", p, p)
    out = np.empty(len(p))
    for s in range(0, len(p), chunk):
        q = p[s:s + chunk]
        d2 = sq[s:s + chunk, None] + sq[None, :] - 2.0 * (q @ p.T)
        d2[np.arange(len(q)), np.arange(s, s + len(q))] = np.inf
        out[s:s + chunk] = np.sqrt(np.maximum(d2.min(axis=1), 0.0))
    return out


def crop_stats(crop: np.ndarray, p0: np.ndarray) -> CropStats:
    """The three comparison figures (and P0's distance to the surface) of one crop."""
    c = np.asarray(crop, dtype=np.float64)
    if len(c) < 2:
        raise ValueError(f"a crop needs at least 2 points, got {len(c)}")
    return CropStats(
        extent=c.max(axis=0) - c.min(axis=0),
        spacing=float(np.median(nearest_neighbour_distances(c))),
        count=len(c),
        p0_to_surface=float(np.linalg.norm(c - np.asarray(p0, dtype=np.float64), axis=1).min()),
    )


def summarize_crops(stats: list[CropStats]) -> dict[str, object]:
    """Means, medians and ranges over crops: extent mean (3,), spacing median, count median/min/max,
    P0-to-surface median."""
    ext = np.stack([s.extent for s in stats])
    counts = np.array([s.count for s in stats])
    return {
        "n_crops": len(stats),
        "extent_mean_m": ext.mean(axis=0).round(4).tolist(),
        "spacing_median_m": round(float(np.median([s.spacing for s in stats])), 5),
        "count_median": int(np.median(counts)),
        "count_p5_p95": [int(np.percentile(counts, 5)), int(np.percentile(counts, 95))],
        "count_min_max": [int(counts.min()), int(counts.max())],
        "p0_to_surface_median_m": round(float(np.median([s.p0_to_surface for s in stats])), 4),
    }


def read_real_crops(folder: str | Path) -> list[tuple[str, np.ndarray, np.ndarray, np.ndarray]]:
    """(name, points (N,3) float64, p0 (3,), nz (3,)) of each labelled crop in a paper-layout
    folder (``NAME.ply`` + ``NAME.json``, e.g. shared/data/real_ears), first plane of each."""
    from annotator.clouds.paper import read_paper_dir

    out = []
    for item in read_paper_dir(folder):
        if item.planes:
            plane = item.planes[0]
            out.append((item.name, item.frame.valid_points().astype(np.float64), plane.p0, plane.nz))
    return out
