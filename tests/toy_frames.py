"""Toy organized frames with ear-like patches and known cutting planes (test and benchmark data).

Not a substitute for the synthetic generator (``annotator synth``): each "ear" is a tilted,
curved egg-shaped patch in front of a background wall, and its cutting plane is tied to the
patch's pose (P0 a few cm from the patch centre along its long axis, nz along that axis,
tilted with the patch), so a network can learn it from the shape alone.
"""

from __future__ import annotations

import numpy as np

from annotator.clouds.camera import KINECT_V2, CameraIntrinsics, depth_to_points
from annotator.clouds.frame import Frame
from annotator.geometry import CuttingPlane
from annotator.store import LabelStore

__all__ = ["make_store", "toy_frame"]


def toy_frame(rng: np.random.Generator, n_ears: int = 2, intrinsics: CameraIntrinsics = KINECT_V2,
              wall_m: float = 1.4) -> tuple[Frame, list[tuple[np.ndarray, CuttingPlane]]]:
    """(organized Frame, [(ear centre (3,) m, cutting plane)] ) in the camera frame."""
    w, h = intrinsics.width, intrinsics.height
    depth = np.full((h, w), wall_m, dtype=np.float64)
    v, u = np.mgrid[0:h, 0:w].astype(np.float64)
    ears = []
    for k in range(n_ears):
        x0 = (k - (n_ears - 1) / 2) * 0.3 + rng.uniform(-0.03, 0.03)
        c = np.array([x0, rng.uniform(-0.05, 0.05), rng.uniform(0.95, 1.05)])
        ang = rng.uniform(-0.6, 0.6)  # in-image rotation of the long axis
        tilt = rng.uniform(-0.4, 0.4)  # depth slope along the long axis
        a, b = 0.09, 0.05  # half axes, m
        # pixel -> metric coordinates on the plane z = c_z
        X = (u - intrinsics.cx) * c[2] / intrinsics.fx - c[0]
        Y = (v - intrinsics.cy) * c[2] / intrinsics.fy - c[1]
        s = np.cos(ang) * X + np.sin(ang) * Y
        t = -np.sin(ang) * X + np.cos(ang) * Y
        # egg-shaped: wider towards +s, so the patch shows which way its axis points (an ellipse
        # would look the same turned by 180 deg, or mirrored, with the opposite label)
        r2 = (s / a) ** 2 + (t / (b * np.clip(1.0 + 0.4 * s / a, 0.2, None))) ** 2
        m = r2 <= 1.0
        z = c[2] + tilt * s - 0.02 * (1 - r2)
        depth[m] = np.minimum(depth[m], z[m])
        axis = np.array([np.cos(ang), np.sin(ang), tilt])
        axis /= np.linalg.norm(axis)
        p0 = c + 0.6 * a * axis + np.array([0.0, 0.0, -0.02])
        ears.append((c, CuttingPlane(p0, axis)))
    depth += rng.normal(scale=0.002, size=depth.shape)
    drop = rng.random(depth.shape) < 0.02
    depth[drop] = np.nan
    pts = depth_to_points(depth, intrinsics).reshape(-1, 3).astype(np.float32)
    return Frame(points=pts, shape=(h, w), intrinsics=intrinsics, source="toy"), ears


def make_store(path, n_groups: int = 6, views: int = 2, seed: int = 0, noise: float = 0.0):
    """Store with n_groups animals x views camera views x 2 ears; demonstrations (expert round 1,
    plus a second round for the first group) and references; returns {(frame, roi): plane}."""
    rng = np.random.default_rng(seed)
    truth = {}
    with LabelStore(path) as s:
        for g in range(n_groups):
            for v in range(views):
                frame, ears = toy_frame(rng)
                fid = s.add_frame(frame, group=f"pig{g:02d}")
                for k, (c, plane) in enumerate(ears):
                    roi = f"ear{k}"
                    s.add_roi(fid, roi, center=tuple(c + rng.normal(scale=0.01, size=3)))
                    s.add_reference(fid, roi, plane)
                    p0 = plane.p0 + rng.normal(scale=noise, size=3)
                    s.add_demonstration(fid, roi, p0, plane.nz, annotator="expert", round=1)
                    if g == 0:
                        s.add_demonstration(fid, roi, plane.p0 + [0.01, 0, 0], plane.nz, annotator="expert", round=2)
                    truth[(fid, roi)] = plane
    return truth
