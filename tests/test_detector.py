"""The ear-centre detector (issue 25): a tiny one trained here on toy frames finds the ears of
held-out frames; detect --json / --write (idempotent, never touching existing ROIs, provenance
model:NAME), unorganized frames skipped with a notice, predict --detector end to end with its
stage times, evaluate-detector, and the clear errors. The committed detector's own checks
(real Kinect frames, the sample store) are in test_detector_committed.py."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np
import pytest

from annotator.cli import main
from annotator.clouds.camera import CameraIntrinsics
from annotator.clouds.frame import Frame
from annotator.model.detect_eval import evaluate_detector
from annotator.model.detect_train import DetectTrainConfig, select_frames, train_detector
from annotator.store import LabelStore

from toy_frames import toy_frame

#: A Kinect V2 scaled to a quarter (128x106): frames small enough to train on in seconds.
SMALL = CameraIntrinsics(fx=91.4, fy=91.4, cx=64.0, cy=53.0, width=128, height=106)
TINY = dict(widths=(8, 16, 32), sub=2, crop=None, batch_size=4, epochs=100, lr=3e-3, warmup_epochs=1, threads=1, workers=0)


def toy_store(path: Path, n: int, seed: int) -> None:
    """``n`` toy frames (an animal each: one or two ear patches in front of a wall), ROIs at
    the ears with reference planes."""
    rng = np.random.default_rng(seed)
    with LabelStore(path) as s:
        for i in range(n):
            f, ears = toy_frame(rng, n_ears=int(rng.integers(1, 3)), intrinsics=SMALL)
            fid = s.add_frame(f, frame_id=f"s{seed}_{i}", group=f"animal{seed}_{i}")
            for k, (c, plane) in enumerate(ears):
                s.add_roi(fid, f"ear{k}", center=c)
                s.add_reference(fid, f"ear{k}", plane)


@pytest.fixture(scope="module")
def trained(tmp_path_factory):
    """(dir, train store, held-out store, detector run): a tiny detector trained on 8 toy frames."""
    d = tmp_path_factory.mktemp("detector")
    toy_store(d / "train.h5", 8, seed=1)
    toy_store(d / "held.h5", 8, seed=2)
    run = d / "det"
    train_detector(d / "train.h5", run, DetectTrainConfig(**TINY, seed=0), rois="references", progress=False)
    return d, d / "train.h5", d / "held.h5", run


def run_cli(args: list, capsys) -> tuple[int, str, str]:
    code = main([str(a) for a in args])
    out, err = capsys.readouterr()
    return code, out, err


@pytest.mark.numerics
def test_a_tiny_detector_finds_the_ears_of_held_out_frames(trained):
    _, _, held, run = trained
    r = evaluate_detector(run, held, rois="references")
    # measured over seeds 0-4 under ATEN_CPU_CAPABILITY=default and avx2: recall and precision
    # 1.0 every time, centre error <= 6 mm; the margins below leave room for other CPUs
    assert r["recall"] >= 0.8 and r["precision"] >= 0.8, r
    assert r["center_error_mean_m"] < 0.015, r


def test_select_frames_learns_from_decided_labels_and_marked_negatives(tmp_path: Path):
    path = tmp_path / "s.h5"
    toy_store(path, 3, seed=5)
    with LabelStore(path) as s:
        ids = s.frame_ids()
        f, _ = toy_frame(np.random.default_rng(9), n_ears=0, intrinsics=SMALL)
        s.add_frame(f, frame_id="empty")
        s.add_frame(f, frame_id="unknown")
        s.add_demonstration(ids[0], "ear0", (0, 0, 1.0), (0, 0, -1), annotator="alice", round=1)
        s.add_demonstration(ids[1], "ear0", None, None, annotator="alice", round=1, status="skip")
        s.add_roi(ids[2], "det1", center=(0.3, 0.0, 1.0), provenance="model:x")
        lab, _ = select_frames(s, "labeled", negatives=("empty",))
        assert [(t.frame_id, t.ear_ids, len(t.ignore)) for t in lab] == [
            (ids[0], ("ear0",), len(s.rois(ids[0])) - 1), ("empty", (), 0)]
        every, _ = select_frames(s, "all")
        assert {t.frame_id for t in every} == set(ids) and "det1" not in every[2].ear_ids
        assert len(every[2].ignore) == 1  # the detector's own ROI, nobody labelled it: left out
        with pytest.raises(Exception, match="no frame 'nope'"):
            select_frames(s, "labeled", negatives=("nope",))


def test_train_detector_on_a_store_without_labels_says_what_to_do(trained, tmp_path: Path, capsys):
    _, train, _, _ = trained
    code, _, err = run_cli(["train-detector", train, "--out", tmp_path / "r", "--epochs", 1], capsys)
    assert code == 2 and "no organized frame with an ROI to learn from (--rois labeled)" in err and "--rois references" in err
    code, _, err = run_cli(["train-detector", train, "--out", trained[3], "--rois", "references"], capsys)
    assert code == 2 and "already holds a detector" in err


def test_detect_json_lists_the_ears_and_write_is_idempotent(trained, tmp_path: Path, capsys):
    _, _, held, run = trained
    path = tmp_path / "h.h5"
    shutil.copy(held, path)
    shutil.copytree(held.with_suffix(".frames"), path.with_suffix(".frames"))
    shutil.copy(held.parent / (held.name + ".journal"), tmp_path / "h.h5.journal")
    with LabelStore(path) as s:
        fid = s.frame_ids()[0]
        kept = {(r.frame_id, r.roi_id): r.center.copy() for r in s.rois() if r.frame_id != fid}
        truth = {r.roi_id: r.center.copy() for r in s.rois(fid)}
        for r in s.rois(fid):
            s.delete_roi(fid, r.roi_id)
    code, out, _ = run_cli(["detect", run, path, "--json", "--frames", fid], capsys)
    rows = json.loads(out)
    assert code == 0 and {r["frame"] for r in rows} == {fid} and len(rows) == len(truth)
    assert all(set(r) == {"frame", "center", "score"} and 0.5 <= r["score"] <= 1 for r in rows)
    code, out, _ = run_cli(["detect", run, path, "--write"], capsys)
    assert code == 0 and f"wrote {len(truth)} new ROIs with provenance model:det" in out
    with LabelStore(path, readonly=True) as s:
        new = s.rois(fid)
        assert sorted(r.roi_id for r in new) == [f"det{k + 1}" for k in range(len(truth))]
        assert all(r.provenance == "model:det" for r in new)
        for r in new:  # each is one of the frame's ears, within 3 cm
            assert min(np.linalg.norm(r.center - c) for c in truth.values()) < 0.03
        others = {(r.frame_id, r.roi_id): r for r in s.rois() if r.frame_id != fid}
        assert set(others) == set(kept) and all(np.array_equal(others[k].center, kept[k]) for k in kept)
        assert all(r.provenance == "" for r in others.values())
        before = [(r.frame_id, r.roi_id, r.center.tolist()) for r in s.rois()]
    code, out, _ = run_cli(["detect", run, path, "--write"], capsys)
    assert code == 0 and "wrote 0 new ROIs" in out
    with LabelStore(path, readonly=True) as s:
        assert [(r.frame_id, r.roi_id, r.center.tolist()) for r in s.rois()] == before
    with LabelStore(path) as s:  # and the provenance survives a checkpoint and a reopen
        s.checkpoint()
    with LabelStore(path, readonly=True) as s:
        assert {r.provenance for r in s.rois(fid)} == {"model:det"}


def test_unorganized_frames_are_skipped_with_a_notice(trained, tmp_path: Path, capsys):
    _, _, _, run = trained
    path = tmp_path / "m.h5"
    toy_store(path, 1, seed=3)
    crop = Frame(points=np.random.default_rng(0).normal(size=(200, 3)).astype(np.float32))
    with LabelStore(path) as s:
        s.add_frame(crop, frame_id="ply_crop")
    code, out, _ = run_cli(["detect", run, path], capsys)
    assert code == 0 and "skipped 1 unorganized frame (the detector needs a pixel grid): ply_crop" in out
    only = tmp_path / "u.h5"
    with LabelStore(only) as s:
        s.add_frame(crop, frame_id="a")
        s.add_frame(crop, frame_id="b")
    code, _, err = run_cli(["detect", run, only], capsys)
    assert code == 2 and "no organized frame to detect ears in (2 unorganized" in err and "Traceback" not in err


def test_predict_with_a_detector_goes_end_to_end_and_times_each_stage(trained, tmp_path: Path, capsys):
    d, train, held, run = trained
    ts = tmp_path / "t.h5"
    assert main(["export", str(train), "--out", str(ts), "--labels", "references", "--points", "64", "--split", "train"]) == 0
    assert main(["train", str(ts), "--out", str(tmp_path / "plane"), "--epochs", "1", "--width", "16", "--fc", "16", "8",
                 "--threads", "1"]) == 0
    path = tmp_path / "frames.h5"
    rng = np.random.default_rng(4)
    with LabelStore(path) as s:  # new frames, nobody has marked an ear
        for i in range(3):
            s.add_frame(toy_frame(rng, n_ears=2, intrinsics=SMALL)[0], frame_id=f"new{i}")
    capsys.readouterr()
    code, out, _ = run_cli(["predict", tmp_path / "plane", path, "--model-id", "m", "--detector", run], capsys)
    assert code == 0, out
    for stage in ("detect   frame      3", "crop     ear", "plane    ear", "end to end:"):
        assert stage in out, out
    with LabelStore(path, readonly=True) as s:
        rois = s.rois()
        preds = s.predictions("m")
        assert len(rois) == 6 and {r.provenance for r in rois} == {"model:det"}
        assert {(p.frame_id, p.roi_id) for p in preds} == {(r.frame_id, r.roi_id) for r in rois}


def test_evaluate_detector_reports_recall_precision_and_the_plane_error(trained, tmp_path: Path, capsys):
    _, train, held, run = trained
    code, out, _ = run_cli(["evaluate-detector", run, held, "--rois", "references", "--json"], capsys)
    r = json.loads(out)
    assert code == 0 and r["n_frames"] == 8 and r["true_positives"] + len(r["missed"]) == r["n_ears"]
    code, _, err = run_cli(["evaluate-detector", tmp_path / "nothing", held], capsys)
    assert code == 2 and "no detector here" in err


def test_a_plane_run_is_not_a_detector(trained, tmp_path: Path, capsys):
    _, _, held, _ = trained
    run = tmp_path / "fake"
    run.mkdir()
    import torch

    torch.save({"net": {}, "model": {}}, run / "detector.pt")
    code, _, err = run_cli(["detect", run, held], capsys)
    assert code == 2 and "not a detector's" in err
