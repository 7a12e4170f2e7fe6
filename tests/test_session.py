"""The labeling session's rules, without a browser or a websocket (annotator.labeling.session).

Every test runs a real LabelingWorkspace over a real HDF5 store and checks what the store holds.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from annotator.app.wording import desktop_text
from annotator.labeling.frames import median_spacing
from annotator.labeling.session import LabelingSession
from annotator.labeling.workspace import LabelingWorkspace
from annotator.app.views import cloud_sphere, fit_sphere, project, PANEL_FRACTION
from annotator.store import LabelStore
from test_app_labeling import bump_frame, make_store


@pytest.fixture
def ws(tmp_path: Path):
    path = tmp_path / "labels.h5"
    ids = make_store(path)
    w = LabelingWorkspace(path, prefetch=False)
    yield w, ids
    w.close()


def demos(ws: LabelingWorkspace, **kw) -> list:
    with ws.lock:
        return ws.store.demonstrations(**kw)


def on_bump(fid_index: int = 0) -> np.ndarray:
    """A cloud point on the bump of frame ``fid_index`` (pixel row 24, column 40)."""
    f = bump_frame(fid_index)
    return f.points[f.pixel_index(24, 40)].astype(np.float64)


def test_the_session_module_needs_no_viser():
    code = "import sys, annotator.labeling.session, annotator.app.views; assert 'viser' not in sys.modules"
    subprocess.run([sys.executable, "-c", code], check=True)


def test_saving_an_untouched_roi_writes_nothing_and_says_so(ws):
    w, ids = ws
    s = LabelingSession(w, "alice")
    st = s.open(0)
    assert st.selected == "ear_left" and not st.tool_placed
    st = s.save()
    assert demos(w) == []
    assert any("place the tool first" in desktop_text(m) for m in st.messages)
    st = s.save_and_next()
    assert demos(w) == [] and st.index == 0 and st.selected == "ear_left"
    s.next_frame()
    s.close()
    assert demos(w) == []  # neither the frame switch nor the close autosaved anything


def test_a_click_off_the_cloud_moves_nothing(ws):
    w, ids = ws
    s = LabelingSession(w, "alice")
    st0 = s.open(0)
    # A ray to the side of the 64x48 bump frame (0.64 m wide at z = 1): far from every point.
    st = s.click((0.0, 0.0, 0.0), (2.0, 0.0, 1.0))
    assert any("missed the cloud" in desktop_text(m) for m in st.messages)
    np.testing.assert_array_equal(st.tool_p0, st0.tool_p0)
    assert not st.dirty and not st.tool_placed
    s.save()
    s.close()
    assert demos(w) == []


def test_a_click_on_the_cloud_places_p0_and_close_saves_it(ws):
    w, ids = ws
    s = LabelingSession(w, "alice")
    s.open(0)
    target = on_bump(0)
    ray = target + [0.0004, 0.0, 0.0]
    st = s.click((0.0, 0.0, 0.0), ray)
    under = ray * (target @ ray) / (ray @ ray)  # on the ray, at the picked point's depth
    np.testing.assert_allclose(st.tool_p0, under, atol=1e-9)
    assert np.linalg.norm(st.tool_p0 - target) < 0.0004
    assert st.dirty and st.tool_placed
    s.close()  # the browser went away: autosaved as ok
    (d,) = demos(w)
    assert (d.roi_id, d.status, d.annotator, d.round) == ("ear_left", "ok", "alice", 1)
    np.testing.assert_allclose(d.p0, under, atol=1e-9)


def test_the_click_tolerance_is_a_few_point_spacings(ws):
    w, ids = ws
    s = LabelingSession(w, "alice")
    st = s.open(0)
    spacing = st.frame.spacing
    assert 0.009 < spacing < 0.011  # the bump frame's 1 cm grid
    edge = st.frame.points[np.argmax(st.frame.points[:, 0])].astype(np.float64)
    near = edge + [2.0 * spacing, 0.0, 0.0]  # two spacings beyond the last column: counts
    far = edge + [4.0 * spacing, 0.0, 0.0]  # four: does not
    assert s.click((near[0], near[1], 0.0), (0.0, 0.0, 1.0)).tool_placed
    st = s.undo()
    assert not st.tool_placed
    assert not s.click((far[0], far[1], 0.0), (0.0, 0.0, 1.0)).tool_placed


def test_undo_and_redo_step_one_edit_at_a_time(ws):
    w, ids = ws
    s = LabelingSession(w, "alice")
    s.open(0)
    nz = np.array([0.0, 0.0, -1.0])
    s.move_tool((0.01, 0.0, 0.9), nz)
    s.move_tool((0.02, 0.0, 0.9), nz)  # the same drag: one undo step
    s.end_move()
    s.move_tool((0.05, 0.0, 0.9), nz)
    s.end_move()
    st = s.undo()
    np.testing.assert_array_equal(st.tool_p0, [0.02, 0.0, 0.9])
    st = s.undo()
    assert not st.tool_placed and not st.dirty  # back to the untouched start
    st = s.redo()
    np.testing.assert_array_equal(st.tool_p0, [0.02, 0.0, 0.9])
    st = s.redo()
    np.testing.assert_array_equal(st.tool_p0, [0.05, 0.0, 0.9])
    assert any("nothing to redo" in desktop_text(m) for m in s.redo().messages)
    s.save()
    assert len(demos(w)) == 1
    st = s.undo()  # undoes the save: the label is deleted (a new version), the edit stays undoable
    assert demos(w) == [] and st.rois[0].status is None
    st = s.redo()
    (d,) = demos(w)
    np.testing.assert_array_equal(d.p0, [0.05, 0.0, 0.9])


def test_a_drag_that_moves_p0_by_centimetres_says_so(ws):
    """Finding 5: a drag meant for the tilt moved P0 4.4 cm, shown only as "unsaved changes"."""
    w, ids = ws
    s = LabelingSession(w, "alice")
    st = s.open(0)
    c, nz = st.tool_p0.copy(), st.tool_nz.copy()
    s.move_tool(c + [0.01, 0.0, 0.0], nz)
    s.move_tool(c + [0.044, 0.0, 0.0], nz)
    st = s.move_tool(c + [0.044, 0.0, 0.0], nz, end=True)  # one drag; its end repeats the last pose
    assert any("moved P0 of ear_left by 44 mm" in desktop_text(m) for m in st.messages)
    st = s.move_tool(c + [0.046, 0.0, 0.0], nz, end=True)  # a 2 mm nudge: nothing to say
    assert not any("moved P0" in desktop_text(m) for m in st.messages)
    s.undo()
    assert np.allclose(s.undo().tool_p0, c)  # each drag one undo step


def test_removing_a_new_roi_and_saving_both_undo(tmp_path: Path):
    """Finding 9: Delete of an ROI just created could not be undone, and undoing a save showed
    the grey starting pose instead of the plane that had been saved."""
    path = tmp_path / "norois.h5"
    make_store(path, n_frames=1, rois=False)
    w = LabelingWorkspace(path, prefetch=False)
    try:
        s = LabelingSession(w, "alice")
        s.open(0)
        p = on_bump(0)
        st = s.click((0.0, 0.0, 0.0), p)
        assert st.selected == "roi0" and st.tool_placed  # named as `annotator import` names them
        st = s.delete_label()  # never saved: the ROI itself goes
        assert st.rois == () and "roi0" not in w.rois(st.frame_id)
        st = s.undo()
        assert [r.roi_id for r in st.rois] == ["roi0"] and st.tool_placed and st.dirty
        np.testing.assert_allclose(st.tool_p0, p, atol=1e-7)
        st = s.redo()
        assert st.rois == ()
        st = s.undo()
        st = s.save()
        assert [d.status for d in demos(w)] == ["ok"]
        st = s.undo()  # the save: the store goes back, the plane stays (unsaved again)
        assert demos(w) == [] and st.tool_placed and st.dirty
        np.testing.assert_allclose(st.tool_p0, p, atol=1e-7)
        st = s.undo()  # then the placement
        assert not st.tool_placed
    finally:
        w.close()


def test_skip_needs_no_placement_but_unsure_does(ws):
    w, ids = ws
    s = LabelingSession(w, "alice")
    s.open(0)
    st = s.mark("unsure", "hidden behind the head")
    assert demos(w) == [] and any("place the tool first" in desktop_text(m) for m in st.messages)
    s.mark("skip", "no ear")
    (d,) = demos(w)
    assert d.status == "skip" and d.comment == "no ear" and not d.has_plane
    s.select_roi("ear_right")
    s.move_tool((0.05, 0.0, 0.9), (0.0, 0.0, -1.0))
    s.mark("unsure", "ear folded")
    got = {x.roi_id: x for x in demos(w)}
    assert got["ear_right"].status == "unsure" and got["ear_right"].has_plane


def test_next_unlabeled_finds_unsure_and_skipped_rois(ws):
    w, ids = ws
    s = LabelingSession(w, "alice")
    s.open(1)
    s.mark("skip")
    s.select_roi("ear_right")
    s.move_tool((0.05, 0.0, 0.9), (0.0, 0.0, -1.0))
    s.mark("unsure")
    s.open(0)
    assert s.next_unlabeled().index == 2  # frame 1 is decided: not "unlabeled"
    assert s.next_unlabeled(("unsure",)).index == 1
    rows = {fid: st for _, fid, st in w.frame_rows("alice")}
    assert rows[ids[1]] == {"ear_left": "skip", "ear_right": "unsure"}
    assert rows[ids[0]] == {"ear_left": "unlabeled", "ear_right": "unlabeled"}


def test_p0_outside_the_crop_sphere_is_flagged(ws):
    w, ids = ws
    s = LabelingSession(w, "alice")
    s.open(0)
    st = s.move_tool((-0.05, 0.0, 0.92 + 0.1), (0.0, 0.0, -1.0))
    assert not st.outside_crop
    st = s.move_tool((-0.05, 0.0, 0.92 + 0.16), (0.0, 0.0, -1.0))
    assert st.outside_crop and any("crop sphere" in desktop_text(m) for m in st.messages)
    st = s.move_tool((-0.05, 0.0, 0.92 + 0.17), (0.0, 0.0, -1.0))  # still outside: said once, not per update
    assert st.outside_crop and not st.messages


def test_malformed_tool_poses_are_refused(ws):
    w, ids = ws
    s = LabelingSession(w, "alice")
    s.open(0)
    for p0, nz in (((1e308, -1e308, 1e308), (0, 0, 1)), ((0.1,), (0, 0, 1)), ((np.nan, 0, 0), (0, 0, 1)),
                   ((0, 0, 0.9), (0, 0, 0)), (("a", None, 1), (0, 0, 1)), ((0.0, 0.0, 50.0), (0, 0, 1))):
        st = s.move_tool(p0, nz)
        assert not st.tool_placed and st.messages and st.messages[0].level == "error", (p0, nz)
    s.close()
    assert demos(w) == []


def test_round_two_reads_only_its_own_labels(tmp_path: Path):
    path = tmp_path / "r.h5"
    ids = make_store(path, n_frames=3)
    with LabelStore(path) as store:
        store.add_demonstration(ids[0], "ear_left", (0.01, 0.0, 0.9), (0, 0, -1), annotator="alice", round=1)
        store.add_demonstration(ids[0], "ear_left", (0.02, 0.0, 0.9), (0, 0, -1), annotator="bob", round=2)
    w = LabelingWorkspace(path, round=2, seed=3, prefetch=False)
    try:
        s = LabelingSession(w, "alice")
        st = s.open(w.index_of[ids[0]])
        assert all(r.status is None and r.p0 is None for r in st.rois)
        assert st.done == 0
    finally:
        w.close()


@pytest.fixture(scope="module")
def office(shared_data: Path, tmp_path_factory):
    """A store of the real 640x480 Kinect frame office1.pcd, one ROI, and a session on it."""
    from annotator.clouds import read_path

    path = tmp_path_factory.mktemp("office") / "office.h5"
    with LabelStore(path) as s:
        fid = s.add_frame(read_path(shared_data / "kinect_frames" / "office1.pcd")[0].frame)
        s.add_roi(fid, "roi0", center=(0.0, 0.0, 2.0))
    w = LabelingWorkspace(path, prefetch=False)
    sess = LabelingSession(w, "alice")
    sess.open(0)
    yield sess
    w.close()


@pytest.mark.parametrize("camera_z", [-8.0, 0.0])
def test_clicks_through_points_of_a_real_frame_are_taken_from_near_and_far(office, camera_z):
    """Finding 4: an angular window (best angle + 4 mrad, 34 mm at 8.5 m) picked a front-most
    point too far from the ray, which the metric check then refused; now the test is the
    nearest point's distance, whatever the range, and the pick stays on the surface hit."""
    s = office
    pts = s.frame.points.astype(np.float64)
    tol = s.frame.spacing * 3.0
    origin = np.array([0.0, 0.0, camera_z])  # 8 m behind the sensor, then the sensor itself
    rng = np.random.default_rng(1)
    for i in rng.choice(len(pts), size=40, replace=False):
        st = s.click(origin, pts[i] - origin)
        assert st.tool_placed, f"a click through point {i} ({np.linalg.norm(pts[i] - origin):.1f} m away) was refused: {st.messages}"
        u = (pts[i] - origin) / np.linalg.norm(pts[i] - origin)
        rel = st.tool_p0 - origin
        assert np.linalg.norm(rel - (rel @ u) * u) <= tol + 1e-6  # P0 near the ray
        assert rel @ u <= (pts[i] - origin) @ u + tol + 1e-6  # never behind the point clicked
    # A ray past the frame's edge, 10 tolerances off the outermost point, still misses.
    edge = pts[np.argmax(pts[:, 0])]
    far = edge + [10 * tol, 0.0, 0.0]
    st = s.click(origin, far - origin)
    assert any("missed the cloud" in desktop_text(m) for m in st.messages)


def test_a_click_through_the_experts_cut_puts_p0_on_that_ray_on_real_ears(shared_data: Path, tmp_path: Path):
    """Click where the cut goes, then Shift+drag along the line of sight (the documented way):
    P0 lands on the click ray at the depth of the surface it hit, so the line of sight through
    P0 is the ray through the expert's P0. Snapped to the picked cloud point (4.6 mm spacing),
    P0 at the expert's depth was a median 4.2 mm (up to 16 mm) beside his on the 70 real ears
    (`benchmarks/bench_expert.py --click-study --ears 70`), so a third drag was needed."""
    from annotator.labeling.picking import pick_point
    from annotator.store.cloud_import import import_clouds

    path = tmp_path / "ears.h5"
    import_clouds(sorted((shared_data / "real_ears").glob("ear_*.ply"))[:10], path, annotator="expert")
    w = LabelingWorkspace(path, prefetch=False)
    try:
        s = LabelingSession(w, "alice")
        for i, fid in enumerate(w.order):
            (d,) = demos(w, frame_id=fid)
            st = s.open(i)
            view = fit_sphere(st.crop_center, st.crop_radius_m)  # the sensor view ("1")
            cam = view.position
            ray = d.p0 - cam
            u = ray / np.linalg.norm(ray)
            nz_before = st.tool_nz.copy()
            st = s.click(cam, ray)
            assert st.tool_placed, st.messages
            hit, _ = pick_point(st.frame.points, cam, ray, 3.0 * st.frame.spacing)
            rel = st.tool_p0 - cam
            assert np.linalg.norm(rel - (rel @ u) * u) < 1e-9  # on the ray: under the pointer
            assert rel @ u == pytest.approx((st.frame.points[hit] - cam) @ u, abs=1e-6)  # at the surface's depth
            np.testing.assert_array_equal(st.tool_nz, nz_before)  # the click keeps nz
            s.undo()
    finally:
        w.close()


def test_the_start_pose_is_the_mean_demonstrated_plane_blind_rounds_their_own(tmp_path: Path):
    path = tmp_path / "labels.h5"
    ids = make_store(path)
    w = LabelingWorkspace(path, prefetch=False)
    try:
        a = LabelingSession(w, "alice")
        st = a.open(0)
        center = w.rois(ids[0])["ear_left"]
        np.testing.assert_allclose(st.tool_p0, center)  # no label yet: today's rule
        nz = np.array([0.0, 0.6, -0.8])
        a.move_tool(center + [0.01, 0.02, -0.03], nz)
        st = a.next_frame()  # autosaved; frame 2's unlabeled ear starts at the mean plane
        np.testing.assert_allclose(st.tool_p0, w.rois(ids[1])[st.selected] + [0.01, 0.02, -0.03], atol=1e-12)
        np.testing.assert_allclose(st.tool_nz, nz, atol=1e-12)
        assert not st.tool_placed and not st.dirty
        st = LabelingSession(w, "carol").open(1)  # round 1: everybody's labels count
        np.testing.assert_allclose(st.tool_nz, nz, atol=1e-12)
    finally:
        w.close()
    w2 = LabelingWorkspace(path, round=2, prefetch=False)
    try:
        b = LabelingSession(w2, "bob")
        st = b.open(w2.order.index(ids[1]))
        c = w2.rois(ids[1])[st.selected]
        np.testing.assert_allclose(st.tool_p0, c)  # blind: never alice's round-1 plane
        assert abs(st.tool_nz @ nz) < 0.999
        b.move_tool(c + [0.0, 0.0, -0.05], (0.0, 0.0, -1.0))
        b.save()
        other = next(f for f in ids if f != ids[1])
        st = b.open(w2.order.index(other))
        np.testing.assert_allclose(st.tool_p0, w2.rois(other)[st.selected] + [0.0, 0.0, -0.05], atol=1e-12)
        np.testing.assert_allclose(st.tool_nz, [0.0, 0.0, -1.0], atol=1e-12)  # bob's own, this round
    finally:
        w2.close()


def test_on_real_ears_the_start_normal_is_near_the_experts(shared_data: Path, tmp_path: Path):
    """Finding 6: the old start (from the cloud centroid out through the ROI centre) was a
    median 51 deg off the expert on these ears. With the other ears labeled, the mean plane:
    measured median 15.9 deg, max 31 deg over all 70 ears (leave one out); the 30 here give
    about the same. 25 deg is the target."""
    from annotator.store.cloud_import import import_clouds

    path = tmp_path / "ears.h5"
    import_clouds(sorted((shared_data / "real_ears").glob("ear_*.ply"))[:30], path, annotator="expert")
    w = LabelingWorkspace(path, prefetch=False)
    try:
        s = LabelingSession(w, "alice")
        off = []
        for i, fid in enumerate(w.order):
            (d,) = demos(w, frame_id=fid)
            w.write(fid, d.roi_id, None, None, "deleted", "", "test", "expert")  # this ear unlabeled
            st = s.open(i)
            off.append(np.degrees(np.arccos(np.clip(st.tool_nz @ d.nz, -1.0, 1.0))))
            w.write(fid, d.roi_id, d.p0, d.nz, "ok", "", "test", "expert")  # and labeled again
        assert np.median(off) <= 25.0, f"median start {np.median(off):.1f} deg from the expert"
    finally:
        w.close()


def test_median_spacing_matches_a_brute_force_search(shared_data: Path):
    from annotator.clouds import read_path

    frame = read_path(shared_data / "kinect_frames" / "office1.pcd")[0].frame
    pts = frame.points[frame.valid].astype(np.float64)
    rng = np.random.default_rng(0)
    rng.choice(len(pts), size=4096, replace=False)  # the same draws median_spacing makes first
    qi = rng.choice(len(pts), size=128, replace=False)
    exact = []
    for i in qi:
        d2 = ((pts - pts[i]) ** 2).sum(axis=1)
        d2[i] = np.inf
        exact.append(d2.min())
    assert median_spacing(pts) == pytest.approx(float(np.sqrt(np.median(exact))), rel=1e-9)


@pytest.mark.parametrize("aspect", [16 / 9, 4 / 3])
def test_the_fit_view_frames_the_sphere_in_the_free_part_of_the_view(aspect):
    center, radius = np.array([0.01, -0.02, 0.03]), 0.15
    view = fit_sphere(center, radius, aspect=aspect)
    assert view.position[2] < center[2] - radius  # from the sensor's side, outside the sphere
    x, y = project(view, center, aspect)
    free_left, free_right = -1.0, 1.0 - 2.0 * PANEL_FRACTION
    assert x == pytest.approx((free_left + free_right) / 2.0) and y == pytest.approx(0.0)
    # The sphere's rim stays inside the free part and fills most of it.
    edge_x, _ = project(view, center + [radius, 0.0, 0.0], aspect)
    edge_y = project(view, center + [0.0, radius, 0.0], aspect)[1]
    half_w = (free_right - free_left) / 2.0
    assert 0.6 < max((edge_x - x) / half_w, abs(edge_y)) < 1.0


def test_real_ear_crops_open_in_a_view_outside_the_cloud(shared_data: Path):
    """Finding 1: the old first view put the camera at (0,0,0), inside crops centred near it."""
    from annotator.clouds import read_path

    for ply in sorted((shared_data / "real_ears").glob("*.ply"))[:5]:
        pts = read_path(ply)[0].frame.points.astype(np.float64)
        center, radius = cloud_sphere(pts)
        view = fit_sphere(center, radius)
        nearest = float(np.min(np.linalg.norm(pts - view.position, axis=1)))
        assert nearest > 0.2, f"{ply.name}: the camera is {nearest * 1000:.0f} mm from the cloud"
        x, y = np.array([project(view, p, 16 / 9) for p in pts]).T
        assert np.mean((np.abs(x - (-0.25)) < 0.75) & (np.abs(y) < 1.0)) > 0.95  # the cloud is in view


def test_names_bound_to_tokens_are_reserved(ws):
    """Issue 24 item 4: a session without a bound token cannot switch to a bound name, and a
    bound session cannot switch at all."""
    from annotator.errors import AnnotatorError

    w, ids = ws
    w.reserved_names = frozenset({"alice"})
    s = LabelingSession(w, "guest")
    s.open(0)
    with pytest.raises(AnnotatorError, match="'alice' is bound to another person's token"):
        s.set_annotator("alice")
    assert s.annotator == "guest"
    bound = LabelingSession(w, "alice", bound=True)
    bound.open(0)
    with pytest.raises(AnnotatorError, match="your token binds the name 'alice'"):
        bound.set_annotator("mallory")
    assert s.set_annotator("carol").annotator == "carol"


def test_a_label_outside_its_rois_crop_sphere_is_refused(ws):
    """Issue 24 item 9. Before: a crafted move 0.5 m (up to 2 m) off the ROI saved as a label,
    from either front end. The rule lives in the session: save, mark, autosave on a frame
    switch or close all refuse a P0 outside the crop sphere, with a message."""
    w, ids = ws
    s = LabelingSession(w, "alice")
    st = s.open(0)
    center = np.asarray(next(r.center for r in st.rois if r.roi_id == st.selected))
    far = center + [0.0, 0.0, 0.5]
    s.move_tool(far, (0.0, 0.0, -1.0))
    st = s.save()
    assert any("not saved" in desktop_text(m) and "outside the 0.15 m crop sphere" in desktop_text(m) for m in st.messages), st.messages
    st = s.mark("unsure")
    assert not any("marked" in desktop_text(m) for m in st.messages)
    s.next_frame()  # the autosave refuses it too
    s.close()
    assert demos(w, include_deleted=True) == []
    s = LabelingSession(w, "alice")
    s.open(0)
    inside = center + [0.0, 0.0, 0.149]
    s.move_tool(inside, (0.0, 0.0, -1.0))
    s.save()
    (d,) = demos(w)
    np.testing.assert_allclose(d.p0, inside, atol=1e-12)


def test_a_damaged_frame_file_is_skipped_with_a_notice(ws):
    """Issue 24 item 13. Before: N on the frame before a damaged frame file showed the error and
    stayed put, every time. Now N and B step over it, saying which frame was skipped and why."""
    w, ids = ws
    with w.lock:
        cloud = w.store.paths.frames / w.store._state.frames[w.order[1]]["cloud_file"]
    data = bytearray(cloud.read_bytes())
    data[len(data) // 2] ^= 0x10
    cloud.write_bytes(bytes(data))
    s = LabelingSession(w, "alice")
    s.open(0)
    st = s.next_frame()
    assert st.index == 2 and st.frame_id == w.order[2]
    (note,) = [m for m in st.messages if "skipped" in desktop_text(m)]
    assert note.level == "warning" and w.order[1] in desktop_text(note) and "damaged" in desktop_text(note)
    assert s.prev_frame().index == 0
    assert s.open(1).index == 2


def _brute_statuses(w: LabelingWorkspace, annotator: str) -> dict[str, dict[str, str]]:
    """Every frame's statuses straight from the store (the oracle for the workspace's index)."""
    with w.lock:
        latest = {(d.frame_id, d.roi_id): d.status
                  for d in w.store.demonstrations(annotator=annotator, round=w.round, include_deleted=True)}
        return {f: {r.roi_id: (latest.get((f, r.roi_id)) if latest.get((f, r.roi_id)) in ("ok", "unsure", "skip")
                               else "unlabeled") for r in w.store.rois(f)} for f in w.order}


def test_the_status_index_agrees_with_the_store_after_every_change(tmp_path):
    """progress, the frame list's filters and "next unlabeled" read an index the workspace keeps
    up to date (so they cost the same on 10,000 frames as on 4); after each write, ROI added or
    removed, and another process's write, it equals a recount from the store."""
    from annotator.app.frame_list import FILTERS

    path = tmp_path / "labels.h5"
    ids = make_store(path, n_frames=5)
    w = LabelingWorkspace(path, prefetch=False)
    try:
        rng = np.random.default_rng(3)
        for step in range(40):
            who = ("alice", "bob")[step % 2]
            fid = ids[int(rng.integers(len(ids)))]
            rois = sorted(w.rois(fid))
            kind = rng.choice(["ok", "skip", "deleted", "roi", "drop", "other"])
            if kind == "roi":
                w.add_roi(fid, np.array([0.0, 0.02, 0.92]))
            elif kind == "drop" and rois:
                w.delete_empty_roi(fid, rois[-1])
            elif kind == "other" and rois:  # another process writes: the next refresh reindexes
                with LabelStore(path) as other:
                    other.add_demonstration(fid, rois[0], (0.0, 0.0, 0.92), (0, 0, -1), annotator=who, round=1)
                w.refresh()
            elif rois:
                plane = (None, None) if kind != "ok" else ((0.0, 0.0, 0.92), (0.0, 0.0, -1.0))
                w.write(fid, rois[0], *plane, str(kind), "", "test", who)
            for a in ("alice", "bob"):
                truth = _brute_statuses(w, a)
                assert {f: w.statuses(f, a) for f in ids} == truth
                done = sum(bool(st) and "unlabeled" not in st.values() for st in truth.values())
                assert w.progress(a) == (done, len(ids))
                for want in FILTERS.values():
                    listed = [i for i, f in enumerate(w.order) if want is None
                              or (not truth[f] and "unlabeled" in want) or any(s in want for s in truth[f].values())]
                    assert list(w.matching(a, want)) == listed
                    if want is not None:
                        for here in range(len(ids)):
                            nxt = next((j % len(ids) for j in range(here + 1, here + len(ids) + 1) if j % len(ids) in listed), None)
                            assert w.next_matching(a, want, here) == nxt
    finally:
        w.close()


def test_the_undo_history_needs_only_its_declared_interfaces(ws):
    """UndoHistory works on any EditTarget and LabelStoreSide (here a bare target on the real
    workspace, no session): an edit undone and redone, a save undone by a "deleted" version."""
    from annotator.labeling.undo import Edit, UndoHistory, Working

    w, ids = ws
    rid = next(iter(w.rois(ids[0])))

    class Target:  # the EditTarget protocol, nothing more
        frame_id, annotator, provenance = ids[0], "alice", "test"

        def __init__(self) -> None:
            self.working = {rid: self.start_pose(rid)}

        def start_pose(self, roi_id: str) -> Working:
            return Working(np.zeros(3), np.array([0.0, 0.0, -1.0]))

        def stored_pose(self, roi_id: str) -> Working:
            return self.start_pose(roi_id)

    t = Target()
    h = UndoHistory(t, w)
    placed = Working(np.array([0.01, 0.0, 0.9]), np.array([0.0, 0.0, -1.0]), True, True)
    h.record(Edit("edit", rid, t.working[rid].copy(), placed.copy()))
    t.working[rid] = placed
    assert h.can_undo() and not h.can_redo()
    assert h.undo().kind == "edit" and not t.working[rid].placed
    e, done = h.redo()
    assert done and t.working[rid].placed and np.allclose(t.working[rid].p0, [0.01, 0.0, 0.9])
    demo = w.write(ids[0], rid, placed.p0, placed.nz, "ok", "", "test", "alice")
    h.record(Edit("save", rid, placed.copy(), None, None, demo))
    assert not h.can_redo() and h.undo().kind == "save"
    assert w.label(ids[0], rid, "alice").status == "deleted"  # the save undone: a new version
    assert [d.status for d in w.history(ids[0], rid, "alice")] == ["ok", "deleted"]
    assert t.working[rid].placed  # the plane that was saved, unsaved again
