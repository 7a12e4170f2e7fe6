"""The labeling app driven headless over viser's websocket protocol, as a browser would.

Each test starts the real server on a free port over a real HDF5 store, connects
:class:`ViserTestClient` (tests/viser_client.py) and asserts what lands in the store and what
reaches the "browser".
"""

from __future__ import annotations

import re
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from viser_client import ViserTestClient, eventually

from annotator.app.labeling import LabelingApp
from annotator.errors import AnnotatorError
from annotator.labeling.workspace import frame_order
from annotator.app.editor import aim
from annotator.labeling.picking import pick_point
from annotator.clouds.frame import Frame
from annotator.store import LabelStore

pytestmark = [
    pytest.mark.timeout(60),
    # A test ends by closing its client while the server may still be redrawing after the last
    # action; viser then reports messages queued to the closed connection. Benign at teardown.
    pytest.mark.filterwarnings("ignore:Queued a .* on a closed connection:UserWarning"),
    # Likewise a GUI value set by the server just as the server stops: viser hands our (async)
    # callback to an event loop that has closed.
    pytest.mark.filterwarnings("ignore:coroutine .* was never awaited:RuntimeWarning"),
]


def bump_frame(seed: int, h: int = 48, w: int = 64) -> Frame:
    """An organized 64x48 cloud: a plane at z = 1 m with a 0.1 m bump (the "ear") in the middle."""
    rng = np.random.default_rng(seed)
    v, u = np.mgrid[0:h, 0:w]
    x = (u - w / 2) * 0.01
    y = (v - h / 2) * 0.01
    z = 1.0 - 0.1 * np.exp(-(x**2 + y**2) / 0.01) + 0.001 * seed
    pts = np.stack([x, y, z], -1).reshape(-1, 3).astype(np.float32)
    pts[::97] = np.nan  # invalid pixels stay in place
    cols = rng.integers(0, 255, size=pts.shape, dtype=np.uint8)
    return Frame(pts, cols, shape=(h, w))


def make_store(path: Path, n_frames: int = 4, rois: bool = True) -> list[str]:
    with LabelStore(path) as s:
        ids = []
        for i in range(n_frames):
            fid = s.add_frame(bump_frame(i), group=f"pig{i // 2}")
            if rois:
                s.add_roi(fid, "ear_left", center=(-0.05, 0.0, 0.92))
                s.add_roi(fid, "ear_right", center=(0.05, 0.0, 0.92))
            ids.append(fid)
    return ids


def labels(path: Path, **kw) -> list:
    with LabelStore(path, readonly=True) as s:
        return s.demonstrations(**kw)


def history(path: Path, fid: str, roi: str, annotator: str, round: int) -> list:
    with LabelStore(path, readonly=True) as s:
        return s.history(fid, roi, annotator, round)


@pytest.fixture
def store(tmp_path: Path) -> tuple[Path, list[str]]:
    path = tmp_path / "labels.h5"
    return path, make_store(path)


@pytest.fixture
def app_factory():
    apps: list[LabelingApp] = []
    clients: list[ViserTestClient] = []

    def start(path: Path, annotator: str = "alice", round: int = 1, **kw) -> LabelingApp:
        app = LabelingApp(path, annotator, round, port=0, **kw)
        apps.append(app)
        return app

    def connect(app: LabelingApp) -> ViserTestClient:
        n = len(app.clients)
        c = ViserTestClient(app.port)
        clients.append(c)
        c.wait_for(lambda: c.node("/cloud") and c.command_by_label("Save"), what="first frame drawn")
        eventually(lambda: len(app.clients) > n, what="session")
        c.wait_for(lambda: "### Frame" in status_text(c) and "labeled" in status_text(c), what="status panel")
        for sess in list(app.clients.values()):
            sess.wait_idle()
        return c

    yield start, connect
    for c in clients:
        c.close()
    for a in apps:
        a.stop()


def session_of(app: LabelingApp, k: int = 0):
    return app.clients[sorted(app.clients)[k]]


def status_text(c: ViserTestClient) -> str:
    """The panel's markdown as it reads (store text is backslash-escaped for markdown)."""
    return re.sub(r"\\(.)", r"\1", "\n".join(c.markdown()))


def drag_to(app: LabelingApp, c: ViserTestClient, p0, nz=None, k: int = 0) -> None:
    """Browser ``k`` (client ``c``) drags the tool to p0 (and aims it at nz) with its handles,
    from where the server shows it once its worker is idle (so an earlier hotkey's move is in)."""
    desk = session_of(app, k)
    desk.wait_idle()
    c.move_tool(p0, nz, camera=camera_of(app, k), start=desk.editor.plane())


def camera_of(app: LabelingApp, k: int = 0) -> tuple:
    """The camera the server knows for browser ``k`` (a handle drag is seen through it)."""
    cam = session_of(app, k).client.camera
    return cam.position, cam.wxyz


# ---- pure parts ----------------------------------------------------------------------------


def test_the_aim_knob_turns_nz_like_a_trackball():
    fwd = np.array([0.0, 0.0, 1.0])
    toward = np.array([0.0, 0.0, -1.0])  # nz facing the camera: the knob follows the pointer
    n = aim(toward, fwd, np.array([0.001, 0.0, 0.0]), 0.08)
    assert n[0] > 0 and n @ toward == pytest.approx(np.cos(0.001 / 0.08))
    # Across the view the same travel turns nz by the same angle (no blow-up at the rim).
    across = np.array([0.0, 1.0, 0.0])
    n = aim(across, fwd, np.array([0.0, -0.008, 0.0]), 0.08)
    assert np.degrees(np.arccos(n @ across)) == pytest.approx(np.degrees(0.1)) and n[2] < 0
    # Travel along the view (off the drag plane) turns nothing; nz stays unit.
    np.testing.assert_array_equal(aim(across, fwd, np.array([0.0, 0.0, 0.05]), 0.08), across)
    assert np.linalg.norm(aim(across, fwd, np.array([0.03, 0.02, 0.0]), 0.08)) == pytest.approx(1.0)


def test_click_ray_picks_front_most_point_near_the_ray():
    pts = np.array([[0.0, 0.0, 2.0], [0.001, 0.0, 1.0], [0.3, 0.0, 1.0], [0.0, 0.0, -1.0]], dtype=np.float32)
    # A ray straight down +z passes 1 mm from the near point and through the far one: the
    # near surface wins (within the 5 mm tolerance); the point behind the camera never does.
    assert pick_point(pts, (0, 0, 0), (0, 0, 1), 0.005) == (1, 0.0)
    assert pick_point(pts, (0, 0, 0), (0.3, 0.0, 1.0), 0.005)[0] == 2
    assert pick_point(pts, (0, 0, 0), (0, 0, -1), 0.005)[0] == 3
    assert pick_point(pts[:3], (0, 0, 0), (0, 0, -1), 0.005) == (None, float("inf"))
    # The tolerance is a distance: a ray 6 mm from every point misses, and says how far it was.
    i, miss = pick_point(pts[:3], (0.0, 0.006, 0.0), (0, 0, 1), 0.005)
    assert i is None and miss == pytest.approx(0.006, abs=1e-6)


def test_round_two_order_is_a_seeded_shuffle():
    ids = [f"f{i:06d}" for i in range(1, 41)]
    assert frame_order(ids, 1, 0) == ids
    r2 = frame_order(ids, 2, 0)
    assert sorted(r2) == ids and r2 != ids
    assert frame_order(ids, 2, 0) == r2
    assert frame_order(ids, 2, 1) != r2


# ---- through the websocket -------------------------------------------------------------------


def test_dragged_pose_is_saved_exactly_with_annotator_and_round(store, app_factory):
    path, ids = store
    start, connect = app_factory
    app = start(path, "alice", 1)
    c = connect(app)
    pos = (0.0123456789, -0.0456789123, 0.9345678912)
    expected_nz = (Rotation.from_euler("x", 23.5, degrees=True) * Rotation.from_euler("y", -41.25, degrees=True)).apply([0, 0, 1])
    drag_to(app, c, pos, expected_nz)  # the P0 dot, then the knob at nz's tip
    c.wait_for(lambda: "unsaved changes" in status_text(c), what="unsaved marker")
    c.hotkey("Save")
    saved = eventually(lambda: labels(path, frame_id=ids[0]), what="saved label")
    by_roi = {d.roi_id: d for d in saved}
    d = by_roi["ear_left"]  # the first ROI is selected first
    np.testing.assert_array_equal(d.p0, np.array(pos))
    np.testing.assert_allclose(d.nz, expected_nz, atol=1e-12)
    assert (d.annotator, d.round, d.status, d.provenance) == ("alice", 1, "ok", "annotator serve")
    assert "ear_right" not in by_roi  # untouched ROI: nothing written
    c.wait_for(lambda: "✓ saved" in status_text(c) and "1 of 4 labeled" not in status_text(c), what="saved marker")


def test_last_of_many_rapid_updates_wins(store, app_factory):
    path, ids = store
    start, connect = app_factory
    app = start(path, "alice", 1)
    c = connect(app)
    positions = [(-0.05 + 0.001 * i, -0.001 * i, 0.9 + 0.0005 * i) for i in range(60)]  # inside the crop sphere
    grab = c.wait_for(lambda: (n := c.node("/tool")) and n.get("position"), what="the tool")
    c.drag_node("/tool/p0", grab, positions)  # one drag, 60 updates, then Save without waiting
    c.hotkey("Save")
    d = eventually(lambda: [x for x in labels(path, frame_id=ids[0]) if x.roi_id == "ear_left"], what="label")[0]
    np.testing.assert_array_equal(d.p0, np.array(positions[-1]))


def test_click_puts_tool_under_the_pointer_at_the_nearest_cloud_points_depth(store, app_factory):
    path, ids = store
    start, connect = app_factory
    app = start(path, "alice", 1)
    c = connect(app)
    frame = bump_frame(0)
    target = frame.points[frame.pixel_index(24, 40)].astype(np.float64)  # on the bump's flank
    origin = np.array([0.0, 0.0, 0.0])
    ray = target - origin + np.array([0.0004, 0.0, 0.0])
    under = origin + ray * ((target - origin) @ ray) / (ray @ ray)  # the point's foot on the ray
    c.click_scene(tuple(origin), tuple(ray))
    c.wait_for(lambda: np.allclose(c.node("/tool").get("position", (9, 9, 9)), under, atol=1e-7), what="tool moved")
    c.hotkey("Save")
    d = eventually(lambda: [x for x in labels(path, frame_id=ids[0]) if x.roi_id == "ear_left"], what="label")[0]
    np.testing.assert_allclose(d.p0, under, atol=1e-9)


def test_skip_unsure_undo_delete_through_history(store, app_factory):
    path, ids = store
    start, connect = app_factory
    app = start(path, "alice", 1)
    c = connect(app)
    fid = ids[0]
    hist = lambda: history(path, fid, "ear_left", "alice", 1)  # noqa: E731

    c.set_value("Comment", "ear folded over")
    c.hotkey("Skip ROI")
    eventually(lambda: len(hist()) == 1, what="skip")
    assert hist()[-1].status == "skip" and hist()[-1].comment == "ear folded over"

    c.hotkey("Undo")  # nothing before the skip: undo deletes it
    eventually(lambda: len(hist()) == 2, what="undo of skip")
    assert hist()[-1].status == "deleted"
    assert labels(path, frame_id=fid) == []

    drag_to(app, c, (0.01, 0.02, 0.9))
    c.hotkey("Save")
    eventually(lambda: len(hist()) == 3, what="first save")
    drag_to(app, c, (0.03, 0.04, 0.91))
    c.hotkey("Unsure")
    eventually(lambda: len(hist()) == 4, what="unsure")
    assert hist()[-1].status == "unsure"
    np.testing.assert_array_equal(hist()[-1].p0, [0.03, 0.04, 0.91])

    c.hotkey("Undo")  # back to the first save, appended as a new version
    eventually(lambda: len(hist()) == 5, what="undo of unsure")
    assert hist()[-1].status == "ok"
    np.testing.assert_array_equal(hist()[-1].p0, [0.01, 0.02, 0.9])
    # The tool keeps the plane that was marked, unsaved again; the next Z undoes that drag.
    c.wait_for(lambda: "unsaved changes" in status_text(c), what="the marked plane, unsaved")
    assert np.allclose(c.node("/tool")["position"], (0.03, 0.04, 0.91))
    c.hotkey("Undo")
    c.wait_for(lambda: np.allclose(c.node("/tool")["position"], (0.01, 0.02, 0.9)), what="tool back at the undone pose")
    c.wait_for(lambda: "✓ saved" in status_text(c), what="as saved")
    assert len(hist()) == 5

    c.hotkey("Delete label")
    eventually(lambda: len(hist()) == 6, what="delete")
    assert hist()[-1].status == "deleted"
    assert [d.roi_id for d in labels(path, frame_id=fid)] == []
    assert [d.status for d in labels(path, frame_id=fid, include_deleted=True)] == ["deleted"]

    # Unsaved edits are undone first, without touching the store.
    drag_to(app, c, (0.2, 0.2, 0.2))
    c.wait_for(lambda: "unsaved changes" in status_text(c), what="dirty")
    c.hotkey("Undo")
    c.wait_for(lambda: "✓ saved" in status_text(c), what="clean again")
    time.sleep(0.2)
    assert len(hist()) == 6


def test_next_autosaves_and_progress_counts_frames(store, app_factory):
    path, ids = store
    start, connect = app_factory
    app = start(path, "alice", 1)
    c = connect(app)
    assert "0 of 4 labeled" in status_text(c)
    for roi_pos, then in (((0.01, 0.0, 0.9), "ear_right"), ((0.02, 0.0, 0.9), "ear_left")):
        drag_to(app, c, roi_pos)
        c.hotkey("Next ROI")
        c.wait_for(lambda: f"**{then}:" in status_text(c), what=f"{then} selected")
    c.wait_for(lambda: "unsaved changes" in status_text(c), what="dirty")
    c.hotkey("Next frame")  # autosave both ROIs
    c.wait_for(lambda: "Frame 2 / 4" in status_text(c), what="frame 2")
    got = {d.roi_id: d for d in labels(path, frame_id=ids[0])}
    np.testing.assert_array_equal(got["ear_left"].p0, [0.01, 0.0, 0.9])
    np.testing.assert_array_equal(got["ear_right"].p0, [0.02, 0.0, 0.9])
    c.wait_for(lambda: "1 of 4 labeled" in status_text(c), what="progress 1 of 4")
    c.hotkey("Previous frame")
    c.wait_for(lambda: "Frame 1 / 4" in status_text(c), what="back on frame 1")
    # The saved label comes back onto the tool.
    c.wait_for(lambda: np.allclose(c.node("/tool")["position"], (0.01, 0.0, 0.9)), what="saved pose shown")
    c.hotkey("Next unlabeled")
    c.wait_for(lambda: "Frame 2 / 4" in status_text(c), what="next unlabeled")


def test_two_clients_do_not_interfere(store, app_factory):
    path, ids = store
    start, connect = app_factory
    app = start(path, "alice", 1)
    a = connect(app)
    b = connect(app)
    b.hotkey("Next frame")
    b.wait_for(lambda: "Frame 2 / 4" in status_text(b), what="b on frame 2")
    assert "Frame 1 / 4" in status_text(a)
    n_a = a.message_count()
    drag_to(app, b, (-0.02, 0.03, 0.95), k=1)  # both inside ear_left's crop sphere
    drag_to(app, a, (-0.04, 0.01, 0.9))
    a.hotkey("Save")
    b.hotkey("Save")
    eventually(lambda: labels(path, frame_id=ids[0]) and labels(path, frame_id=ids[1]), what="both saved")
    np.testing.assert_array_equal(labels(path, frame_id=ids[0])[0].p0, [-0.04, 0.01, 0.9])
    np.testing.assert_array_equal(labels(path, frame_id=ids[1])[0].p0, [-0.02, 0.03, 0.95])
    time.sleep(0.2)
    # Nothing of b's drag reached a: no pose message carrying b's position.
    for m in a.messages_since(n_a):
        assert tuple(m.get("position", ())) != (-0.02, 0.03, 0.95)
    assert "Frame 1 / 4" in status_text(a)


def _numbers(obj, out: list[float]) -> None:
    if isinstance(obj, dict):
        for v in obj.values():
            _numbers(v, out)
    elif isinstance(obj, (list, tuple)):
        for v in obj:
            _numbers(v, out)
    elif isinstance(obj, np.ndarray) and obj.dtype.kind == "f":
        out.extend(obj.ravel().astype(np.float64).tolist())
    elif isinstance(obj, float):
        out.append(obj)


def test_round_two_never_receives_round_one_or_other_annotators_labels(store, app_factory):
    path, ids = store
    secret = {}
    with LabelStore(path) as s:
        for i, fid in enumerate(ids):
            for roi in ("ear_left", "ear_right"):
                p0 = np.array([0.0111 + 0.001 * i, -0.0222 - (roi == "ear_right") * 0.003, 0.9333])
                nz = np.array([0.3141, -0.2718, 0.9101]) / np.linalg.norm([0.3141, -0.2718, 0.9101])
                s.add_demonstration(fid, roi, p0, nz, annotator="alice", round=1, comment="round one secret")
                s.add_demonstration(fid, roi, p0 + 0.0017, nz, annotator="bob", round=2, comment="bob secret")
                secret[(fid, roi)] = (p0, nz)
    start, connect = app_factory
    app = start(path, "alice", 2, seed=7)
    assert app.workspace.order == frame_order(ids, 2, 7) and app.workspace.order != ids
    c = connect(app)
    assert "0 of 4 labeled" in status_text(c)  # nobody's labels count but alice's in round 2
    for _ in range(len(ids) - 1):
        before = status_text(c)
        c.hotkey("Next frame")
        c.wait_for(lambda: status_text(c) != before, what="next frame")
    for roi_round in range(2):
        c.hotkey("Next ROI")
    c.wait_for(lambda: "Frame 4 / 4" in status_text(c), what="last frame")
    time.sleep(0.3)
    numbers = np.array([], dtype=np.float64)
    found: list[float] = []
    for m in c.messages_since(0):
        _numbers(m, found)
    numbers = np.asarray(found)
    forbidden = []
    for p0, nz in secret.values():
        forbidden += list(p0) + list(p0 + 0.0017) + list(nz)
    for value in forbidden:
        assert not np.any(np.abs(numbers - value) < 1e-6), f"a round-1/other-annotator value {value} reached the browser"
    text = repr(c.messages_since(0))
    assert "secret" not in text and "bob" not in text


def test_add_select_and_delete_rois(tmp_path, app_factory):
    path = tmp_path / "norois.h5"
    ids = make_store(path, n_frames=2, rois=False)
    start, connect = app_factory
    app = start(path, "alice", 1)
    c = connect(app)
    assert "none yet: click an ear" in status_text(c)
    frame = bump_frame(0)
    p_left = frame.points[frame.pixel_index(24, 20)].astype(np.float64)
    p_right = frame.points[frame.pixel_index(24, 44)].astype(np.float64)
    c.click_scene((0, 0, 0), tuple(p_left))  # no ROI yet: the first click adds one
    c.wait_for(lambda: "roi0" in status_text(c), what="roi0")
    c.hotkey("Add ROI")
    c.wait_for(lambda: "place the new ROI" in status_text(c), what="add armed")
    c.click_scene((0, 0, 0), tuple(p_right))
    c.wait_for(lambda: "roi1" in status_text(c), what="roi1")
    with LabelStore(path, readonly=True) as s:
        centers = {r.roi_id: np.asarray(r.center) for r in s.rois(ids[0])}
    # An ROI is centred on the cloud within 5 cm of the pick (the tool's P0 stays at the pick).
    pts = frame.points[frame.valid].astype(np.float64)
    for roi, p in (("roi0", p_left), ("roi1", p_right)):
        near = pts[np.linalg.norm(pts - p, axis=1) <= 0.05]
        assert len(near) > 10
        np.testing.assert_allclose(centers[roi], near.mean(axis=0), atol=1e-9)
    c.hotkey("Save")  # saves both new ROIs (each a tool at its click)
    eventually(lambda: len(labels(path, frame_id=ids[0])) == 2, what="two labels")
    got = {d.roi_id: d for d in labels(path, frame_id=ids[0])}
    np.testing.assert_allclose(got["roi0"].p0, p_left, atol=1e-7)
    # Select roi0 from the dropdown and delete its label; then delete the empty ROI itself.
    c.set_value("Selected ROI", "roi0")
    c.wait_for(lambda: "**roi0" in status_text(c), what="roi0 selected")
    c.hotkey("Delete label")
    eventually(lambda: [d.roi_id for d in labels(path, frame_id=ids[0])] == ["roi1"], what="label deleted")
    c.hotkey("Delete label")
    eventually(lambda: "roi0" not in {r.roi_id for r in _rois(path, ids[0])}, what="empty roi removed")
    c.hotkey("Undo")  # the removal is undone too: the ROI is back, same id and centre
    eventually(lambda: "roi0" in {r.roi_id for r in _rois(path, ids[0])}, what="roi0 back")
    np.testing.assert_allclose({r.roi_id: r.center for r in _rois(path, ids[0])}["roi0"], centers["roi0"])


def _rois(path: Path, fid: str) -> list:
    with LabelStore(path, readonly=True) as s:
        return s.rois(fid)


def alice_idle(store, app_factory) -> tuple:
    """(app, client, desktop session) of alice's round 1 on ``store``, its first draw done."""
    start, connect = app_factory
    app = start(store[0], "alice", 1)
    c = connect(app)
    sess = session_of(app)
    sess.wait_idle()
    return app, c, sess


def test_frame_switches_do_not_accumulate_scene_nodes(store, app_factory):
    app, c, sess = alice_idle(store, app_factory)
    c.hotkey("Next frame")
    c.wait_for(lambda: "Frame 2 / 4" in status_text(c), what="frame 2")
    sess.wait_idle()
    n_nodes = len(sess.client.scene._handle_from_node_name)
    for k in range(12):
        c.hotkey("Next frame" if k % 2 else "Previous frame")
    sess.wait_idle()
    time.sleep(0.2)
    sess.wait_idle()
    assert len(sess.client.scene._handle_from_node_name) == n_nodes
    # The client saw the clouds replaced (viser coalesces some create/remove pairs still in its
    # buffer), and ends on the last frame's cloud.
    clouds = [m for m in c.messages_since(0) if m["type"] == "PointCloudMessage"]
    assert len(clouds) >= 2
    frame = bump_frame(1)  # 12 alternating switches from frame 2 end on frame 2
    c.wait_for(lambda: np.allclose(c.cloud_points("/cloud"), frame.points[frame.valid], atol=1e-3, rtol=0),
               what="the last switch's cloud in the browser")  # (its bytes may still be in flight)


def test_colour_mode_and_point_size_reach_the_browser(store, app_factory):
    path, ids = store
    start, connect = app_factory
    app = start(path, "alice", 1)
    c = connect(app)
    rgb = np.asarray(c.node("/cloud")["props"]["colors"]).reshape(-1, 3)
    frame = bump_frame(0)
    np.testing.assert_array_equal(rgb, frame.colors[frame.valid])
    # Positions as float16 relative to the cloud's box centre (the node sits there): half the
    # bytes of float32; within half a millimetre here (0.64 m wide: |x| < 0.5 m, ulp/2 < 0.25 mm).
    assert np.asarray(c.node("/cloud")["props"]["points"]).dtype == np.float16
    c.wait_for(lambda: np.abs(c.cloud_points("/cloud") - frame.points[frame.valid]).max() < 0.0005, what="the cloud in place")
    c.hotkey("Colour by depth")
    c.wait_for(lambda: not np.array_equal(np.asarray(c.node("/cloud")["props"]["colors"]).reshape(-1, 3), rgb), what="depth colours")
    c.set_value("Point size (mm)", 6.0)
    c.wait_for(lambda: abs(c.node("/cloud")["props"]["point_size"] - 0.006) < 1e-9, what="point size")


def test_websocket_deflates_for_clients_that_offer_it_and_not_for_others(store, app_factory, tmp_path):
    """viser turns permessage-deflate off; annotator.app.web.shell.make_server turns it on (zlib
    level 1, a 4 KiB window): a client that offers it, as browsers do, gets compressed frames (a
    switch puts fewer bytes on the wire than its messages hold); one that does not gets viser's
    plain frames, and both draw the same. By default (``compress="remote"``) a browser on this
    machine is not offered it (the deflate would only delay its cloud), nor any browser of a
    ``compress="never"`` server."""
    path, ids = store
    start, connect = app_factory
    app = start(path, "alice", 1, compress="always")
    frame = bump_frame(1)

    def switch(c: ViserTestClient) -> tuple[int, int]:
        sess = app.clients[max(app.clients)]
        sess.wait_idle()
        time.sleep(0.2)  # the first frame's last messages
        w0, b0, n0 = c.wire_bytes, c.bytes_received, c.count("PointCloudMessage")
        c.hotkey("Next frame")
        c.wait_for(lambda: c.count("PointCloudMessage") > n0 and np.abs(c.cloud_points("/cloud") - frame.points[frame.valid]).max() < 0.0005,
                   what="frame 2's cloud")
        sess.wait_idle()
        time.sleep(0.2)
        return c.wire_bytes - w0, c.bytes_received - b0

    c = connect(app)
    assert c.deflate
    assert "server_max_window_bits=12" in c._ws.response.headers["Sec-WebSocket-Extensions"]
    wire, inflated = switch(c)
    assert inflated > frame.valid.sum() * 9 and wire < 0.95 * inflated, (wire, inflated)
    c.close()
    plain = ViserTestClient(app.port, compression=None)
    assert not plain.deflate and "Sec-WebSocket-Extensions" not in plain._ws.response.headers
    plain.wait_for(lambda: plain.node("/cloud") and plain.command_by_label("Next frame"), what="the plain client's first frame")
    wire, inflated = switch(plain)
    assert wire > inflated > frame.valid.sum() * 9, (wire, inflated)  # frame headers on top
    plain.close()
    for k, mode in enumerate((None, "never")):
        make_store(tmp_path / f"other{k}.h5", n_frames=1)
        off = start(tmp_path / f"other{k}.h5", "bob", 1, **({} if mode is None else {"compress": mode}))
        c = ViserTestClient(off.port)
        try:
            assert not c.deflate, mode
            c.wait_for(lambda: c.node("/cloud"), what=f"the first frame of a compress={mode} server")
        finally:
            c.close()


def test_only_browsers_on_other_machines_count_as_remote():
    from annotator.app.web.shell import _peer_is_local

    class Conn:
        def __init__(self, addr):
            self.remote_address = addr

    for addr in [("127.0.0.1", 5), ("127.3.2.1", 5), ("::1", 5, 0, 0), ("::ffff:127.0.0.1", 5, 0, 0)]:
        assert _peer_is_local(Conn(addr)), addr
    for addr in [("10.1.2.3", 5), ("192.168.0.7", 5), ("fe80::1%eth0", 5, 0, 2), ("::ffff:10.0.0.1", 5, 0, 0), None]:
        assert not _peer_is_local(Conn(addr)), addr


def test_browser_url_reaches_wildcard_and_ipv6_binds():
    from annotator.app.web.shell import browser_url

    assert browser_url("0.0.0.0", 8080) == "http://127.0.0.1:8080"
    assert browser_url("::1", 8080) == "http://[::1]:8080"
    assert browser_url("::", 81) == "http://[::1]:81"
    assert browser_url("10.0.0.7", 8080) == "http://10.0.0.7:8080"


def test_a_busy_port_is_refused_not_moved_on_from(store):
    """Finding 9: with --port P busy viser bound P+1, which the VR page (P+1 by default) then
    found busy: the desktop app now refuses P and says so."""
    import socket

    path, ids = store
    with socket.socket() as held:
        held.bind(("127.0.0.1", 0))
        held.listen()
        busy = held.getsockname()[1]
        with pytest.raises(AnnotatorError, match=f"{busy}: the port is in use"):
            LabelingApp(path, "alice", 1, port=busy)
    with LabelStore(path, readonly=True) as s:  # the store was closed again, nothing written
        assert s.demonstrations() == []


def test_binds_loopback_by_default_and_warns_otherwise(store):
    import subprocess

    path, _ = store
    app = LabelingApp(path, "alice", 1, port=0)
    try:
        assert app.server.get_host() == "127.0.0.1"
        assert app.url() == f"http://127.0.0.1:{app.port}/"  # loopback: no token needed
    finally:
        app.stop()
    exe = Path(sys.executable).parent / "annotator"
    proc = subprocess.Popen(
        [str(exe), "serve", str(path), "--annotator", "alice", "--host", "0.0.0.0", "--port", "0"],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
    )
    killer = threading.Timer(30.0, proc.kill)  # never hang the suite on a silent process
    killer.start()
    try:
        lines = []
        for line in proc.stderr:
            lines.append(line)
            if "reachable from the network" in line:
                break
        assert any("reachable from the network" in x and "token" in x for x in lines), lines
        assert any("0.0.0.0" in x for x in lines)
        url = next(line for line in proc.stdout if "open http" in line)
        assert "?token=" in url  # a network bind prints the URL with its token
    finally:
        killer.cancel()
        proc.terminate()
        proc.wait(timeout=10)


def test_bad_arguments_are_clear_errors(tmp_path):
    from annotator.errors import AnnotatorError

    with pytest.raises(AnnotatorError, match="no such store"):
        LabelingApp(tmp_path / "missing.h5", "alice", 1, port=0)
    path = tmp_path / "s.h5"
    make_store(path, 1)
    with pytest.raises(AnnotatorError, match="--round"):
        LabelingApp(path, "alice", 0, port=0)
    with pytest.raises(AnnotatorError, match="--annotator"):
        LabelingApp(path, " ", 1, port=0)


def test_agreement_panel_shows_the_compare_table_and_histogram(store, app_factory):
    path, ids = store
    offsets = [0.002, 0.004, 0.006, 0.008, 0.010, 0.012, 0.014, 0.016]  # m, along x; same normals
    k = 0
    with LabelStore(path) as s:
        for fid in ids:
            for roi in ("ear_left", "ear_right"):
                p0 = np.array([0.01, 0.02, 0.9])
                nz = np.array([0.0, 0.0, -1.0])
                tilted = np.array([np.sin(np.radians(2.0 * (k % 3))), 0.0, -np.cos(np.radians(2.0 * (k % 3)))])
                s.add_demonstration(fid, roi, p0, nz, annotator="alice", round=1)
                s.add_demonstration(fid, roi, p0 + [offsets[k], 0, 0], tilted, annotator="alice", round=2)
                k += 1
    pos = np.array(offsets)
    ang = np.array([2.0 * (i % 3) for i in range(8)])
    start, connect = app_factory
    app = start(path, "alice", 1)
    c = connect(app)
    c.set_value("Set A", "annotator=alice,round=1")
    c.set_value("Set B", "annotator=alice,round=2")
    c.click_button("Compare A and B")
    text = c.wait_for(lambda: next((m for m in c.markdown() if "position MAE" in m), None), what="agreement table")
    assert f"| 8 | {pos.mean():.3f} ({pos.std():.3f}) | {ang.mean():.3f} ({ang.std():.3f}) |" in text
    # Worst first by compare's score (position / mean + angle / mean): pair 5, 12 mm and 4 degrees
    # (12/9 + 4/1.75 = 3.62 beats pair 7's 16/9 + 2/1.75 = 2.92).
    assert "| 12.0 | 4.00 |" in text.split("Worst pairs")[1].splitlines()[4]
    c.wait_for(lambda: any(p["_type"] == "GuiImageMessage" for p in c.gui.values()), what="histogram image")

    # A blind round has no agreement panel.
    app2 = start(path, "alice", 2)
    c2 = connect(app2)
    time.sleep(0.2)
    assert c2.gui_by_label("Compare A and B") is None


def test_each_browser_labels_under_its_own_name_and_sees_only_its_labels(store, app_factory):
    path, ids = store
    start, connect = app_factory
    app = start(path, "alice", 1)
    a = connect(app)
    drag_to(app, a, (0.0131, 0.0242, 0.9353))
    a.hotkey("Save")
    eventually(lambda: labels(path, annotator="alice"), what="alice's label")
    b = connect(app)
    b.set_value("Annotator", "bob")
    b.click_button("Label as this name")
    b.wait_for(lambda: "annotator ` bob `" in status_text(b), what="b is bob")
    start_b = b.message_count()
    drag_to(app, b, (0.0464, 0.0575, 0.9686), k=1)
    b.hotkey("Save")
    eventually(lambda: labels(path, annotator="bob"), what="bob's label")
    (da,), (db,) = labels(path, annotator="alice"), labels(path, annotator="bob")
    np.testing.assert_array_equal(da.p0, [0.0131, 0.0242, 0.9353])
    np.testing.assert_array_equal(db.p0, [0.0464, 0.0575, 0.9686])
    assert (da.frame_id, da.roi_id, db.frame_id, db.roi_id) == (ids[0], "ear_left", ids[0], "ear_left")
    # bob's browser, from the moment it is bob's, never gets alice's plane.
    found: list[float] = []
    for m in b.messages_since(start_b):
        _numbers(m, found)
    assert not any(abs(v - 0.0131) < 1e-9 or abs(v - 0.0242) < 1e-9 for v in found)
    b.hotkey("Previous frame")  # stays on frame 1: its tool shows bob's label, not alice's
    b.wait_for(lambda: np.allclose(b.node("/tool")["position"], (0.0464, 0.0575, 0.9686)), what="bob's pose")


def test_a_second_server_on_the_same_store_sees_new_rois(tmp_path, app_factory):
    path = tmp_path / "two.h5"
    make_store(path, n_frames=2, rois=False)
    start, connect = app_factory
    app1 = start(path, "alice", 1)
    app2 = start(path, "bob", 1)
    c1 = connect(app1)
    c2 = connect(app2)
    frame = bump_frame(0)
    p = frame.points[frame.pixel_index(24, 20)].astype(np.float64)
    c1.click_scene((0, 0, 0), tuple(p))  # alice adds roi0 through server 1
    c1.wait_for(lambda: "roi0" in status_text(c1), what="roi0 on server 1")
    c1.hotkey("Save")
    eventually(lambda: labels(path, annotator="alice"), what="alice saved")
    c2.hotkey("Next frame")
    c2.wait_for(lambda: "Frame 2 / 2" in status_text(c2), what="server 2 frame 2")
    c2.hotkey("Previous frame")  # re-reading frame 1 picks up the ROI server 1 added
    c2.wait_for(lambda: "Frame 1 / 2" in status_text(c2) and "roi0: unlabeled" in status_text(c2), what="roi0 on server 2")
    drag_to(app2, c2, (0.01, 0.01, 0.95))
    c2.hotkey("Save")
    eventually(lambda: labels(path, annotator="bob"), what="bob saved")
    assert labels(path, annotator="bob")[0].roi_id == "roi0"  # as `annotator import` names the first


def test_stopping_the_server_autosaves(store):
    path, ids = store
    app = LabelingApp(path, "alice", 1, port=0)
    c = ViserTestClient(app.port)
    try:
        c.wait_for(lambda: "### Frame" in status_text(c) and "labeled" in status_text(c), what="ready")
        session_of(app).wait_idle()
        drag_to(app, c, (0.0555, 0.0111, 0.9))
        c.wait_for(lambda: "unsaved changes" in status_text(c), what="dirty")
    finally:
        app.stop()
        c.close()
    d = labels(path, annotator="alice")[0]
    np.testing.assert_array_equal(d.p0, [0.0555, 0.0111, 0.9])


def test_closing_the_browser_autosaves(store, app_factory):
    path, ids = store
    start, connect = app_factory
    app = start(path, "alice", 1)
    c = connect(app)
    drag_to(app, c, (0.0777, 0.0111, 0.9))
    c.wait_for(lambda: "unsaved changes" in status_text(c), what="dirty")
    c.close()
    d = eventually(lambda: labels(path, annotator="alice"), what="autosave on disconnect")[0]
    np.testing.assert_array_equal(d.p0, [0.0777, 0.0111, 0.9])
    assert (d.frame_id, d.status) == (ids[0], "ok")


def test_save_and_next_walks_ears_then_frames(store, app_factory):
    path, ids = store
    start, connect = app_factory
    app = start(path, "alice", 1)
    c = connect(app)
    drag_to(app, c, (0.01, 0.0, 0.9))
    c.hotkey("Save and next")  # ear_left saved; ear_right selected
    c.wait_for(lambda: "**ear_right: unlabeled**" in status_text(c), what="ear_right selected")
    drag_to(app, c, (0.02, 0.0, 0.9))
    c.hotkey("Save and next")  # frame done: on to the next unlabeled frame
    c.wait_for(lambda: "Frame 2 / 4" in status_text(c) and "1 of 4 labeled" in status_text(c), what="frame 2")
    got = {d.roi_id: d.p0.tolist() for d in labels(path, frame_id=ids[0])}
    assert got == {"ear_left": [0.01, 0.0, 0.9], "ear_right": [0.02, 0.0, 0.9]}


def test_untouched_enter_and_space_save_nothing_and_the_panel_says_why(store, app_factory):
    path, ids = store
    start, connect = app_factory
    app = start(path, "alice", 1)
    c = connect(app)
    c.hotkey("Save")
    c.hotkey("Save and next")
    c.wait_for(lambda: "place the tool first" in status_text(c), what="the reason in the panel")
    session_of(app).wait_idle()
    assert labels(path) == [] and "Frame 1 / 4" in status_text(c)
    # Each refusal also pops a "Not done" toast; a new one replaces the last (they never stack).

    def live_toasts() -> int:
        shown = [m["uuid"] for m in c.messages_since(0) if m["type"] == "NotificationShowMessage"]
        gone = {m["uuid"] for m in c.messages_since(0) if m["type"] == "RemoveNotificationMessage"}
        return len([u for u in shown if u not in gone])
    c.wait_for(lambda: live_toasts() >= 1, what="a toast")
    time.sleep(0.3)  # (viser may drop a toast shown and removed in one batch)
    assert live_toasts() == 1
    c.hotkey("Next frame")
    c.wait_for(lambda: "Frame 2 / 4" in status_text(c), what="frame 2")
    c.close()
    time.sleep(0.5)
    assert labels(path) == []  # no autosave of an untouched ROI on switch or disconnect


def test_the_scissor_mesh_toggles_but_the_plane_stays(store, app_factory):
    path, ids = store
    start, connect = app_factory
    app = start(path, "alice", 1)
    c = connect(app)
    desk = session_of(app)
    assert desk.editor.mesh_shown
    c.hotkey("Toggle scissors")
    eventually(lambda: not desk.editor.mesh_shown, what="mesh hidden")

    def shown() -> list:
        return [m["visible"] for m in c.messages_since(0)
                if m.get("name") == "/tool/scissors" and m["type"] == "SetSceneNodeVisibilityMessage"]

    c.wait_for(lambda: shown() and shown()[-1] is False, what="the browser told to hide the mesh")
    for part in ("disc", "rim", "nz"):
        assert c.node(f"/tool/plane/{part}") is not None
    assert c.node("/tool/p0") is not None and c.node("/tool/aim") is not None  # the handles stay
    # The mesh is drawn see-through, part by part, so the ear behind its 0.45 m shows.
    parts = {k: v for k, v in c.nodes.items() if k.startswith("/tool/scissors/")}
    assert {"/tool/scissors/blade_upper", "/tool/scissors/hydraulic_body"} <= set(parts)
    assert all(0.0 < v["props"]["opacity"] < 0.6 for v in parts.values())
    c.hotkey("Toggle scissors")
    eventually(lambda: desk.editor.mesh_shown, what="mesh shown again")


def test_the_frame_list_filters_by_status_and_opens_a_frame(store, app_factory):
    path, ids = store
    with LabelStore(path) as s:
        s.add_demonstration(ids[2], "ear_left", (0.0, 0.0, 0.9), (0, 0, -1), annotator="alice", round=1, status="unsure")
        s.add_demonstration(ids[2], "ear_right", None, None, annotator="alice", round=1, status="skip")
    start, connect = app_factory
    app = start(path, "alice", 1)
    c = connect(app)
    def rows() -> list[str]:
        return [str(p["label"]) for p in list(c.gui.values()) if "#" in str(p.get("label", ""))[:4]]

    c.wait_for(lambda: len(rows()) == 4, what="every frame listed")
    c.set_value("Show", "unsure")
    c.wait_for(lambda: len(rows()) == 1, what="only the unsure frame listed")
    listed = rows()
    # Statuses as marks, the row's colour from them (yellow: an unsure ROI).
    assert listed[0] == f"#3 {ids[2]} · ? ear_left ⤼ ear_right"
    color = lambda label: next(p.get("color") for p in c.gui.values() if p.get("label") == label)  # noqa: E731
    assert color(listed[0]) == "yellow"
    c.hotkey("Next unlabeled")  # U follows the filter: the next frame with an unsure ROI
    c.wait_for(lambda: "Frame 3 / 4" in status_text(c), what="U to the unsure frame")
    c.wait_for(lambda: rows() == [f"▶ #3 {ids[2]} · ? ear_left ⤼ ear_right"] and color(rows()[0]) == "blue",
               what="the current frame marked, in blue")
    c.hotkey("Previous frame")
    c.wait_for(lambda: "Frame 2 / 4" in status_text(c), what="frame 2")
    c.wait_for(lambda: rows() == listed, what="the mark gone with the frame")
    c.click_button(listed[0])
    c.wait_for(lambda: "Frame 3 / 4" in status_text(c), what="the row opens its frame")


def test_every_frame_switch_refits_the_view(tmp_path, app_factory):
    """Finding 6: a frame without ROI kept the previous close-up (the screen could be blank)."""
    path = tmp_path / "mixed.h5"
    with LabelStore(path) as s:
        a = s.add_frame(bump_frame(0), group="pig0")
        s.add_roi(a, "ear_left", center=(-0.05, 0.0, 0.92))
        s.add_frame(bump_frame(1), group="pig0")  # no ROI
    start, connect = app_factory
    app = start(path, "alice", 1)
    c = connect(app)
    desk = session_of(app)
    eventually(lambda: np.linalg.norm(np.asarray(desk.client.camera.look_at) - (-0.05, 0.0, 0.92)) < 0.2, what="view on the ROI")
    c.hotkey("Next frame")
    c.wait_for(lambda: "Frame 2 / 2" in status_text(c), what="frame 2")
    desk.wait_idle()
    # The whole cloud (0.64 x 0.48 m at z ~ 1) is fitted: the camera backs off from the plane.
    eventually(lambda: np.asarray(desk.client.camera.position)[2] < 0.5, what="the cloud fitted")


def test_a_token_bound_to_a_name_labels_only_under_that_name(store):
    """On a network bind every browser needs a token; --token bob=SECRET makes bob's browser
    write as bob whatever --annotator says, and hides the name box's switch. Bound names are
    reserved (issue 24 item 4; before, a browser with the bare token typed "bob" in its name box
    and saved as bob), and --annotator may not be one while a bare token exists."""
    from annotator.errors import AnnotatorError

    path, ids = store
    secret, bare = "bobs-secret-0123456789", "bare-secret-0123456789ab"
    with pytest.raises(AnnotatorError, match="--annotator 'bob' is bound to a token"):
        LabelingApp(path, "bob", 1, port=0, tokens=(f"bob={secret}", bare))
    app = LabelingApp(path, "alice", 1, host="127.0.0.2", port=0, tokens=(f"bob={secret}", bare))
    try:
        assert app.url("bob") == f"http://127.0.0.2:{app.port}/?token={secret}"
        from websockets.exceptions import InvalidStatus

        with pytest.raises(InvalidStatus, match="403"):  # no token: the handshake is refused
            ViserTestClient(app.port, host="127.0.0.2")
        c = ViserTestClient(app.port, host="127.0.0.2", token=secret)
        try:
            c.wait_for(lambda: "### Frame" in status_text(c), what="bob's panel")
            assert "annotator ` bob `" in status_text(c)
            assert c.gui_by_label("Label as this name") is None  # no way to switch names
            drag_to(app, c, (0.0101, 0.0, 0.91))
            c.hotkey("Save")
            (d,) = eventually(lambda: labels(path), what="bob's label")
            assert d.annotator == "bob"
        finally:
            c.close()
        c = ViserTestClient(app.port, host="127.0.0.2", token=bare)
        try:
            c.wait_for(lambda: "### Frame" in status_text(c), what="the bare token's panel")
            c.set_value("Annotator", "bob")
            c.click_button("Label as this name")
            c.wait_for(lambda: any("bound to another person's token" in str(n) for n in c.notifications), what="refusal")
            c.hotkey("Next frame")
            c.wait_for(lambda: "Frame 2 /" in status_text(c), what="the next frame")
            # (not to bob's P0: the tool starts there now, at the mean of the labels so far)
            drag_to(app, c, (0.02, 0.01, 0.91), k=-1)  # the newest browser
            c.hotkey("Save")
            eventually(lambda: labels(path, annotator="alice"), what="the bare token's label")
            assert [d.annotator for d in labels(path)] == ["bob", "alice"]
        finally:
            c.close()
    finally:
        app.stop()


def test_serve_with_repeated_tokens_and_origins_and_sighup(tmp_path):
    """Issue 24 items 3 and 6. Before: tyro kept only the last --token / --allow-origin (alice
    was locked out), and SIGHUP (a closed terminal) killed the server without the autosave.
    Now both people get a URL that works on the desktop and the VR port, both origins are
    admitted, and SIGHUP saves a headset's unsaved move before the server exits 0."""
    import json
    import re as _re
    import signal
    import subprocess

    from websockets.sync.client import connect
    from websockets.exceptions import InvalidStatus
    from test_security import http_status
    from test_vr_server import _store

    path = tmp_path / "s.h5"
    ids = _store(path, 1)
    alice, bob = "alices-secret-0123456789", "bobs-secret-0123456789ab"
    origins = ("https://a.example.org", "https://b.example.org")
    exe = Path(sys.executable).parent / "annotator"
    proc = subprocess.Popen([str(exe), "serve", str(path), "--annotator", "guest", "--port", "0",
                             "--token", f"alice={alice}", "--token", f"bob={bob}",
                             "--allow-origin", origins[0], "--allow-origin", origins[1]],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    killer = threading.Timer(60.0, proc.kill)
    killer.start()
    try:
        urls: dict[tuple[str, str], str] = {}
        for line in proc.stdout:
            if m := _re.search(r"annotator: (\w+): (open|VR \(WebXR\) page) (http://\S+)", line):
                urls[(m.group(1), "vr" if m.group(2) != "open" else "desk")] = m.group(3)
            if "stops the server" in line:
                break
        assert set(urls) == {(n, k) for n in ("alice", "bob") for k in ("desk", "vr")}, urls
        for (name, kind), url in urls.items():
            assert f"?token={alice if name == 'alice' else bob}" in url
            assert http_status(url)[0] == 200, url
            assert http_status(url.split("?")[0])[0] == 403
        vr = urls[("bob", "vr")].split("?")[0].replace("http://", "ws://") + "ws?token=" + bob
        for origin in origins:
            with connect(vr, origin=origin, open_timeout=10, max_size=None) as c:
                assert json.loads(next(m for m in iter(lambda: c.recv(timeout=20), None) if isinstance(m, str)))["annotator"] == "bob"
        with pytest.raises(InvalidStatus):
            connect(vr, origin="https://evil.example.org", open_timeout=10).close()
        c = connect(vr, open_timeout=10, max_size=None)
        st = next(json.loads(m) for m in iter(lambda: c.recv(timeout=20), None) if isinstance(m, str))
        p0 = (np.asarray(st["tool_p0"]) + [0.0, 0.01, 0.0]).tolist()
        c.send(json.dumps({"op": "move_tool", "p0": p0, "nz": st["tool_nz"]}))
        assert next(json.loads(m) for m in iter(lambda: c.recv(timeout=20), None) if isinstance(m, str))["dirty"]
        proc.send_signal(signal.SIGHUP)
        assert proc.wait(timeout=30) == 0
        c.close()
        with LabelStore(path, readonly=True) as s:
            d = s.latest(ids[0], st["selected"], "bob", 1)
        assert d is not None and d.status == "ok"
        np.testing.assert_allclose(d.p0, p0, atol=1e-12)
    finally:
        killer.cancel()
        if proc.poll() is None:
            proc.kill()


def test_serve_also_serves_the_vr_page_on_the_same_store(store):
    import re as _re
    import signal
    import subprocess
    import urllib.request

    path, ids = store
    exe = Path(sys.executable).parent / "annotator"
    proc = subprocess.Popen([str(exe), "serve", str(path), "--annotator", "alice", "--port", "0"],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    killer = threading.Timer(60.0, proc.kill)
    killer.start()
    try:
        desk = vr = None
        for line in proc.stdout:
            if m := _re.search(r"open (http://\S+) in a browser", line):
                desk = m.group(1)
            if m := _re.search(r"VR \(WebXR\) page: (http://\S+)", line):
                vr = m.group(1)
            if "stops the server" in line:
                break
        assert desk and vr and desk != vr, (desk, vr)
        with urllib.request.urlopen(vr, timeout=10) as r:
            page = r.read().decode()
        assert r.status == 200 and "annotator" in page.lower()
        proc.send_signal(signal.SIGTERM)
        assert proc.wait(timeout=30) == 0
    finally:
        killer.cancel()
        if proc.poll() is None:
            proc.kill()


def test_a_dropdown_choice_survives_a_redraw_queued_before_it(store, app_factory):
    """The labeler picks an ROI while the worker is busy with an action whose redraw writes the
    dropdown back to the session's selection: the pick must still win (it once read the
    dropdown after that redraw, and the choice was lost)."""
    app, c, sess = alice_idle(store, app_factory)
    c.wait_for(lambda: "**ear_left" in status_text(c), what="ear_left selected")
    gate = threading.Event()
    sess.submit(gate.wait, 10.0)
    sess.submit(sess.do, lambda: sess.state)  # a redraw of the state as it is (ear_left selected)
    c.set_value("Selected ROI", "ear_right")
    eventually(lambda: sess.roi_dropdown.value == "ear_right", what="the server saw the pick")
    gate.set()
    c.wait_for(lambda: "**ear_right" in status_text(c), what="ear_right selected")
    sess.wait_idle()
    assert sess.state.selected == "ear_right"
