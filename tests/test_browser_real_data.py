"""A labeler's first minute on real data, in Debian chromium against `annotator serve` run as a
real process: the first view, the keys a hurried person presses on an untouched frame, a click
on empty background, a click on the cloud, then SIGTERM to the server (what `kill`, systemd and
docker stop send). Screenshots of the first views go to test-artifacts/ (docs/img/ has copies).
"""

from __future__ import annotations

import re
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from annotator.labeling.frames import median_spacing
from annotator.store import LabelStore
from viser_client import CHROMIUM, CHROMIUM_ARGS, dismiss_notices

pytestmark = [pytest.mark.browser, pytest.mark.timeout(400)]  # a hang guard; includes waiting for the browser lock (conftest)

ANNOTATOR = Path(sys.executable).parent / "annotator"
PANEL_PX = 400  # viser's control panel, on the right (annotator.app.views.PANEL_WIDTH_PX)


def _import(sources: list[Path], store: Path) -> None:
    subprocess.run([str(ANNOTATOR), "import", *map(str, sources), "--store", str(store), "--annotator", "expert"],
                   check=True, capture_output=True, text=True)


def _labels(store: Path, annotator: str) -> list:
    with LabelStore(store, readonly=True) as s:
        return s.demonstrations(annotator=annotator)


def _points(store: Path, frame_id: str) -> np.ndarray:
    with LabelStore(store, readonly=True) as s:
        f = s.load_frame(frame_id)
        return f.points[f.valid]


def _screen(page) -> np.ndarray:
    from io import BytesIO

    from PIL import Image

    return np.asarray(Image.open(BytesIO(page.screenshot())).convert("RGB")).astype(np.int16)


def _free_mask(img: np.ndarray) -> np.ndarray:
    """Pixels of the 3D view not covered by the panel or the axes widget."""
    h, w, _ = img.shape
    mask = np.zeros((h, w), bool)
    mask[:, : w - PANEL_PX] = True
    mask[h - 80 :, :80] = False
    return mask


def _drawn(img: np.ndarray) -> np.ndarray:
    return np.abs(img - 255).sum(axis=2) > 40  # not the white background


def _pick(mask: np.ndarray, avoid: tuple[float, float] | None, min_dist: float, solid: int) -> list[tuple[int, int]]:
    """Pixels (x, y) whose (2*solid+1)^2 neighbourhood is all ``mask``, at least ``min_dist`` px
    from ``avoid``, nearest first to the mask's centre of mass."""
    from numpy.lib.stride_tricks import sliding_window_view

    k = 2 * solid + 1
    win = sliding_window_view(np.pad(mask, solid), (k, k)).all(axis=(2, 3))
    ys, xs = np.nonzero(win)
    if avoid is not None:
        keep = np.hypot(xs - avoid[0], ys - avoid[1]) >= min_dist
        xs, ys = xs[keep], ys[keep]
    if len(xs) == 0:
        return []
    cy, cx = np.argwhere(mask).mean(axis=0)
    order = np.argsort(np.hypot(xs - cx, ys - cy))
    return [(int(xs[i]), int(ys[i])) for i in order[:: max(1, len(order) // 40)]]


@pytest.fixture
def real_store(request, shared_data: Path, tmp_path: Path) -> tuple[str, Path]:
    store = tmp_path / "real.h5"
    if request.param == "real_ears":
        _import(sorted((shared_data / "real_ears").glob("ear_00*.ply"))[:3], store)
    else:
        _import([shared_data / "kinect_frames" / "office1.pcd"], store)
    return request.param, store


@pytest.mark.parametrize("real_store", ["real_ears", "office1"], indirect=True)
def test_first_minute_on_real_data(real_store, artifacts_dir: Path):
    if not CHROMIUM.exists():
        pytest.skip("/usr/bin/chromium is missing: install Debian's chromium (make test does, with apt)")
    sync_api = pytest.importorskip("playwright.sync_api", reason="playwright (python) is not installed")
    name, store = real_store
    with LabelStore(store, readonly=True) as s:
        first_frame = s.frame_ids()[0]
    proc = subprocess.Popen([str(ANNOTATOR), "serve", str(store), "--annotator", "alice", "--port", "0"],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        url = None
        for line in proc.stdout:
            m = re.search(r"open (http://\S+)", line)
            if m:
                url = m.group(1)
                break
        assert url, "serve printed no URL"
        with sync_api.sync_playwright() as pw:
            browser = pw.chromium.launch(executable_path=str(CHROMIUM), headless=True, args=CHROMIUM_ARGS)
            page = browser.new_page(viewport={"width": 1280, "height": 800})
            page.goto(url)
            page.get_by_text("Frame 1 /").first.wait_for(timeout=30_000)
            dismiss_notices(page, timeout_ms=90_000)  # "software WebGL" notice: not part of the app

            # The first view: the cloud fills a sensible part of the free view, centred in it.
            # (Polled: on a loaded machine the first view reaches the browser and renders late.)
            deadline = time.monotonic() + 90
            while True:
                time.sleep(1.0)
                dismiss_notices(page, timeout_ms=90_000)
                img = _screen(page)
                free = _free_mask(img)
                drawn = _drawn(img) & free
                share = drawn.sum() / free.sum()
                ys, xs = np.nonzero(drawn)
                free_w = img.shape[1] - PANEL_PX
                centred = len(xs) > 0 and abs(np.median(xs) - free_w / 2) < 0.2 * free_w \
                    and abs(np.median(ys) - img.shape[0] / 2) < 0.2 * img.shape[0]
                if (0.12 < share < 0.9 and centred) or time.monotonic() > deadline:
                    break
            page.screenshot(path=str(artifacts_dir / f"first_view_{name}.png"))
            assert 0.12 < share < 0.9, f"the cloud covers {share:.0%} of the free view"
            assert centred, f"the cloud is not centred in the free view: median x {np.median(xs):.0f}, y {np.median(ys):.0f}"

            # Enter and Space on an untouched frame save nothing.
            page.mouse.move(5, 400)
            page.keyboard.press("Enter")
            page.keyboard.press("Space")
            time.sleep(1.0)
            assert _labels(store, "alice") == []

            # A click on empty background moves nothing; Enter after it saves nothing. (Not in
            # the top-left corner, where the app's notices pop up.)
            dismiss_notices(page, timeout_ms=90_000)
            free[:200, :360] = False
            background = _pick(~_drawn(img) & free, None, 0, solid=40)
            assert background, "no empty background in view"
            bx, by = background[-1]
            page.mouse.click(bx, by)
            page.get_by_text("missed the cloud").first.wait_for(timeout=10_000)
            page.keyboard.press("Enter")
            time.sleep(1.0)
            assert _labels(store, "alice") == []

            # A click on the cloud (away from the tool's gizmo in the middle) shows "unsaved".
            centre = (free_w * 0.5, img.shape[0] * 0.5)
            # Enter's answer replaces the miss first: else the wait below would take the old miss
            # for the answer to a click still on its way, and click again.
            page.get_by_text("missed the cloud").first.wait_for(state="hidden", timeout=30_000)
            unsaved = page.get_by_text("unsaved changes").first
            for x, y in _pick(drawn, centre, 150, solid=4):
                dismiss_notices(page, timeout_ms=90_000)
                page.mouse.click(x, y)
                # the server's answer: the tool placed, or a refusal (or none: a handle caught it)
                try:
                    unsaved.or_(page.get_by_text("missed the cloud")).first.wait_for(timeout=30_000)  # a loaded machine: never a second click before the answer
                except sync_api.TimeoutError:
                    continue
                if unsaved.is_visible():
                    break
            else:
                pytest.fail("no click on the cloud placed the tool")
            time.sleep(0.5)
            assert _labels(store, "alice") == []  # unsaved: the browser stays open, SIGTERM saves it
            proc.send_signal(signal.SIGTERM)
            assert proc.wait(timeout=60) == 0
            out = proc.stdout.read()
            browser.close()
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    saved = _labels(store, "alice")
    assert len(saved) == 1, f"SIGTERM saved {len(saved)} labels; serve said:\n{out[-3000:]}"
    (d,) = saved
    assert (d.frame_id, d.status, d.round) == (first_frame, "ok", 1)
    pts = _points(store, first_frame)
    near = float(np.nanmin(np.linalg.norm(pts - d.p0, axis=1)))  # P0 under the pointer, at a cloud point's depth
    assert near <= 3.0 * median_spacing(pts[np.isfinite(pts).all(axis=1)]), f"P0 {near * 1000:.1f} mm from the cloud"
    shutil.copyfile(artifacts_dir / f"first_view_{name}.png", artifacts_dir / f"first_view_{name}_latest.png")
