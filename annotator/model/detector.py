"""The ear-centre detector at inference: an organized frame in, ear centres (3D) out.

A run of ``annotator train-detector`` (:mod:`annotator.model.detect_train`) holds
``detector.pt``: the network (:mod:`annotator.model.detect_net`) and its config. On a frame:
features of the subsampled pixel grid -> heat-map -> peaks (local maxima of a 3x3
neighbourhood with a score of at least ``threshold``, the heat-map's value there, 0 to 1) ->
for each peak, the sub-cell offset gives its pixel (u, v); its 3D centre is the median of the
valid cloud points of the 5x5 grid cells around that pixel (the window grows to 9x9 and 17x17
where those hold none), moved along its viewing ray by the predicted depth offset (an ear's
centroid lies behind or in front of its curved surface). Peaks whose centres lie within
``SAME_EAR_M`` (3 cm) of a stronger one are the same ear and are dropped. A run with the 3D
second stage (:mod:`annotator.model.detect_refine`; runs trained before it, or with
``--no-refine``, have none) then moves each centre onto the ear's, from the cloud's points about
it (its pixel then the grid pixel whose ray passes nearest the new centre), and drops those
whose ear probability is below ``MIN_EAR_PROB``.

Frames must be organized (a pixel grid, ``Frame.shape``): an unorganized cloud (a PLY crop, a
bag without a grid) raises :class:`DetectError`. Positions are metres in the frame's camera
frame; pixels (u, v) are the frame's columns and rows.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from annotator.errors import AnnotatorError

__all__ = ["DEFAULT_THRESHOLD", "MAX_DETECTIONS", "MIN_EAR_PROB", "SAME_EAR_M", "DetectError", "Detection", "Detector",
           "center_from_window", "decode_peaks", "front_cluster", "heat_output", "load_detector", "organized_grid",
           "pinhole", "pixel_of", "run_name"]

#: Two centres closer than this (m) are the same ear (detections, written ROIs, evaluation).
SAME_EAR_M = 0.03
#: The default heat-map score a peak needs to count as a detection.
DEFAULT_THRESHOLD = 0.5
#: The ear probability of the 3D second stage a detection needs (runs that have one).
MIN_EAR_PROB = 0.5
MAX_DETECTIONS = 16
_WINDOWS = (2, 4, 8)  # half-widths (grid cells) of the reference window, tried in turn
_CLUSTER_GAP_M = 0.02  # a depth step that separates two surfaces of a window
_CLUSTER_MIN = 3


class DetectError(AnnotatorError):
    """Detection cannot run (an unorganized frame, a run that is not a detector, ...)."""


@dataclass(frozen=True)
class Detection:
    """One detected ear: ``center`` (3,) m camera frame, ``score`` 0..1, pixel ``(u, v)``."""

    center: np.ndarray
    score: float
    u: float
    v: float

    def as_dict(self, frame_id: str) -> dict:
        return {"frame": frame_id, "center": [float(c) for c in self.center], "score": round(float(self.score), 4)}


def organized_grid(frame, what: str = "frame") -> tuple[np.ndarray, np.ndarray | None]:
    """((H, W, 3) float32 points, (H, W, 3) uint8 colours or None) of an organized frame;
    DetectError naming ``what`` for an unorganized one."""
    if getattr(frame, "shape", None) is None:
        raise DetectError(f"{what}: the detector needs an organized frame (a pixel grid); this cloud has none")
    h, w = frame.shape
    pts = np.asarray(frame.points, dtype=np.float32).reshape(h, w, 3)
    cols = None if frame.colors is None else np.asarray(frame.colors).reshape(h, w, 3)
    return pts, cols


def pinhole(frame) -> tuple[float, float, float, float]:
    """(fx, fy, cx, cy) pixels of an organized frame: its intrinsics, or where it has none (a
    PCD) a least-squares fit of u = fx x/z + cx, v = fy y/z + cy over its valid pixels."""
    intr = getattr(frame, "intrinsics", None)
    if intr is not None:
        return float(intr.fx), float(intr.fy), float(intr.cx), float(intr.cy)
    pts, _ = organized_grid(frame)
    h, w = pts.shape[:2]
    vv, uu = np.mgrid[0:h, 0:w]
    ok = np.all(np.isfinite(pts), axis=-1) & (pts[..., 2] > 0)
    if ok.sum() < 10:
        raise DetectError("frame: too few valid pixels to recover its camera model")
    sel = np.flatnonzero(ok.ravel())[:: max(1, int(ok.sum()) // 20000)]
    p = pts.reshape(-1, 3)[sel].astype(np.float64)
    out = []
    for k, pix in ((0, uu), (1, vv)):
        a = np.stack([p[:, k] / p[:, 2], np.ones(len(p))], axis=1)
        f, c = np.linalg.lstsq(a, pix.ravel()[sel].astype(np.float64), rcond=None)[0]
        out.append((float(f), float(c)))
    return out[0][0], out[1][0], out[0][1], out[1][1]


def center_from_window(grid: np.ndarray, u: float, v: float, dz_m: float = 0.0, how="median") -> np.ndarray | None:
    """The 3D centre at grid position (u, v) (columns, rows of ``grid`` (H, W, 3)): a reference
    point of the valid points around it, moved along its viewing ray to depth z + ``dz_m``;
    None where no window holds a valid point. ``how``: ``"median"`` (the default) the median of
    all the window's points; ``"front"`` the median of its nearest depth cluster
    (:func:`front_cluster`: the surface in front, not a median across a depth edge; measured
    worse on validation animals, docs/detector.md); or a function of the window's valid points
    (n, 3) returning the reference point (3,) (benchmarks/detect_rules.py compares such rules)."""
    ref = how if callable(how) else (front_cluster if how == "front" else lambda win: np.median(win, axis=0))
    h, w = grid.shape[:2]
    ui, vi = int(round(u)), int(round(v))
    for r in _WINDOWS:
        win = grid[max(0, vi - r):min(h, vi + r + 1), max(0, ui - r):min(w, ui + r + 1)].reshape(-1, 3)
        win = win[np.all(np.isfinite(win), axis=1)]
        if len(win):
            p = np.asarray(ref(win), dtype=np.float64)
            if p[2] <= 0:
                return None
            return p * max(p[2] + dz_m, 1e-3) / p[2]
        if vi + r < 0 or vi - r >= h or ui + r < 0 or ui - r >= w:
            break
    return None


def front_cluster(win: np.ndarray) -> np.ndarray:
    """The median of the nearest depth cluster of points ``win`` (n, 3): the depths sorted and
    cut where consecutive ones differ by over ``_CLUSTER_GAP_M``; the first cluster (nearest the
    camera) of at least ``_CLUSTER_MIN`` points (or all the points, where the window holds
    fewer); the median of all where no cluster has as many (scattered points)."""
    z = np.sort(win[:, 2])
    cuts = np.flatnonzero(np.diff(z) > _CLUSTER_GAP_M)
    for s, e in zip(np.r_[0, cuts + 1], np.r_[cuts + 1, len(z)]):
        if e - s >= min(_CLUSTER_MIN, len(z)):
            return np.median(win[(win[:, 2] >= z[s]) & (win[:, 2] <= z[e - 1])], axis=0)
    return np.median(win, axis=0)


def run_name(run: str | Path) -> str:
    """The name a run's detections carry (provenance ``model:NAME``): its directory's name."""
    run = Path(run).resolve()
    return run.parent.name if run.suffix == ".pt" else run.name


def _checkpoint_file(run: Path) -> Path:
    path = run / "detector.pt" if run.is_dir() else run
    if not path.is_file():
        raise DetectError(f"{run}: no detector here (train one with `annotator train-detector STORE --out RUN`)")
    return path


def load_detector(run: str | Path):
    """(CenterNet in eval mode, checkpoint dict) of a detector run (its directory or
    ``detector.pt``); DetectError naming the run where it is not one."""
    from annotator.model.detect_net import CenterNet, DetectorConfig
    from annotator.model.train import load_checkpoint

    path = _checkpoint_file(Path(run))
    try:
        ck = load_checkpoint(path)
    except AnnotatorError as exc:
        raise DetectError(str(exc)) from exc
    if ck.get("kind") != "detector":
        raise DetectError(f"{path}: a plane model's checkpoint, not a detector's (train one with `annotator train-detector`)")
    try:
        model = CenterNet(DetectorConfig.from_dict(ck["net"]))
        model.load_state_dict(ck["model"])
    except (TypeError, ValueError, KeyError, RuntimeError) as exc:
        raise DetectError(f"{path}: the detector's network does not load ({exc})") from exc
    return model.eval(), ck


class Detector:
    """A loaded detector run: :meth:`detect` finds the ears of one organized frame.

    ``threads``: torch threads (0: min(2, cores)); ``threshold``: the score a peak needs."""

    def __init__(self, run: str | Path, threads: int = 1, threshold: float = DEFAULT_THRESHOLD) -> None:
        from annotator.model.detect_net import fuse_bn
        from annotator.model.train import set_threads

        if not 0.0 < float(threshold) < 1.0:
            raise DetectError(f"--threshold must lie between 0 and 1, got {threshold}")
        set_threads(threads)
        model, ck = load_detector(run)
        self.model = fuse_bn(model)
        self.config = model.config
        self.refiner = _load_refiner(ck, run)
        self.threshold = float(threshold)
        self.name = str(ck.get("name") or run_name(run))
        self.run = Path(run)

    def heatmap(self, grid: np.ndarray, colors: np.ndarray | None) -> np.ndarray:
        """(N_OUT, Ho, Wo) float32 network output on the subsampled ``grid`` (H, W, 3) and
        ``colors`` (H, W, 3) uint8 or None; channel 0 already through the sigmoid."""
        return heat_output(self.model, grid, None if colors is None else colors.astype(np.float32) / 255.0)

    def detect(self, frame, what: str = "frame") -> list[Detection]:
        """The ears of an organized ``frame``, strongest first (DetectError for an unorganized one)."""
        pts, cols = organized_grid(frame, what)
        s = self.config.sub
        grid = pts[::s, ::s]
        return self.decode(self.heatmap(grid, None if cols is None else cols[::s, ::s]), grid)

    def decode(self, out: np.ndarray, grid: np.ndarray, how=None) -> list[Detection]:
        """Detections, strongest first, from the network output ``out`` (:meth:`heatmap`) on the
        subsampled ``grid``: :func:`decode_peaks` with the run's reference (or ``how``); where the
        run has the 3D second stage (:mod:`annotator.model.detect_refine`), each centre refined on
        the grid's points, and those it gives an ear probability below ``MIN_EAR_PROB`` dropped."""
        found = decode_peaks(out, grid, self.config.sub, how or self.config.center, self.threshold)
        if self.refiner is None or not found:
            return found
        from annotator.model.detect_refine import refine

        valid = grid.reshape(-1, 3)
        valid = valid[np.all(np.isfinite(valid), axis=1)]
        kept: list[Detection] = []
        for d, r in zip(found, refine(self.refiner, valid, [d.center for d in found])):
            if r is None or r[1] < MIN_EAR_PROB or any(np.linalg.norm(r[0] - k.center) < SAME_EAR_M for k in kept):
                continue
            kept.append(Detection(r[0], d.score, *pixel_of(grid, r[0], self.config.sub)))
        return kept


def heat_output(model, grid: np.ndarray, colors: np.ndarray | None) -> np.ndarray:
    """(N_OUT, Ho, Wo) float32 output of heat-map network ``model`` on ``grid`` (H, W, 3) m and
    ``colors`` (H, W, 3) float 0..1 or None; channel 0 already through the sigmoid."""
    import torch

    from annotator.model.detect_net import features

    with torch.inference_mode():
        p = torch.from_numpy(np.ascontiguousarray(grid))[None]
        c = None if colors is None else torch.from_numpy(np.ascontiguousarray(colors, dtype=np.float32))[None]
        out = model(features(p, c))[0]
        out[0].sigmoid_()
        return out.numpy()


def decode_peaks(out: np.ndarray, grid: np.ndarray, sub: int, how, threshold: float) -> list[Detection]:
    """Detections, strongest first, from a heat-map network's output ``out`` (N_OUT, Ho, Wo) on
    the grid ``grid`` (H, W, 3) subsampled by ``sub``: peaks of at least ``threshold``, their
    pixels and 3D centres (:func:`center_from_window` with ``how``); peaks within ``SAME_EAR_M``
    of a stronger one dropped."""
    from annotator.model.detect_net import DZ_SCALE_M, OUT_STRIDE

    heat = out[0]
    found: list[Detection] = []
    for i, j in _peaks(heat, threshold)[:4 * MAX_DETECTIONS]:
        u = (j + float(out[1, i, j])) * OUT_STRIDE
        v = (i + float(out[2, i, j])) * OUT_STRIDE
        c = center_from_window(grid, u, v, float(out[3, i, j]) * DZ_SCALE_M, how)
        if c is None or any(np.linalg.norm(c - d.center) < SAME_EAR_M for d in found):
            continue
        found.append(Detection(c, float(heat[i, j]), u * sub, v * sub))
        if len(found) >= MAX_DETECTIONS:
            break
    return found


def pixel_of(grid: np.ndarray, center: np.ndarray, sub: int) -> tuple[float, float]:
    """The full-resolution pixel (u, v) of ``center`` (3,) m: that of the point of ``grid``
    (H, W, 3), subsampled by ``sub``, whose viewing ray lies nearest the centre's (a refined
    centre has moved off the heat-map's peak pixel)."""
    d = grid.reshape(-1, 3).astype(np.float64)
    with np.errstate(invalid="ignore", divide="ignore"):
        cos = (d @ center) / (np.linalg.norm(d, axis=1) * max(float(np.linalg.norm(center)), 1e-12))
    k = int(np.nanargmax(np.where(np.isfinite(cos), cos, np.nan)))
    i, j = divmod(k, grid.shape[1])
    return float(j * sub), float(i * sub)


def _load_refiner(ck: dict, run):
    """The run's 3D second stage (eval mode), or None for a run without one (trained before it,
    or with ``--no-refine``)."""
    entry = ck.get("refiner")
    if entry is None:
        return None
    from annotator.model.detect_refine import RefineNet

    try:
        net = RefineNet(tuple(entry["net"]["widths"]), int(entry["net"]["fc"]))
        net.load_state_dict(entry["model"])
    except (TypeError, ValueError, KeyError, RuntimeError) as exc:
        raise DetectError(f"{run}: the detector's second stage does not load ({exc})") from exc
    return net.eval()


def _peaks(heat: np.ndarray, threshold: float) -> list[tuple[int, int]]:
    """(row, col) of the 3x3 local maxima of ``heat`` with at least ``threshold``, strongest first."""
    h, w = heat.shape
    pad = np.pad(heat, 1, constant_values=-np.inf)
    best = np.max(np.stack([pad[di:di + h, dj:dj + w] for di in range(3) for dj in range(3)]), axis=0)
    ii, jj = np.nonzero((heat >= best) & (heat >= threshold))
    order = np.argsort(-heat[ii, jj], kind="stable")
    return [(int(ii[k]), int(jj[k])) for k in order]
