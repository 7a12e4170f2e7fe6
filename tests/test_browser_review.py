"""Review mode in a real browser (Debian chromium through Playwright): real pig-ear crops with the
expert's planes against perturbed "predictions"; jump to the worst sample, accept it from the
page, assert the store, and save a screenshot."""

from __future__ import annotations

import math
import shutil
import time
from pathlib import Path

import numpy as np
import pytest

from viser_client import CHROMIUM, CHROMIUM_ARGS, dismiss_notices, eventually

from annotator.app.review import ReviewApp, ReviewData
from annotator.clouds.paper import read_paper_dir
from annotator.store import LabelStore, PredictionIn

pytestmark = [pytest.mark.browser, pytest.mark.timeout(400)]  # a hang guard; includes waiting for the browser lock (conftest)



def ear_review_store(path: Path, ears_dir: Path, n: int = 8) -> dict[str, tuple[float, float]]:
    """n real ears: the expert plane as alice's round-1 label; a 'prediction' = that plane moved
    by 2..9 mm and tilted by 1..8 degrees (seeded), model id `perturbed`."""
    rng = np.random.default_rng(0)
    tmp = path.parent / "ears"
    tmp.mkdir()
    for p in sorted(ears_dir.glob("ear_*.ply"))[:n]:
        shutil.copy(p, tmp / p.name)
        shutil.copy(p.with_suffix(".json"), tmp / p.with_suffix(".json").name)
    truth = {}
    with LabelStore(path) as s:
        preds = []
        for k, lf in enumerate(read_paper_dir(tmp)):
            fid = s.add_frame(lf.frame, frame_id=lf.name, split="val" if k % 2 else "train")
            plane = lf.planes[0]
            s.add_roi(fid, "ear", center=tuple(plane.p0))
            s.add_demonstration(fid, "ear", plane.p0, plane.nz, annotator="alice", round=1)
            d_m, t_deg = (k + 2) / 1000, float(k + 1)
            step = rng.normal(size=3)
            step *= d_m / np.linalg.norm(step)
            axis = np.cross(plane.nz, rng.normal(size=3))
            axis /= np.linalg.norm(axis)
            t = math.radians(t_deg)
            nz = plane.nz * math.cos(t) + np.cross(axis, plane.nz) * math.sin(t)
            preds.append(PredictionIn(fid, "ear", plane.p0 + step, nz, 60.0, plane.p0))
            truth[fid] = (d_m, t_deg)
        s.add_predictions("perturbed", preds)
    return truth


def test_review_in_chromium(shared_data: Path, tmp_path: Path, artifacts_dir: Path) -> None:
    """Worst first by hotkey (X), accept by hotkey (P), in the camera frame's fitted first view."""
    if not CHROMIUM.exists():
        pytest.skip(f"{CHROMIUM} not found (make test installs Debian chromium with apt)")
    sync_api = pytest.importorskip("playwright.sync_api")
    from PIL import Image

    path = tmp_path / "ears.h5"
    truth = ear_review_store(path, shared_data / "real_ears")
    worst = max(truth, key=lambda f: truth[f][0])
    store = LabelStore(path)
    app = ReviewApp(ReviewData(store, "perturbed", "alice/1", reviewer="rita"), port=0, verbose=False)
    try:
        with sync_api.sync_playwright() as pw:
            browser = pw.chromium.launch(executable_path=str(CHROMIUM), headless=True, args=CHROMIUM_ARGS)
            page = browser.new_page(viewport={"width": 1400, "height": 900})
            page.goto(app.url() + "/")
            page.get_by_text("position error", exact=False).first.wait_for(timeout=30_000)
            ui = eventually(lambda: next(iter(app.clients.values()), None), what="the client")
            # the first view is the fit of the sample, and the browser shows it
            eventually(lambda: getattr(ui, "last_view", None) is not None, what="the fitted view")
            eventually(lambda: np.allclose(ui.client.camera.position, ui.last_view.position, atol=1e-3),
                       what="the browser's camera at the fitted view")
            page.mouse.click(300, 450)  # keyboard focus on the 3D view (a click there changes nothing in review)
            page.keyboard.press("x")  # worst
            eventually(lambda: ui.view.jump_label() == "worst 1", timeout=15, what="the X hotkey handled")
            page.get_by_text(worst, exact=False).first.wait_for(timeout=10_000)
            d_m, t_deg = truth[worst]
            page.get_by_text(f"position error {d_m * 1000:.1f} mm", exact=False).first.wait_for(timeout=20_000)
            page.keyboard.press("p")  # accept

            def saved() -> list:
                with LabelStore(path, readonly=True) as s:
                    return [d for d in s.demonstrations(annotator="rita", round=1) if d.frame_id == worst]

            assert eventually(saved, timeout=10, what="the accepted label in the store", interval=0.1)[0].provenance == "model:perturbed"
            eventually(lambda: "accepted by rita" in ui.info.content, timeout=10, what="the panel saying so (server)")
            page.get_by_text("accepted by rita", exact=False).first.wait_for(timeout=30_000)
            eventually(lambda: np.allclose(ui.client.camera.position, ui.last_view.position, atol=1e-3),
                       what="the browser's camera at the worst sample's view")
            dismiss_notices(page)  # "software WebGL" notice: not part of the app
            time.sleep(1.5)  # let the WebGL canvas draw the cloud and the planes
            shot = artifacts_dir / "review.png"
            page.screenshot(path=str(shot))
            browser.close()
        # the cloud fills a sensible part of the view the panel leaves free (left 3/4)
        img = np.asarray(Image.open(shot).convert("RGB")).astype(int)
        free = img[:, : int(img.shape[1] * 0.7)]
        background = np.median(free.reshape(-1, 3), axis=0)
        drawn = (np.abs(free - background).sum(axis=2) > 60).mean()
        assert 0.03 < drawn < 0.8, drawn
    finally:
        app.stop()
        store.close()
