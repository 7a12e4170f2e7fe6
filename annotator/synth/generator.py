"""Scenes: one animal's head on the line seen by two Kinect V2 cameras, with the ears' ground truth.

World frame of the robot cell (metres): X along the line (the direction the heads travel), Y
across it (+Y = the "left" camera's side), Z up; the belt's top surface is Z = 0. A lying head
rests on the belt on its jaw, snout roughly along +X; a hanging head hangs snout-down above the
belt position. Two cameras, one on each side of the line (paper Fig. 5a), look at the ears from
above at a working range of about 1.35-1.7 m, each giving its own frame in its own camera frame.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

import numpy as np

from annotator.clouds.camera import KINECT_V2, depth_to_points
from annotator.clouds.frame import Frame
from annotator.geometry import CuttingPlane
from annotator.synth.head import LABEL_BELT, PART_NAMES, PigHead, build_head, sample_head_params
from annotator.synth.shapes import rigid
from annotator.synth.kinect import BeltPlane, KinectNoise, apply_tof_noise, rasterize, zbuffer

__all__ = ["CAMERAS", "SceneConfig", "SynthEar", "SynthView", "generate_scene", "camera_pose"]

#: Camera ids, one on each side of the line.
CAMERAS = ("left", "right")


@dataclass(frozen=True)
class SceneConfig:
    """How scenes are drawn. Distances in metres, angles in degrees; ranges are uniform (lo, hi).

    Camera placement (per camera, about the head's ears): ``camera_distance_m`` from the aim
    point; ``camera_elevation_deg`` above the horizontal; ``camera_azimuth_deg`` = how far the
    camera sits towards the snout (+) or the neck (-) from a pure side view; ``camera_roll_deg``
    (std) about the optical axis; ``aim_jitter_m`` (std per axis) of the aim point.
    Head: ``head_yaw_deg`` (uniform +-) about the vertical, ``head_tilt_deg`` (std) roll and
    pitch, ``head_shift_m`` (uniform +-) on the belt; ``hang_fraction`` of heads hang instead of
    lying. ``spacing_m``: surface sampling step (about half a pixel, 3.2-4.7 mm, at 1.15-1.7 m; finer
    sampling only costs time, the renderer fills the pin-holes coarser sampling leaves).
    An ear is reported (gets an ROI and a reference) when at least ``min_visible_fraction`` of
    its unoccluded pixels and ``min_visible_pixels`` pixels are seen. With ``partial_min_pixels``
    > 0, an ear seen below those limits but on at least that many pixels is reported as
    *partly visible* (``SynthView.partial``: an ROI without a reference, which the detector's
    training and evaluation leave out: neither ear nor background).
    """

    camera_distance_m: tuple[float, float] = (1.35, 1.7)
    camera_elevation_deg: tuple[float, float] = (40.0, 62.0)
    camera_azimuth_deg: tuple[float, float] = (-15.0, 35.0)
    camera_roll_deg: float = 3.0
    aim_jitter_m: float = 0.03
    head_yaw_deg: float = 15.0
    head_tilt_deg: float = 6.0
    head_shift_m: float = 0.05
    hang_fraction: float = 0.0
    belt: bool = True
    spacing_m: float = 0.002
    min_visible_fraction: float = 0.25
    min_visible_pixels: int = 150
    partial_min_pixels: int = 0
    noise: KinectNoise = field(default_factory=KinectNoise)

    def __post_init__(self) -> None:
        for name in ("camera_distance_m", "camera_elevation_deg", "camera_azimuth_deg"):
            lo, hi = (float(v) for v in getattr(self, name))
            if not (np.isfinite(lo) and np.isfinite(hi) and lo <= hi):
                raise ValueError(f"SceneConfig.{name} must be a range (lo, hi) with lo <= hi, got {getattr(self, name)}")
        if self.camera_distance_m[0] <= 0.5:
            raise ValueError(f"SceneConfig.camera_distance_m must stay beyond the Kinect's 0.5 m minimum range, got {self.camera_distance_m}")
        if not (-89.0 <= self.camera_elevation_deg[0] and self.camera_elevation_deg[1] <= 89.0):
            raise ValueError(f"SceneConfig.camera_elevation_deg must lie within -89..89, got {self.camera_elevation_deg}")
        for name in ("camera_roll_deg", "aim_jitter_m", "head_yaw_deg", "head_tilt_deg", "head_shift_m"):
            v = float(getattr(self, name))
            if not (np.isfinite(v) and v >= 0):
                raise ValueError(f"SceneConfig.{name} must be >= 0, got {v}")
        if not 0.0 <= self.hang_fraction <= 1.0:
            raise ValueError(f"SceneConfig.hang_fraction must be within 0..1, got {self.hang_fraction}")
        if not 0.0005 <= self.spacing_m <= 0.01:
            raise ValueError(f"SceneConfig.spacing_m must be within 0.0005..0.01 m, got {self.spacing_m}")
        if not 0.0 <= self.min_visible_fraction <= 1.0 or self.min_visible_pixels < 1:
            raise ValueError("SceneConfig.min_visible_fraction must be within 0..1 and min_visible_pixels >= 1")
        if self.partial_min_pixels < 0:
            raise ValueError(f"SceneConfig.partial_min_pixels must be >= 0, got {self.partial_min_pixels}")

    def shifted(self) -> "SceneConfig":
        """The validation viewpoint distribution: a movable tripod (paper section 2.1), so a
        wider spread of camera distance, elevation, azimuth and roll."""
        return dataclasses.replace(
            self, camera_distance_m=(1.15, 1.9), camera_elevation_deg=(25.0, 72.0),
            camera_azimuth_deg=(-45.0, 55.0), camera_roll_deg=8.0, aim_jitter_m=0.06,
        )


@dataclass(frozen=True)
class SynthEar:
    """Ground truth of one visible ear in one view (camera frame, metres).

    ``roi_id``: "ear_left" / "ear_right" (the animal's anatomical side, the same in both views);
    ``reference``: the anatomical cutting plane; ``center``: (3,) centroid of the ear's visible
    points, like a detector's ROI output (not P0); ``visible_fraction``: seen / unoccluded ear
    pixels; ``base_visible_fraction``: the same for the ear's base (up to just past the cut);
    ``n_points``: visible ear points; ``posture``: erect / intermediate / flopped;
    ``base_hidden_by``: the part in front of most of the base's hidden pixels where it hides at
    least 5% of the base ("head", "snout", "cut", the other ear), else "noise" where at least 5%
    of the base has no return, else "".
    """

    roi_id: str
    reference: CuttingPlane
    center: np.ndarray
    visible_fraction: float
    base_visible_fraction: float
    n_points: int
    posture: str
    base_hidden_by: str = ""


@dataclass(frozen=True)
class SynthView:
    """One camera's frame of a scene, the animal id (``group``, the same for both views) and
    the visible ears; ``partial``: the ears seen below the visibility limits (only with
    ``SceneConfig.partial_min_pixels``)."""

    frame: Frame
    group: str
    ears: list[SynthEar]
    #: (H,W) int16 part label per pixel after noise (0 = no return); see annotator.synth.head
    labels: np.ndarray = field(repr=False, default_factory=lambda: np.zeros((0, 0), np.int16))
    partial: list[SynthEar] = field(default_factory=list)


def _rot_z(a: float) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]])


def _rot_y(a: float) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, 0, s], [0, 1.0, 0], [-s, 0, c]])


def _rot_x(a: float) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    return np.array([[1.0, 0, 0], [0, c, -s], [0, s, c]])


def camera_pose(position: np.ndarray, target: np.ndarray, roll_deg: float = 0.0) -> np.ndarray:
    """(4,4) camera-to-world of a camera at ``position`` looking at ``target`` (world Z up):
    camera x right, y down, z forward."""
    zc = target - position
    zc = zc / np.linalg.norm(zc)
    xc = np.cross(zc, np.array([0.0, 0.0, 1.0]))
    xc /= np.linalg.norm(xc)
    yc = np.cross(zc, xc)
    rot = np.stack([xc, yc, zc], axis=1) @ _rot_z(np.radians(roll_deg))
    pose = np.eye(4)
    pose[:3, :3] = rot
    pose[:3, 3] = position
    return pose


def _reproducible(a: np.ndarray) -> np.ndarray:
    """``a`` rounded to float32 precision (still float64), so that the same seed writes the same
    bytes on any CPU. The float64 pose differs between CPUs in its last 1-2 bits (OpenBLAS picks
    its matmul and dot kernels by CPU, numpy its SIMD trig); such values round to the same float32
    unless they straddle a float32 rounding boundary, a chance of about 2**-28 per element.
    Precision kept: 1e-7 relative (0.1 um at 1 m)."""
    return np.asarray(a, dtype=np.float64).astype(np.float32).astype(np.float64)


def _place_head(head: PigHead, rng: np.random.Generator, cfg: SceneConfig, hanging: bool) -> tuple[np.ndarray, np.ndarray]:
    """Head-to-world rotation and translation."""
    yaw = np.radians(rng.uniform(-cfg.head_yaw_deg, cfg.head_yaw_deg))
    roll = np.radians(rng.normal(0, cfg.head_tilt_deg))
    pitch = np.radians(rng.normal(0, cfg.head_tilt_deg))
    if hanging:
        rot = _rot_z(yaw + np.radians(rng.uniform(-20, 20))) @ _rot_y(np.radians(90.0) + pitch) @ _rot_x(roll)
    else:
        rot = _rot_z(yaw) @ _rot_y(pitch) @ _rot_x(roll)
    world = rigid(head.surface.points, rot)
    shift = rng.uniform(-cfg.head_shift_m, cfg.head_shift_m, 2)
    lift = 0.25 if hanging else 0.0
    trans = np.array([shift[0], shift[1], lift - world[:, 2].min() - 0.005])
    return rot, trans


def generate_scene(seed: int, config: SceneConfig = SceneConfig()) -> list[SynthView]:
    """One animal on the line seen by both cameras: a list of two views ("left", "right").

    Deterministic from ``seed`` (same seed and config -> bit-identical frames). Frames are
    organized 424x512 Kinect V2 clouds in metres in each camera's frame (x right, y down,
    z forward), NaN where there is no return; colours registered per pixel.
    """
    ss = np.random.SeedSequence(int(seed))
    rng_head, rng_place, *rng_cams = (np.random.default_rng(s) for s in ss.spawn(2 + len(CAMERAS)))
    params = sample_head_params(rng_head)
    head = build_head(params, spacing=config.spacing_m)
    hanging = bool(rng_place.random() < config.hang_fraction)
    rot, trans = _place_head(head, rng_place, config, hanging)
    surf_w = head.surface.transformed(rot, trans)
    roots_w = np.array([e.root for e in head.ears]) @ rot.T + trans
    group = f"synth{int(seed)}"
    light_w = np.array([0.25, 0.15, 1.0])
    light_w /= np.linalg.norm(light_w)
    views = []
    for cam, rng in zip(CAMERAS, rng_cams):
        side = 1.0 if cam == "left" else -1.0
        d = rng.uniform(*config.camera_distance_m)
        el = np.radians(rng.uniform(*config.camera_elevation_deg))
        az = np.radians(side * (90.0 - rng.uniform(*config.camera_azimuth_deg)))
        target = roots_w.mean(axis=0) + rng.normal(0, config.aim_jitter_m, 3)
        pos = target + d * np.array([np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)])
        pose = _reproducible(camera_pose(pos, target, rng.normal(0, config.camera_roll_deg)))
        r_cw, t_cw = pose[:3, :3], pose[:3, 3]
        # world -> camera: p_c = R^T (p_w - t)
        r_wc = r_cw.T
        # back faces of closed parts can never win the z-buffer: cull before transforming
        facing = np.einsum("ij,ij->i", surf_w.normals, surf_w.points - t_cw.astype(np.float32)) < 0
        surf_c = surf_w.select(facing | surf_w.two_sided).transformed(r_wc, -r_wc @ t_cw)
        planes = ()
        if config.belt and not hanging:
            planes = (BeltPlane(origin=r_wc @ (np.zeros(3) - t_cw), u=r_wc @ np.array([1.0, 0, 0]),
                                v=r_wc @ np.array([0, 1.0, 0]), half_u=1.5, half_v=0.3,
                                albedo=(0.22, 0.27, 0.33), label=LABEL_BELT),)
        raster = rasterize(surf_c, KINECT_V2, r_wc @ light_w, planes)
        depth, colors, _flying = apply_tof_noise(raster, config.noise, rng)
        ok = np.isfinite(depth)
        labels = np.where(ok, raster.labels, 0).astype(np.int16)
        points = depth_to_points(depth, KINECT_V2)

        ears, partial = [], []
        sample_s = np.where(raster.sample >= 0, surf_c.param[np.maximum(raster.sample, 0)], np.inf)
        for anat in head.ears:
            mine = surf_c.labels == anat.label
            ear_pts = surf_c.points[mine]
            # the ear rendered alone: what would be seen without occlusion and noise
            _, alone = zbuffer(ear_pts, KINECT_V2)
            n_alone = int((alone >= 0).sum())
            base_alone = ((alone >= 0) & (surf_c.param[mine][np.maximum(alone, 0)] <= anat.base_s)).reshape(labels.shape)
            n_base_alone = int(base_alone.sum())
            seen = labels == anat.label
            n_seen = int(seen.sum())
            base_seen = seen & (sample_s <= anat.base_s)
            n_base_seen = int(base_seen.sum())
            hidden = base_alone & ~base_seen
            hidden_by = ""
            occ = raster.labels[hidden]
            lost = occ == anat.label  # the ear's own pixels, lost to noise (no return), not occluded
            vals, cnt = np.unique(occ[~lost], return_counts=True)
            if cnt.size and cnt.max() >= 0.05 * n_base_alone:
                hidden_by = PART_NAMES.get(int(vals[np.argmax(cnt)]), "")
            elif lost.sum() >= 0.05 * n_base_alone:
                hidden_by = "noise"
            frac = n_seen / n_alone if n_alone else 0.0
            below = n_seen < config.min_visible_pixels or frac < config.min_visible_fraction
            if below and not (config.partial_min_pixels and n_seen >= config.partial_min_pixels):
                continue
            p0_c = r_wc @ (rot @ anat.p0 + trans - t_cw)
            nz_c = r_wc @ (rot @ anat.nz)
            (partial if below else ears).append(SynthEar(
                roi_id=anat.roi_id, reference=CuttingPlane(p0_c, nz_c),
                center=points[seen.ravel()].astype(np.float64).mean(axis=0),
                visible_fraction=float(min(frac, 1.0)),
                base_visible_fraction=float(min(n_base_seen / n_base_alone, 1.0)) if n_base_alone else 0.0,
                n_points=n_seen, posture=anat.posture, base_hidden_by=hidden_by,
            ))
        frame = Frame(
            points=points, colors=colors.reshape(-1, 3), shape=(KINECT_V2.height, KINECT_V2.width),
            intrinsics=KINECT_V2, extrinsics=pose, source=f"synth:seed={int(seed)}:camera={cam}", camera_id=cam,
            metadata={"generator": "annotator.synth", "pose": "hanging" if hanging else "lying",
                      "postures": ",".join(e.posture for e in head.ears)},
        )
        views.append(SynthView(frame=frame, group=group, ears=ears, labels=labels, partial=partial))
    return views
