"""The review app driven headless: the real viser server on a free port, a websocket client
that speaks viser's protocol (tests/viser_client.py), and the real HDF5 store."""

from __future__ import annotations

import re
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from test_review import build_review_store
from viser_client import ViserTestClient, eventually

from annotator.app import views
from annotator.app.web.security import md_text
from annotator.app.review import HOTKEYS, ReviewApp, ReviewData, ReviewView, sample_sphere
from annotator.clouds.frame import Frame
from annotator.geometry import DEFAULT_ROB, compare_planes, quaternion_to_matrix, tool_pose
from annotator.store import LabelStore, PredictionIn

pytestmark = pytest.mark.timeout(60)


def add_cloud_sample(path: Path) -> str:
    """One frame with a real organized cloud (64x48 plane with a bump), demo + prediction."""
    v, u = np.mgrid[0:48, 0:64]
    x, y = (u - 32) * 0.01, (v - 24) * 0.01
    pts = np.stack([x, y, 1.0 - 0.1 * np.exp(-(x**2 + y**2) / 0.01)], -1).reshape(-1, 3).astype(np.float32)
    pts[::50] = np.nan
    with LabelStore(path) as s:
        fid = s.add_frame(Frame(pts, None, shape=(48, 64)), frame_id="cloud01", split="train")
        s.add_roi(fid, "ear", center=(0.0, 0.0, 0.9))
        s.add_demonstration(fid, "ear", np.array([0.0, 0.0, 0.9]), np.array([0.0, 0.0, 1.0]), annotator="alice", round=1)
        s.add_predictions("m1", [PredictionIn(fid, "ear", np.array([0.0, 0.0005, 0.9]), np.array([0.0, 0.01, 1.0]), 2.0,
                                              np.array([0.0, 0.0, 0.9]))])
    return fid


@pytest.fixture()
def app(tmp_path: Path):
    path = tmp_path / "review.h5"
    err = build_review_store(path)
    cloud_fid = add_cloud_sample(path)
    store = LabelStore(path)
    data = ReviewData(store, "m1", ["alice/1"], reviewer="rita", round=2)
    app = ReviewApp(data, port=0, verbose=False)
    client = ViserTestClient(app.port)
    client.wait_for(lambda: client.gui_by_label("Accept prediction"), what="the review GUI")
    ui = eventually(lambda: next(iter(app.clients.values()), None), what="the client's UI")
    try:
        yield app, client, ui, path, err, cloud_fid
    finally:
        ui.close()  # let a callback in flight finish, then ignore late ones
        client.close()
        app.stop()
        store.close()


def info(client: ViserTestClient) -> str:
    """The current-sample panel's text (waits until it has arrived)."""
    return client.wait_for(
        lambda: next((m for m in client.markdown() if "position error" in m or "No sample" in m), None),
        what="the sample panel")


def shown(client: ViserTestClient) -> tuple[str, float, float]:
    """(frame id, position error mm, angle error deg) as the info panel shows them."""
    text = info(client)
    fid = re.search(r"\*\*(\S+)\*\* ROI", text).group(1)
    m = re.search(r"position error ([\d.]+) mm · angle error ([\d.]+)°", text)
    return fid, float(m.group(1)), float(m.group(2))


def wait_shown(client: ViserTestClient, fid: str) -> tuple[str, float, float]:
    return client.wait_for(lambda: shown(client) if shown(client)[0] == fid else None, what=f"sample {fid} shown")


def store_errors(path: Path, fid: str) -> tuple[float, float]:
    with LabelStore(path, readonly=True) as s:
        d = next(x for x in s.demonstrations(annotator="alice", round=1) if x.frame_id == fid)
        p = next(x for x in s.predictions("m1") if x.frame_id == fid)
    pos, ang = compare_planes(np.r_[d.p0, d.nz][None], np.r_[p.p0, p.nz][None])
    return float(pos[0]), float(ang[0])


def test_selected_sample_errors_and_planes(app) -> None:
    app_, client, ui, path, err, _ = app
    fid, pos_mm, ang = shown(client)
    assert fid == max(err, key=err.get)  # starts on the worst (combined score)
    pos, angle = store_errors(path, fid)
    assert ui.view.sample.position_m == pos and ui.view.sample.angle_deg == angle
    assert pos_mm == pytest.approx(pos * 1000, abs=0.05) and ang == pytest.approx(angle, abs=0.005)
    # the drawn planes: demonstrated blue dot at demo P0, predicted red at the prediction
    with LabelStore(path, readonly=True) as s:
        d = next(x for x in s.demonstrations(annotator="alice", round=1) if x.frame_id == fid)
        p = next(x for x in s.predictions("m1") if x.frame_id == fid)
    demo_dot = client.wait_for(lambda: client.node("/sample/demo/p0"), what="demo P0")
    pred_dot = client.wait_for(lambda: client.node("/sample/pred/p0"), what="pred P0")
    np.testing.assert_allclose(demo_dot["position"], d.p0, atol=1e-6)
    np.testing.assert_allclose(pred_dot["position"], p.p0, atol=1e-6)
    assert client.node("/sample/demo/disc") and client.node("/sample/pred/nz")
    assert client.node("/sample/cloud") is None  # cloud-less sample: planes and numbers only
    assert "No cloud for this frame" in info(client)
    # the scissor mesh at either pose (origin = P0, z = nz, roll from the robot-cell vector)
    for at, lab in (("predicted", p), ("demonstrated", d)):
        client.set_value("Scissor mesh at", at)
        pos, quat = tool_pose(lab.p0, lab.nz)
        # position and orientation arrive as two messages: wait for both
        tool = client.wait_for(lambda: (n := client.node("/sample/tool")) and np.allclose(n.get("position", (9, 9, 9)), pos)
                               and np.allclose(n.get("wxyz", (9, 9, 9, 9)), quat, atol=1e-9) and n,
                               what=f"tool at the {at} pose")
        np.testing.assert_allclose(tool["wxyz"], quat, atol=1e-9)


def test_jump_sort_filter_and_table(app) -> None:
    _, client, ui, path, err, cloud_fid = app
    by_err = sorted(err, key=err.get)
    client.set_value("Jump (Fig. 13)", "best")
    f, pos_mm, ang = wait_shown(client, cloud_fid)  # the cloud sample's error is the smallest
    assert ui.view.jump_label() == "best 1"
    client.set_value("Jump (Fig. 13)", "best")
    wait_shown(client, by_err[0])
    client.set_value("Jump (Fig. 13)", "worst")
    wait_shown(client, by_err[-1])
    client.set_value("Step", "next ▶")
    wait_shown(client, by_err[-2])
    # sort by angle, smallest first: row 1 = the best, table's first row too
    client.set_value("Largest error first", False)
    client.wait_for(lambda: not ui.view.descending, what="ascending order")
    client.set_value("Sort by", "angle")
    client.wait_for(lambda: ui.view.sort == "angle", what="sorted by angle")
    client.set_value("Row", 2)
    wait_shown(client, by_err[0])
    table = next(p["content"] for p in client.gui.values() if p["_type"] == "GuiHtmlMessage")
    first_rows = re.findall(r"<tr[^>]*><td[^>]*>\d+</td><td[^>]*>([^<]+)</td>", table)
    assert first_rows[:3] == [cloud_fid, by_err[0], by_err[1]]
    # filter: test split only, min position 5 mm
    client.set_value("Split", "test")
    client.wait_for(lambda: ui.view.split == "test", what="split filter")
    client.set_value("Min position (mm)", 5.0)
    expect = sorted((f for f, e in err.items() if int(f[1:]) % 2 == 1 and e >= 5.0), key=err.get)
    client.wait_for(lambda: [ui.view.data.samples[i].frame_id for i in ui.view.rows] == expect, what="filtered rows")
    client.click_button("Step through worst first")
    wait_shown(client, expect[-1])


def test_a_burst_of_clicks_applies_in_the_order_sent(app) -> None:
    """Clicks sent back to back, without waiting for the renders, apply in the order sent (one
    render each): four steps, best, worst, two steps -> the rows the view went through."""
    _, client, ui, _, err, _ = app
    by_err = sorted(err, key=err.get)
    shown_rows: list[str] = []
    original = ui.render

    def recording() -> None:
        original()
        shown_rows.append(ui.view.sample.frame_id)

    ui.render = recording
    wait_shown(client, by_err[-1])  # starts on the worst (row 1 of the descending sort)
    for _ in range(3):
        start = ui.view.position
        shown_rows.clear()
        for _ in range(4):
            client.set_value("Step", "next ▶")
        client.set_value("Jump (Fig. 13)", "best")
        client.set_value("Jump (Fig. 13)", "worst")
        client.set_value("Step", "next ▶")
        client.set_value("Step", "next ▶")
        eventually(lambda: len(shown_rows) >= 8, what="eight renders")
        ui.wait_idle()
        rows = [ui.view.data.samples[i].frame_id for i in ui.view.rows]
        best = ui.view.data.samples[ui.view.best_median_worst(4)["best"][0]].frame_id
        assert shown_rows == rows[start + 1: start + 5] + [best] + by_err[::-1][:3], (start, rows, shown_rows)


def test_accept_and_correct_from_the_browser(app) -> None:
    _, client, ui, path, err, _ = app
    worst = max(err, key=err.get)
    wait_shown(client, worst)
    client.click_button("Accept prediction")

    def saved(fid):
        with LabelStore(path, readonly=True) as s:
            return next((d for d in s.demonstrations(annotator="rita", round=2) if d.frame_id == fid), None)

    a = eventually(lambda: saved(worst), what="accepted label")
    with LabelStore(path, readonly=True) as s:
        p = next(x for x in s.predictions("m1") if x.frame_id == worst)
    assert a.provenance == "model:m1" and a.status == "ok"
    np.testing.assert_allclose(a.p0, p.p0)
    np.testing.assert_allclose(a.nz, p.nz / np.linalg.norm(p.nz))

    client.set_value("Step", "next ▶")
    second = sorted(err, key=err.get)[-2]
    wait_shown(client, second)
    client.click_button("Correct: drag the tool")
    tool = client.wait_for(lambda: (n := client.node("/correct")) and n.get("position") is not None and n, what="the correction tool")
    pred = ui.view.sample.predicted
    np.testing.assert_allclose(tool["position"], pred.p0, atol=1e-9)  # the tool starts at the prediction
    # Save before any drag: nothing is written, the panel says why
    client.click_button("Save correction")
    client.wait_for(lambda: any("not moved" in m for m in client.markdown()), what="the refusal")
    assert saved(second) is None
    # the plane editor's handles: the dot /correct/p0 moves P0, the knob /correct/aim aims nz
    pos = (0.123, -0.01, 0.81)
    nz = np.array([0.0, -np.sin(0.4), np.cos(0.4)])  # 0.4 rad about x
    cam = ui.client.camera
    ui.wait_idle()
    client.move_tool(pos, nz, name="/correct", camera=(cam.position, cam.wxyz), start=ui.editor.plane())
    eventually(lambda: ui.correction is not None and np.allclose(ui.correction[1], nz, atol=1e-9), what="the dragged pose")
    client.click_button("Save correction")
    c = eventually(lambda: saved(second), what="corrected label")
    assert c.provenance == "model:m1 corrected"
    np.testing.assert_allclose(c.p0, pos, atol=1e-9)
    np.testing.assert_allclose(c.nz, nz, atol=1e-9)
    client.wait_for(lambda: "corrected" in info(client), what="reviewed marker")
    # the saved correction is drawn (green), in the cloud's camera frame, and the tool is put away
    dot = client.wait_for(lambda: client.node("/sample/corrected/p0"), what="the corrected plane")
    np.testing.assert_allclose(dot["position"], pos, atol=1e-6)
    arrow = client.node("/sample/corrected/nz")["props"]["points"].reshape(-1, 3)
    np.testing.assert_allclose((arrow[1] - arrow[0]) / np.linalg.norm(arrow[1] - arrow[0]), nz, atol=1e-6)
    eventually(lambda: ui.editor.visible is False, what="the tool put away")
    # back on this sample later, the correction is still drawn
    client.set_value("Step", "next ▶")
    client.wait_for(lambda: client.node("/sample/corrected/p0") is None, what="no correction on the next sample")
    client.set_value("Step", "◀ prev")
    client.wait_for(lambda: client.node("/sample/corrected/p0"), what="the correction again")


def test_cloud_frame_is_drawn_and_removed(app) -> None:
    _, client, ui, path, err, cloud_fid = app
    client.set_value("Frame contains", "cloud")
    wait_shown(client, cloud_fid)
    cloud = client.wait_for(lambda: client.node("/sample/cloud"), what="the cloud node")
    n_valid = 48 * 64 - len(range(0, 48 * 64, 50))
    assert cloud["props"]["points"].size // 3 == n_valid
    assert "No cloud" not in info(client)
    client.set_value("Frame contains", "")
    client.wait_for(lambda: len(ui.view.rows) == len(err) + 1, what="filter cleared")
    client.set_value("Jump (Fig. 13)", "worst")
    wait_shown(client, max(err, key=err.get))
    client.wait_for(lambda: client.node("/sample/cloud") is None, what="the cloud removed")


def test_review_command_serves_the_store(tmp_path: Path) -> None:
    """`annotator review S.h5 --model m1 --against alice/1 alice/2` in a subprocess."""
    import os
    import signal
    import socket
    import subprocess

    path = tmp_path / "cli.h5"
    err = build_review_store(path)
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        port = sock.getsockname()[1]
    exe = Path(sys.executable).with_name("annotator")
    # Ctrl+C as a terminal delivers it: a suite started in the background (``nohup make test &``)
    # runs with SIGINT ignored, which the server would inherit and rightly keep ignoring
    proc = subprocess.Popen([str(exe), "review", str(path), "--model", "m1", "--against", "alice/1", "alice/2",
                             "--annotator", "rita", "--port", str(port)],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    try:
        line = ""
        deadline = time.monotonic() + 30
        while "open http://" not in line and time.monotonic() < deadline:
            line = proc.stdout.readline()
            assert line or proc.poll() is None, "annotator review exited early"
        assert f"open http://127.0.0.1:{port}" in line and "13 samples" in line
        with ViserTestClient(port) as client:
            fid, pos_mm, ang = shown(client)
            assert fid == max(err, key=err.get)
            # the second round is shown beside the model: round 2 vs model and round 1 vs round 2
            assert f"{md_text('annotator=alice,round=1 vs annotator=alice,round=2')}: 2.0 mm, 0.00°" in info(client)
        proc.send_signal(signal.SIGINT)
        assert proc.wait(timeout=20) == 0
    finally:
        if proc.poll() is None:
            os.kill(proc.pid, signal.SIGKILL)


def test_one_render_per_step(app) -> None:
    """A step renders the sample once: the server setting the Row box (or the sort boxes) must
    not run the GUI callbacks into a second, nested render."""
    _, _, ui, _, _, _ = app
    renders = []
    original = ui.render

    def counting() -> None:
        renders.append(ui.view.current)
        original()

    ui.render = counting
    for step in (lambda: ui.view.step(1), lambda: ui.view.step(1), ui._worst_first):
        renders.clear()
        before = int(ui.row_number.value)
        ui._do(step)
        assert len(renders) == 1, renders
        assert ui.view.position + 1 == int(ui.row_number.value)
    assert before != 1 and ui.view.position == 0  # worst first: back to row 1


def test_hotkeys_are_commands_listed_in_the_panel_and_a_burst_applies_in_order(app) -> None:
    """Every hotkey is a viser command with its key, listed in the Hotkeys panel; a burst of
    jump / step hotkeys sent back to back lands in the order sent (one render each)."""
    app_, client, ui, _, err, _ = app
    for label, key, modifier, _desc in HOTKEYS:
        uuid = client.wait_for(lambda: client.command_by_label(label), what=f"command {label}")
        props = client.commands[uuid]
        assert props["hotkey"] == key and props.get("modifier") == modifier, (label, props)
    listed = next(m for m in client.markdown() if "| Key | Action |" in m)
    for label, key, modifier, _desc in HOTKEYS:
        assert label in listed
    assert "| Shift+X | Worst first" in listed and "| Enter | Save correction" in listed
    wait_shown(client, max(err, key=err.get))
    burst = ["Worst", "Worst", "Best", "Median", "Next sample", "Next sample", "Previous sample", "Worst", "Worst first"]
    # the same calls on a fresh view give the rows the app must go through
    replay = ReviewView(app_.data)
    calls = {"Worst": lambda: replay.jump("worst"), "Best": lambda: replay.jump("best"),
             "Median": lambda: replay.jump("median"), "Next sample": lambda: replay.step(1),
             "Previous sample": lambda: replay.step(-1), "Worst first": replay.worst_first}
    expected = [calls[label]().frame_id for label in burst]
    assert len(set(expected)) > 4  # the burst goes through different samples
    shown_rows: list[str] = []
    original = ui.render

    def recording() -> None:
        original()
        shown_rows.append(ui.view.sample.frame_id)

    ui.render = recording
    for _ in range(3):
        shown_rows.clear()
        for label in burst:
            client.hotkey(label)
        eventually(lambda: len(shown_rows) >= len(burst), what="one render per hotkey")
        ui.wait_idle()
        assert shown_rows == expected


def test_accept_and_correct_hotkeys(app) -> None:
    _, client, ui, path, err, _ = app
    worst = max(err, key=err.get)
    wait_shown(client, worst)
    client.hotkey("Accept prediction")

    def saved(fid):
        with LabelStore(path, readonly=True) as s:
            return next((d for d in s.demonstrations(annotator="rita", round=2) if d.frame_id == fid), None)

    assert eventually(lambda: saved(worst), what="accepted label").provenance == "model:m1"
    client.hotkey("Next sample")
    second = sorted(err, key=err.get)[-2]
    wait_shown(client, second)
    client.hotkey("Correct")
    client.wait_for(lambda: client.node("/correct"), what="the correction tool")
    eventually(lambda: ui.editor.visible, what="the tool shown")
    ui.wait_idle()
    client.move_tool((0.2, 0.0, 0.8), name="/correct", start=ui.editor.plane())
    eventually(lambda: ui.correction is not None, what="the dragged pose")
    client.hotkey("Cancel correction")
    eventually(lambda: not ui.editor.visible, what="the tool put away")
    client.hotkey("Save correction")  # nothing to save after a cancel
    client.wait_for(lambda: any("first" in m and "Not done" in m for m in client.markdown()), what="the refusal")
    assert saved(second) is None
    client.hotkey("Correct")
    eventually(lambda: ui.editor.visible, what="the tool shown again")
    ui.wait_idle()
    client.move_tool((0.21, 0.0, 0.8), name="/correct", start=ui.editor.plane())
    eventually(lambda: ui.correction is not None and np.isclose(ui.correction[0][0], 0.21), what="the new pose")
    client.hotkey("Save correction")
    c = eventually(lambda: saved(second), what="the corrected label")
    assert c.provenance == "model:m1 corrected"
    np.testing.assert_allclose(c.p0, (0.21, 0.0, 0.8), atol=1e-9)
    # H hides the correction tool's scissor mesh only
    client.hotkey("Correct")
    eventually(lambda: ui.editor.visible, what="the tool shown")
    assert ui.editor.mesh_shown
    client.hotkey("Toggle scissors")
    eventually(lambda: not ui.editor.mesh_shown, what="scissors hidden")
    client.wait_for(lambda: client.gui_value("Correction tool's scissors (H)") is False, what="the checkbox follows")
    assert ui.editor.visible  # the plane, dot and arrow stay


def _camera(client: ViserTestClient) -> tuple[np.ndarray, np.ndarray]:
    """The last camera position and look-at the server sent this client."""
    pos = [m for m in client.received if m["type"] == "SetCameraPositionMessage"]
    look = [m for m in client.received if m["type"] == "SetCameraLookAtMessage"]
    return np.asarray(pos[-1]["position"]), np.asarray(look[-1]["look_at"])


def test_first_view_fits_the_sample_in_the_clouds_camera_frame(app) -> None:
    """No world rotation: the sample's nodes sit at camera-frame coordinates under an identity
    /sample frame, and each sample's first view is views.fit_sphere of it (sensor side, y down),
    with both P0s inside the part of the view the panel leaves free."""
    _, client, ui, path, err, cloud_fid = app
    client.set_value("Frame contains", "cloud")
    wait_shown(client, cloud_fid)
    s = ui.view.sample
    root = client.wait_for(lambda: client.node("/sample"), what="the sample frame")
    assert np.allclose(root.get("wxyz", (1.0, 0.0, 0.0, 0.0)), (1.0, 0.0, 0.0, 0.0))
    assert np.allclose(root.get("position", (0.0, 0.0, 0.0)), 0.0)
    # (the sample's nodes may come a message after the panel that names it)
    client.wait_for(lambda: (n := client.node("/sample/demo/p0")) and np.allclose(n["position"], s.demonstrated.p0, atol=1e-6),
                    what="the demonstrated P0 of the sample shown")
    cloud = client.wait_for(lambda: client.node("/sample/cloud"), what="the cloud")
    with LabelStore(path, readonly=True) as st:
        f = st.load_frame(cloud_fid)
    # as stored, to float16 relative to the cloud's box centre (the node's position, which may
    # come a message after the points)
    client.wait_for(lambda: np.allclose(client.cloud_points("/sample/cloud"), f.points[f.valid], atol=5e-4, rtol=0),
                    what="the cloud where it is stored")
    center, radius = sample_sphere(s)
    want = views.fit_sphere(center, radius, aspect=1280 / 720)
    pos, look = client.wait_for(lambda: (c := _camera(client)) and np.allclose(c[0], want.position, atol=1e-6) and c,
                                what="the fitted camera")
    np.testing.assert_allclose(look, want.look_at, atol=1e-6)
    assert want.position[2] < center[2]  # on the sensor's side, looking along +z
    for p in (s.demonstrated.p0, s.predicted.p0):
        x, y = views.project(want, p, 1280 / 720)
        assert -1.0 < x < 1.0 - 2 * views.PANEL_FRACTION and -1.0 < y < 1.0
    # key 2: the same sample from its left
    client.hotkey("Left view")
    left = views.side_view(center, radius, "left", aspect=1280 / 720)
    client.wait_for(lambda: np.allclose(_camera(client)[0], left.position, atol=1e-6), what="the left view")


def test_point_size_follows_the_cloud_and_the_slider(app) -> None:
    _, client, ui, path, err, cloud_fid = app
    client.set_value("Frame contains", "cloud")
    wait_shown(client, cloud_fid)
    cloud = client.wait_for(lambda: client.node("/sample/cloud"), what="the cloud")
    spacing = ui.app.frames.prepared(cloud_fid).spacing
    assert cloud["props"]["point_size"] == pytest.approx(np.clip(spacing, 0.0005, 0.02))
    client.set_value("Point size (mm)", 6.5)
    client.wait_for(lambda: client.node("/sample/cloud")["props"]["point_size"] == pytest.approx(0.0065),
                    what="the new point size")


def test_scissor_mesh_where_rob_is_parallel_to_nz(tmp_path: Path) -> None:
    """A prediction whose nz is parallel to the robot-cell vector has no tool pose; the review
    draws the mesh there with geometry.drawing_rotation (z = nz, roll from camera x)."""
    path = tmp_path / "rob.h5"
    nz = -np.asarray(DEFAULT_ROB, float)
    with LabelStore(path) as s:
        fid = s.add_cloudless_frame("f1", split="test")
        s.add_roi(fid, "ear", center=(0.0, 0.0, 0.8))
        s.add_demonstration(fid, "ear", np.array([0.0, 0.0, 0.8]), np.array([0.0, 0.0, 1.0]), annotator="alice", round=1)
        s.add_predictions("m1", [PredictionIn(fid, "ear", np.array([0.0, 0.0, 0.8]), nz, 1.0, np.zeros(3))])
    with LabelStore(path) as store:
        app_ = ReviewApp(ReviewData(store, "m1", "alice/1"), port=0)
        try:
            with ViserTestClient(app_.port) as client:
                client.set_value("Scissor mesh at", "predicted")
                def along_nz():
                    n = client.node("/sample/tool")
                    if n and "wxyz" in n and np.allclose(quaternion_to_matrix(np.asarray(n["wxyz"]))[:, 2], nz, atol=1e-9):
                        return n
                    return None

                rot = quaternion_to_matrix(np.asarray(client.wait_for(along_nz, what="the mesh along nz")["wxyz"]))
                x = np.cross(nz, (1.0, 0.0, 0.0))
                np.testing.assert_allclose(rot[:, 0], x / np.linalg.norm(x), atol=1e-9)
        finally:
            app_.stop()


def _labels_of(path: Path, annotator: str) -> list:
    with LabelStore(path, readonly=True) as s:
        return s.demonstrations(annotator=annotator)


def _serve(path: Path, *args: str) -> tuple["subprocess.Popen", str]:
    import subprocess

    exe = Path(sys.executable).with_name("annotator")
    proc = subprocess.Popen([str(exe), "review", str(path), "--model", "m1", "--against", "alice/1", *args],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    line, deadline = "", time.monotonic() + 30
    while "open http" not in line and time.monotonic() < deadline:
        line = proc.stdout.readline()
        assert line or proc.poll() is None, "annotator review exited early"
    return proc, line


@pytest.mark.timeout(240)  # a server process starting on a loaded machine
@pytest.mark.parametrize("host,url_host,token", [("::1", "[::1]", False), ("0.0.0.0", "127.0.0.1", True)])
def test_printed_url_reaches_the_server_and_sigterm_stops_it(tmp_path: Path, host: str, url_host: str, token: bool) -> None:
    """`annotator review --host ::1` / `--host 0.0.0.0` print a URL a browser on this machine
    can open (brackets for IPv6, loopback for a wildcard bind; a network bind behind a token);
    SIGTERM (kill, docker stop) stops the server like Ctrl+C: exit status 0, the store intact."""
    import signal
    import socket

    path = tmp_path / "cli.h5"
    build_review_store(path)
    fam = socket.AF_INET6 if ":" in host else socket.AF_INET
    with socket.socket(fam) as sock:
        sock.bind((host, 0))
        port = sock.getsockname()[1]
    proc, line = _serve(path, "--host", host, "--port", str(port), "--annotator", "rita")
    try:
        m = re.search(r"open (http://(\S+?):(\d+)/(?:\?token=(\S+))?)\s", line)
        assert m and m.group(2) == url_host and int(m.group(3)) == port, line
        assert bool(m.group(4)) == token, line
        if token:  # without it the network bind refuses the websocket
            with pytest.raises(Exception):
                ViserTestClient(port, host=url_host).close()
        with ViserTestClient(port, host=url_host, token=m.group(4)) as client:
            def sample_shown():
                try:
                    return shown(client)[0]
                except AttributeError:  # no panel with a sample yet
                    return None
            client.wait_for(sample_shown, timeout=60, what="a sample shown")
            client.hotkey("Accept prediction")
            eventually(lambda: _labels_of(path, "rita"), timeout=60, what="the accepted label")  # a loaded machine
        proc.send_signal(signal.SIGTERM)
        assert proc.wait(timeout=60) == 0, proc.stdout.read()
    finally:
        if proc.poll() is None:
            proc.kill()
    assert len(_labels_of(path, "rita")) == 1


def test_drags_then_save_in_one_burst_save_the_last_drag(app) -> None:
    """Drags and the save sent back to back, without waiting: the saved plane is the last pose
    dragged before the save (the drags reach the worker in message order, ahead of the save)."""
    _, client, ui, path, err, _ = app
    worst = max(err, key=err.get)
    wait_shown(client, worst)
    client.hotkey("Correct")
    client.wait_for(lambda: client.node("/correct"), what="the correction tool")
    grab = client.wait_for(lambda: (n := client.node("/correct")) and n.get("position"), what="the tool's pose")
    client.drag_node("/correct/p0", grab, [(0.01 * k, 0.0, 0.8) for k in range(10)])
    client.hotkey("Save correction")
    client.drag_node("/correct/p0", (0.09, 0.0, 0.8), [(0.5, 0.5, 0.5)])  # after the save: not part of it

    def saved():
        with LabelStore(path, readonly=True) as s:
            return next((d for d in s.demonstrations(annotator="rita", round=2) if d.frame_id == worst), None)

    c = eventually(saved, what="the corrected label")
    np.testing.assert_allclose(c.p0, (0.09, 0.0, 0.8), atol=1e-9)


def test_a_token_bound_to_a_name_saves_that_browsers_reviews_under_it(tmp_path: Path) -> None:
    """The labeling app's gate guards review too: with --token NAME=SECRET a browser needs a
    token, and the one holding bob's saves its accepts as bob (the others as --annotator)."""
    path = tmp_path / "tok.h5"
    err = build_review_store(path)
    secret = "bobs-secret-token-0123456789"
    with LabelStore(path) as store:
        app_ = ReviewApp(ReviewData(store, "m1", "alice/1", reviewer="rita"), port=0, tokens=(f"bob={secret}",))
        try:
            assert app_.url("bob").endswith(f"/?token={secret}")
            with pytest.raises(Exception):
                ViserTestClient(app_.port).close()  # no token: refused
            with ViserTestClient(app_.port, token=secret) as client:
                client.wait_for(lambda: "position error" in "".join(client.markdown()), what="the panel")
                client.hotkey("Accept prediction")
                eventually(lambda: _labels_of(path, "bob"), what="bob's label")
            assert _labels_of(path, "rita") == []
            assert _labels_of(path, "bob")[0].frame_id == max(err, key=err.get)
        finally:
            app_.stop()
        # a bound name is reserved (issue 24 item 4): the bare token's browsers may not review as bob
        with pytest.raises(Exception, match="'bob' is bound to a token"):
            ReviewApp(ReviewData(store, "m1", "alice/1", reviewer="bob"), port=0,
                      tokens=(f"bob={secret}", "bare-secret-0123456789ab"))


def test_one_palette_across_the_desktop_review_and_vr_pages():
    """The VR page's palette.js holds the shared palette's colours, and the planes each front end
    draws mean the same: a person's own plane red, a model's blue, another person's saved plane
    green. (Before, the VR page drew P0 red and the desktop green, review's demonstration blue.)"""
    from annotator.app import labeling, review
    from annotator.app.palette import PALETTE, js_palette

    root = Path(__file__).resolve().parent.parent
    js = js_palette((root / "annotator/app/vr/src/palette.js").read_text())
    shared = {k: v for k, v in js.items() if k in PALETTE}
    assert set(shared) >= {"placed", "start", "suggested", "demonstrated", "p0", "warning"}
    assert shared == {k: PALETTE[k] for k in shared}
    assert review.DEMO_COLOR == labeling.OTHER_LABEL == PALETTE["demonstrated"]
    assert review.PRED_COLOR == PALETTE["suggested"] and review.CORRECTED_COLOR == PALETTE["placed"]
    assert len({PALETTE[k] for k in ("placed", "start", "suggested", "demonstrated", "p0")}) == 5
    # The bundle the server sends was built from it (make vr): its colours are in it.
    bundle = (root / "annotator/app/vr/static/vr.js").read_text()
    for name in ("placed", "p0", "demonstrated"):
        r, g, b = PALETTE[name]
        assert re.search(rf"\b({(r << 16) | (g << 8) | b}|0x{r:02x}{g:02x}{b:02x})\b", bundle, re.I), name
