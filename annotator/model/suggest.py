"""Model suggestions for the labeling app: a starting plane and an uncertainty per ROI.

:func:`suggest` loads a trained run once and predicts every ROI of a store (or the ROIs asked
for) the way ``annotator predict`` does (:func:`annotator.model.crop.crop_center`, the run's
crop spec, :class:`annotator.model.infer.EarPredictor`'s sphere crop of the full frame), but
several times per ROI, with **test-time augmentation** (:class:`TTA`): ``samples`` crops, the
first at the ROI's crop centre and the others at a centre moved uniformly within a ball of
``jitter_m`` (a detector's error, as in training), each a fresh random sample of the crop's
points; with ``mirror`` each crop is also predicted mirrored in the crop frame's x axis
(:func:`annotator.model.data.mirror`) and its prediction mirrored back. ``batch`` = 1 (the
default) runs each crop through ``annotator predict``'s fused batch-1 network
(:class:`annotator.model.infer.FusedPlaneNet`), by default on one torch thread: on the shared
2-core CPU it measured 2-9x faster per crop than the plain network on batches of 8 or 64 crops,
and two threads, 1.4x faster when the machine was quiet, were up to 50x slower when other jobs
ran (docs/benchmarks.md, "Model in the loop"); ``batch`` > 1 runs the plain network on batches
of that many crops.

The suggestion is the mean plane: P0 the mean of the predicted P0s; nz the normalised mean of
the predicted normals, each first turned into the hemisphere of the first (unaugmented)
prediction (a plane's normal and its negative describe the same cut: one flipped prediction
must not cancel another). The uncertainty is the spread of the predictions about that mean:
``spread_m`` the mean distance of the P0s to the mean P0 (m), ``spread_deg`` the mean angle of
the normals to the mean normal (degrees). :attr:`Suggestion.uncertainty` folds the two into one
number in units of the human inter-rater error (0.009 m, 5.38 degrees; the paper's), the
ordering key of :func:`order_by_uncertainty`. docs/benchmarks.md ("Model in the loop") measures
how well each mix of augmentations ranks the real errors. On a synthetic set against its
noise-free references the default mix (mirror, 4 crops, 20 mm jitter: 8 predictions) ranked
them best of the mixes tried (Spearman 0.33); on the real ears, where the model's error is
below the human inter-rater error and so mostly the expert's own, no mix ranked them (Spearman
-0.12 to 0.13 over the mixes and two training recipes). The mean of the augmentations is itself more accurate than one prediction (the mirrored
ones most: 11 % less angle error on the real ears).

The random draws of an ROI are seeded by (``tta.seed``, frame id, ROI id): a suggestion does not
depend on which other ROIs were asked for, or in what order.

:func:`suggestions_from_predictions` turns predictions already in the store (``annotator
predict --model-id ID``) into suggestions, without uncertainty (NaN spreads).

Positions are metres in the frame's camera frame; nz is a unit vector. No UI here.
"""

from __future__ import annotations

import math
import sys
import zlib
from dataclasses import dataclass
from pathlib import Path
from typing import Iterable

import numpy as np

from annotator.errors import AnnotatorError

__all__ = [
    "DEFAULT_TTA",
    "HUMAN_ANGLE_DEG",
    "HUMAN_POSITION_M",
    "Key",
    "SuggestError",
    "Suggestion",
    "TTA",
    "aggregate",
    "augmented_predictions",
    "frame_uncertainty",
    "order_by_uncertainty",
    "suggest",
    "suggestions_from_predictions",
]

#: The paper's human inter-rater error (the same ears annotated twice): the units of
#: :attr:`Suggestion.uncertainty`.
HUMAN_POSITION_M = 0.009
HUMAN_ANGLE_DEG = 5.38

Key = tuple[str, str]  # (frame_id, roi_id)


class SuggestError(AnnotatorError):
    """Suggestions cannot be made (a bad run directory, an unknown ROI, no predictions, ...)."""


@dataclass(frozen=True, eq=False)
class Suggestion:
    """A model's starting plane for one ROI: ``p0`` (3,) m camera frame, ``nz`` (3,) unit;
    ``spread_m`` / ``spread_deg`` the spread of the augmented predictions (m / degrees; NaN
    where unknown); ``model`` the run's name or the model id."""

    p0: np.ndarray
    nz: np.ndarray
    spread_m: float
    spread_deg: float
    model: str

    @property
    def uncertainty(self) -> float:
        """``spread_m / 0.009 + spread_deg / 5.38``: the spread in human inter-rater errors
        (NaN where the spreads are unknown)."""
        return self.spread_m / HUMAN_POSITION_M + self.spread_deg / HUMAN_ANGLE_DEG


@dataclass(frozen=True)
class TTA:
    """Test-time augmentation: ``samples`` crops per ROI (the first at the crop centre, the
    others with the centre jittered uniformly within ``jitter_m`` m), each a fresh random
    sample; ``mirror``: each crop also predicted mirrored (2 x samples predictions)."""

    mirror: bool = True
    samples: int = 4
    jitter_m: float = 0.02
    seed: int = 0

    def __post_init__(self) -> None:
        if not (isinstance(self.samples, (int, np.integer)) and self.samples >= 1):
            raise SuggestError(f"test-time augmentation: samples must be a whole number >= 1, got {self.samples!r}")
        if not (math.isfinite(float(self.jitter_m)) and self.jitter_m >= 0):
            raise SuggestError(f"test-time augmentation: jitter must be a non-negative number of metres, "
                               f"got {self.jitter_m!r}")

    @property
    def n(self) -> int:
        """Predictions per ROI."""
        return self.samples * (2 if self.mirror else 1)


DEFAULT_TTA = TTA()


def _open_store(store):
    """(LabelStore, whether we opened it): a LabelStore is used as is, a path opened read-only."""
    from annotator.store import LabelStore

    if isinstance(store, LabelStore):
        return store, False
    path = Path(store)
    if not path.exists():
        raise SuggestError(f"{path}: no such store")
    return LabelStore(path, readonly=True), True


def _load_run(run_dir: str | Path):
    """(PlaneNet in eval mode, CropSpec) of a trained run; SuggestError naming the run."""
    from annotator.model.train import checkpoint_crop_spec, load_model

    run = Path(run_dir)
    if not run.exists():
        raise SuggestError(f"{run}: no such run directory (train one with `annotator train`)")
    try:
        model, ck = load_model(run)
        spec = checkpoint_crop_spec(ck, run)
    except AnnotatorError as exc:
        raise SuggestError(f"{run}: not a trained run: {exc}") from exc
    return model, spec


def _rng(tta: TTA, fid: str, roi: str) -> np.random.Generator:
    return np.random.default_rng([int(tta.seed), zlib.crc32(fid.encode()), zlib.crc32(roi.encode())])


def _ball(rng: np.random.Generator, radius: float) -> np.ndarray:
    """A point (3,) uniform in a ball of ``radius`` m (as training's crop-centre jitter)."""
    v = rng.normal(size=3)
    return v * (radius * rng.random() ** (1 / 3) / max(float(np.linalg.norm(v)), 1e-12))


def _targets(store, keys: Iterable[Key] | None, extra: Iterable = ()) -> list[tuple[str, list]]:
    """[(frame_id, [Roi, ...])] in store order: every ROI of the frames with a cloud, or ``keys``
    (SuggestError naming an unknown one); ``extra``: ROIs not in the store (a detector's
    proposals) treated as if they were."""
    by_frame: dict[str, list] = {}
    for r in [*store.rois(), *extra]:
        by_frame.setdefault(r.frame_id, []).append(r)
    if keys is None:
        want = None
    else:
        want = {(str(f), str(r)) for f, r in keys}
        have = {(r.frame_id, r.roi_id) for rs in by_frame.values() for r in rs}
        unknown = sorted(want - have)
        if unknown:
            more = f" (and {len(unknown) - 1} more)" if len(unknown) > 1 else ""
            raise SuggestError(f"{store.path}: no ROI {unknown[0][1]!r} on frame {unknown[0][0]!r}{more}")
    out = []
    for fid in store.frame_ids():
        rois = [r for r in by_frame.get(fid, []) if want is None or (fid, r.roi_id) in want]
        if rois and store.frame_info(fid).has_cloud:
            out.append((fid, rois))
    return out


def augmented_predictions(run_dir: str | Path, store, keys: Iterable[Key] | None = None, *,
                          tta: TTA = DEFAULT_TTA, batch: int = 1, threads: int = 1,
                          unit: bool = True, centres: dict[Key, np.ndarray] | None = None,
                          extra: Iterable = ()) -> dict[Key, np.ndarray]:
    """Every augmented prediction: ``(frame_id, roi_id) -> (tta.n, 6)`` float64 ``[P0 m camera
    frame, unit nz]``, row 0 the unaugmented crop; mirrored rows (already mirrored back) follow
    their crop's row. ROIs whose crop holds too few points are left out (a warning names them);
    frames without a cloud are skipped. ``threads``: torch's thread count (0: min(2, cores)).
    ``unit=False``: the network's raw normals, not normalised (an MSE regressor's normal comes out
    shorter where the plausible normals of a crop disagree). ``centres``, when given, receives
    each ROI's crop centre (3,) m. ``extra``: ROIs (``frame_id``, ``roi_id``, ``center``) not in
    the store, e.g. a detector's proposals, predicted as well."""
    import torch

    from annotator.model.crop import CropError, crop_center, frame_center
    from annotator.model.data import mirror as mirror_crop
    from annotator.model.infer import EarPredictor

    if int(batch) < 1:
        raise SuggestError(f"batch must be at least 1, got {batch}")
    from annotator.model.infer import FusedPlaneNet
    from annotator.model.train import set_threads

    model, spec = _load_run(run_dir)
    if tta.mirror:
        # the rows mirror explicitly: one pass each, so that the spread sees how far the crop's
        # and its mirror's predictions disagree (their mean is the network's mirror mean)
        model.set_inference(mirror_mean=False)
    fused = FusedPlaneNet(model, spec.n_points, threads) if int(batch) == 1 else None
    set_threads(threads)
    st, opened = _open_store(store)
    cropper = EarPredictor(None, spec)  # the crop of `annotator predict` (no network used)
    n, k_per = spec.n_points, tta.n
    per_batch = max(1, int(batch) // k_per) * k_per  # whole ROIs per forward pass
    buf = np.empty((per_batch, n, 3), dtype=np.float32)
    offsets = np.empty((per_batch, 3), dtype=np.float64)
    flips = np.zeros(per_batch, dtype=bool)
    pending: list[Key] = []
    out: dict[Key, np.ndarray] = {}
    scale = model.config.scale

    def flush(used: int) -> None:
        if not used:
            return
        if fused is not None:
            r = np.stack([fused.forward_raw(buf[i]) for i in range(used)]).astype(np.float64)
        else:
            with torch.inference_mode():
                r = model(torch.from_numpy(buf[:used])).numpy().astype(np.float64)
            r[:, :3] *= scale
        if unit:
            r[:, 3:] /= np.maximum(np.linalg.norm(r[:, 3:], axis=1, keepdims=True), 1e-12)
        f = flips[:used]
        if f.any():
            _, r[f, :3], r[f, 3:] = mirror_crop(np.zeros((1, 3)), r[f, :3], r[f, 3:])
        r[:, :3] += offsets[:used]
        for i, key in enumerate(pending):
            out[key] = r[i * k_per:(i + 1) * k_per]
        pending.clear()

    try:
        used = 0
        for fid, rois in _targets(st, keys, extra):
            frame = st.load_frame(fid)
            fallback = None
            for roi in rois:
                if used + k_per > per_batch:
                    flush(used)
                    used = 0
                what = f"frame {fid} roi {roi.roi_id}"
                if fallback is None and not np.all(np.isfinite(np.asarray(roi.center, float))):
                    fallback = frame_center(frame)
                c = crop_center(frame, roi, fallback)
                if centres is not None:
                    centres[(fid, roi.roi_id)] = c
                cropper.rng = _rng(tta, fid, roi.roi_id)
                try:
                    first = cropper.crop(frame, c, what)
                except CropError as exc:
                    print(f"annotator: warning: {exc}; no suggestion", file=sys.stderr)
                    continue
                j = used
                for s in range(tta.samples):
                    if s == 0:
                        pts, off, _ = first
                    else:
                        cs = c + (_ball(cropper.rng, tta.jitter_m) if tta.jitter_m > 0 else 0.0)
                        try:
                            pts, off, _ = cropper.crop(frame, cs, what)
                        except CropError:  # the jitter left the object: crop at the centre again
                            pts, off, _ = cropper.crop(frame, c, what)
                    buf[j], offsets[j], flips[j] = pts, off, False
                    j += 1
                    if tta.mirror:
                        buf[j] = buf[j - 1]
                        buf[j, :, 0] *= -1.0
                        offsets[j], flips[j] = off, True
                        j += 1
                pending.append((fid, roi.roi_id))
                used = j
        flush(used)
    finally:
        if opened:
            st.close()
    return out


def aggregate(planes: np.ndarray) -> tuple[np.ndarray, np.ndarray, float, float]:
    """(P0 (3,), unit nz (3,), spread_m, spread_deg) of (k, 6) ``[P0, nz]`` predictions: the mean
    plane (normals turned into the hemisphere of row 0 first) and the mean distance / angle of
    the predictions to it (see the module docstring)."""
    from annotator.geometry import angle_errors_deg

    a = np.asarray(planes, dtype=np.float64).reshape(-1, 6)
    if len(a) == 1:  # one prediction: no spread (not the rounding of a renormalisation)
        n1 = a[0, 3:] / max(float(np.linalg.norm(a[0, 3:])), 1e-12)
        return a[0, :3].copy(), n1, 0.0, 0.0
    p = a[:, :3]
    nz = a[:, 3:] / np.maximum(np.linalg.norm(a[:, 3:], axis=1, keepdims=True), 1e-12)
    nz = np.where((nz @ nz[0] < 0)[:, None], -nz, nz)
    p0 = p.mean(axis=0)
    m = nz.sum(axis=0)
    m /= max(float(np.linalg.norm(m)), 1e-12)
    spread_m = float(np.linalg.norm(p - p0, axis=1).mean())
    spread_deg = float(angle_errors_deg(nz, np.tile(m, (len(nz), 1))).mean())
    return p0, m, spread_m, spread_deg


def _run_name(run_dir: str | Path) -> str:
    run = Path(run_dir).resolve()
    return run.parent.name if run.suffix == ".pt" else run.name


def suggest(run_dir: str | Path, store, keys: Iterable[Key] | None = None, *, tta: TTA = DEFAULT_TTA,
            batch: int = 1, threads: int = 1, model: str | None = None, extra: Iterable = ()) -> dict[Key, Suggestion]:
    """Suggestions ``(frame_id, roi_id) -> Suggestion`` from a trained run (a run directory or
    its ``.pt``) for every ROI of ``store`` (a LabelStore, or the path of one, opened read-only)
    or only ``keys``; see the module docstring. ``model`` names the suggestions (default: the
    run directory's name). ROIs whose crop holds too few points get none (a warning names them).
    ``extra``: ROIs not in the store (a detector's proposals) suggested as well."""
    name = model or _run_name(run_dir)
    centres: dict[Key, np.ndarray] = {}
    planes = augmented_predictions(run_dir, store, keys, tta=tta, batch=batch, threads=threads, centres=centres,
                                    extra=extra)
    out = {}
    for key, rows in planes.items():
        p0, nz, sm, sd = aggregate(rows)
        out[key] = Suggestion(p0, nz, sm, sd, name)
    from annotator.model.train import crop_spec_of

    return _inside_crop(out, centres, crop_spec_of(run_dir).radius_m, str(run_dir))


def _inside_crop(sugs: dict[Key, Suggestion], centres: dict[Key, np.ndarray], radius_m: float,
                 source: str) -> dict[Key, Suggestion]:
    """The suggestions whose P0 lies within ``radius_m`` of their ROI's crop centre (the labeling
    app refuses a label outside it: one P keypress must never offer one). The others are left
    out with a warning; SuggestError when none is left (a mis-scaled or mismatched model)."""
    keep = {k: s for k, s in sugs.items()
            if k not in centres or float(np.linalg.norm(s.p0 - centres[k])) <= radius_m + 1e-9}
    dropped = sorted(set(sugs) - set(keep))
    if dropped:
        worst = max(float(np.linalg.norm(sugs[k].p0 - centres[k])) for k in dropped)
        msg = (f"{source}: {len(dropped)} of {len(sugs)} suggestions lie outside the {radius_m:g} m crop sphere of "
               f"their ROI (up to {worst:.3g} m from its centre; first: frame {dropped[0][0]} roi {dropped[0][1]})")
        if not keep:
            raise SuggestError(f"{msg}: none is usable; is the model mis-scaled or trained on other data?")
        print(f"annotator: warning: {msg}; they get no suggestion", file=sys.stderr)
    return keep


def suggestions_from_predictions(store, model_id: str, radius_m: float | None = None) -> dict[Key, Suggestion]:
    """Suggestions from the predictions ``annotator predict --model-id ID`` wrote into the store
    (no uncertainty: NaN spreads), those outside the ``radius_m`` crop sphere of their ROI left
    out (default: the default crop radius). SuggestError naming the store and its models where
    it holds none of ``model_id``."""
    from annotator.model.crop import DEFAULT_RADIUS_M

    radius_m = DEFAULT_RADIUS_M if radius_m is None else float(radius_m)
    st, opened = _open_store(store)
    try:
        preds = st.predictions(model_id)
        if not preds:
            have = st.model_ids()
            listed = ", ".join(map(repr, have)) if have else "none"
            raise SuggestError(f"{st.path}: no predictions of model {model_id!r} (models in the store: {listed}; "
                               "write some with `annotator predict RUN STORE --model-id ID`)")
        sugs = {(p.frame_id, p.roi_id): Suggestion(np.asarray(p.p0, float).copy(), np.asarray(p.nz, float).copy(),
                                                   math.nan, math.nan, model_id) for p in preds}
        rois = {(r.frame_id, r.roi_id): np.asarray(r.center, float) for r in st.rois()}
        centres = {k: rois[k] for k in sugs if k in rois and np.all(np.isfinite(rois[k]))}
        return _inside_crop(sugs, centres, radius_m, f"model {model_id!r}")
    finally:
        if opened:
            st.close()


def frame_uncertainty(suggestions: dict[Key, Suggestion]) -> dict[str, float]:
    """frame_id -> the largest :attr:`Suggestion.uncertainty` of its ROIs (NaN where unknown)."""
    out: dict[str, float] = {}
    for (fid, _), s in suggestions.items():
        u = s.uncertainty
        prev = out.get(fid)
        out[fid] = u if prev is None or (not math.isnan(u) and (math.isnan(prev) or u > prev)) else prev
    return out


def order_by_uncertainty(frame_ids: list[str], suggestions: dict[Key, Suggestion]) -> list[str]:
    """``frame_ids`` most uncertain first (:func:`frame_uncertainty`); frames without a known
    uncertainty keep their given order after the others (a stable sort)."""
    u = frame_uncertainty(suggestions)
    known = [f for f in frame_ids if not math.isnan(u.get(f, math.nan))]
    rest = [f for f in frame_ids if math.isnan(u.get(f, math.nan))]
    return sorted(known, key=lambda f: -u[f]) + rest
