"""Clutter for the detector's training frames: random objects drawn into a frame's pixel grid.

A store's frames show what its line shows (a head on a belt): a detector trained on them alone
learns that anything sticking out of the background is an ear, and fires on every object edge
of another scene (measured on the real Kinect frames of ``../shared/data/kinect_frames``: 20+
peaks scored over 0.5 per frame). So training draws, into some of its samples, objects of no
ear shape: planes (walls, floors, table tops; a background plane behind everything or a
finite patch), boxes, spheres and cylinders, of random size (5-60 cm), pose, distance (0.5-4 m)
and colour (some skin-coloured), ray-cast through the grid's pixels (pinhole ``(fx, fy, cx,
cy)`` on the grid) with a z-buffer against the frame's points. Pixels near an ear are never
covered by a nearer object (the ear stays visible), only filled where they had no return.

Plain numpy; positions in metres in the camera frame.
"""

from __future__ import annotations

import numpy as np

__all__ = ["add_clutter"]


def _rays(h: int, w: int, intr: tuple[float, float, float, float]) -> np.ndarray:
    fx, fy, cx, cy = intr
    v, u = np.mgrid[0:h, 0:w].astype(np.float32)
    return np.stack([(u - np.float32(cx)) / np.float32(fx), (v - np.float32(cy)) / np.float32(fy), np.ones_like(u)], axis=-1)


def _rotation(rng: np.random.Generator) -> np.ndarray:
    q = rng.normal(size=4)
    q /= np.linalg.norm(q)
    a, b, c, d = q
    return np.array([[a * a + b * b - c * c - d * d, 2 * (b * c - a * d), 2 * (b * d + a * c)],
                     [2 * (b * c + a * d), a * a - b * b + c * c - d * d, 2 * (c * d - a * b)],
                     [2 * (b * d - a * c), 2 * (c * d + a * b), a * a - b * b - c * c + d * d]])


def _box(d: np.ndarray, c: np.ndarray, half: np.ndarray, rot: np.ndarray) -> np.ndarray:
    """Ray parameter t (= depth z, rays have z = 1) of the nearest hit of a rotated box; inf where none."""
    o = -c @ rot  # the camera origin in the box frame
    dl = d @ rot
    with np.errstate(divide="ignore", invalid="ignore"):
        t1, t2 = (-half - o) / dl, (half - o) / dl
    lo = np.nanmax(np.minimum(t1, t2), axis=-1)
    hi = np.nanmin(np.maximum(t1, t2), axis=-1)
    return np.where((hi >= lo) & (lo > 0), lo, np.inf)


def _sphere(d: np.ndarray, c: np.ndarray, r: float) -> np.ndarray:
    a = (d * d).sum(-1)
    b = -2 * (d @ c)
    disc = b * b - 4 * a * (c @ c - r * r)
    t = (-b - np.sqrt(np.maximum(disc, 0))) / (2 * a)
    return np.where((disc >= 0) & (t > 0), t, np.inf)


def _cylinder(d: np.ndarray, c: np.ndarray, r: float, half_len: float, rot: np.ndarray) -> np.ndarray:
    o, dl = -c @ rot, d @ rot  # axis = the local y axis
    a = dl[..., 0] ** 2 + dl[..., 2] ** 2
    b = 2 * (o[0] * dl[..., 0] + o[2] * dl[..., 2])
    disc = b * b - 4 * a * (o[0] ** 2 + o[2] ** 2 - r * r)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (-b - np.sqrt(np.maximum(disc, 0))) / (2 * a)
    y = o[1] + t * dl[..., 1]
    return np.where((disc >= 0) & (t > 0) & (np.abs(y) <= half_len), t, np.inf)


def _plane(d: np.ndarray, rng: np.random.Generator, far: bool) -> np.ndarray:
    """A plane facing the camera at 0.8-4 m; a finite image rectangle of it unless ``far``."""
    n = rng.normal(size=3)
    n[2] = -abs(n[2]) - 0.5
    n /= np.linalg.norm(n)
    dist = rng.uniform(2.0, 4.5) if far else rng.uniform(0.8, 3.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = -dist / (d @ n)
    t = np.where(t > 0, t, np.inf)
    if not far:
        h, w = t.shape
        r0, c0 = rng.integers(0, h), rng.integers(0, w)
        mask = np.zeros_like(t, dtype=bool)
        mask[r0:r0 + rng.integers(h // 8, h), c0:c0 + rng.integers(w // 8, w)] = True
        t = np.where(mask, t, np.inf)
    return t


def _upright_rotation(rng: np.random.Generator) -> np.ndarray:
    """A rotation whose local y axis is the camera's vertical (y down) tilted by up to 35 degrees
    (the camera looking down at a table), turned about it at random."""
    yaw, tilt, roll = rng.uniform(0, 2 * np.pi), rng.uniform(-0.6, 0.6), rng.uniform(-0.15, 0.15)
    ry = np.array([[np.cos(yaw), 0, np.sin(yaw)], [0, 1, 0], [-np.sin(yaw), 0, np.cos(yaw)]])
    rx = np.array([[1, 0, 0], [0, np.cos(tilt), -np.sin(tilt)], [0, np.sin(tilt), np.cos(tilt)]])
    rz = np.array([[np.cos(roll), -np.sin(roll), 0], [np.sin(roll), np.cos(roll), 0], [0, 0, 1]])
    return rx @ rz @ ry


def _upright(d: np.ndarray, c: np.ndarray, size: float, bottle: bool, rng: np.random.Generator) -> list:
    """A standing object at ``c`` on a table top (a finite plane under it, in half the cases): a
    bottle (a body, a shoulder and a neck, with a handle-like bump in half the cases) or a carton
    (a box and a gabled top of two slanted boxes); (depths, colour) items."""
    rot = _upright_rotation(rng)
    up = -rot[:, 1]  # camera y points down
    h = max(size, 0.08)
    col = _color(rng)
    out = []
    if bottle:
        r = h * rng.uniform(0.15, 0.35)
        out.append((_cylinder(d, c, r, h / 2, rot), col))
        out.append((_sphere(d, c + up * h / 2, r * rng.uniform(0.7, 1.0)), col))
        out.append((_cylinder(d, c + up * (h / 2 + r), r * rng.uniform(0.25, 0.45), r * rng.uniform(0.3, 0.8), rot), _color(rng)))
        if rng.random() < 0.5:
            side = rot[:, 0] * (r * rng.uniform(0.9, 1.3))
            out.append((_box(d, c + side + up * h * 0.2, np.array([r * 0.15, h * 0.2, r * 0.3]), rot), col))
    else:
        half = np.array([h * rng.uniform(0.15, 0.4), h / 2, h * rng.uniform(0.15, 0.4)])
        out.append((_box(d, c, half, rot), col))
        if rng.random() < 0.7:
            for sgn in (-1.0, 1.0):
                a = sgn * rng.uniform(0.5, 0.9)
                ra = rot @ np.array([[np.cos(a), -np.sin(a), 0], [np.sin(a), np.cos(a), 0], [0, 0, 1]])
                off = rot @ np.array([-sgn * half[0] / 2, -half[1] - half[0] * 0.3, 0])
                out.append((_box(d, c + off, np.array([half[0] * 0.6, 0.004, half[2]]), ra), col))
    if rng.random() < 0.5:  # the table top it stands on
        foot = c - up * h / 2
        n = -up
        with np.errstate(divide="ignore", invalid="ignore"):
            t = (foot @ n) / (d @ n)
        hit = d * t[..., None] - foot
        extent = rng.uniform(0.3, 1.2)
        t = np.where((t > 0) & (np.abs(hit).max(axis=-1) < extent), t, np.inf)
        out.append((t, _color(rng)))
    return out


def _color(rng: np.random.Generator) -> np.ndarray:
    if rng.random() < 0.25:  # skin-like, as a pig's ear
        return np.array([rng.uniform(0.75, 1.0), rng.uniform(0.5, 0.72), rng.uniform(0.42, 0.62)])
    return rng.uniform(0.05, 1.0, 3)


def add_clutter(grid: np.ndarray, colors: np.ndarray | None, intr: tuple[float, float, float, float],
                protect: np.ndarray, rng: np.random.Generator, n_objects: int | None = None) -> tuple[np.ndarray, np.ndarray | None]:
    """(points (H, W, 3) float32, colours (H, W, 3) float32 0..1 or None) with clutter drawn in.

    ``grid``: the frame's points on the grid (NaN = no return); ``intr``: its pinhole on the
    grid; ``protect``: (H, W) bool, pixels (around the ears) a nearer object must not cover."""
    h, w = grid.shape[:2]
    d = _rays(h, w, intr)
    z = np.where(np.isfinite(grid[..., 2]), grid[..., 2], np.inf).astype(np.float32)
    out, col = grid.copy(), None if colors is None else colors.copy()
    items: list[tuple[np.ndarray, np.ndarray]] = []
    if rng.random() < 0.6:
        items.append((_plane(d, rng, far=True), _color(rng)))
    for _ in range(int(rng.integers(1, 7)) if n_objects is None else n_objects):
        u, v, depth = rng.uniform(0, w), rng.uniform(0, h), float(np.exp(rng.uniform(np.log(0.5), np.log(4.0))))
        c = depth * np.array([(u - intr[2]) / intr[0], (v - intr[3]) / intr[1], 1.0])
        size = float(np.exp(rng.uniform(np.log(0.05), np.log(0.6))))
        kind = rng.integers(0, 7)
        if kind == 6:  # a thin plate larger than an ear: a chair's back or arm rest, a board, a lid
            half = np.array([max(size, 0.25) * rng.uniform(0.4, 1.0), max(size, 0.25) * rng.uniform(0.2, 0.6),
                             rng.uniform(0.005, 0.02)])
            items.append((_box(d, c, half, _rotation(rng)), _color(rng)))
            continue
        if kind >= 4:  # household objects standing upright (a bottle, a carton): what the real frames hold
            items += _upright(d, c, size, kind == 4, rng)
            continue
        if kind == 0:
            t = _box(d, c, size * rng.uniform(0.2, 1.0, 3), _rotation(rng))
        elif kind == 1:
            t = _sphere(d, c, size / 2)
        elif kind == 2:
            t = _cylinder(d, c, size * rng.uniform(0.1, 0.5), size * rng.uniform(0.5, 1.5), _rotation(rng))
        else:
            t = _plane(d, rng, far=False)
        items.append((t, _color(rng)))
    for t, rgb in items:
        take = (t < z) & ~(protect & np.isfinite(z))
        if not take.any():
            continue
        z = np.where(take, t, z)
        out[take] = (d[take] * t[take, None]).astype(np.float32)
        if col is not None:
            shade = rng.uniform(0.6, 1.1) + rng.normal(0, 0.03, (int(take.sum()), 1))
            col[take] = np.clip(rgb * shade, 0, 1).astype(np.float32)
    return out, col
