"""How good a detector is on a store (``annotator evaluate-detector``).

The labelled ears are chosen as for training (:func:`annotator.model.detect_train.select_frames`:
``rois`` labeled / references / all, frames named as ``negatives``). On every such frame the
detections, strongest first, are matched one to one to the nearest unmatched labelled ear
within ``SAME_EAR_M`` (3 cm): a match is a true positive; a detection within 3 cm of an ROI left
out of the selection (not decided, skipped, a detector's) counts neither way; any other is a
false positive. Recall = matched / labelled ears, precision = matched / (matched + false).

With a plane model (``plane_run``), the plane error **end to end**: for every matched ear, the
plane predicted from the crop around the detected centre and the one from the crop around the
labelled ROI's centre, both against the ear's label plane (its reference, or the latest ok
demonstration of the annotator given, else of the first annotator in name order). The two
crops of an ear draw their points with the same seed, so the difference is the centre's.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from annotator.model.detector import DEFAULT_THRESHOLD, SAME_EAR_M, DetectError, Detector
from annotator.store.status import Status

__all__ = ["evaluate_detector", "match"]


def match(dets, ears: np.ndarray, ignore: np.ndarray) -> tuple[list[tuple[int, int, float]], int]:
    """([(detection index, ear index, distance m)] matches, false positives) of ``dets``
    (strongest first) against ``ears`` (k, 3) and ``ignore`` (m, 3) centres."""
    used: set[int] = set()
    pairs, fp = [], 0
    for i, d in enumerate(dets):
        dist = np.linalg.norm(ears - d.center, axis=1) if len(ears) else np.zeros(0)
        order = [j for j in np.argsort(dist) if dist[j] < SAME_EAR_M and j not in used]
        if order:
            used.add(int(order[0]))
            pairs.append((i, int(order[0]), float(dist[order[0]])))
        elif not (len(ignore) and np.min(np.linalg.norm(ignore - d.center, axis=1)) < SAME_EAR_M):
            fp += 1
    return pairs, fp


def _label_planes(store, rois: str, planes: str, annotator: str | None, round: int | None) -> dict:
    if planes == "references":
        return {(r.frame_id, r.roi_id): np.concatenate([r.p0, r.nz]) for r in store.references()}
    out: dict = {}
    for d in sorted(store.demonstrations(annotator=annotator, round=round), key=lambda d: (d.annotator, d.round)):
        if d.status == Status.OK and d.has_plane:
            out.setdefault((d.frame_id, d.roi_id), np.concatenate([d.p0, d.nz]))
    return out


def evaluate_detector(run: str | Path, store_path: str | Path, *, rois: str = "labeled", annotator: str | None = None,
                      round: int | None = None, negatives: tuple[str, ...] = (), plane_run: str | Path | None = None,
                      planes: str | None = None, threshold: float = DEFAULT_THRESHOLD, threads: int = 1,
                      seed: int = 0) -> dict:
    """Recall, precision and centre error of detector ``run`` on ``store_path``, and with
    ``plane_run`` the plane error from detected against labelled centres (module docstring)."""
    from annotator.geometry import compare_planes, summarize_errors
    from annotator.model.detect_store import skip_notice
    from annotator.model.detect_train import select_frames
    from annotator.store import LabelStore

    planes = planes or ("references" if rois == "references" else "demonstrations")
    if planes not in ("references", "demonstrations"):
        raise DetectError(f"unknown --planes {planes!r} (references or demonstrations)")
    if not Path(store_path).exists():
        raise DetectError(f"{store_path}: no such store")
    det = Detector(run, threads=threads, threshold=threshold)
    pred = None
    if plane_run is not None:
        from annotator.model.predict import make_predictor

        pred = make_predictor(plane_run, threads=threads)
    with LabelStore(store_path, readonly=True) as store:
        targets, skipped = select_frames(store, rois, annotator, round, negatives)
        if skipped:
            print(skip_notice(skipped))
        if not targets:
            raise DetectError(f"{store_path}: no organized frame with labelled ears to evaluate on (--rois {rois})")
        label = _label_planes(store, rois, planes, annotator, round) if pred is not None else {}
        n_ears = n_dets = fp = 0
        dists, ms, rows_lab, rows_det, truth = [], [], [], [], []
        missed = []
        import time

        for t in targets:
            frame = store.load_frame(t.frame_id)
            t0 = time.perf_counter()
            dets = det.detect(frame, f"frame {t.frame_id}")
            ms.append((time.perf_counter() - t0) * 1000.0)
            pairs, f = match(dets, t.ears, t.ignore)
            n_ears += len(t.ears)
            n_dets += len(dets)
            fp += f
            dists += [d for _, _, d in pairs]
            hit = {j for _, j, _ in pairs}
            missed += [(t.frame_id, t.ear_ids[j]) for j in range(len(t.ears)) if j not in hit]
            for i, j, _ in pairs:
                key = (t.frame_id, t.ear_ids[j])
                if pred is None or key not in label:
                    continue
                k = len(truth)
                out = []
                for c in (t.ears[j], dets[i].center):
                    pred.rng = np.random.default_rng([seed, k])
                    p0, nz, _ = pred.predict(frame, c, what=f"frame {key[0]} roi {key[1]}")
                    out.append(np.concatenate([p0, nz]))
                rows_lab.append(out[0])
                rows_det.append(out[1])
                truth.append(label[key])
    tp = len(dists)
    res = {"detector": det.name, "threshold": det.threshold, "n_frames": len(targets), "n_ears": n_ears,
           "n_detections": n_dets, "true_positives": tp, "false_positives": fp,
           "recall": tp / n_ears if n_ears else float("nan"),
           "precision": tp / (tp + fp) if tp + fp else float("nan"),
           "center_error_mean_m": float(np.mean(dists)) if dists else float("nan"),
           "center_error_median_m": float(np.median(dists)) if dists else float("nan"),
           "detect_ms_median": float(np.median(ms)), "missed": [list(m) for m in missed], "skipped": skipped}
    if pred is not None:
        if not truth:
            raise DetectError(f"{store_path}: no matched ear has a label plane ({planes}) to compare with")
        lab = summarize_errors(*compare_planes(np.array(rows_lab), np.array(truth)))
        dd = summarize_errors(*compare_planes(np.array(rows_det), np.array(truth)))
        res["plane"] = {"planes": planes, "plane_run": str(plane_run), "labeled_rois": lab.as_dict(),
                        "detected_rois": dd.as_dict(),
                        "position_ratio": dd.position_mae_m / lab.position_mae_m if lab.position_mae_m else float("nan"),
                        "angle_ratio": dd.angle_mae_deg / lab.angle_mae_deg if lab.angle_mae_deg else float("nan")}
    return res
