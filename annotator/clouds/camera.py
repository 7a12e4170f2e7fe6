"""Pinhole camera intrinsics and depth-image <-> organized-cloud conversion.

Camera frame (as the Kinect SDK / OpenCV / ROS optical frame): x right, y down, z forward
along the optical axis, metres. Pixel (u, v): u = column, v = row, origin top-left.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

__all__ = ["CameraIntrinsics", "KINECT_V2", "TUM_RGBD", "depth_to_points", "project_points"]


@dataclass(frozen=True)
class CameraIntrinsics:
    """Pinhole intrinsics of a depth camera.

    ``fx, fy, cx, cy`` in pixels; ``width, height`` in pixels; ``depth_scale`` = raw depth units
    per metre (Kinect V2 / OpenNI PNGs: 1000, i.e. millimetres; TUM RGB-D: 5000).
    """

    fx: float
    fy: float
    cx: float
    cy: float
    width: int
    height: int
    depth_scale: float = 1000.0

    def __post_init__(self) -> None:
        for name in ("fx", "fy", "depth_scale"):
            v = getattr(self, name)
            if not (np.isfinite(v) and v > 0):
                raise ValueError(f"intrinsics {name} must be a positive number, got {v!r}")
        for name in ("cx", "cy"):
            if not np.isfinite(getattr(self, name)):
                raise ValueError(f"intrinsics {name} must be finite")
        if int(self.width) <= 0 or int(self.height) <= 0:
            raise ValueError(f"intrinsics size must be positive, got {self.width}x{self.height}")

    def as_dict(self) -> dict[str, float]:
        return asdict(self)

    @classmethod
    def from_dict(cls, d: dict) -> "CameraIntrinsics":
        known = {"fx", "fy", "cx", "cy", "width", "height", "depth_scale"}
        unknown = set(d) - known
        if unknown:
            raise ValueError(f"unknown intrinsics field(s): {sorted(unknown)}")
        missing = {"fx", "fy", "cx", "cy"} - set(d)
        if missing:
            raise ValueError(f"missing intrinsics field(s): {sorted(missing)}")
        base = KINECT_V2.as_dict()
        base.update(d)
        return cls(
            fx=float(base["fx"]), fy=float(base["fy"]), cx=float(base["cx"]), cy=float(base["cy"]),
            width=int(base["width"]), height=int(base["height"]), depth_scale=float(base["depth_scale"]),
        )


#: Kinect V2 depth camera, typical factory values (512x424, ~70.6 x 60 deg field of view).
KINECT_V2 = CameraIntrinsics(fx=365.5, fy=365.5, cx=257.0, cy=211.0, width=512, height=424, depth_scale=1000.0)

#: The TUM RGB-D benchmark's default intrinsics (Kinect V1, 640x480, depth scale 5000).
TUM_RGBD = CameraIntrinsics(fx=525.0, fy=525.0, cx=319.5, cy=239.5, width=640, height=480, depth_scale=5000.0)


def depth_to_points(depth_m: np.ndarray, intr: CameraIntrinsics) -> np.ndarray:
    """(H,W) depth in metres (0 or NaN = no return) -> (H*W,3) float32 points, NaN where invalid."""
    depth = np.asarray(depth_m, dtype=np.float32)
    h, w = depth.shape
    u = np.arange(w, dtype=np.float32)[None, :]
    v = np.arange(h, dtype=np.float32)[:, None]
    z = np.where(np.isfinite(depth) & (depth > 0), depth, np.float32(np.nan))
    x = (u - np.float32(intr.cx)) * z / np.float32(intr.fx)
    y = (v - np.float32(intr.cy)) * z / np.float32(intr.fy)
    return np.stack([x, y, z], axis=-1).reshape(-1, 3).astype(np.float32, copy=False)


def project_points(points: np.ndarray, intr: CameraIntrinsics) -> np.ndarray:
    """(N,3) camera-frame points -> (N,2) pixel coordinates (u, v) as float64; NaN behind the camera."""
    p = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    with np.errstate(invalid="ignore", divide="ignore"):
        z = np.where(p[:, 2] > 0, p[:, 2], np.nan)
        u = intr.fx * p[:, 0] / z + intr.cx
        v = intr.fy * p[:, 1] / z + intr.cy
    return np.stack([u, v], axis=1)
