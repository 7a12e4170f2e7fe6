"""The Frame: one captured point cloud, organized or not, with what is known about it."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from annotator.clouds.camera import CameraIntrinsics

__all__ = ["Frame", "colors_to_uint8"]


def colors_to_uint8(colors: np.ndarray) -> np.ndarray:
    """RGB as uint8: floats all <= 1 are taken as [0, 1] and scaled by 255, others as 0-255;
    NaN becomes 0 and everything is clipped to 0..255."""
    c = np.asarray(colors)
    if c.dtype == np.uint8:
        return c
    if np.issubdtype(c.dtype, np.floating):
        c = np.nan_to_num(c.astype(np.float64))
        if c.max(initial=0.0) <= 1.0:
            c = np.round(c * 255.0)
    return np.clip(c, 0, 255).astype(np.uint8)


@dataclass(frozen=True, eq=False)
class Frame:
    """A point cloud in the camera frame (metres).

    - ``points``: (N,3) float32. For organized clouds N = H*W in row-major pixel order and
      invalid pixels stay in place as NaN (masked, never dropped), so pixel (v, u) is
      ``points[v * W + u]``.
    - ``colors``: (N,3) uint8 RGB, or None.
    - ``shape``: (H, W) for organized clouds (Kinect V2 depth: (424, 512)), else None.
    - ``valid``: (N,) bool, True where the point is finite. Derived from ``points``.
    - ``intrinsics``: pinhole intrinsics where known; ``extrinsics``: (4,4) camera-to-world where known.
    - ``source``: where it came from (file path, bag topic, generator seed); ``camera_id``;
      ``capture_time``: Unix seconds where known; ``metadata``: free-form strings.
    """

    points: np.ndarray
    colors: np.ndarray | None = None
    shape: tuple[int, int] | None = None
    intrinsics: CameraIntrinsics | None = None
    extrinsics: np.ndarray | None = None
    source: str = ""
    camera_id: str = ""
    capture_time: float | None = None
    metadata: dict[str, str] = field(default_factory=dict)
    valid: np.ndarray = field(init=False, repr=False)

    def __post_init__(self) -> None:
        pts = np.ascontiguousarray(self.points, dtype=np.float32)
        if pts.ndim != 2 or pts.shape[1] != 3:
            raise ValueError(f"points must be (N,3), got shape {np.shape(self.points)}")
        object.__setattr__(self, "points", pts)
        if self.colors is not None:
            cols = np.asarray(self.colors)
            if cols.shape != pts.shape:
                raise ValueError(f"colors must be (N,3) like points {pts.shape}, got {cols.shape}")
            object.__setattr__(self, "colors", np.ascontiguousarray(colors_to_uint8(cols)))
        if self.shape is not None:
            h, w = (int(s) for s in self.shape)
            if h * w != len(pts):
                raise ValueError(f"organized shape {h}x{w} does not match {len(pts)} points")
            object.__setattr__(self, "shape", (h, w))
        if self.extrinsics is not None:
            ext = np.asarray(self.extrinsics, dtype=np.float64)
            if ext.shape != (4, 4):
                raise ValueError(f"extrinsics must be a (4,4) matrix, got {ext.shape}")
            object.__setattr__(self, "extrinsics", ext)
        object.__setattr__(self, "valid", np.all(np.isfinite(pts), axis=1))

    @property
    def n_points(self) -> int:
        return len(self.points)

    @property
    def n_valid(self) -> int:
        return int(self.valid.sum())

    @property
    def is_organized(self) -> bool:
        return self.shape is not None

    def valid_points(self) -> np.ndarray:
        """(M,3) float32, the finite points only."""
        return self.points[self.valid]

    def pixel_index(self, v: int, u: int) -> int:
        """Index into ``points`` of pixel row ``v``, column ``u`` (organized clouds only)."""
        if self.shape is None:
            raise ValueError("pixel lookup needs an organized cloud")
        h, w = self.shape
        if not (0 <= v < h and 0 <= u < w):
            raise IndexError(f"pixel (v={v}, u={u}) outside {h}x{w}")
        return v * w + u
