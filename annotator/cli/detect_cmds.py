"""Subcommands from frames to cuts: train-detector, detect, evaluate-detector, predict."""

from __future__ import annotations

import json as _json
from pathlib import Path
from typing import Annotated, Callable, Literal, Optional

import tyro

from annotator.geometry import DEFAULT_ROB
from annotator.model.detector import DEFAULT_THRESHOLD

__all__ = ["COMMANDS"]

Pos = tyro.conf.Positional
Many = Annotated[tuple[str, ...], tyro.conf.UseAppendAction]


def train_detector(
    store: Pos[Path],
    out: Path,
    rois: Literal["labeled", "references", "all"] = "labeled",
    annotator: Optional[str] = None,
    round: Optional[int] = None,
    negatives: Many = (),
    epochs: int = 150,
    batch_size: int = 8,
    lr: float = 3e-3,
    width: int = 16,
    no_augment: bool = False,
    center: Literal["median", "front"] = "median",
    no_refine: bool = False,
    refine_epochs: int = 20,
    heat_from: Optional[Path] = None,
    seed: int = 0,
    threads: int = 0,
    workers: int = 1,
    overwrite: bool = False,
) -> int:
    """Train the ear-centre detector (a heat-map network on the frame's pixel grid) on a store's ROIs.

    Writes OUT/detector.pt, config.json, log.csv and loss.png (docs/detector.md).

    Args:
        store: The label store whose organized frames and ROIs to learn from.
        out: Run directory.
        rois: Which ROIs are ears: those with a decided label (ok / unsure), those with a
            reference plane (synthetic stores), or all (except a detector's that nobody labelled).
        annotator: Only this annotator's labels (with --rois labeled).
        round: Only this round's labels (with --rois labeled).
        negatives: A frame without ROIs that has no ear (repeatable): learnt as background.
        epochs: Passes over the training frames.
        batch_size: Frames per step.
        lr: Peak learning rate (AdamW, cosine schedule).
        width: Channels of the first stage (the others: 2x and 4x).
        no_augment: Train on the frames as they are (no flips, scale, noise, colour changes).
        center: What the predicted depth offset is measured from: the median point about the
            centre's pixel (median) or the nearest surface there (front; measured worse, see
            docs/detector.md).
        no_refine: Without the 3D second stage (a small PointNet that moves each peak's centre
            onto the ear's and drops peaks it finds no ear at; trained after the heat-map).
        refine_epochs: Passes of the second stage's training over its candidates.
        heat_from: Keep this detector run's heat-map network as it is and train only the second
            stage (e.g. to add one to a run trained without it).
        seed: Seed of initialisation, order and augmentation.
        threads: torch threads of the training step (0: one).
        workers: Processes that make the augmented batches ahead of the step (0: in the step's
            process); one uses the second core of a 2-core machine.
        overwrite: Replace a detector already in OUT.
    """
    from annotator.model.detect_train import DetectTrainConfig
    from annotator.model.detect_train import train_detector as _train

    cfg = DetectTrainConfig(epochs=epochs, batch_size=batch_size, lr=lr, widths=(width, 2 * width, 4 * width),
                            augment=not no_augment, center=center, refine=not no_refine,
                            refine_epochs=refine_epochs, seed=seed, threads=threads, workers=workers)
    res = _train(store, out, cfg, rois=rois, annotator=annotator, round=round, negatives=tuple(negatives),
                 overwrite=overwrite, heat_from=heat_from)
    what = f"{res['epochs']} epochs" if heat_from is None else f"the second stage on {heat_from}'s heat-map network,"
    print(f"trained detector {res['name']!r}: {what} on {res['n_frames']} frames "
          f"({res['n_ears']} ears, {res['n_negative_frames']} frames without) in {res['seconds']:.0f} s "
          f"({res['cpu_seconds']:.0f} s CPU in the training process) -> {res['out']}")
    return 0


def detect(
    run: Pos[Path],
    store: Pos[Path],
    frames: Many = (),
    threshold: float = DEFAULT_THRESHOLD,
    write: bool = False,
    json: bool = False,
    threads: int = 1,
) -> int:
    """Find the ears of a store's organized frames; --write adds them as ROIs (provenance model:NAME).

    Unorganized frames (PLY crops, bags without a pixel grid) are skipped with a notice. A
    detection within 3 cm of an existing ROI is that ROI's ear: existing ROIs are never touched,
    so --write twice adds nothing the second time.

    Args:
        run: Detector run from `annotator train-detector`.
        store: The label store.
        frames: Only this frame (repeatable).
        threshold: Heat-map score (0-1) a peak needs to count as an ear.
        write: Add the detections as ROIs det1, det2, ... of their frames.
        json: Print a list of {"frame", "center" [x, y, z] m, "score"}.
        threads: torch threads.
    """
    from annotator.model.detect_store import detect_store, skip_notice, write_detections
    from annotator.model.detector import Detector
    from annotator.store import LabelStore

    det = Detector(run, threads=threads, threshold=threshold)
    if not Path(store).exists():
        from annotator.model.detector import DetectError

        raise DetectError(f"{store}: no such store")
    with LabelStore(store, readonly=not write) as s:
        rep = detect_store(det, s, frames or None)
        added = write_detections(s, rep) if write else []
    if rep.skipped:
        print(skip_notice(rep.skipped), flush=True)
    if json:
        print(_json.dumps(rep.rows(), indent=1))
        return 0
    n = sum(len(d) for d in rep.detections.values())
    print(f"{det.name}: {n} ears in {len(rep.detections)} frames (threshold {det.threshold:g})")
    if write:
        print(f"wrote {len(added)} new ROIs with provenance model:{det.name} to {store}"
              f" ({n - len(added)} detections were ears that already had an ROI)")
    return 0


def evaluate_detector(
    run: Pos[Path],
    store: Pos[Path],
    rois: Literal["labeled", "references", "all"] = "labeled",
    annotator: Optional[str] = None,
    round: Optional[int] = None,
    negatives: Many = (),
    plane_run: Optional[Path] = None,
    planes: Optional[Literal["references", "demonstrations"]] = None,
    threshold: float = DEFAULT_THRESHOLD,
    json: bool = False,
) -> int:
    """Recall and precision of detected ear centres within 3 cm, the centre error, and with
    --plane-run the plane error end to end (detected ROI -> crop -> plane) against the same
    model's planes from the labelled ROIs.

    Args:
        run: Detector run from `annotator train-detector`.
        store: A store with labelled ears (not the one the detector learnt from).
        rois: Which ROIs are the true ears (as for train-detector).
        annotator: Only this annotator's labels (with --rois labeled).
        round: Only this round's labels (with --rois labeled).
        negatives: A frame without ROIs that has no ear (repeatable): any detection there is false.
        plane_run: A plane model run (`annotator train`) for the end-to-end plane error.
        planes: The planes to measure against (default: references with --rois references, else
            the ok demonstrations).
        threshold: Heat-map score a peak needs.
        json: Print the figures as JSON.
    """
    from annotator.model.detect_eval import evaluate_detector as _eval

    r = _eval(run, store, rois=rois, annotator=annotator, round=round, negatives=tuple(negatives),
              plane_run=plane_run, planes=planes, threshold=threshold)
    if json:
        print(_json.dumps(r, indent=1))
        return 0
    print(f"{r['detector']} on {r['n_frames']} frames, {r['n_ears']} ears (threshold {r['threshold']:g}, within 3 cm):\n"
          f"  recall {r['recall']:.3f}, precision {r['precision']:.3f} ({r['true_positives']} found, "
          f"{r['false_positives']} false, {len(r['missed'])} missed); centre error mean "
          f"{r['center_error_mean_m'] * 1000:.1f} mm, median {r['center_error_median_m'] * 1000:.1f} mm; "
          f"detection {r['detect_ms_median']:.1f} ms per frame (median)")
    if "plane" in r:
        p = r["plane"]
        for key, what in (("labeled_rois", "labelled ROIs"), ("detected_rois", "detected ROIs")):
            e = p[key]
            print(f"  plane error from {what:<14} {e['position_mae_m']:.4f} ({e['position_std_m']:.4f}) m, "
                  f"{e['angle_mae_deg']:.2f} ({e['angle_std_deg']:.2f})° over {e['n']} ears vs {p['planes']}")
        print(f"  detected / labelled: position x{p['position_ratio']:.3f}, angle x{p['angle_ratio']:.3f}")
    return 0


def predict(
    run: Pos[Path],
    store: Pos[Path],
    model_id: str,
    roi_from: Literal["demonstrations", "references", "detections", "detector"] = "demonstrations",
    detections: Optional[Path] = None,
    detector: Optional[Path] = None,
    rob: tuple[float, float, float] = DEFAULT_ROB,
    backend: Literal["torch", "onnx"] = "torch",
    precision: Literal["auto", "float32", "bfloat16"] = "float32",
    p0_draws: int = 0,
    poses: Optional[Path] = None,
    json: bool = False,
    workers: int = 1,
) -> int:
    """Predict the cutting plane of every ROI and write the predictions into the store.

    Each prediction carries its per-ear time (crop + sample + forward). The 6-DoF tool pose
    (P0 + quaternion w x y z from nz and --rob) goes to --poses (JSON) and to --json output.
    With --detector, frames without ROIs go end to end: detect, crop, plane (the detections
    are added as ROIs, provenance model:NAME); the time of each stage is printed.

    Args:
        run: Run directory from `annotator train`.
        store: The label store to write predictions into.
        model_id: Name of this model's predictions in the store.
        roi_from: Which ROIs: those with demonstrations, with references, YOLO detections, or
            the ears --detector finds on the frames without ROIs (implied by --detector).
        detections: YOLO boxes: a directory of FRAME_ID.txt or one file of "FRAME_ID class cx cy w h".
        detector: A detector run (`annotator train-detector`): detect, crop and plane end to end.
        rob: Robot-cell vector fixing the tool roll (camera frame).
        backend: torch (fused, preallocated) or onnx (ONNX Runtime).
        precision: The torch backend's per-point layers: float32 (the same numbers on every
            machine), bfloat16 (planes within ~0.2 mm / 0.3 deg of float32's; ~15 % faster per
            ear where the CPU has bfloat16 in hardware, slower where not) or auto (bfloat16
            where the CPU has it, else float32).
        p0_draws: Samples of each crop P0 is averaged over; 0: the run's own (train --p0-draws).
        poses: Also write the planes and tool poses to this JSON file.
        json: Print the results as JSON.
        workers: Processes that read frames while the network runs (on one thread then); the same crops for any number.
    """
    import numpy as np

    from annotator.model.predict import predict_store

    if detector is not None and roi_from == "demonstrations":
        roi_from = "detector"
    stages: dict = {}
    res = predict_store(run, store, model_id, roi_from, detections, rob, backend, detector=detector, stages=stages,
                        workers=workers, precision=precision, p0_draws=p0_draws)
    rows = [r.as_dict() for r in res]
    if poses:
        Path(poses).parent.mkdir(parents=True, exist_ok=True)
        Path(poses).write_text(_json.dumps(rows, indent=1))
    if json:
        print(_json.dumps(rows, indent=1))
        return 0
    ms = np.array([r.inference_ms for r in res])
    print(f"wrote {len(res)} predictions as {model_id!r} to {store}; per ear median "
          f"{np.median(ms):.1f} ms, p90 {np.percentile(ms, 90):.1f} ms")
    if "detect" in stages:
        print(_stage_table(stages, len(res)))
    return 0


def _stage_table(stages: dict, n_ears: int) -> str:
    """The per-stage times (ms, median and p90) like the paper's timing table."""
    import numpy as np

    lines = [f"{'stage':<8} {'per':<6} {'n':>5} {'median ms':>10} {'p90 ms':>8}"]
    for key, per in (("detect", "frame"), ("crop", "ear"), ("plane", "ear")):
        v = np.asarray(stages.get(key, []), float)
        if len(v):
            lines.append(f"{key:<8} {per:<6} {len(v):>5} {np.median(v):>10.1f} {np.percentile(v, 90):>8.1f}")
    n_frames = len(stages["detect"])
    per_frame = (np.sum(stages["detect"]) + np.sum(stages.get("crop", [])) + np.sum(stages.get("plane", []))) / max(n_frames, 1)
    lines.append(f"end to end: {per_frame:.1f} ms per frame on average ({n_ears} ears in {n_frames} frames)")
    return "\n".join(lines)


COMMANDS: dict[str, Callable] = {
    "train-detector": train_detector,
    "detect": detect,
    "evaluate-detector": evaluate_detector,
    "predict": predict,
}
