"""One augmented training sample of the ear-centre detector (:func:`augment_sample`): the scene
moved away or closer, zoomed, shifted, flipped, a window cut out, clutter drawn in
(:mod:`annotator.model.detect_clutter`), colour gains, depth noise, dropped pixels, a cut-out.
The recipe is described in :mod:`annotator.model.detect_train` and docs/detector.md.

Plain numpy; positions in metres in the camera frame, pixels on the detector's input grid.
"""

from __future__ import annotations

import numpy as np

__all__ = ["augment_sample"]


def augment_sample(grid, colors, intr, ears, ears_pix, ign_pix, rng, on: bool, crop: tuple[int, int] | None,
             clutter: float = 0.7):
    """One augmented sample: (grid (h, w, 3), colours float (h, w, 3) or None, ears (k, 3) m,
    ears' (u, v, zoom) (k, 3), ignored (u, v, zoom) (m, 3)); see the module docstring.
    ``crop``: (rows, cols) of the window cut out (around an ear 3 times in 4); only the window's
    pixels are made (the zoom, shift and flip are a mapping of pixel indices)."""
    from annotator.model.detect_clutter import add_clutter

    h, w = grid.shape[:2]
    ears = ears.copy()
    if not on:
        ones = np.ones((len(ears_pix), 1))
        col = None if colors is None else colors.astype(np.float32) / 255.0
        return grid, col, ears, np.hstack([ears_pix[:, :2], ones]), np.hstack([ign_pix[:, :2], np.ones((len(ign_pix), 1))])
    k = float(np.exp(rng.uniform(np.log(0.8), np.log(1.25))))
    zoom = rng.uniform(0.9, 1.1) / k
    tu, tv = rng.uniform(-0.12, 0.12) * w, rng.uniform(-0.12, 0.12) * h
    flip = rng.random() < 0.5
    cu, cv = (w - 1) / 2.0, (h - 1) / 2.0
    fx, fy = intr[0] * zoom, intr[1] * zoom
    cx, cy = zoom * (intr[2] - cu) + cu + tu, zoom * (intr[3] - cv) + cv + tv

    def move(pix):  # source grid pixels -> output pixels
        u = (pix[:, 0] - cu) * zoom + cu + tu
        v = (pix[:, 1] - cv) * zoom + cv + tv
        return np.stack([w - 1 - u if flip else u, v, np.full(len(pix), zoom * k)], axis=1)

    ep, ip = move(ears_pix), move(ign_pix)
    ears *= k
    if flip:
        ears[:, 0] *= -1
        cx = w - 1 - cx
    r0, c0, ch, cw = 0, 0, h, w
    if crop is not None and crop[0] < h and crop[1] < w:
        ch, cw = crop
        if len(ep) and rng.random() < 0.75:
            u, v = ep[rng.integers(len(ep)), :2] + rng.uniform(-0.35, 0.35, 2) * (cw, ch)
            c0, r0 = int(np.clip(u - cw / 2, 0, w - cw)), int(np.clip(v - ch / 2, 0, h - ch))
        else:
            c0, r0 = int(rng.integers(0, w - cw + 1)), int(rng.integers(0, h - ch + 1))
        ep, ip = ep - [c0, r0, 0], ip - [c0, r0, 0]
        cx, cy = cx - c0, cy - r0
    cols_out = np.arange(c0, c0 + cw)
    if flip:
        cols_out = w - 1 - cols_out
    uu = np.round((cols_out - cu - tu) / zoom + cu).astype(np.int64)
    vv = np.round((np.arange(r0, r0 + ch) - cv - tv) / zoom + cv).astype(np.int64)
    ou, ov = (uu < 0) | (uu >= w), (vv < 0) | (vv >= h)
    rows, cols = np.clip(vv, 0, h - 1), np.clip(uu, 0, w - 1)
    g = grid[rows][:, cols] * np.float32(k)
    g[ov] = np.nan
    g[:, ou] = np.nan
    if flip:
        g[..., 0] *= -1
    col = None
    if colors is not None and rng.random() > 0.2:
        col = colors[rows][:, cols].astype(np.float32) / 255.0
    if rng.random() < clutter:
        yy, xx = np.mgrid[0:ch, 0:cw]
        protect = np.zeros((ch, cw), bool)
        for c, (u, v, _) in zip(ears, ep):
            r = 0.12 * fx / max(c[2], 0.3)
            protect |= (xx - u) ** 2 + (yy - v) ** 2 <= r * r
        g, col = add_clutter(g, col, (fx, fy, cx, cy), protect, rng)
    if col is not None:
        col = col * rng.uniform(0.9, 1.1, 3).astype(np.float32) * np.float32(rng.uniform(0.6, 1.4))
        col = (col - col.mean()) * np.float32(rng.uniform(0.7, 1.3)) + col.mean()
        col = np.clip(col + rng.normal(0, 0.02, col.shape).astype(np.float32), 0.0, 1.0)
    sigma = rng.uniform(0.0, 0.004)
    if sigma > 0:
        zz = g[..., 2:3]
        g = g * (1.0 + rng.normal(0, sigma, zz.shape).astype(np.float32) / np.where(np.isfinite(zz), zz, 1.0))
    g[rng.random((ch, cw)) < rng.uniform(0.0, 0.05)] = np.nan  # dropped pixels
    if rng.random() < 0.5:  # a cut-out away from the ears
        bh, bw = int(rng.uniform(0.1, 0.3) * ch), int(rng.uniform(0.1, 0.3) * cw)
        b0, a0 = int(rng.integers(0, ch - bh)), int(rng.integers(0, cw - bw))
        near = (ep[:, 0] > a0 - 8) & (ep[:, 0] < a0 + bw + 8) & (ep[:, 1] > b0 - 8) & (ep[:, 1] < b0 + bh + 8)
        if not near.any():
            g[b0:b0 + bh, a0:a0 + bw] = np.nan
    return np.ascontiguousarray(g), None if col is None else np.ascontiguousarray(col), ears, ep, ip
