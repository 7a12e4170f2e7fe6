"""Label in a real browser: Debian chromium driven by Playwright against the real server.

Load the page, wait for "Connected", click on the cloud, drag the tool's P0 dot and its aim
knob, press the save hotkey (Enter), go to the next frame (N), and check the store. Leaves screenshots in the
``artifacts_dir`` folder (test-artifacts/); docs/img/annotator.png is a copy of one of them.
"""

from __future__ import annotations

import shutil
import time
from pathlib import Path

import numpy as np
import pytest

from annotator.app.labeling import LabelingApp
from annotator.geometry import quaternion_to_matrix
from annotator.store import LabelStore
from test_vr_server import cropped
from viser_client import CHROMIUM, CHROMIUM_ARGS, dismiss_notices, eventually, view_box

SAMPLE = Path(__file__).resolve().parent.parent / "datasets" / "sample" / "sample.h5"

pytestmark = [pytest.mark.browser, pytest.mark.timeout(400)]  # a hang guard; includes waiting for the browser lock (conftest)


def _store(path: Path) -> list[str]:
    """Two frames: the first two of the sample dataset when it is there, cut to 0.3 m round their
    ROIs (SwiftShader draws a few thousand points many times faster than the whole cloud), else
    synthetic ones."""
    with LabelStore(path) as out:
        if SAMPLE.exists():
            with LabelStore(SAMPLE, readonly=True) as src:
                ids = src.frame_ids()[:2]
                for fid in ids:
                    out.add_frame(cropped(src.load_frame(fid), [r.center for r in src.rois(fid)], 0.3), frame_id=fid)
                    for roi in src.rois(fid):
                        out.add_roi(fid, roi.roi_id, center=tuple(roi.center))
            return ids
        from test_app_labeling import bump_frame

        ids = []
        for i in range(2):
            fid = out.add_frame(bump_frame(i, 212, 256))
            out.add_roi(fid, "ear_left", center=(0.0, 0.0, 0.95))
            ids.append(fid)
        return ids


def project(cam, point: np.ndarray, width: float, height: float) -> tuple[float, float]:
    """World point -> CSS pixel in the viewer canvas, from the camera the browser reported
    (T_world_camera, OpenCV convention: +z forward, +y down; vertical fov in radians)."""
    rot = quaternion_to_matrix(np.asarray(cam.wxyz, dtype=np.float64))
    pc = rot.T @ (np.asarray(point, dtype=np.float64) - np.asarray(cam.position, dtype=np.float64))
    f = (height / 2.0) / np.tan(cam.fov / 2.0)
    return float(width / 2.0 + f * pc[0] / pc[2]), float(height / 2.0 + f * pc[1] / pc[2])


def wait(pred, timeout: float = 20.0, what: str = "condition"):
    return eventually(pred, timeout=timeout, what=what, interval=0.05)


def test_label_in_chromium(tmp_path: Path, artifacts_dir: Path):
    if not CHROMIUM.exists():
        pytest.skip("/usr/bin/chromium is missing: install Debian's chromium (make test does, with apt)")
    sync_api = pytest.importorskip("playwright.sync_api", reason="playwright (python) is not installed")

    path = tmp_path / "browser.h5"
    ids = _store(path)
    sockets: list = []  # the server side of each websocket the page opens

    def record(connection, request):
        if request.headers.get("Upgrade") == "websocket":
            sockets.append(connection)

    # compress="always": a browser on another machine's deflated websocket (the default,
    # "remote", leaves this one on loopback uncompressed).
    app = LabelingApp(path, "browser-user", 1, port=0, hooks=(record,), compress="always")
    try:
        with sync_api.sync_playwright() as pw:
            browser = pw.chromium.launch(executable_path=str(CHROMIUM), headless=True, args=CHROMIUM_ARGS)
            page = browser.new_page(viewport={"width": 1280, "height": 800})
            page.goto(app.url())
            page.get_by_text("Connected").first.wait_for(timeout=30_000)
            page.get_by_text("Frame 1 / 2").first.wait_for(timeout=30_000)
            # Chromium's websocket took the server's permessage-deflate (annotator.app.web.shell
            # .make_server): everything below, clouds included, reaches the page deflated.
            assert sockets and all([e.name for e in ws.protocol.extensions] == ["permessage-deflate"] for ws in sockets), sockets
            sess = wait(lambda: next(iter(app.clients.values()), None), what="browser")
            sess.wait_idle()
            box = view_box(page)  # the 3D view's canvas, once laid out
            time.sleep(1.0)  # the camera preset reaches the browser and comes back
            dismiss_notices(page)  # "software WebGL" notice: not part of the app

            # Click on the cloud: aim at a real cloud point ~60 px from the tool.
            frame = sess.state.frame
            cam = sess.client.camera
            tool_u, tool_v = project(cam, sess.editor.plane()[0], box["width"], box["height"])
            sub = frame.points[np.isfinite(frame.points).all(axis=1)][::3]
            uv = np.array([project(cam, p, box["width"], box["height"]) for p in sub])
            for angle in (225.0, 270.0, 180.0, 135.0, 315.0, 90.0):
                a = np.radians(angle)
                aim = np.array([tool_u + 60.0 * np.cos(a), tool_v + 60.0 * np.sin(a)])
                target = sub[int(np.argmin(np.linalg.norm(uv - aim, axis=1)))].astype(np.float64)
                u, v = project(cam, target, box["width"], box["height"])
                assert 0 < u < box["width"] and 0 < v < box["height"], "the cloud is not in view"
                page.mouse.click(box["x"] + u, box["y"] + v)
                try:
                    wait(lambda: sess.state.tool_placed, timeout=3.0, what="the click to reach the server")
                    break
                except AssertionError:
                    continue
            assert sess.state.tool_placed, "no click on the cloud reached the server"
            sess.wait_idle()
            assert sess.state.dirty
            clicked = sess.state.tool_p0.copy()
            assert np.linalg.norm(clicked - target) < 0.02, f"click landed at {clicked}, aimed at {target}"
            near = np.nanmin(np.linalg.norm(frame.points - clicked, axis=1))
            assert near <= 3.0 * sess.state.frame.spacing, f"P0 {near * 1000:.1f} mm from the cloud"
            time.sleep(0.5)
            page.screenshot(path=str(artifacts_dir / "browser_label_1_clicked.png"))

            # Drag the amber P0 dot 60 px to the right: P0 moves across the view, nz stays.
            def drag(start_px, delta_px, steps=10):
                page.mouse.move(box["x"] + start_px[0], box["y"] + start_px[1])
                page.mouse.down()
                for k in range(1, steps + 1):
                    page.mouse.move(box["x"] + start_px[0] + delta_px[0] * k / steps, box["y"] + start_px[1] + delta_px[1] * k / steps)
                    time.sleep(0.03)
                time.sleep(0.15)
                page.mouse.up()
                time.sleep(0.4)
                sess.wait_idle()

            p_before, n_before = sess.editor.plane()
            drag(project(cam, p_before, box["width"], box["height"]), (60.0, 0.0))
            p_now, n_now = wait(lambda: (st := sess.state).tool_p0 is not None and not np.array_equal(st.tool_p0, p_before)
                                and (st.tool_p0, st.tool_nz), what="the dot dragged")
            np.testing.assert_array_equal(n_now, n_before)
            right = np.asarray(quaternion_to_matrix(np.asarray(cam.wxyz)))[:, 0]
            assert (p_now - p_before) @ right > 0.8 * np.linalg.norm(p_now - p_before)  # across the view, to the right
            page.screenshot(path=str(artifacts_dir / "browser_label_2_dragged.png"))

            # Drag the knob at the tip of nz 40 px up: nz turns, P0 stays exactly.
            knob = p_now + sess.editor.arrow_length * n_now
            drag(project(cam, knob, box["width"], box["height"]), (0.0, -40.0))
            (n_aimed,) = wait(lambda: not np.array_equal(sess.state.tool_nz, n_now) and (sess.state.tool_nz.copy(),),
                              what="the knob dragged")
            np.testing.assert_array_equal(sess.state.tool_p0, p_now)
            assert 3.0 < np.degrees(np.arccos(np.clip(n_aimed @ n_now, -1, 1))) < 90.0
            dragged_p0, dragged_nz = sess.state.tool_p0, sess.state.tool_nz

            # Save with the hotkey (focus on the 3D view, not a text box).
            page.keyboard.press("Enter")
            saved = wait(lambda: [d for d in _labels(path, ids[0]) if d.roi_id == sess.state.selected], what="saved label")
            d = saved[0]
            np.testing.assert_array_equal(d.p0, dragged_p0)
            np.testing.assert_allclose(d.nz, dragged_nz, atol=1e-12)
            assert (d.annotator, d.round, d.status) == ("browser-user", 1, "ok")
            page.get_by_text("✓ saved").first.wait_for(timeout=10_000)
            page.keyboard.press("f")  # close-up of the tool
            wait(lambda: np.linalg.norm(np.asarray(sess.client.camera.look_at) - dragged_p0) < 1e-3, what="close-up camera")
            time.sleep(1.0)
            shot = artifacts_dir / "annotator.png"
            page.screenshot(path=str(shot))

            # Next frame with its hotkey.
            page.keyboard.press("n")
            page.get_by_text("Frame 2 / 2").first.wait_for(timeout=20_000)
            wait(lambda: sess.state.frame_id == ids[1], what="server on frame 2")
            page.screenshot(path=str(artifacts_dir / "browser_label_3_next.png"))

            # A comment and K from the keyboard alone: type in the box, Escape leaves it (K is
            # a hotkey again, not a letter), and the click that leaves a box never moves P0.
            tool_before = sess.state.tool_p0.copy()
            # viser's <label for=uuid> names no input id: take the input beside the label.
            box_input = page.locator("label", has_text="Comment").first.locator("xpath=ancestor::*[.//input][1]//input")
            box_input.click()
            page.keyboard.type("ear folded k")
            page.keyboard.press("Escape")
            page.keyboard.press("k")
            skipped = wait(lambda: _labels(path, ids[1]), what="skip saved")
            assert (skipped[0].status, skipped[0].comment) == ("skip", "ear folded k")
            box_input.click()
            page.keyboard.type(" twice")
            cloud_uv = [project(cam, p, box["width"], box["height"]) for p in sess.state.frame.points[::50]]
            u, v = next((u, v) for u, v in cloud_uv if 50 < u < box["width"] - 450 and 50 < v < box["height"] - 50)
            page.mouse.click(box["x"] + u, box["y"] + v)  # leaves the box only
            time.sleep(1.0)
            sess.wait_idle()
            np.testing.assert_array_equal(sess.state.tool_p0, tool_before)
            page.keyboard.press("i")  # the hotkeys work again after that click
            browser.close()
    finally:
        app.stop()
    # Frame 1 keeps exactly the one saved version; frame 2 only the explicit skip.
    assert len(_labels(path, ids[0])) == 1
    assert [d.status for d in _labels(path, ids[1])] == ["skip"]
    assert shot.stat().st_size > 10_000
    shutil.copyfile(shot, artifacts_dir / "annotator_latest.png")


def _labels(path: Path, fid: str) -> list:
    with LabelStore(path, readonly=True) as s:
        return s.demonstrations(frame_id=fid)
