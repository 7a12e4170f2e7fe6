"""The committed ear detector (datasets/detector, `make detector`: `annotator train-detector` on
40 synthetic animals; docs/detector.md): it finds the ears of the bundled sample store (12 other
animals) and proposes nothing on the real Kinect frames of ../shared/data/kinect_frames, which
hold no ear (an office, bottles on a floor, a TUM RGB-D desk), except one proposal on the
bottles frame (issue 25's target not met there: xfail)."""

from __future__ import annotations

from pathlib import Path

import pytest

from annotator.clouds import read_path
from annotator.clouds.camera import TUM_RGBD
from annotator.model.detect_eval import evaluate_detector
from annotator.model.detector import DEFAULT_THRESHOLD, Detector

REPO = Path(__file__).resolve().parent.parent
RUN = REPO / "datasets" / "detector"
SAMPLE = REPO / "datasets" / "sample" / "sample.h5"

pytestmark = pytest.mark.numerics  # scores of a trained network


@pytest.fixture(scope="module")
def detector() -> Detector:
    return Detector(RUN, threshold=0.05)


@pytest.fixture(scope="module")
def kinect(shared_data: Path) -> dict:
    k = shared_data / "kinect_frames"
    return {"office1": read_path(k / "office1.pcd")[0].frame,
            "milk_cartoon": read_path(k / "milk_cartoon_all_small_clorox.pcd")[0].frame,
            "tum": read_path(k / "tum_depth.png", intrinsics=TUM_RGBD)[0].frame}


@pytest.mark.parametrize("name", [
    "office1",
    pytest.param("milk_cartoon", marks=pytest.mark.xfail(
        reason="issue 25 not met here: the committed detector proposes one ear (score 0.56) on a chair's leg and caster "
               "at (-0.42, -0.61, 1.54) m, an ear-sized blob 30 cm before the floor where the cropped cloud ends; no "
               "decoding variant or 3D check measured separates it from true ears, nor does the second stage (ear "
               "probability 1.0 there; docs/detector.md, Results)",
        strict=False)),
    "tum"])
def test_no_proposals_on_real_kinect_frames(detector, kinect, name, margin):
    best = max((d.score for d in detector.detect(kinect[name])), default=0.0)
    # the best detection stays below the default threshold (0.5), the same to 3 digits on the native,
    # default and avx2 kernels: office1 0.08 (the heat-map's 0.18 peak there has an ear probability
    # below 0.5) [ratio 0.21 of 0.4], tum 0.48 (a chair's back; ratio 0.96 of the threshold itself:
    # no proposal, but a thin margin); milk_cartoon 0.56, a proposal (xfail)
    margin(f"best_score_{name}", best, DEFAULT_THRESHOLD - 0.1 if name == "office1" else DEFAULT_THRESHOLD)


def test_finds_the_ears_of_the_sample_store(margin):
    r = evaluate_detector(RUN, SAMPLE, rois="references")
    # measured (native kernels; default and avx2 give the same detections, to 1e-9 m):
    # recall 46 / 47 = 0.979, precision 46 / 46 = 1, centre error 5.8 mm [ratios 0.21, 0, 0.39]
    margin("missed_share", 1 - r["recall"], 0.1)
    margin("false_share", 1 - r["precision"], 0.1)
    margin("center_error_mean_m", r["center_error_mean_m"], 0.015)


def test_each_detection_lies_on_its_pixel(detector):
    """A detection's pixel is where its (refined) centre projects: the sample frames' pinhole
    puts each centre within half a cell of the detector's grid (every 2nd pixel) of (u, v).
    Measured: 49 detections, at most 1.1 px off; the heat-map peaks' pixels the second stage
    starts from are up to 6.5 px off its centres (90th percentile 3.6)."""
    from annotator.store import LabelStore

    with LabelStore(SAMPLE, readonly=True) as store:
        frames = [store.load_frame(fid) for fid in store.frame_ids()]
    tol = 0.5 * detector.config.sub + 0.5
    n = 0
    for f in frames:
        k = f.intrinsics
        for d in detector.detect(f):
            x, y, z = d.center
            assert abs(k.fx * x / z + k.cx - d.u) <= tol and abs(k.fy * y / z + k.cy - d.v) <= tol, (d, k)
            n += 1
    assert n >= 40
