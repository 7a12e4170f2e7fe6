"""A procedural pig head with two ears, and each ear's anatomical cutting plane.

Head frame (metres): origin at the cranium centre, x forward (towards the snout), y to the
animal's left, z up (dorsal). The head is a union of superquadrics (cranium, jowls, a tapered
face wedge and a tapered snout ending in a flat snout disc) cut off flat at the neck; each
ear is a cupped, leaf-shaped sheet rising from the top of the cranium and bending forward by
its posture (erect -> intermediate -> flopped).

The reference cut of an ear (paper section 1.1): a plane roughly parallel to the head surface,
far enough out that the ear canal is separated. Here: P0 on the axis of the ear's cupped base
(the middle of the base cross-section, so it lies in the air inside the cup, 1.5-2.5 cm from
the ear's skin, as the real P0 lies in front of the visible surface), ``CUT_HEIGHT_M`` out from
the head surface (an ear whose axis never rises that far: a quarter of the way along it);
nz = normalize(n_head + 0.5 t_ear), between the head's outward surface normal at the ear root
and the ear's direction there, pointing out towards the ear.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from annotator.synth.shapes import Superquadric, Surface, concat_surfaces, sample_plane_patch

__all__ = [
    "LABEL_NONE", "LABEL_BELT", "LABEL_HEAD", "LABEL_SNOUT", "LABEL_CUT", "LABEL_EAR",
    "PART_NAMES", "EarParams", "HeadParams", "EarAnatomy", "PigHead", "sample_head_params", "build_head",
    "POSTURES", "CUT_HEIGHT_M",
]

LABEL_NONE = 0
LABEL_BELT = 1
LABEL_HEAD = 2
LABEL_SNOUT = 3
LABEL_CUT = 4
#: ear labels: LABEL_EAR[roi_id]
LABEL_EAR = {"ear_left": 10, "ear_right": 11}

#: label -> part name
PART_NAMES = {LABEL_BELT: "belt", LABEL_HEAD: "head", LABEL_SNOUT: "snout", LABEL_CUT: "cut",
              **{v: k for k, v in LABEL_EAR.items()}}

POSTURES = ("erect", "intermediate", "flopped")
#: P0's height over the head surface (m), the same for every ear: the reference cut is a fixed
#: procedure on the visible anatomy, so a model can learn it; experts' spread is the simulated
#: annotators' noise (annotator.synth.annotators), not part of the reference.
CUT_HEIGHT_M = 0.023
_POSTURE_RANGE = {"erect": (0.0, 0.25), "intermediate": (0.35, 0.65), "flopped": (0.75, 1.0)}


@dataclass(frozen=True)
class EarParams:
    """One ear. Lengths in metres, angles in degrees; ``posture`` 0 (erect) .. 1 (flopped)."""

    side: int  # +1 = animal's left (head +y), -1 = right
    posture: float
    length: float  # base -> tip along the spine
    half_width_max: float
    half_width_base: float
    base_radius: float  # radius of the cupped base cross-section
    root_x: float  # where the root sits along the head (fraction of the cranium's half-length)
    root_lateral_deg: float  # root direction from the top of the head towards the side
    splay_deg: float  # ear direction at the root, tilted outwards from the head's up axis
    forward_deg: float  # ... and forwards
    cut_height: float = CUT_HEIGHT_M  # P0's height over the head surface (m)

    @property
    def bend_deg(self) -> float:
        return 10.0 + 120.0 * self.posture

    @property
    def posture_name(self) -> str:
        return "erect" if self.posture < 0.3 else ("intermediate" if self.posture < 0.7 else "flopped")


@dataclass(frozen=True)
class HeadParams:
    """Size and shape of one animal's head; ``scale`` multiplies all head dimensions."""

    scale: float
    snout_length: float  # multiplier of the snout's half-length
    snout_droop_deg: float
    jowl: float  # multiplier of the jowl size
    skin: tuple[float, float, float]  # RGB 0..1
    ears: tuple[EarParams, EarParams]  # (left, right)


def sample_head_params(rng: np.random.Generator) -> HeadParams:
    """Draw an animal: size, shape, skin tone and ear posture (both ears alike, not equal)."""
    scale = float(rng.uniform(0.88, 1.12))
    posture_name = POSTURES[int(rng.choice(3, p=[0.3, 0.4, 0.3]))]
    lo, hi = _POSTURE_RANGE[posture_name]
    base_posture = rng.uniform(lo, hi)
    tone = rng.uniform(-1, 1)
    skin = (float(np.clip(0.93 + 0.04 * tone, 0, 1)), float(np.clip(0.70 + 0.06 * tone, 0, 1)),
            float(np.clip(0.63 + 0.05 * tone, 0, 1)))
    length = rng.uniform(0.15, 0.21) * scale
    hw_max = rng.uniform(0.055, 0.075) * scale
    hw_base = rng.uniform(0.030, 0.038) * scale
    radius = rng.uniform(0.016, 0.022) * scale
    ears = []
    for side in (+1, -1):
        f = rng.uniform(0.95, 1.05)
        ears.append(EarParams(
            side=side,
            posture=float(np.clip(base_posture + rng.normal(0, 0.07), 0.0, 1.0)),
            length=float(length * f), half_width_max=float(hw_max * f), half_width_base=float(hw_base * f),
            base_radius=float(radius * rng.uniform(0.95, 1.05)),
            root_x=float(rng.uniform(-0.35, -0.05)), root_lateral_deg=float(rng.uniform(38, 52)),
            splay_deg=float(rng.uniform(15, 35)), forward_deg=float(rng.uniform(0, 20)),
        ))
        # Drawn and unused: it keeps every later draw, and so every scene's cloud, as it was when
        # the cut height was random (it was unobservable: a hidden +-5 mm in the reference).
        rng.uniform(0.018, 0.028)
    return HeadParams(scale=scale, snout_length=float(rng.uniform(0.85, 1.2)),
                      snout_droop_deg=float(rng.uniform(8, 22)), jowl=float(rng.uniform(0.9, 1.1)),
                      skin=skin, ears=(ears[0], ears[1]))


@dataclass(frozen=True)
class EarAnatomy:
    """Where one ear is, in the head frame: the reference plane {p0, nz}, the root point on the
    head surface and its outward normal, and ``base_s`` = the arc length (m) up to which ear
    samples count as the ear's base (for occlusion statistics)."""

    roi_id: str
    label: int
    p0: np.ndarray
    nz: np.ndarray
    root: np.ndarray
    head_normal: np.ndarray
    base_s: float
    posture: str


@dataclass
class PigHead:
    """The sampled surface (head frame) and the ears' anatomy."""

    params: HeadParams
    surface: Surface
    ears: list[EarAnatomy]


def _rotation_about(axis: np.ndarray, angle: np.ndarray) -> np.ndarray:
    """Rodrigues: (K,) angles (rad) about the unit ``axis`` -> (K,3,3)."""
    k = axis / np.linalg.norm(axis)
    kx = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    a = np.asarray(angle, dtype=np.float64)[:, None, None]
    return np.eye(3) + np.sin(a) * kx + (1 - np.cos(a)) * (kx @ kx)


def _smoothstep(x: np.ndarray) -> np.ndarray:
    x = np.clip(x, 0.0, 1.0)
    return x * x * (3 - 2 * x)


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v)


def _ear(ep: EarParams, cranium: Superquadric, spacing: float, skin: tuple[float, float, float],
         roi_id: str) -> tuple[Surface, EarAnatomy]:
    lat = np.radians(ep.root_lateral_deg)
    direction = np.array([ep.root_x * cranium.a / cranium.c, ep.side * np.sin(lat), np.cos(lat)])
    root = cranium.surface_point(direction)
    n_h = cranium.normal_at(root)
    fwd = _unit(np.array([1.0, 0, 0]) - n_h * n_h[0])
    out = _unit(np.cross(n_h, fwd) * ep.side)  # towards the animal's side of this ear
    if out[1] * ep.side < 0:
        out = -out
    # ear direction at the root: from the head's up axis, splayed outwards and tilted forwards
    up = np.array([0.0, 0.0, 1.0])
    side_h = np.array([0.0, float(ep.side), 0.0])
    t0 = _unit(up + np.tan(np.radians(ep.splay_deg)) * side_h + np.tan(np.radians(ep.forward_deg)) * fwd)
    bend_dir = fwd + 0.35 * out
    bend_dir = _unit(bend_dir - t0 * (bend_dir @ t0))
    axis = _unit(np.cross(t0, bend_dir))  # rotating t0 about it moves it towards bend_dir

    n_s = max(24, int(np.ceil(ep.length / spacing)))
    s = np.linspace(0.0, ep.length, n_s)
    u = s / ep.length
    theta = np.radians(ep.bend_deg) * _smoothstep((u - 0.22) / 0.5)
    rots = _rotation_about(axis, theta)
    tangent = rots @ t0
    front = rots @ bend_dir  # the concave (inner) side of the ear
    lateral = np.cross(tangent, front)
    kappa = (1.0 / ep.base_radius) * (1.0 - _smoothstep(u / 0.6)) + 4.0
    rise = ep.half_width_base + (ep.half_width_max - ep.half_width_base) * np.sin(np.clip(u / 0.4, 0, 1) * np.pi / 2)
    fall = np.sqrt(np.clip(1.0 - (np.clip(u - 0.4, 0, None) / 0.6) ** 2, 0.0, 1.0))
    half_width = np.maximum(rise * fall, 0.002)
    half_width = np.minimum(half_width, 2.7 / kappa)  # the cup stays open at the front

    # spine (the back of the cup): integrate the tangent, starting 1.5 cm inside the head
    ds = np.diff(s, prepend=0.0)[:, None]
    spine0 = root - 0.015 * t0 - front[0] / kappa[0]
    spine = spine0 + np.cumsum(tangent * ds, axis=0) - tangent[0] * ds[0]
    axis_pts = spine + front / kappa[:, None]

    n_w = max(12, int(np.ceil(2 * ep.half_width_max / spacing)))
    w = np.linspace(-1.0, 1.0, n_w)[None, :] * half_width[:, None]  # arc length across
    kw = kappa[:, None] * w
    along_l = np.sin(kw) / kappa[:, None]
    along_f = (1 - np.cos(kw)) / kappa[:, None]
    pts = spine[:, None, :] + along_l[..., None] * lateral[:, None, :] + along_f[..., None] * front[:, None, :]
    d_s = np.gradient(pts, axis=0)
    d_w = np.gradient(pts, axis=1)
    nrm = np.cross(d_s, d_w)
    nrm /= np.maximum(np.linalg.norm(nrm, axis=-1, keepdims=True), 1e-12)
    pts = pts.reshape(-1, 3)
    nrm = nrm.reshape(-1, 3)
    param = np.broadcast_to(s[:, None], (n_s, n_w)).reshape(-1).astype(np.float32)
    # skin a little redder towards the thin, translucent rim and tip
    edge = np.abs(np.linspace(-1, 1, n_w))[None, :] ** 4 + 0.5 * u[:, None] ** 2
    col = np.asarray(skin)[None, None, :] * (1 - 0.12 * edge[..., None]) + np.array([0.03, -0.04, -0.04]) * edge[..., None]
    col = np.clip(col, 0, 1).reshape(-1, 3)
    n = len(pts)
    label = LABEL_EAR[roi_id]
    surf = Surface(pts, nrm, col, np.full(n, label, np.int16), np.ones(n, bool), param)

    height = (axis_pts - root) @ n_h
    i_cut = int(np.argmax(height >= ep.cut_height)) if np.any(height >= ep.cut_height) else n_s // 4
    p0 = axis_pts[i_cut]
    nz = _unit(n_h + 0.5 * tangent[i_cut])
    anatomy = EarAnatomy(roi_id=roi_id, label=label, p0=p0, nz=nz, root=root, head_normal=n_h,
                         base_s=float(s[i_cut] + 0.012), posture=ep.posture_name)
    return surf, anatomy


def build_head(params: HeadParams, spacing: float = 0.002) -> PigHead:
    """Sample the head's surface every ~``spacing`` metres (head frame) and place the ears."""
    k = params.scale
    cranium = Superquadric(0.11 * k, 0.085 * k, 0.08 * k, e1=0.8, e2=0.85)
    jowl = Superquadric(0.10 * k * params.jowl, 0.095 * k * params.jowl, 0.07 * k, e1=0.85, e2=0.85,
                        center=np.array([0.015 * k, 0.0, -0.05 * k]))
    droop = np.radians(params.snout_droop_deg)
    # face and snout: local z along the head's forward axis, drooping down by `droop`
    fwd = np.array([np.cos(droop), 0.0, -np.sin(droop)])
    up = np.array([np.sin(droop), 0.0, np.cos(droop)])
    along = np.stack([np.array([0.0, 1.0, 0.0]), up, fwd], axis=1)
    face = Superquadric(0.075 * k, 0.065 * k, 0.11 * k, e1=0.7, e2=0.9, taper=0.3, rot=along,
                        center=np.array([0.07 * k, 0.0, -0.01 * k]))
    half_len = 0.09 * k * params.snout_length
    snout = Superquadric(0.055 * k, 0.05 * k, half_len, e1=0.3, e2=1.0, taper=0.3, rot=along,
                         center=np.array([0.10 * k, 0.0, -0.03 * k]) + fwd * half_len)
    closed = [cranium, jowl, face, snout]
    skin = params.skin
    parts = [cranium.sample(spacing, skin, LABEL_HEAD), jowl.sample(spacing, skin, LABEL_HEAD),
             face.sample(spacing, skin, LABEL_HEAD), snout.sample(spacing, skin, LABEL_SNOUT)]
    # the snout disc (flat front) is darker
    sn = parts[3]
    loc_z = (sn.points - snout.center) @ fwd
    disc = loc_z > 0.93 * half_len
    sn.colors[disc] = np.asarray(skin) * np.array([0.82, 0.68, 0.70])
    kept = []
    for i, part in enumerate(parts):
        keep = np.ones(len(part), bool)
        for j, other in enumerate(closed):
            if j != i:
                keep &= ~other.inside_mask(part.points, 0.999)
        kept.append(part.select(keep))
    body = concat_surfaces(kept)
    x_cut = -0.075 * k
    body = body.select(body.points[:, 0] >= x_cut)
    cut = sample_plane_patch(np.array([x_cut, 0.0, 0.0]), np.array([0.0, 0.0, 1.0]), np.array([0.0, 1.0, 0.0]),
                             0.16 * k, 0.16 * k, spacing, (0.62, 0.16, 0.15), LABEL_CUT)
    cut = cut.select(cranium.inside_mask(cut.points) | jowl.inside_mask(cut.points))
    # the cut is meat: mottled
    cut.colors *= 1.0 + 0.15 * np.sin(cut.points[:, 1:2] * 180.0) * np.sin(cut.points[:, 2:3] * 150.0)

    surfaces = [body, cut]
    ears = []
    for ep, roi_id in zip(params.ears, ("ear_left", "ear_right")):
        surf, anat = _ear(ep, cranium, spacing, skin, roi_id)
        keep = np.ones(len(surf), bool)
        for prim in closed:
            keep &= ~prim.inside_mask(surf.points)
        keep &= surf.points[:, 0] >= x_cut - 0.2  # ears are never cut
        surfaces.append(surf.select(keep))
        ears.append(anat)
    surf = concat_surfaces(surfaces)
    surf = Surface(surf.points.astype(np.float32), surf.normals.astype(np.float32), surf.colors.astype(np.float32),
                   surf.labels, surf.two_sided, surf.param)
    return PigHead(params=params, surface=surf, ears=ears)
