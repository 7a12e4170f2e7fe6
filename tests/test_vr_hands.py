"""The expert's hands in VR (issue 23), in Debian chromium with Meta's emulated Quest 3 (npm
``iwer``) against the real VR server and a real store: the scissors grabbed by the handle, both
ears of a frame labeled (the right stick switches ROIs), the point size, and a model's suggestion
accepted with the trigger, skip and unsure, each answered in the headset's own words.

The frames are the committed sample's, cut to 0.3 m round their ROIs (test_vr_server.cropped):
SwiftShader draws a few thousand points many times faster than the whole cloud, and the tests
wait on XR frames. One browser serves the module; one page (and
server) serves them all, each test starting from the frame it needs.
Screenshots go to test-artifacts/ (docs/img/vr_handle_grab.png and vr_both_ears.png are copies).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from annotator.app.vr.server import VRFrontEnd
from annotator.labeling.workspace import LabelingWorkspace
from annotator.model.suggest import Suggestion
from annotator.store import LabelStore
from test_vr_browser import ANNOTATOR, CROP_M, Page, _angle_deg, _latest, _m4, _need_browser, _only_own_server, _quat_mul
from test_vr_server import _store
from viser_client import CHROMIUM, CHROMIUM_ARGS

pytestmark = [pytest.mark.browser, pytest.mark.timeout(400)]  # a hang guard; includes waiting for the browser lock (conftest)

# A point on the scissors 25 cm behind P0, in the tool's frame (-x runs back along the tool to
# the handle; annotator/assets/make_scissor_mesh.py): inside the hydraulic body, in front of the
# grip handle, and twice the old 12 cm grab radius from P0.
HANDLE = np.array([-0.25, 0.0, 0.0])


@pytest.fixture(scope="module")
def browser():
    sync_api = _need_browser()
    with sync_api.sync_playwright() as pw:
        b = pw.chromium.launch(executable_path=str(CHROMIUM), headless=True, args=CHROMIUM_ARGS)
        yield b
        b.close()


class Hands(Page):
    """A Page with the controls these tests use: one eye at 960x540 (SwiftShader draws every XR
    frame on the CPU), two frames per step (a button or pose set now is read on the next one)."""

    def __init__(self, browser, url: str):
        super().__init__(browser, url, xr=True, viewport=(640, 360), stereo=False)

    def frames(self, n: int = 2) -> None:
        super().frames(n)

    def stick(self, hand: str, x: float, y: float) -> None:
        """Flick the thumbstick to (x, y) and back to the centre."""
        for v in ((x, y), (0.0, 0.0)):
            self.js("([h, x, y]) => window.__xr.controllers[h].updateAxes('thumbstick', x, y)", [hand, *v])
            self.frames()

    def goto(self, index: int) -> None:
        while self.state["index"] != index:
            i = self.state["index"]
            self.press("right" if i < index else "left", "a-button" if i < index else "x-button")
            self.wait("(i) => window.annotatorVR.state.index !== i", i)

    def look_from(self, pos, pitch_deg: float = 0.0) -> None:
        """Put the headset at ``pos`` (world, m), looking along -z tilted down by ``pitch_deg``."""
        h = math.radians(-pitch_deg) / 2
        self.js("([p, q]) => { window.__xr.position.set(...p); window.__xr.quaternion.set(...q); }",
                [list(map(float, pos)), [math.sin(h), 0.0, 0.0, math.cos(h)]])
        self.frames()

    def tool_world(self) -> np.ndarray:
        return _m4(self.js("() => window.annotatorVR.toolMatrixWorld()"))

    def hold(self, hand: str, at_tool, offset, axis, turn_deg: float, shot: Path | None = None):
        """Grip the tool at ``at_tool`` (its own frame, m), move the controller by ``offset``
        (world, m) and turn it by ``turn_deg`` about the world ``axis`` through the controller
        (a screenshot to ``shot`` while still holding it), release. Returns the (P0, nz) the motion implies, in the cloud's camera frame, computed
        from the controller's motion and the cloud's placement, independently of the page."""
        t = self.tool_world()
        p_w, z_w = t[:3, 3], t[:3, 2] / np.linalg.norm(t[:3, 2])
        _, q0 = self.controller(hand)
        self.put_grip(hand, (t @ np.r_[at_tool, 1.0])[:3], q0)
        assert self.js("(h) => window.annotatorVR.toolDistance(h)", hand) < 0.04
        self.wait("() => window.annotatorVR.toolLit")
        self.button(hand, "squeeze", 1.0)
        self.wait("() => window.annotatorVR.grabbingTool")
        c, _ = self.controller(hand)
        axis = np.asarray(axis, float) / np.linalg.norm(axis)
        half = math.radians(turn_deg) / 2
        self.set_controller(hand, c + offset, _quat_mul((*(math.sin(half) * axis), math.cos(half)), q0))
        if shot is not None:
            head = self.js("() => { const d = window.__xr, p = d.position, q = d.quaternion; "
                           "return [[p.x, p.y, p.z], [q.x, q.y, q.z, q.w]]; }")
            self.look_from((0.05, 1.45, -0.2), 15.0)
            self.page.screenshot(path=str(shot))
            self.js("([p, q]) => { window.__xr.position.set(...p); window.__xr.quaternion.set(...q); }", head)
        n_sent = len(self.js("() => window.annotatorVR.sent"))
        self.button(hand, "squeeze", 0.0)
        self.wait("() => !window.annotatorVR.grabbingTool")
        self.wait("(n) => window.annotatorVR.sent.length > n", n_sent)
        r = _rotation(axis, turn_deg)
        w = _m4(self.js("() => window.annotatorVR.cloudMatrixWorld()"))
        p_cam = (np.linalg.inv(w) @ np.r_[c + offset + r @ (p_w - c), 1.0])[:3]
        nz_cam = w[:3, :3].T @ (r @ z_w)
        return p_cam, nz_cam / np.linalg.norm(nz_cam), z_w

    def saved(self, roi: str) -> None:
        self.wait("(r) => window.annotatorVR.state.rois.find(x => x.roi_id === r).status === 'ok'", roi)


def _rotation(axis, deg: float) -> np.ndarray:
    """Rotation matrix about the unit ``axis`` by ``deg`` (Rodrigues)."""
    x, y, z = axis
    k = np.array([[0, -z, y], [z, 0, -x], [-y, x, 0]])
    t = math.radians(deg)
    return np.eye(3) + math.sin(t) * k + (1 - math.cos(t)) * k @ k


def _check(ws, fid, roi, expect_p0, expect_nz, round=1):
    d = _latest(ws, fid, roi, ANNOTATOR, round)
    assert d is not None and d.status == "ok" and "vr" in d.provenance, d
    err_mm = float(np.linalg.norm(d.p0 - expect_p0)) * 1000
    err_deg = _angle_deg(d.nz, expect_nz)
    assert err_mm < 1.0, f"{roi}: P0 {d.p0} is {err_mm:.3f} mm from the expected {expect_p0}"
    assert err_deg < 0.5, f"{roi}: nz {d.nz} is {err_deg:.3f} deg from the expected {expect_nz}"
    return d


@pytest.fixture(scope="module")
def hands(browser, tmp_path_factory):
    path = tmp_path_factory.mktemp("vr_hands") / "ears.h5"
    ids = _store(path, n=3, crop_m=CROP_M)
    with LabelStore(path, readonly=True) as s:  # the third frame opens at a model's suggestions
        sug = {(ids[2], r.roi_id): Suggestion(np.asarray(r.center, float), np.array([0.0, 0.6, -0.8]), 0.002, 1.5, "m1")
               for r in s.rois(ids[2])}
    ws = LabelingWorkspace(path, round=1, suggestions=sug)
    vr = VRFrontEnd(ws, ANNOTATOR).start()
    try:
        p = Hands(browser, vr.url())
        p.enter_vr()
        yield p, ws, ids
        assert not p.errors, p.errors
        _only_own_server(p, vr.url())
        p.page.close()
    finally:
        vr.stop()
        ws.close()


def test_vr_grab_by_the_handle(hands, artifacts_dir: Path):
    """Grip 25 cm behind P0, move 5 cm and turn 20 degrees, trigger: the label is where the
    motion put the tool (1 mm / 0.5 deg); the scissors glow while the hand is in reach."""
    p, ws, ids = hands
    p.goto(0)
    roi = p.state["selected"]
    t = p.tool_world()
    handle = (t @ np.r_[HANDLE, 1.0])[:3]
    assert abs(np.linalg.norm(handle - t[:3, 3]) - 0.25) < 1e-6  # the world is at 1:1
    _, q0 = p.controller("right")
    p.put_grip("right", handle + [0.0, 0.25, 0.0], q0)  # 25 cm above the body: out of reach
    p.wait("() => !window.annotatorVR.toolLit")
    # turn about a horizontal axis across the tool's nz, so that nz itself turns by 20 degrees
    z_w = t[:3, 2]
    axis = np.cross(z_w, [0.0, 1.0, 0.0])
    move = np.array([0.03, 0.0, -0.04])  # 5 cm
    expect_p0, expect_nz, z0 = p.hold("right", HANDLE, move, axis, 20.0, shot=artifacts_dir / "vr_handle_grab.png")
    assert p.state["dirty"] and p.state["tool_placed"]
    p.press("right", "trigger")
    p.saved(roi)
    d = _check(ws, ids[0], roi, expect_p0, expect_nz)
    w = _m4(p.js("() => window.annotatorVR.cloudMatrixWorld()"))
    assert abs(_angle_deg(d.nz, w[:3, :3].T @ z0) - 20.0) < 0.5  # the turn was real
    start_p0 = (np.linalg.inv(w) @ np.r_[t[:3, 3], 1.0])[:3]
    assert np.linalg.norm(d.p0 - start_p0) > 0.03  # and so was the move


def test_vr_labels_both_ears(hands, artifacts_dir: Path):
    """Both ROIs of a two-ear frame saved from VR: label one, the right stick selects the other
    (the panel and the ROI tags say which), label it; the left stick sizes the points."""
    p, ws, ids = hands
    p.goto(1)
    st = p.state
    rois = [r["roi_id"] for r in st["rois"]]
    assert len(rois) == 2 and st["selected"] == rois[0]
    for k, roi in enumerate(rois):
        assert p.state["selected"] == roi
        p.wait("(k) => document.getElementById('info').textContent.includes(`ROI ${k + 1} of 2`)", k)
        expect_p0, expect_nz, _ = p.hold("right", (-0.1, 0.0, 0.0), np.array([0.0, 0.02, 0.01]), (0.0, 1.0, 0.0), 15.0)
        p.press("right", "trigger")
        p.saved(roi)
        _check(ws, ids[1], roi, expect_p0, expect_nz)
        if k == 0:
            p.stick("right", 1.0, 0.0)  # next ROI
            p.wait("(r) => window.annotatorVR.state.selected === r", rois[1])
    p.stick("right", -1.0, 0.0)  # and back: both are labeled
    p.wait("(r) => window.annotatorVR.state.selected === r", rois[0])
    with ws.lock:
        assert ws.is_labeled(ids[1], ANNOTATOR)
    # point size: up is bigger, down smaller, and the panel says how big
    size = p.js("() => window.annotatorVR.pointSize")
    p.stick("left", 0.0, -1.0)
    assert p.js("() => window.annotatorVR.pointSize") == pytest.approx(size * 1.25)
    shown = p.js("() => `point size (${(1000 * window.annotatorVR.pointSize).toFixed(1)} mm)`")
    assert shown != "point size (3.0 mm)"
    p.wait("(s) => document.getElementById('info').textContent.includes(s)", shown)
    p.stick("left", 0.0, 1.0)
    assert p.js("() => window.annotatorVR.pointSize") == pytest.approx(size)
    p.set_controller("right", (0.25, 1.1, -0.3))
    p.look_from((0.0, 1.75, -0.45), 50.0)  # from above: both planes face up here
    p.page.screenshot(path=str(artifacts_dir / "vr_both_ears.png"))


def test_vr_suggestion_accept_skip_and_unsure(hands):
    """With a model's suggestions (frame 3): the panel says the pose is suggested and that the
    trigger accepts it; the trigger saves it as accepted; Y skips the other ear; B on a
    suggestion nobody moved is refused in the headset's words; the right stick's press undoes."""
    p, ws, ids = hands
    p.goto(2)
    info = "() => document.getElementById('info').textContent"
    first, second = [r["roi_id"] for r in p.state["rois"]]
    p.wait("() => document.getElementById('info').textContent.includes('suggested by m1 (spread 2.0 mm, 1.5°)')")
    assert "trigger accepts it" in p.js(info)
    p.press("right", "b-button")  # unsure needs a plane someone gave
    p.wait("() => document.getElementById('info').textContent.includes('not marked unsure')")
    text = p.js(info)
    assert "(grip)" in text and "skip (Y)" in text and "click" not in text and "(P)" not in text
    assert _latest(ws, ids[2], first, ANNOTATOR, 1) is None
    p.press("right", "trigger")  # accept
    p.saved(first)
    d = _latest(ws, ids[2], first, ANNOTATOR, 1)
    assert d.provenance == "suggest:m1 accepted"
    np.testing.assert_allclose(d.p0, ws.suggestions[(ids[2], first)].p0, atol=1e-12)
    p.stick("right", 1.0, 0.0)
    p.wait("(r) => window.annotatorVR.state.selected === r", second)
    p.press("left", "y-button")  # skip
    p.wait("(r) => window.annotatorVR.state.rois.find(x => x.roi_id === r).status === 'skip'", second)
    d = _latest(ws, ids[2], second, ANNOTATOR, 1)
    assert d.status == "skip" and not d.has_plane
    p.press("right", "thumbstick")  # undo the skip
    p.wait("(r) => window.annotatorVR.state.rois.find(x => x.roi_id === r).status === null", second)
    p.wait("() => document.getElementById('info').textContent.includes('undid the save of')")
    assert _latest(ws, ids[2], second, ANNOTATOR, 1).status == "deleted"
