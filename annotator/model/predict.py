"""Predict cutting planes for the ROIs of a store and write them back as predictions.

For each ROI: crop a sphere around its crop centre in the full frame, centre, sample, forward
(one ear, batch 1), map P0 back to the camera frame; the per-ear wall time of those steps is
stored as ``inference_ms``. The 6-DoF tool pose (P0 + quaternion w, x, y, z from nz and the
robot-cell vector ``rob``, :func:`annotator.geometry.tool_pose`) comes with every result; where
``rob`` is parallel to the predicted nz the pose is undefined and, by the one policy
(:mod:`annotator.geometry`), the plane is still stored and the result carries a null pose and the
reason as ``pose_error`` (a warning names the frame and ROI).

The crop is the run's (:func:`annotator.model.train.run_crop_spec`: the training set's radius,
points and sampling). Crop centres: ``demonstrations`` / ``references`` take the ROIs that carry
such labels (:func:`annotator.model.crop.crop_center`: the ROI's centre, or the frame's
bounding-box centre where it has none, as in export);
``detector`` runs an ear detector (``annotator train-detector``; :mod:`annotator.model.detector`)
on every organized frame without ROIs, adds its detections as ROIs (provenance ``model:NAME``,
:func:`annotator.model.detect_store.write_detections`) and predicts those: frames in, cuts out,
with the time of each stage (detect per frame, crop and plane per ear) in ``stages``.
``detections`` reads YOLO boxes (``class cx cy w h``, normalised to the image) for the organized
frames and takes the 3D centre as the median of the valid points in the central part of the box
(NaN pixels ignored; the window grows up to the whole box until it finds valid points).
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from annotator.errors import AnnotatorError
from annotator.store.status import Status

__all__ = ["PredictError", "PoseResult", "box_center_3d", "read_yolo", "predict_store", "make_predictor"]


class PredictError(AnnotatorError):
    """Prediction cannot proceed (bad detections file, no ROIs, ...)."""


@dataclass(frozen=True)
class PoseResult:
    """One predicted ear: plane and 6-DoF tool pose in the camera frame."""

    frame_id: str
    roi_id: str
    p0: np.ndarray
    nz: np.ndarray
    position: np.ndarray | None
    quaternion_wxyz: np.ndarray | None
    inference_ms: float
    crop_center: np.ndarray
    resampled: bool
    pose_error: str | None = None
    crop_ms: float | None = None
    plane_ms: float | None = None

    def as_dict(self) -> dict:
        return {"frame_id": self.frame_id, "roi_id": self.roi_id, "p0": self.p0.tolist(), "nz": self.nz.tolist(),
                "position": None if self.position is None else self.position.tolist(),
                "quaternion_wxyz": None if self.quaternion_wxyz is None else self.quaternion_wxyz.tolist(),
                "inference_ms": self.inference_ms, "crop_center": self.crop_center.tolist(),
                "resampled": self.resampled, **({"pose_error": self.pose_error} if self.pose_error else {}),
                **({"crop_ms": self.crop_ms, "plane_ms": self.plane_ms} if self.crop_ms is not None else {})}


def read_yolo(path: str | Path, frame_ids: list[str]) -> dict[str, list[tuple[int, float, float, float, float]]]:
    """YOLO boxes per frame: a directory of ``<frame_id>.txt`` files (``class cx cy w h``) or one
    file of ``<frame_id> class cx cy w h`` lines. Coordinates normalised to [0, 1]."""
    path = Path(path)
    out: dict[str, list] = {}

    def parse(line: str, where: str, n: int):
        parts = line.split()
        if len(parts) != n:
            raise PredictError(f"{where}: expected {n} fields, got {len(parts)}: {line.strip()!r}")
        try:
            vals = [float(v) for v in parts[n - 5:]]
        except ValueError as exc:
            raise PredictError(f"{where}: not numbers: {line.strip()!r}") from exc
        if not all(0.0 <= v <= 1.0 for v in vals[1:]):
            raise PredictError(f"{where}: box coordinates must be normalised to [0, 1]: {line.strip()!r}")
        return parts, (int(vals[0]), *vals[1:])

    if path.is_dir():
        for fid in frame_ids:
            f = path / f"{fid}.txt"
            if f.is_file():
                rows = [ln for ln in f.read_text().splitlines() if ln.strip()]
                out[fid] = [parse(ln, f"{f}:{i + 1}", 5)[1] for i, ln in enumerate(rows)]
    elif path.is_file():
        for i, ln in enumerate(path.read_text().splitlines()):
            if ln.strip():
                parts, box = parse(ln, f"{path}:{i + 1}", 6)
                out.setdefault(parts[0], []).append(box)
    else:
        raise PredictError(f"{path}: no such detections file or directory")
    return out


def box_center_3d(frame, box: tuple[float, float, float, float]) -> np.ndarray | None:
    """Median 3D point (camera frame, m) of the valid pixels around the centre of a YOLO box
    ``(cx, cy, w, h)`` normalised; None where the whole box holds no valid pixel."""
    if frame.shape is None:
        raise PredictError(f"frame {frame.source or ''}: detections need an organized frame (with a shape)")
    h, w = frame.shape
    pts = np.asarray(frame.points).reshape(h, w, 3)
    cx, cy, bw, bh = box
    for frac in (0.2, 0.5, 1.0):
        hw, hh = max(1.0, frac * bw * w / 2), max(1.0, frac * bh * h / 2)
        u0, u1 = int(max(0, np.floor(cx * w - hw))), int(min(w, np.ceil(cx * w + hw)))
        v0, v1 = int(max(0, np.floor(cy * h - hh))), int(min(h, np.ceil(cy * h + hh)))
        win = pts[v0:v1, u0:u1].reshape(-1, 3)
        win = win[np.all(np.isfinite(win), axis=1)]
        if len(win):
            return np.median(win, axis=0).astype(np.float64)
    return None


def make_predictor(run: str | Path, backend: str = "torch", threads: int = 0, seed: int = 0,
                   precision: str = "float32", p0_draws: int = 0):
    """An EarPredictor for a run: ``torch`` (fused BN, preallocated; ``precision`` of its
    per-point layers, :data:`annotator.model.infer.PRECISIONS`) or ``onnx`` (ONNX Runtime;
    exports ``<run>/model.onnx`` first if missing or made for other ``p0_draws``).
    ``p0_draws`` > 0: samples per crop for P0 instead of the run's."""
    from annotator.model.infer import EarPredictor, FusedPlaneNet
    from annotator.model.onnx_net import OrtPlaneNet, export_onnx
    from annotator.model.train import checkpoint_crop_spec, load_model

    model, ck = load_model(run)
    if p0_draws:
        model.set_inference(p0_draws=p0_draws)
    spec = checkpoint_crop_spec(ck, run)
    n = spec.n_points
    if backend == "torch":
        net = FusedPlaneNet(model, n, threads, precision)
    elif backend == "onnx":
        path = Path(run) / "model.onnx" if Path(run).is_dir() else Path(run).with_suffix(".onnx")
        if not path.is_file():
            export_onnx(model, path, n)
        net = OrtPlaneNet(path, threads)
        if net.p0_draws != model.config.p0_draws:
            export_onnx(model, path, n)
            net = OrtPlaneNet(path, threads)
    else:
        raise PredictError(f"unknown backend {backend!r} (torch or onnx)")
    return EarPredictor(net, spec, seed)


def _detector_targets(store, detector, stages: dict) -> list[tuple[str, str, np.ndarray]]:
    """Detect the ears of the organized frames without ROIs, add them as ROIs, return them."""
    from annotator.model.detect_store import detect_store, skip_notice, write_detections
    from annotator.model.detector import Detector

    det = detector if isinstance(detector, Detector) else Detector(detector)
    rep = detect_store(det, store, only_without_rois=True)
    if rep.skipped:
        print(skip_notice(rep.skipped))
    stages.setdefault("detect", []).extend(rep.ms.values())
    added = write_detections(store, rep)
    if not added:
        raise PredictError(f"{store.path}: the detector found no ear in the {len(rep.ms)} organized frames without ROIs")
    return [(fid, rid, np.asarray(c, float)) for fid, rid, c in added]


def _targets(store, roi_from: str, detections: str | Path | None) -> list[tuple[str, str, np.ndarray | None]]:
    if roi_from in ("demonstrations", "references"):
        keys = ({(d.frame_id, d.roi_id) for d in store.demonstrations() if d.status == Status.OK}
                if roi_from == "demonstrations" else {(r.frame_id, r.roi_id) for r in store.references()})
        if not keys:
            raise PredictError(f"the store has no {roi_from} to take ROIs from")
        centers = {}
        for fid in sorted({f for f, _ in keys}):
            for r in store.rois(fid):
                centers[(fid, r.roi_id)] = None if r.center is None else np.asarray(r.center, float)
        return [(f, r, centers.get((f, r))) for f, r in sorted(keys)]
    if roi_from == "detections":
        if detections is None:
            raise PredictError("--roi-from detections needs --detections FILE")
        boxes = read_yolo(detections, store.frame_ids())
        if not boxes:
            raise PredictError(f"{detections}: no detections for any frame of the store")
        out = []
        for fid in store.frame_ids():
            for k, b in enumerate(boxes.get(fid, [])):
                out.append((fid, f"det{k}", ("box", b)))
        return out
    raise PredictError(f"unknown --roi-from {roi_from!r} (demonstrations, references, detections or detector)")


def _frame_windows(store, job: tuple) -> tuple[str, list[tuple]]:
    """One frame's part of a prediction (runs in a worker process where ``--workers`` > 1): per
    target (roi, crop centre or None where a box holds no valid pixel, the points the crop
    examines, the milliseconds that took, whether the centre came from a box). Only these leave
    the process, not the frame."""
    from annotator.model.crop import crop_center
    from annotator.model.infer import EarPredictor

    fid, targets, spec = job
    frame = store.load_frame(fid)
    cropper = EarPredictor(None, spec)
    out = []
    for roi, c in targets:
        t0 = time.perf_counter()
        box = isinstance(c, tuple)
        if box:
            c = box_center_3d(frame, c[1][1:])
            if c is None:
                out.append((roi, None, None, 0.0, box))
                continue
        c = crop_center(frame, c)
        window = cropper.window(frame, c)
        out.append((roi, c, window, (time.perf_counter() - t0) * 1000.0, box))
    return fid, out


def _by_frame(targets: list, spec) -> list[tuple]:
    """Consecutive targets of one frame as one job."""
    jobs: list[tuple] = []
    for fid, roi, c in targets:
        if not jobs or jobs[-1][0] != fid:
            jobs.append((fid, [], spec))
        jobs[-1][1].append((roi, c))
    return jobs


def predict_store(run: str | Path, store_path: str | Path, model_id: str, roi_from: str = "demonstrations",
                  detections: str | Path | None = None, rob=None, backend: str = "torch",
                  progress: bool = True, detector=None, stages: dict | None = None,
                  workers: int = 1, precision: str = "float32", p0_draws: int = 0) -> list[PoseResult]:
    """Predict every target ROI of the store and write the predictions under ``model_id``.

    ``precision``: of the fused network's per-point layers (``float32``: the same numbers on
    every machine; ``bfloat16`` / ``auto``: see :func:`annotator.model.infer.resolve_precision`,
    planes within ~0.2 mm / 0.3° of float32's).

    ``detector`` (a run or a Detector, with ``roi_from="detector"``): the ROIs come from it (see
    the module docstring); ``stages`` (a dict) gets the per-stage times in ms: ``detect`` per
    frame (detector only), ``crop`` and ``plane`` per ear.

    Frames are read one at a time; ``workers`` > 1 reads them (and takes each crop's pixel
    window) in that many processes while the network runs here, in target order with the one
    random generator, so the crops and samples are the same for any ``workers``; the network then
    runs on one thread, so the predictions agree up to float rounding. ``inference_ms`` is the
    window's time plus the crop's, sampling's and forward pass's (``crop`` includes the window's)."""
    from tqdm import tqdm

    from annotator.geometry import DEFAULT_ROB, RollUndefinedError, as_vec3, tool_pose
    from annotator.model._parallel import map_frames
    from annotator.model.crop import CropError
    from annotator.store import LabelStore, PredictionIn

    if not model_id:
        raise PredictError("--model-id must not be empty")
    if int(workers) < 1:
        raise PredictError(f"--workers must be at least 1, got {workers}")
    if int(p0_draws) < 0:
        raise PredictError(f"--p0-draws must be 0 (the run's) or more, got {p0_draws}")
    if not Path(store_path).exists():  # predict writes into an existing store, never a new one
        raise PredictError(f"{store_path}: no such store")
    rob = as_vec3(DEFAULT_ROB if rob is None else rob, "--rob")  # GeometryError, an AnnotatorError
    if np.linalg.norm(rob) <= 1e-6:
        raise PredictError(f"--rob must be a non-zero vector, got {rob.tolist()}")
    # the workers have the other cores
    pred = make_predictor(run, backend, threads=1 if int(workers) > 1 else 0, precision=precision, p0_draws=p0_draws)
    results: list[PoseResult] = []
    rows = []
    with LabelStore(str(store_path)) as store:
        stages = {} if stages is None else stages
        if roi_from == "detector":
            if detector is None:
                raise PredictError("--roi-from detector needs --detector RUN")
            targets = _detector_targets(store, detector, stages)
        else:
            targets = _targets(store, roi_from, detections)
        existing = {(r.frame_id, r.roi_id) for r in store.rois()}
        bar = tqdm(total=len(targets), desc="predict", unit="ear", disable=not progress)
        for fid, windows in map_frames(store, _frame_windows, _by_frame(targets, pred.spec), workers):
            for roi, c, window, window_ms, box in windows:
                bar.update(1)
                if c is None:
                    print(f"annotator: warning: frame {fid} {roi}: no valid pixel in the box; skipped")
                    continue
                if box and (fid, roi) not in existing:
                    store.add_roi(fid, roi, center=tuple(float(v) for v in c))
                t0 = time.perf_counter()
                try:
                    pts, off, resampled = pred.crop_window(window, c, what=f"frame {fid} roi {roi}")
                except CropError as exc:
                    print(f"annotator: warning: {exc}; skipped")
                    continue
                t1 = time.perf_counter()
                r = pred.net.predict(pts)
                p0, nz = r[:3] + off, r[3:]
                t2 = time.perf_counter()
                crop_ms, plane_ms = window_ms + (t1 - t0) * 1000.0, (t2 - t1) * 1000.0
                ms = crop_ms + plane_ms
                stages.setdefault("crop", []).append(crop_ms)
                stages.setdefault("plane", []).append(plane_ms)
                pos = quat = why = None
                try:
                    pos, quat = tool_pose(p0, nz, rob)
                except RollUndefinedError as exc:  # the geometry policy: the plane stands, no pose
                    why = str(exc)
                    print(f"annotator: warning: frame {fid} roi {roi}: no tool pose: {why}")
                results.append(PoseResult(fid, roi, p0, nz, pos, quat, ms, np.asarray(c, float), resampled, why,
                                          crop_ms, plane_ms))
                rows.append(PredictionIn(frame_id=fid, roi_id=roi, p0=p0, nz=nz, inference_ms=ms,
                                         crop_center=tuple(float(v) for v in c)))
        bar.close()
        if not rows:
            raise PredictError("no ROI could be predicted")
        store.add_predictions(model_id, rows)
    return results
