"""Label in VR without a headset: Debian chromium, Meta's emulated Quest 3 (npm ``iwer``,
installed into the page with ``add_init_script``) and the real VR server on a real store.

Enter VR, move the right controller to the tool, squeeze, move it by a known offset and turn it
by a known angle, release, pull the trigger: the store holds the label we expect (P0 within
1 mm, nz within 0.5 deg), by the right annotator and round, with VR provenance. A goes to the
next frame; X back, autosaving an edit; a round-2 page receives nothing of round 1; every
request of the page goes to our own server. Leaves screenshots in test-artifacts/
(docs/img/vr_emulated.png and docs/img/vr_fallback.png are copies). The frames are the
committed sample's cut to 0.3 m round their ROIs: in the emulated headset chromium draws every
XR frame on the CPU, and a few thousand points draw many times faster than the whole cloud.
"""

from __future__ import annotations

import json
import math
import shutil
from pathlib import Path

import numpy as np
import pytest

from annotator.labeling.workspace import LabelingWorkspace
from annotator.app.vr.server import CLOUD_MAGIC, VRFrontEnd, decode_cloud
from annotator.store import LabelStore
from test_vr_server import _store, cropped
from viser_client import CHROMIUM, CHROMIUM_ARGS

REPO = Path(__file__).resolve().parent.parent
SAMPLE = REPO / "datasets" / "sample" / "sample.h5"
IWER = REPO / "node_modules" / "iwer" / "build" / "iwer.min.js"
ANNOTATOR = "vr-expert"
CROP_M = 0.3  # the frames are cut to this radius round their ROIs (test_vr_server.cropped)

pytestmark = [pytest.mark.browser, pytest.mark.timeout(400)]  # a hang guard; includes waiting for the browser lock (conftest)

# The emulated headset, installed before the page's own scripts run.
INSTALL_IWER = """
window.__xr = new IWER.XRDevice(IWER.metaQuest3, { stereoEnabled: true });
window.__xr.installRuntime({ forceInstall: true });
"""


def _need_browser():
    if not CHROMIUM.exists():
        pytest.skip("/usr/bin/chromium is missing: install Debian's chromium (make test does, with apt)")
    if not IWER.exists():
        if shutil.which("node") is None or shutil.which("npm") is None:
            pytest.skip("node/npm are missing, so the emulated headset (npm iwer) cannot be installed")
        pytest.fail(f"{IWER} is missing: run `npm ci` in the repository (make test does)")
    return pytest.importorskip("playwright.sync_api", reason="playwright (python) is not installed")


def _m4(a) -> np.ndarray:
    """three.js Matrix4.toArray() (column-major) -> (4,4)."""
    return np.asarray(a, dtype=np.float64).reshape(4, 4).T


def _quat_mul(a, b):
    """Hamilton product of (x, y, z, w) quaternions."""
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return (aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw, aw * bw - ax * bx - ay * by - az * bz)


def _rot_y(deg: float) -> np.ndarray:
    t = math.radians(deg)
    return np.array([[math.cos(t), 0, math.sin(t)], [0, 1, 0], [-math.sin(t), 0, math.cos(t)]])


def _angle_deg(a, b) -> float:
    a, b = np.asarray(a, float), np.asarray(b, float)
    return math.degrees(math.acos(np.clip(a @ b / np.linalg.norm(a) / np.linalg.norm(b), -1, 1)))


class Page:
    """A chromium page on the VR server, recording its requests and what its websocket receives."""

    def __init__(self, browser, url: str, xr: bool, viewport=(640, 360), stereo: bool = True):
        self.page = browser.new_page(viewport={"width": viewport[0], "height": viewport[1]})
        self.requests: list[str] = []
        self.ws_urls: list[str] = []
        self.received: list[str | bytes] = []
        self.errors: list[str] = []
        self.page.on("request", lambda r: self.requests.append(r.url))
        self.page.on("pageerror", lambda e: self.errors.append(str(e)))
        self.page.on("websocket", self._on_ws)
        if xr:
            self.page.add_init_script(path=str(IWER))
            self.page.add_init_script(script=INSTALL_IWER.replace("stereoEnabled: true", f"stereoEnabled: {str(stereo).lower()}"))
        self.page.goto(url)
        self.wait("() => window.annotatorVR && window.annotatorVR.state && window.annotatorVR.pointCount > 0")

    def _on_ws(self, ws) -> None:
        self.ws_urls.append(ws.url)
        ws.on("framereceived", lambda payload: self.received.append(payload))

    def js(self, expr: str, arg=None):
        return self.page.evaluate(expr, arg)

    def wait(self, fn: str, arg=None, timeout: float = 30_000):
        # A function (not a bare expression): the page's CSP forbids eval.
        return self.page.wait_for_function(fn, arg=arg, timeout=timeout)

    def frames(self, n: int = 4) -> None:
        """Let the page run ``n`` more animation frames (in VR, poses and buttons are read once
        per frame)."""
        k = self.js("() => window.annotatorVR.ticks")
        self.wait("(k) => window.annotatorVR.ticks > k", k + n)

    @property
    def state(self) -> dict:
        return self.js("() => window.annotatorVR.state")

    def enter_vr(self) -> None:
        self.wait("() => !document.getElementById('enter').disabled")
        self.page.click("#enter")
        self.wait("() => window.annotatorVR.presenting")
        self.frames()

    def set_controller(self, hand: str, pos, quat=None) -> None:
        self.js(
            """([hand, p, q]) => {
                const c = window.__xr.controllers[hand];
                c.position.set(p[0], p[1], p[2]);
                if (q) c.quaternion.set(q[0], q[1], q[2], q[3]);
            }""",
            [hand, list(map(float, pos)), None if quat is None else list(map(float, quat))],
        )
        self.frames()

    def button(self, hand: str, button: str, value: float) -> None:
        self.js("([h, b, v]) => window.__xr.controllers[h].updateButtonValue(b, v)", [hand, button, value])
        self.frames()

    def press(self, hand: str, button: str) -> None:
        self.button(hand, button, 1.0)
        self.button(hand, button, 0.0)

    def controller(self, hand: str) -> tuple[np.ndarray, tuple]:
        p, q = self.js(
            """(h) => { const c = window.__xr.controllers[h];
                return [[c.position.x, c.position.y, c.position.z],
                        [c.quaternion.x, c.quaternion.y, c.quaternion.z, c.quaternion.w]]; }""", hand)
        return np.asarray(p, float), tuple(q)

    def put_grip(self, hand: str, target, quat) -> None:
        """Move the controller so that its grip (what the hand holds; IWER adds a grip offset to
        the controller's pose) is at ``target`` (world, m), turned by ``quat``."""
        target = np.asarray(target, float)
        c, q = self.controller(hand)
        if np.abs(np.subtract(q, quat)).max() > 1e-12:
            self.set_controller(hand, c, quat)
        g = _m4(self.js("(h) => window.annotatorVR.gripMatrixWorld(h)", hand))[:3, 3]
        self.set_controller(hand, target - (g - c), quat)  # the offset turns with the controller only
        g = _m4(self.js("(h) => window.annotatorVR.gripMatrixWorld(h)", hand))[:3, 3]
        assert np.linalg.norm(g - target) < 1e-5, (g, target)

    def states_received(self) -> list[dict]:
        out = []
        for m in self.received:
            if isinstance(m, str):
                msg = json.loads(m)
                if msg.get("type") == "state":
                    out.append(msg)
        return out

    def grab_and_move(self, hand: str, offset, turn_deg: float):
        """Controller to the tool, squeeze, move by ``offset`` (m, world) and turn by
        ``turn_deg`` about the world's vertical through the controller, release. Returns the
        tool's expected (P0, nz) in the cloud's camera frame, from the tool pose the page was
        sent and the cloud's placement (independently of the page's grab code)."""
        st = self.state
        w = _m4(self.js("() => window.annotatorVR.cloudMatrixWorld()"))
        p_w = (w @ np.r_[st["tool_p0"], 1.0])[:3]
        z_w = w[:3, :3] @ np.asarray(st["tool_nz"])
        _, q0 = self.controller(hand)
        self.put_grip(hand, p_w + np.array([0.0, 0.0, 0.03]), q0)  # the hand at the tool, 3 cm from P0
        c, _ = self.controller(hand)
        self.button(hand, "squeeze", 1.0)
        self.wait("() => window.annotatorVR.grabbingTool")
        half = math.radians(turn_deg) / 2
        q1 = _quat_mul((0.0, math.sin(half), 0.0, math.cos(half)), q0)
        d = np.asarray(offset, float)
        self.set_controller(hand, c + d, q1)
        n_sent = len(self.js("() => window.annotatorVR.sent"))
        self.button(hand, "squeeze", 0.0)
        self.wait("() => !window.annotatorVR.grabbingTool")
        self.wait("(n) => window.annotatorVR.sent.length > n", n_sent)
        r = _rot_y(turn_deg)
        p_w1 = c + d + r @ (p_w - c)
        z_w1 = r @ z_w
        p_cam = (np.linalg.inv(w) @ np.r_[p_w1, 1.0])[:3]
        nz_cam = w[:3, :3].T @ z_w1
        return p_cam, nz_cam / np.linalg.norm(nz_cam)


def _latest(ws: LabelingWorkspace, fid: str, roi: str, annotator: str, round: int):
    with ws.lock:
        return ws.store.latest(fid, roi, annotator, round)


def _only_own_server(page: Page, base: str) -> None:
    ws_base = base.replace("http://", "ws://", 1)
    foreign = [u for u in page.requests if not (u.startswith(base) or u.startswith(("data:", "blob:")))]
    foreign += [u for u in page.ws_urls if not u.startswith(ws_base)]
    assert not foreign, f"the page reached beyond its server: {foreign}"
    assert page.requests and page.ws_urls


def test_vr_label_with_emulated_quest(tmp_path: Path, artifacts_dir: Path):
    sync_api = _need_browser()
    path = tmp_path / "vr.h5"
    ids = _store(path, crop_m=CROP_M)
    ws = LabelingWorkspace(path, round=1)
    vr = VRFrontEnd(ws, ANNOTATOR).start()
    try:
        with sync_api.sync_playwright() as pw:
            browser = pw.chromium.launch(executable_path=str(CHROMIUM), headless=True, args=CHROMIUM_ARGS)
            try:
                # Without a headset: the 3D view, and a disabled Enter VR button that says why.
                plain = Page(browser, vr.url(), xr=False)
                assert plain.page.locator("#enter").is_disabled()
                why = plain.page.locator("#why").text_content()
                assert "immersive-vr" in why or "WebXR" in why, why
                plain.frames()
                plain.page.screenshot(path=str(artifacts_dir / "vr_fallback.png"))
                _only_own_server(plain, vr.url())
                plain.page.close()

                p = Page(browser, vr.url(), xr=True)
                st = p.state
                assert st["frame_id"] == ids[0] and st["round"] == 1 and st["annotator"] == ANNOTATOR
                roi = st["selected"]
                assert roi is not None and not st["tool_placed"]
                # The cloud the page received is the frame's, point for point.
                cloud = next(m for m in p.received if isinstance(m, bytes))
                assert cloud[:4] == CLOUD_MAGIC
                pts, _, _ = decode_cloud(cloud)
                np.testing.assert_array_equal(pts, ws.frames.prepared(ids[0]).points)
                p.enter_vr()

                expect_p0, expect_nz = p.grab_and_move("right", (0.04, -0.03, 0.05), 30.0)
                p.wait("() => window.annotatorVR.state.dirty")
                assert _latest(ws, ids[0], roi, ANNOTATOR, 1) is None  # moved, not saved yet
                p.page.screenshot(path=str(artifacts_dir / "vr_emulated.png"))
                p.press("right", "trigger")
                p.wait("(r) => window.annotatorVR.state.rois.find(x => x.roi_id === r).status === 'ok'", roi)

                demo = _latest(ws, ids[0], roi, ANNOTATOR, 1)
                assert demo is not None and demo.status == "ok"
                err_mm = float(np.linalg.norm(demo.p0 - expect_p0)) * 1000
                err_deg = _angle_deg(demo.nz, expect_nz)
                assert err_mm < 1.0, f"P0 {demo.p0} is {err_mm:.3f} mm from the expected {expect_p0}"
                assert err_deg < 0.5, f"nz {demo.nz} is {err_deg:.3f} deg from the expected {expect_nz}"
                # the move was real: 30 deg turn, several cm
                assert _angle_deg(demo.nz, st["tool_nz"]) > 10
                assert demo.annotator == ANNOTATOR and demo.round == 1
                assert "vr" in demo.provenance, demo.provenance

                # A: next frame (a new cloud arrives)
                clouds = p.js("() => window.annotatorVR.cloudsReceived")
                p.press("right", "a-button")
                p.wait("() => window.annotatorVR.state.index === 1")
                p.wait("(n) => window.annotatorVR.cloudsReceived > n", clouds)
                assert p.state["frame_id"] == ids[1]
                roi2 = p.state["selected"]
                np.testing.assert_allclose(_m4(p.js("() => window.annotatorVR.worldMatrix()")), np.eye(4), atol=1e-12)

                # The left grip away from the tool moves and turns the world, rigidly.
                w0 = _m4(p.js("() => window.annotatorVR.worldMatrix()"))
                c, q0 = p.controller("left")
                p.button("left", "squeeze", 1.0)
                assert not p.js("() => window.annotatorVR.grabbingTool")
                d, turn = np.array([0.1, 0.05, -0.08]), 25.0
                half = math.radians(turn) / 2
                p.set_controller("left", c + d, _quat_mul((0.0, math.sin(half), 0.0, math.cos(half)), q0))
                p.button("left", "squeeze", 0.0)
                m = np.eye(4)
                m[:3, :3] = _rot_y(turn)
                m[:3, 3] = c + d - _rot_y(turn) @ c
                np.testing.assert_allclose(_m4(p.js("() => window.annotatorVR.worldMatrix()")), m @ w0, atol=1e-5)
                # Both grips (away from the tool) scale it about their midpoint.
                w1 = _m4(p.js("() => window.annotatorVR.worldMatrix()"))
                left, right = np.array([-0.2, 1.2, -0.1]), np.array([0.2, 1.2, -0.1])
                p.set_controller("left", left)
                p.set_controller("right", right)
                g0 = [_m4(p.js("(h) => window.annotatorVR.gripMatrixWorld(h)", h))[:3, 3] for h in ("left", "right")]
                p.button("left", "squeeze", 1.0)
                p.button("right", "squeeze", 1.0)
                assert not p.js("() => window.annotatorVR.grabbingTool")
                p.set_controller("left", left - [0.1, 0, 0])
                p.set_controller("right", right + [0.1, 0, 0])
                g1 = [_m4(p.js("(h) => window.annotatorVR.gripMatrixWorld(h)", h))[:3, 3] for h in ("left", "right")]
                p.button("left", "squeeze", 0.0)
                p.button("right", "squeeze", 0.0)
                # (the grip points are IWER's controller poses plus its grip offset)
                scale = np.linalg.norm(g1[1] - g1[0]) / np.linalg.norm(g0[1] - g0[0])
                mid0, mid1 = (g0[0] + g0[1]) / 2, (g1[0] + g1[1]) / 2
                assert scale > 1.3
                s = np.eye(4)
                s[:3, :3] *= scale
                s[:3, 3] = mid1 - scale * mid0
                np.testing.assert_allclose(_m4(p.js("() => window.annotatorVR.worldMatrix()")), s @ w1, atol=1e-5)

                # In the moved and scaled world, move the tool on frame 2; the label is still in
                # the camera frame. Then X (previous frame) without saving: autosaved.
                p2, nz2 = p.grab_and_move("right", (-0.02, 0.02, 0.0), -20.0)
                p.wait("() => window.annotatorVR.state.dirty")
                assert _latest(ws, ids[1], roi2, ANNOTATOR, 1) is None
                p.press("left", "x-button")
                p.wait("() => window.annotatorVR.state.index === 0")
                auto = _latest(ws, ids[1], roi2, ANNOTATOR, 1)
                assert auto is not None and auto.status == "ok"
                assert float(np.linalg.norm(auto.p0 - p2)) < 1e-3 and _angle_deg(auto.nz, nz2) < 0.5

                assert not p.errors, p.errors
                _only_own_server(p, vr.url())
            finally:
                browser.close()
    finally:
        vr.stop()
        ws.close()


def test_vr_round2_page_receives_no_round1_label(tmp_path: Path):
    sync_api = _need_browser()
    path = tmp_path / "vr2.h5"
    ids = _store(path, crop_m=CROP_M)
    # Round-1 labels by this annotator (and by another) on every ROI.
    planted = []
    with LabelStore(path) as s:
        for fid in ids:
            for roi in s.rois(fid):
                p0 = np.asarray(roi.center, float) + np.array([0.0123, -0.0045, 0.0067])
                nz = np.array([0.28, -0.6, -0.75]) / np.linalg.norm([0.28, -0.6, -0.75])
                for who in (ANNOTATOR, "someone-else"):
                    s.add_demonstration(fid, roi.roi_id, p0, nz, annotator=who, round=1, status="ok", provenance="test")
                planted.append(p0)
    ws = LabelingWorkspace(path, round=2, seed=3)
    vr = VRFrontEnd(ws, ANNOTATOR).start()
    try:
        with sync_api.sync_playwright() as pw:
            browser = pw.chromium.launch(executable_path=str(CHROMIUM), headless=True, args=CHROMIUM_ARGS)
            try:
                p = Page(browser, vr.url(), xr=True)
                p.enter_vr()
                seen = {p.state["frame_id"]}
                p.press("right", "a-button" if p.state["index"] == 0 else "x-button")
                p.wait("(f) => window.annotatorVR.state.frame_id !== f", next(iter(seen)))
                seen.add(p.state["frame_id"])
                assert seen == set(ids)
                states = p.states_received()
                assert len(states) >= 2
                for st in states:
                    assert st["round"] == 2 and st["annotator"] == ANNOTATOR
                    assert not st["tool_placed"], st
                    assert all(r["status"] is None for r in st["rois"]), st["rois"]
                    for q in planted:
                        assert st["tool_p0"] is None or np.linalg.norm(np.asarray(st["tool_p0"]) - q) > 1e-3
                # No number of a round-1 plane appears anywhere in what the page received.
                text = " ".join(m for m in p.received if isinstance(m, str))
                for q in planted:
                    for x in q:
                        assert repr(float(x)) not in text

                # The other buttons, and the session's messages on the panel.
                p.press("right", "trigger")  # nothing placed yet
                p.wait("() => document.getElementById('info').textContent.includes('place the tool on')")
                fid, roi = p.state["frame_id"], p.state["selected"]
                p.grab_and_move("right", (0.01, 0.0, 0.02), 10.0)
                p.press("right", "b-button")  # B: unsure
                p.wait("(r) => window.annotatorVR.state.rois.find(x => x.roi_id === r).status === 'unsure'", roi)
                d = _latest(ws, fid, roi, ANNOTATOR, 2)
                assert d.status == "unsure" and d.round == 2 and "vr" in d.provenance
                p.press("right", "thumbstick")  # undo the save
                p.wait("(r) => window.annotatorVR.state.rois.find(x => x.roi_id === r).status === null", roi)
                assert _latest(ws, fid, roi, ANNOTATOR, 2).status == "deleted"
                p.press("left", "thumbstick")  # left stick press: next unlabeled frame
                p.wait("(f) => window.annotatorVR.state.frame_id !== f", fid)
                assert not p.errors, p.errors
                _only_own_server(p, vr.url())
            finally:
                browser.close()
    finally:
        vr.stop()
        ws.close()


def test_vr_trigger_adds_an_roi_where_the_ray_meets_the_cloud(tmp_path: Path):
    sync_api = _need_browser()
    path = tmp_path / "noroi.h5"
    with LabelStore(path) as out, LabelStore(SAMPLE, readonly=True) as src:
        first = src.frame_ids()[0]
        frame = cropped(src.load_frame(first), [r.center for r in src.rois(first)], CROP_M)
        fid = out.add_frame(frame, frame_id="bare")  # no ROI
    ws = LabelingWorkspace(path)
    pts = ws.frames.prepared(fid).points.astype(np.float64)
    # a point on the surface the sensor saw: nearest to the sensor near the cloud's middle
    mid = np.median(pts, axis=0)
    near = np.linalg.norm(pts[:, :2] - mid[:2], axis=1) < 0.01
    target = pts[near][np.argmin(pts[near][:, 2])]
    vr = VRFrontEnd(ws, ANNOTATOR).start()
    try:
        with sync_api.sync_playwright() as pw:
            browser = pw.chromium.launch(executable_path=str(CHROMIUM), headless=True, args=CHROMIUM_ARGS)
            try:
                p = Page(browser, vr.url(), xr=True)
                assert p.state["selected"] is None and p.state["rois"] == []
                p.wait("() => document.getElementById('info').textContent.includes('no ROI')")
                p.enter_vr()
                w = _m4(p.js("() => window.annotatorVR.cloudMatrixWorld()"))
                t_w = (w @ np.r_[target, 1.0])[:3]
                # aim the right controller's ray (its -z; IWER's pose is the target-ray pose)
                # at the point from 30 cm towards the user (+z in the world)
                p.set_controller("right", t_w + [0.0, 0.0, 0.3], (0.0, 0.0, 0.0, 1.0))
                p.press("right", "trigger")
                p.wait("() => window.annotatorVR.state.selected !== null")
                st = p.state
                assert len(st["rois"]) == 1 and st["dirty"] and st["tool_placed"]
                assert np.linalg.norm(np.asarray(st["tool_p0"]) - target) < 0.005
                p.press("right", "trigger")  # now: save
                p.wait("() => !window.annotatorVR.state.dirty")
                d = _latest(ws, fid, st["selected"], ANNOTATOR, 1)
                assert d is not None and d.status == "ok"
                np.testing.assert_allclose(d.p0, st["tool_p0"], atol=1e-9)
                assert not p.errors, p.errors
                _only_own_server(p, vr.url())
            finally:
                browser.close()
    finally:
        vr.stop()
        ws.close()
