"""`annotator serve --detect` in a real browser: frames of the sample store without their ROIs
open with the committed detector's proposals (orange spheres, "proposed" in the panel); P keeps
one as an ROI of the store (provenance model:NAME), and nothing else is written. Leaves
test-artifacts/annotator_detect.png (docs/img/annotator_detect.png is a copy)."""

from __future__ import annotations

from pathlib import Path

import pytest

from annotator.app.labeling import LabelingApp
from annotator.model.detect_store import proposals
from annotator.store import LabelStore
from viser_client import CHROMIUM, CHROMIUM_ARGS, dismiss_notices, eventually

REPO = Path(__file__).resolve().parent.parent
SAMPLE = REPO / "datasets" / "sample" / "sample.h5"
RUN = REPO / "datasets" / "detector"

pytestmark = [pytest.mark.browser, pytest.mark.numerics, pytest.mark.timeout(400)]  # a hang guard; includes waiting for the browser lock (conftest)


def test_proposals_in_chromium(tmp_path: Path, artifacts_dir: Path):
    if not CHROMIUM.exists():
        pytest.skip("/usr/bin/chromium is missing: install Debian's chromium (make test does, with apt)")
    sync_api = pytest.importorskip("playwright.sync_api", reason="playwright (python) is not installed")
    path = tmp_path / "new.h5"
    with LabelStore(SAMPLE, readonly=True) as src, LabelStore(path) as out:
        ids = src.frame_ids()[:2]
        for fid in ids:  # the frames only: nobody has marked an ear yet
            out.add_frame(src.load_frame(fid), frame_id=fid)
    with LabelStore(path, readonly=True) as s:
        props, _ = proposals(RUN, s)
    assert {f for f, _ in props} == set(ids), props  # every frame shows ears to propose
    app = LabelingApp(path, "browser-user", 1, port=0, proposals=props)
    try:
        with sync_api.sync_playwright() as pw:
            browser = pw.chromium.launch(executable_path=str(CHROMIUM), headless=True, args=CHROMIUM_ARGS)
            page = browser.new_page(viewport={"width": 1280, "height": 800})
            page.goto(app.url())
            page.get_by_text("Connected").first.wait_for(timeout=30_000)
            page.get_by_text("Proposed by detector").first.wait_for(timeout=30_000)
            sess = eventually(lambda: next(iter(app.clients.values()), None), timeout=30.0, what="browser")
            sess.wait_idle()
            dismiss_notices(page)  # "software WebGL" notice: not part of the app
            eventually(lambda: len(sess._proposed) > 0, timeout=30.0, what="the proposal spheres")
            sess.wait_idle()
            _two_frames_drawn(page)  # the camera preset and the spheres have reached the canvas
            page.screenshot(path=str(artifacts_dir / "annotator_detect.png"))
            with LabelStore(path, readonly=True) as s:
                assert s.rois() == [] and s.demonstrations() == []
            selected = sess.state.selected
            page.keyboard.press("p")
            got = eventually(lambda: _rois(path, ids[0]), timeout=30.0, what="the kept ROI")
            assert [(r.roi_id, r.provenance) for r in got] == [(selected, "model:detector")]
            with LabelStore(path, readonly=True) as s:
                assert s.demonstrations() == []
            browser.close()
    finally:
        app.stop()


def _two_frames_drawn(page) -> None:
    page.evaluate("() => new Promise(r => requestAnimationFrame(() => requestAnimationFrame(() => r(true))))")


def _rois(path: Path, fid: str) -> list:
    with LabelStore(path, readonly=True) as s:
        return s.rois(fid)
