"""Model suggestions (annotator.model.suggest) from a tiny model trained here, on real stores."""

from __future__ import annotations

import math

import numpy as np
import pytest

from annotator.cli import main
from annotator.errors import AnnotatorError
from annotator.geometry import angle_errors_deg
from annotator.model.suggest import (
    TTA,
    SuggestError,
    Suggestion,
    aggregate,
    augmented_predictions,
    frame_uncertainty,
    order_by_uncertainty,
    suggest,
    suggestions_from_predictions,
)
from annotator.model.netconfig import NetConfig
from annotator.model.train import TrainConfig, train
from annotator.store import LabelStore

from toy_frames import make_store

TINY = dict(mlp=(32, 64, 128), fc=(64, 32), dropout=0.0)

pytestmark = pytest.mark.numerics  # every test here reads the tiny training's outcome


@pytest.fixture(scope="module")
def trained(tmp_path_factory, numerics_seed):
    """(store path, run dir, {(frame, roi): true plane}): toy frames (4 animals x 2 views x 2
    ears), a tiny network trained on them until it predicts their planes. The toy ears are
    egg-shaped, so a mirrored crop keeps a label the shape shows; with elliptical ears the
    mirrored crops contradicted the plain ones and the outcome hung on the seed (20-50 deg mean
    angle on 4 of seeds 0-4; seed 0 passed on one CPU and failed on another)."""
    d = tmp_path_factory.mktemp("suggest")
    store = d / "S.h5"
    truth = make_store(store, n_groups=4, views=2, seed=numerics_seed)
    ts = d / "t.h5"
    assert main(["export", str(store), "--out", str(ts), "--points", "128", "--round", "1", "--split", "train"]) == 0
    cfg = TrainConfig(net=NetConfig.recipe(**TINY), epochs=120, threads=1, batch_size=16, lr=3e-3, weight_decay=0.0, warmup_epochs=0,
                      jitter_m=0.01, mirror=True, resample=True, seed=numerics_seed)
    train(ts, d / "tiny", cfg, progress=False)
    return store, d / "tiny", truth


def _default_start(store, fid, roi):
    """The labeling app's start (ROI centre, nz from the cloud's centroid out through it)."""
    with LabelStore(store, readonly=True) as s:
        f = s.load_frame(fid)
        c = next(r.center for r in s.rois(fid) if r.roi_id == roi)
    v = c - f.points[f.valid].mean(axis=0)
    return c, v / np.linalg.norm(v)


def test_suggests_every_roi_near_its_plane_and_better_than_the_default_start(trained, margin):
    store, run, truth = trained
    sug = suggest(run, store)
    assert set(sug) == set(truth)
    ang_s, ang_d, pos_s, pos_d = [], [], [], []
    for key, s in sug.items():
        assert isinstance(s, Suggestion) and s.model == "tiny"
        assert s.p0.shape == (3,) and s.nz.shape == (3,) and abs(np.linalg.norm(s.nz) - 1) < 1e-9
        assert s.spread_m >= 0 and s.spread_deg >= 0 and math.isfinite(s.uncertainty)
        t = truth[key]
        c, n = _default_start(store, *key)
        pos_s.append(np.linalg.norm(s.p0 - t.p0))
        pos_d.append(np.linalg.norm(c - t.p0))
        ang_s.append(angle_errors_deg(s.nz, t.nz)[0])
        ang_d.append(angle_errors_deg(n, t.nz)[0])
    # the network learned the planes: the suggestion starts much nearer than the app's default
    # worst value / limit over seeds 0-4 under the native, default, avx2 and baseline kernels
    # (tests/numerics_margins.py) in brackets
    margin("angle_deg", np.mean(ang_s), 20)  # [0.12]
    margin("angle_vs_default", np.mean(ang_s) / np.mean(ang_d), 0.5)  # [0.05]
    margin("position_m", np.mean(pos_s), 0.02)  # [0.21]
    margin("position_vs_default", np.mean(pos_s) / np.mean(pos_d), 0.5)  # [0.14]


def test_first_augmentation_is_the_predict_commands_crop_and_mirrors_are_mapped_back(trained, margin):
    from annotator.model.crop import crop_center
    from annotator.model.predict import make_predictor
    from annotator.model.suggest import _rng

    store, run, truth = trained
    tta = TTA(mirror=True, samples=3, jitter_m=0.01)
    aug = augmented_predictions(run, store, tta=tta)
    raw = augmented_predictions(run, store, tta=tta, unit=False)
    # what `annotator predict` runs (fused network, batch 1), with one sample per crop as each row has
    pred = make_predictor(run, p0_draws=1)
    assert pred.net.copies == 2  # the recipe's mean with the mirrored pass
    m = np.array([-1.0, 1.0, 1.0])
    mapped, unmapped = [], []
    with LabelStore(store, readonly=True) as s:
        for (fid, roi), planes in aug.items():
            assert planes.shape == (6, 6)
            frame = s.load_frame(fid)
            c = crop_center(frame, next(r for r in s.rois(fid) if r.roi_id == roi))
            pred.rng = _rng(tta, fid, roi)  # the same random sample as row 0
            _, off, _ = pred.crop(frame, c)
            pred.rng = _rng(tta, fid, roi)
            p0, nz, _ = pred.predict(frame, c)
            # rows 0 and 1 are the crop and its mirror, one pass each: their mean is what
            # `annotator predict` gives, the network's mirror mean
            np.testing.assert_allclose(planes[:2, :3].mean(0), p0, atol=2e-5)  # float32 sums in another order
            mean_nz = raw[(fid, roi)][:2, 3:].mean(0)
            np.testing.assert_allclose(mean_nz / np.linalg.norm(mean_nz), nz, atol=2e-5)
            np.testing.assert_allclose(np.linalg.norm(planes[:, 3:], axis=1), 1.0, atol=1e-9)
            # row 1 is row 0's crop mirrored, its prediction mapped back: it lands near row 0 (the
            # network was trained with mirroring); left in the mirrored crop frame it would not
            raw_p0, raw_nz = m * (planes[1, :3] - off) + off, m * planes[1, 3:]
            mapped.append((np.linalg.norm(planes[1, :3] - planes[0, :3]), angle_errors_deg(planes[1, 3:], planes[0, 3:])[0]))
            unmapped.append((np.linalg.norm(raw_p0 - planes[0, :3]), angle_errors_deg(raw_nz, planes[0, 3:])[0]))
    mapped, unmapped = np.mean(mapped, axis=0), np.mean(unmapped, axis=0)
    # a briefly trained network: loose limits (worst value / limit over seeds and kernels)
    margin("mirror_position_m", mapped[0], 0.02)  # [0.22]
    margin("mirror_angle_deg", mapped[1], 35)  # [0.10]
    margin("mirror_position_vs_unmapped", mapped[0] / unmapped[0], 0.5)  # [0.10]
    margin("mirror_angle_vs_unmapped", mapped[1] / unmapped[1], 0.5)  # [0.05]


def test_suggestions_do_not_depend_on_which_rois_are_asked_or_the_batch(trained):
    store, run, _ = trained
    full = suggest(run, store)  # the fused batch-1 network
    keys = sorted(full)[3:6]
    part = suggest(run, store, keys=keys, batch=8)  # the plain network, 8 crops per pass
    assert set(part) == set(keys)
    for k in keys:
        np.testing.assert_allclose(part[k].p0, full[k].p0, atol=1e-5)
        np.testing.assert_allclose(part[k].nz, full[k].nz, atol=1e-4)
        assert abs(part[k].spread_m - full[k].spread_m) < 1e-5
    assert all(np.array_equal(suggest(run, store, keys=keys)[k].p0, full[k].p0) for k in keys)
    again = suggest(run, store, keys=keys, batch=8)
    assert all(np.array_equal(again[k].p0, part[k].p0) for k in keys)
    # another seed draws other samples: other (but close) planes
    other = suggest(run, store, keys=keys, tta=TTA(seed=1))
    assert any(not np.allclose(other[k].p0, part[k].p0) for k in keys)


def test_the_suggestion_is_the_mean_and_spread_of_the_augmented_predictions(trained):
    store, run, _ = trained
    tta = TTA(mirror=True, samples=3, jitter_m=0.02)
    aug = augmented_predictions(run, store, tta=tta)
    sug = suggest(run, store, tta=tta)
    assert set(aug) == set(sug)
    for k, planes in aug.items():
        s = sug[k]
        np.testing.assert_allclose(s.p0, planes[:, :3].mean(axis=0), atol=1e-12)
        assert abs(s.spread_m - np.linalg.norm(planes[:, :3] - s.p0, axis=1).mean()) < 1e-12
        n = planes[:, 3:] * np.sign(planes[:, 3:] @ planes[0, 3:])[:, None]  # one hemisphere
        assert abs(s.spread_deg - angle_errors_deg(n, np.tile(s.nz, (6, 1))).mean()) < 1e-9
        assert s.spread_m > 0 and s.spread_deg > 0
        # jittered crops: rows 2 and 4 were cropped around other centres than row 0
        assert len({tuple(np.round(p, 9)) for p in planes[::2, :3]}) == 3
    one = suggest(run, store, tta=TTA(mirror=False, samples=1))
    assert all(s.spread_m == 0 and s.spread_deg == 0 for s in one.values())
    # the raw normals: the same directions, lengths as the network gave them (not all 1)
    raw = augmented_predictions(run, store, tta=tta, unit=False)
    lengths = np.concatenate([np.linalg.norm(r[:, 3:], axis=1) for r in raw.values()])
    assert np.abs(lengths - 1).max() > 1e-3
    for k, r in raw.items():
        np.testing.assert_allclose(r[:, :3], aug[k][:, :3], atol=1e-12)
        np.testing.assert_allclose(r[:, 3:] / np.linalg.norm(r[:, 3:], axis=1, keepdims=True), aug[k][:, 3:], atol=1e-12)


def test_aggregate_mean_plane_spreads_and_the_sign_of_nz():
    n = np.array([0.0, 0.0, 1.0])
    t = np.radians(10.0)
    tilted = np.array([np.sin(t), 0.0, np.cos(t)])
    tilted2 = np.array([-np.sin(t), 0.0, np.cos(t)])
    rows = np.array([[0.01, 0, 1, *n], [-0.01, 0, 1, *tilted], [0.0, 0.02, 1, *(-tilted2)]])  # one flipped
    p0, nz, sm, sd = aggregate(rows)
    np.testing.assert_allclose(p0, [0, 0.02 / 3, 1], atol=1e-12)
    np.testing.assert_allclose(nz, n, atol=1e-12)  # the flipped normal was turned, not cancelled
    want_m = np.mean([np.hypot(0.01, 0.02 / 3), np.hypot(0.01, 0.02 / 3), 0.04 / 3])
    assert abs(sm - want_m) < 1e-12
    assert abs(sd - 20.0 / 3) < 1e-9
    s = Suggestion(p0, nz, 0.009, 5.38, "m")
    assert abs(s.uncertainty - 2.0) < 1e-12


def test_order_by_uncertainty():
    def s(m, d):
        return Suggestion(np.zeros(3), np.array([0, 0, 1.0]), m, d, "m")

    sug = {("a", "r0"): s(0.001, 1.0), ("b", "r0"): s(0.001, 1.0), ("b", "r1"): s(0.02, 1.0),
           ("c", "r0"): s(0.002, 9.0), ("d", "r0"): s(math.nan, math.nan)}
    u = frame_uncertainty(sug)
    assert u["b"] == pytest.approx(0.02 / 0.009 + 1 / 5.38)  # the frame's most uncertain ROI
    assert math.isnan(u["d"])
    assert order_by_uncertainty(["e", "d", "a", "b", "c"], sug) == ["b", "c", "a", "e", "d"]


def test_rois_without_points_or_cloud_get_no_suggestion_and_say_so(trained, tmp_path, capsys):
    store, run, _ = trained
    copy = tmp_path / "S.h5"
    make_store(copy, n_groups=4, views=2)  # the same frames and ROIs (seeded)
    with LabelStore(copy) as s:
        fid = s.frame_ids()[0]
        s.add_roi(fid, "far", center=(3.0, 3.0, 9.0))
        s.add_cloudless_frame("planes_only")
        s.add_roi("planes_only", "ear0", center=(0.0, 0.0, 1.0))
        n_rois = len(s.rois())
    sug = suggest(run, copy)
    assert len(sug) == n_rois - 2 and (fid, "far") not in sug and ("planes_only", "ear0") not in sug
    err = capsys.readouterr().err
    assert f"frame {fid} roi far: only 0 valid points" in err and "no suggestion" in err
    with pytest.raises(SuggestError, match="no ROI 'nope' on frame"):
        suggest(run, copy, keys=[(fid, "nope")])


def test_suggestions_from_stored_predictions(trained, tmp_path):
    store, run, truth = trained
    copy = tmp_path / "P.h5"
    make_store(copy, n_groups=4, views=2)  # the same frames and ROIs (seeded)
    assert main(["predict", str(run), str(copy), "--model-id", "tiny-v1"]) == 0
    sug = suggestions_from_predictions(copy, "tiny-v1")
    with LabelStore(copy, readonly=True) as s:
        preds = {(p.frame_id, p.roi_id): p for p in s.predictions("tiny-v1")}
        assert set(sug) == set(preds) == set(truth)
        for k, p in preds.items():
            assert np.array_equal(sug[k].p0, p.p0) and np.array_equal(sug[k].nz, p.nz)
            assert sug[k].model == "tiny-v1" and math.isnan(sug[k].spread_m) and math.isnan(sug[k].uncertainty)
        # an open store works as well as a path
        assert set(suggestions_from_predictions(s, "tiny-v1")) == set(truth)
        with pytest.raises(SuggestError, match=r"P\.h5: no predictions of model 'other' \(models in the store: 'tiny-v1'"):
            suggestions_from_predictions(s, "other")


def test_bad_run_or_store_is_a_clear_error_naming_it(trained, tmp_path):
    store, run, _ = trained
    with pytest.raises(SuggestError, match=r"norun: no such run directory"):
        suggest(tmp_path / "norun", store)
    empty = tmp_path / "empty_run"
    empty.mkdir()
    with pytest.raises(SuggestError, match=r"empty_run: not a trained run: .*no checkpoint"):
        suggest(empty, store)
    broken = tmp_path / "broken_run"
    broken.mkdir()
    (broken / "best.pt").write_bytes(b"not a checkpoint")
    with pytest.raises(SuggestError, match=r"broken_run: not a trained run: .*broken_run.best\.pt: (refused|cannot read)"):
        suggest(broken, store)
    with pytest.raises(SuggestError, match=r"nostore\.h5: no such store"):
        suggest(run, tmp_path / "nostore.h5")
    with pytest.raises(SuggestError, match="samples must be a whole number >= 1"):
        TTA(samples=0)
    with pytest.raises(SuggestError, match="jitter must be a non-negative"):
        TTA(jitter_m=-0.01)
    with pytest.raises(SuggestError, match="batch must be at least 1"):
        suggest(run, store, batch=0)
    assert issubclass(SuggestError, AnnotatorError)


def test_a_mis_scaled_run_offers_no_suggestion_outside_the_crop_sphere(trained, tmp_path, capsys):
    """Issue 24 item 8. Before: a run whose scale was off put the suggestion 673 m from the ROI,
    and one P keypress saved it. Now a suggestion outside the run's crop sphere around its ROI's
    crop centre is never offered; a run with none left is refused."""
    import shutil

    import torch

    store, run, truth = trained
    bad = tmp_path / "misscaled"
    shutil.copytree(run, bad)
    for pt in bad.glob("*.pt"):
        ck = torch.load(pt, weights_only=True)
        ck["net"]["scale"] = float(ck["net"]["scale"]) * 1000.0
        torch.save(ck, pt)
    with pytest.raises(SuggestError, match=r"of 16 suggestions lie outside the 0\.15 m crop sphere.*mis-scaled"):
        suggest(bad, store)
    # predictions stored by such a model: the ones outside are left out, with a warning
    copy = tmp_path / "P.h5"
    make_store(copy, n_groups=4, views=2)
    with LabelStore(copy) as s:
        fid, roi = next(iter(truth))
        c = next(r.center for r in s.rois(fid) if r.roi_id == roi)
        from annotator.store import PredictionIn

        s.add_predictions("far", [PredictionIn(fid, roi, c + [0.0, 0.0, 0.5], (0, 0, 1))]
                          + [PredictionIn(f, r, truth[(f, r)].p0, truth[(f, r)].nz) for f, r in list(truth)[1:]])
    sug = suggestions_from_predictions(copy, "far")
    assert (fid, roi) not in sug and len(sug) == len(truth) - 1
    assert "1 of 16 suggestions lie outside the 0.15 m crop sphere" in capsys.readouterr().err


def test_a_run_whose_crop_asks_for_too_many_points_is_refused_at_load(trained, tmp_path):
    """Issue 24 item 8. Before: a crop of 2e8 points allocated 2.5 GB, then failed."""
    import json
    import shutil

    from annotator.model.crop import CropError, CropSpec
    from annotator.model.train import crop_spec_of

    store, run, _ = trained
    bad = tmp_path / "huge"
    shutil.copytree(run, bad)
    cfg = json.loads((bad / "config.json").read_text())
    cfg["crop"]["n_points"] = 200_000_000
    (bad / "config.json").write_text(json.dumps(cfg))
    with pytest.raises(AnnotatorError, match="points per crop must be a positive whole number up to 65536, got 200000000"):
        crop_spec_of(bad)
    with pytest.raises(CropError, match="up to 1"):
        CropSpec(radius_m=50.0)
