"""The desktop app in Debian chromium on real ear crops, as an expert uses it: a click on the
expert's cut point is taken (the tool's handles never swallow one, even right on the tool), a
long drag of P0 says so, a dropdown gives the keys back once an option is chosen, and at device
scale 2 the first view still sits in the part of the window the panel leaves free.

One server on one store for all of it; two pages (device scale 1 and 2).
"""

from __future__ import annotations

import re
import time
from pathlib import Path

import numpy as np
import pytest

from annotator.app.labeling import LabelingApp
from annotator.app.wording import desktop_text
from annotator.geometry import quaternion_to_matrix
from annotator.store import LabelStore
from annotator.store.cloud_import import import_clouds
from viser_client import CHROMIUM, CHROMIUM_ARGS, dismiss_notices, eventually

pytestmark = [pytest.mark.browser, pytest.mark.timeout(300)]

PANEL_PX = 400  # viser's control panel, on the right (annotator.app.views.PANEL_WIDTH_PX)
TARGETS = 2


@pytest.fixture(scope="module")
def ears_app(shared_data: Path, tmp_path_factory):
    """Twelve real ears with the expert's planes; the first three withheld (to be labeled)."""
    path = tmp_path_factory.mktemp("ears") / "ears.h5"
    import_clouds(sorted((shared_data / "real_ears").glob("ear_*.ply"))[:12], path, annotator="expert")
    targets = []
    with LabelStore(path) as s:
        for fid in s.frame_ids()[:TARGETS]:
            (d,) = s.demonstrations(frame_id=fid)
            targets.append((fid, np.asarray(d.p0, float)))
            s.add_demonstration(fid, d.roi_id, None, None, annotator="expert", round=1, status="deleted")
    app = LabelingApp(path, "alice", 1, port=0)
    yield app, targets
    app.stop()


@pytest.fixture(scope="module")
def browser():
    if not CHROMIUM.exists():
        pytest.skip("/usr/bin/chromium is missing: install Debian's chromium (make test does, with apt)")
    sync_api = pytest.importorskip("playwright.sync_api", reason="playwright (python) is not installed")
    with sync_api.sync_playwright() as pw:
        b = pw.chromium.launch(executable_path=str(CHROMIUM), headless=True, args=CHROMIUM_ARGS)
        yield b
        b.close()


def _open_page(browser, app: LabelingApp, scale: float):
    before = set(app.clients)
    page = browser.new_page(viewport={"width": 1280, "height": 800}, device_scale_factor=scale)
    page.goto(app.url())
    page.get_by_text(re.compile(r"Frame \d+ /")).first.wait_for(timeout=90_000)
    desk = eventually(lambda: next((app.clients[k] for k in app.clients if k not in before), None), timeout=30, what="the session")
    eventually(lambda: desk.state is not None, timeout=30, what="the first frame")
    desk.wait_idle()
    dismiss_notices(page, timeout_ms=90_000)  # (a loaded machine animates slowly) "software WebGL" notice: not part of the app
    return page, desk


def _px(desk, point: np.ndarray) -> np.ndarray:
    """A world point -> CSS pixel of the 1280x800 canvas, through the camera the browser reported."""
    cam = desk.client.camera
    rot = quaternion_to_matrix(np.asarray(cam.wxyz, dtype=np.float64))
    pc = rot.T @ (np.asarray(point, dtype=np.float64) - np.asarray(cam.position, dtype=np.float64))
    f = 400.0 / np.tan(cam.fov / 2.0)
    return np.array([640.0 + f * pc[0] / pc[2], 400.0 + f * pc[1] / pc[2]])


def _settled(desk) -> None:
    """The view the server last set is the one the browser shows (it animates there)."""
    eventually(lambda: desk.camera.last_view is not None
               and np.linalg.norm(np.asarray(desk.client.camera.position) - desk.camera.last_view.position) < 1e-4,
               timeout=20, what="the view")
    time.sleep(0.5)


def test_clicks_on_the_experts_cut_point_reach_the_cloud_and_the_keys_come_back(ears_app, browser):
    """Finding 5: viser's gizmo sat at the ROI centre, where the cut goes on an ear crop, drawn
    over everything: a click on the expert's cut point grabbed an arrow and placed nothing, and
    a click right on the tool never reached the cloud. Finding 9: the frame list's filter kept
    the keyboard (U typed "u")."""
    app, targets = ears_app
    page, desk = _open_page(browser, app, 1.0)
    for fid, expert_p0 in targets:
        desk.submit(desk.do, desk.session.open, app.workspace.order.index(fid))
        eventually(lambda: desk.state.frame_id == fid, what=f"{fid} open")
        _settled(desk)
        aim = _px(desk, expert_p0)
        for attempt in ("on the cut point", "again, right on the tool now there"):
            n = len(desk.click_ms)
            page.mouse.click(float(aim[0]), float(aim[1]))
            eventually(lambda: len(desk.click_ms) == n + 1, what=f"{fid}: the click {attempt} reaching the cloud")
            desk.wait_idle()
            st = desk.state
            assert st.tool_placed, f"{fid}: the click {attempt} placed nothing: {[desktop_text(m) for m in st.messages]}"
            # P0 is under the pointer, on the ray through the expert's cut point (to the
            # whole pixel chromium clicks), at the depth of a cloud point the ray passed.
            cam = np.asarray(desk.client.camera.position)
            ray = (expert_p0 - cam) / np.linalg.norm(expert_p0 - cam)
            rel = st.tool_p0 - cam
            assert np.linalg.norm(rel - (rel @ ray) * ray) <= 0.002
            assert np.min(np.linalg.norm(st.frame.points - st.tool_p0, axis=1)) <= 3.0 * st.frame.spacing + 1e-6
    # A long drag of the P0 dot says how far it moved P0.
    p0 = desk.state.tool_p0.copy()
    start = _px(desk, p0)
    page.mouse.move(float(start[0]), float(start[1]))
    page.mouse.down()
    for i in range(1, 11):
        page.mouse.move(float(start[0] + 15 * i), float(start[1]))
        time.sleep(0.03)
    time.sleep(0.15)
    page.mouse.up()
    page.get_by_text("that drag moved P0 of roi0 by").first.wait_for(timeout=20_000)
    assert np.linalg.norm(desk.state.tool_p0 - p0) > 0.03
    # The frame list's filter: choose "unlabeled", then U goes to the next such frame at once.
    page.get_by_text("Frame list").first.click()
    show = page.locator(f"input[id='{desk.frame_list.filter._impl.uuid}']")  # viser gives the select its uuid
    show.click()
    page.get_by_role("option", name="unlabeled").first.click()
    eventually(lambda: desk.frame_list.filter.value == "unlabeled", what="the filter set")
    index = desk.state.index
    time.sleep(0.3)
    page.keyboard.press("u")
    eventually(lambda: desk.state.index != index, timeout=20, what="U to the next unlabeled frame")
    assert show.input_value() == "unlabeled"  # nothing typed into the dropdown
    page.close()


def test_at_device_scale_2_the_first_view_sits_in_the_free_part(ears_app, browser):
    """Finding 7: the camera reports its image in device pixels; the panel's share was taken
    from them, so at device scale 2 (or when viser lowered its resolution) the fitted view
    slid under the panel."""
    app, _targets = ears_app
    page, desk = _open_page(browser, app, 2.0)
    assert desk.camera.dpr == 2.0 and desk.client.camera.image_width == 2560  # pinned, and told
    desk.submit(desk.camera.preset, "sensor")
    _settled(desk)
    x, y = _px(desk, desk.state.crop_center)
    free_mid = (1280 - PANEL_PX) / 2.0
    assert abs(x - free_mid) < 25 and abs(y - 400) < 25, f"the ROI's centre at ({x:.0f}, {y:.0f}) px"
    page.close()  # (no screenshot: 2560 x 1600 in software GL takes longer than the check)
