"""The ear-centre detector (issue 25): train-detector writes a run; detect --json / --write
(idempotent, never touching existing ROIs, provenance model:NAME), unorganized frames skipped
with a notice, predict --detector end to end with its stage times, evaluate-detector, and the
clear errors. The detection tests use the committed detector (datasets/detector, `make
detector`: trained on 40 synthetic animals) on frames of the sample store (12 other animals);
its own accuracy checks (the sample store, the real Kinect frames) are in
test_detector_committed.py."""

from __future__ import annotations

import csv
import json
import shutil
from pathlib import Path

import numpy as np
import pytest

from annotator.cli import main
from annotator.clouds.camera import CameraIntrinsics, project_points
from annotator.clouds.frame import Frame
from annotator.model.detect_train import select_frames
from annotator.model.detector import Detector
from annotator.store import LabelStore

from toy_frames import toy_frame

REPO = Path(__file__).resolve().parent.parent
RUN = REPO / "datasets" / "detector"
SAMPLE = REPO / "datasets" / "sample" / "sample.h5"
#: Sample frames on which the committed detector finds both ears clearly: each scores 0.90 or
#: more, nothing else 0.05 (measured on this machine's native kernels; the tests pass under
#: ATEN_CPU_CAPABILITY=default and avx2 too); the tests' threshold is the default 0.5.
CLEAR = ("synth700003_left", "synth700007_right")

#: A Kinect V2 scaled to a quarter (128x106): small toy frames.
SMALL = CameraIntrinsics(fx=91.4, fy=91.4, cx=64.0, cy=53.0, width=128, height=106)


def toy_store(path: Path, n: int, seed: int) -> None:
    """``n`` toy frames (an animal each: one or two ear patches in front of a wall), ROIs at
    the ears (on the patch surface, as a click makes them) with reference planes."""
    rng = np.random.default_rng(seed)
    with LabelStore(path) as s:
        for i in range(n):
            f, ears = toy_frame(rng, n_ears=int(rng.integers(1, 3)), intrinsics=SMALL)
            fid = s.add_frame(f, frame_id=f"s{seed}_{i}", group=f"animal{seed}_{i}")
            pts = f.points.reshape(SMALL.height, SMALL.width, 3)
            for k, (c, plane) in enumerate(ears):
                u, v = (int(round(q)) for q in project_points(c[None], SMALL)[0])
                on = pts[v, u].astype(np.float64)
                s.add_roi(fid, f"ear{k}", center=on if np.all(np.isfinite(on)) else c)
                s.add_reference(fid, f"ear{k}", plane)


def frames_only(dst: Path, ids) -> Path:
    """A new store holding the sample frames ``ids`` without their ROIs (nobody marked an ear)."""
    with LabelStore(SAMPLE, readonly=True) as src, LabelStore(dst) as out:
        for fid in ids:
            out.add_frame(src.load_frame(fid), frame_id=fid)
    return dst


def run_cli(args: list, capsys) -> tuple[int, str, str]:
    code = main([str(a) for a in args])
    out, err = capsys.readouterr()
    return code, out, err


def test_train_detector_writes_a_run_and_its_batches_do_not_depend_on_the_worker(tmp_path: Path, capsys):
    """Two epochs on two toy frames through the CLI: the run's files, and the same weights
    whether a worker process makes the batches or the training process does (each batch is
    seeded by (seed, epoch, step)). How well the real recipe learns is
    test_detector_committed.py's: `make detector` trains it on 40 animals."""
    import torch

    toy_store(tmp_path / "t.h5", 2, seed=1)
    runs = {}
    for workers in (0, 1):
        out = tmp_path / f"w{workers}"
        code, out_txt, _ = run_cli(["train-detector", tmp_path / "t.h5", "--out", out, "--rois", "references",
                                    "--epochs", 2, "--width", 4, "--batch-size", 2, "--workers", workers, "--threads", 1,
                                    "--refine-epochs", 1], capsys)
        assert code == 0 and "2 epochs on 2 frames" in out_txt, out_txt
        assert {p.name for p in out.iterdir()} >= {"detector.pt", "config.json", "log.csv", "loss.png"}
        with open(out / "log.csv") as fh:
            rows = list(csv.DictReader(fh))
        assert [int(r["epoch"]) for r in rows] == [0, 1] and all(np.isfinite(float(r["loss"])) for r in rows)
        meta = json.loads((out / "config.json").read_text())
        assert (meta["rois"], meta["n_frames"], meta["config"]["epochs"]) == ("references", 2, 2)
        ck = torch.load(out / "detector.pt", weights_only=False)
        runs[workers] = {**ck["model"], **{f"refiner.{k}": v for k, v in ck["refiner"]["model"].items()}}
        assert Detector(out).refiner is not None  # loads as a detector, with its second stage
    assert runs[0].keys() == runs[1].keys()
    assert all(torch.equal(runs[0][k], runs[1][k]) for k in runs[0])  # same process kernels: bit for bit
    code, _, _ = run_cli(["train-detector", tmp_path / "t.h5", "--out", tmp_path / "plain", "--rois", "references",
                          "--epochs", 1, "--width", 4, "--batch-size", 2, "--workers", 0, "--no-refine"], capsys)
    assert code == 0 and "refiner" not in torch.load(tmp_path / "plain" / "detector.pt", weights_only=False)
    assert Detector(tmp_path / "plain").refiner is None  # decodes the heat-map's centres as they are
    code, out_txt, _ = run_cli(["train-detector", tmp_path / "t.h5", "--out", tmp_path / "staged", "--rois", "references",
                                "--heat-from", tmp_path / "plain", "--refine-epochs", 1, "--workers", 0], capsys)
    assert code == 0 and "the second stage on" in out_txt, out_txt
    plain, staged = (torch.load(tmp_path / d / "detector.pt", weights_only=False) for d in ("plain", "staged"))
    assert all(torch.equal(plain["model"][k], staged["model"][k]) for k in plain["model"])  # kept as it was
    assert "refiner" in staged and staged["meta"]["heat_from"]["name"] == "plain"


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


def test_train_detector_on_a_store_without_labels_says_what_to_do(tmp_path: Path, capsys):
    toy_store(tmp_path / "t.h5", 2, seed=3)
    code, _, err = run_cli(["train-detector", tmp_path / "t.h5", "--out", tmp_path / "r", "--epochs", 1], capsys)
    assert code == 2 and "no organized frame with an ROI to learn from (--rois labeled)" in err and "--rois references" in err
    shutil.copytree(RUN, tmp_path / "held")
    code, _, err = run_cli(["train-detector", tmp_path / "t.h5", "--out", tmp_path / "held", "--rois", "references"], capsys)
    assert code == 2 and "already holds a detector" in err
    code, _, err = run_cli(["train-detector", tmp_path / "t.h5", "--out", tmp_path / "r2", "--rois", "references",
                            "--heat-from", tmp_path / "nothing"], capsys)
    assert code == 2 and "no detector here" in err and "Traceback" not in err
    code, _, err = run_cli(["train-detector", tmp_path / "t.h5", "--out", tmp_path / "r3", "--rois", "references",
                            "--heat-from", RUN, "--no-refine"], capsys)
    assert code == 2 and "not with --no-refine" in err


@pytest.mark.numerics
def test_detect_json_lists_the_ears_and_write_is_idempotent(tmp_path: Path, capsys):
    fid, marked = CLEAR
    path = frames_only(tmp_path / "s.h5", CLEAR)
    with LabelStore(SAMPLE, readonly=True) as src, LabelStore(path) as s:
        truth = {r.roi_id: r.center.copy() for r in src.rois(fid)}
        for r in src.rois(marked):  # the other frame's ears were marked by a person
            s.add_roi(marked, r.roi_id, center=r.center)
        kept = {r.roi_id: r.center.copy() for r in s.rois(marked)}
    code, out, _ = run_cli(["detect", RUN, path, "--json", "--frames", fid], capsys)
    rows = json.loads(out)
    assert code == 0 and {r["frame"] for r in rows} == {fid} and len(rows) == len(truth) == 2
    assert all(set(r) == {"frame", "center", "score"} and 0.5 <= r["score"] <= 1 for r in rows)
    code, out, _ = run_cli(["detect", RUN, path, "--write"], capsys)
    assert code == 0 and "wrote 2 new ROIs with provenance model:detector" in out, out
    assert "(2 detections were ears that already had an ROI)" in out, out  # the marked frame's
    with LabelStore(path, readonly=True) as s:
        new = s.rois(fid)
        assert sorted(r.roi_id for r in new) == ["det1", "det2"]
        assert all(r.provenance == "model:detector" for r in new)
        for r in new:  # each is one of the frame's ears, within 3 cm
            assert min(np.linalg.norm(r.center - c) for c in truth.values()) < 0.03
        others = {r.roi_id: r for r in s.rois(marked)}
        assert set(others) == set(kept) and all(np.array_equal(others[k].center, kept[k]) for k in kept)
        assert all(r.provenance == "" for r in others.values())
        before = [(r.frame_id, r.roi_id, r.center.tolist()) for r in s.rois()]
    code, out, _ = run_cli(["detect", RUN, path, "--write"], capsys)
    assert code == 0 and "wrote 0 new ROIs" in out
    with LabelStore(path, readonly=True) as s:
        assert [(r.frame_id, r.roi_id, r.center.tolist()) for r in s.rois()] == before
    with LabelStore(path) as s:  # and the provenance survives a checkpoint and a reopen
        s.checkpoint()
    with LabelStore(path, readonly=True) as s:
        assert {r.provenance for r in s.rois(fid)} == {"model:detector"}


def test_unorganized_frames_are_skipped_with_a_notice(tmp_path: Path, capsys):
    path = tmp_path / "m.h5"
    toy_store(path, 1, seed=3)
    crop = Frame(points=np.random.default_rng(0).normal(size=(200, 3)).astype(np.float32))
    with LabelStore(path) as s:
        s.add_frame(crop, frame_id="ply_crop")
    code, out, _ = run_cli(["detect", RUN, path], capsys)
    assert code == 0 and "skipped 1 unorganized frame (the detector needs a pixel grid): ply_crop" in out
    only = tmp_path / "u.h5"
    with LabelStore(only) as s:
        s.add_frame(crop, frame_id="a")
        s.add_frame(crop, frame_id="b")
    code, _, err = run_cli(["detect", RUN, only], capsys)
    assert code == 2 and "no organized frame to detect ears in (2 unorganized" in err and "Traceback" not in err


@pytest.fixture(scope="module")
def plane_run(tmp_path_factory) -> Path:
    """A plane model trained one epoch on the sample store's ears (its accuracy is not tested)."""
    d = tmp_path_factory.mktemp("plane")
    ts = d / "t.h5"
    assert main(["export", str(SAMPLE), "--out", str(ts), "--labels", "references", "--points", "64", "--split", "train"]) == 0
    assert main(["train", str(ts), "--out", str(d / "plane"), "--epochs", "1", "--width", "16", "--fc", "16", "8",
                 "--threads", "1"]) == 0
    return d / "plane"


@pytest.mark.numerics
def test_predict_with_a_detector_goes_end_to_end_and_times_each_stage(plane_run: Path, tmp_path: Path, capsys):
    path = frames_only(tmp_path / "frames.h5", CLEAR)  # new frames, nobody has marked an ear
    capsys.readouterr()
    code, out, _ = run_cli(["predict", plane_run, path, "--model-id", "m", "--detector", RUN], capsys)
    assert code == 0, out
    for stage in ("detect   frame      2", "crop     ear", "plane    ear", "end to end:"):
        assert stage in out, out
    with LabelStore(path, readonly=True) as s:
        rois = s.rois()
        preds = s.predictions("m")
        assert len(rois) == 4 and {r.provenance for r in rois} == {"model:detector"}
        assert {(p.frame_id, p.roi_id) for p in preds} == {(r.frame_id, r.roi_id) for r in rois}


def test_evaluate_detector_reports_recall_precision_and_the_plane_error(plane_run: Path, tmp_path: Path, capsys):
    code, out, _ = run_cli(["evaluate-detector", RUN, SAMPLE, "--rois", "references", "--plane-run", plane_run, "--json"],
                           capsys)
    r = json.loads(out)
    assert code == 0 and r["n_frames"] == 24 and r["n_ears"] == 47
    assert r["true_positives"] + len(r["missed"]) == r["n_ears"]
    assert r["true_positives"] + r["false_positives"] == r["n_detections"]
    code, _, err = run_cli(["evaluate-detector", tmp_path / "nothing", SAMPLE], capsys)
    assert code == 2 and "no detector here" in err


def test_a_plane_run_is_not_a_detector(tmp_path: Path, capsys):
    run = tmp_path / "fake"
    run.mkdir()
    import torch

    torch.save({"net": {}, "model": {}}, run / "detector.pt")
    code, _, err = run_cli(["detect", run, SAMPLE], capsys)
    assert code == 2 and "not a detector's" in err
