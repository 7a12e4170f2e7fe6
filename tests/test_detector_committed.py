"""The committed ear detector (datasets/detector, `make detector`: `annotator train-detector` on
40 synthetic animals; docs/detector.md): it finds the ears of the bundled sample store (12 other
animals) and proposes nothing on the real Kinect frames of ../shared/data/kinect_frames, which
hold no ear (an office, a table with bottles, a TUM RGB-D desk), except one proposal on the
table frame (issue 25's target not met there: xfail)."""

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
        reason="issue 25 not met here: the committed detector proposes one ear (score 0.60) on an object at "
               "(-0.07, -0.63, 1.56) m of this frame (docs/detector.md, Results)", strict=False)),
    "tum"])
def test_no_proposals_on_real_kinect_frames(detector, kinect, name, margin):
    best = max((d.score for d in detector.detect(kinect[name])), default=0.0)
    # the best peak stays well below the default threshold (0.5): worst over the native,
    # default and avx2 kernels (tests/numerics_margins.py -k test_detector; the same on all three): office1 0.22, tum
    # 0.31 [ratios 0.54, 0.76]; milk_cartoon 0.60, a proposal (xfail above)
    margin(f"best_score_{name}", best, DEFAULT_THRESHOLD - 0.1)


def test_finds_the_ears_of_the_sample_store(margin):
    r = evaluate_detector(RUN, SAMPLE, rois="references")
    # measured (native, default and avx2 kernels alike): recall 46 / 47 = 0.979, precision 1.0,
    # centre error 8.5 mm [ratios 0.21, 0.00, 0.57]
    margin("missed_share", 1 - r["recall"], 0.1)
    margin("false_share", 1 - r["precision"], 0.1)
    margin("center_error_mean_m", r["center_error_mean_m"], 0.015)
