"""A scripted expert labels real ears in Debian chromium: how many clicks and drags, and how long.

Builds a store of the real ear crops (``../shared/data/real_ears``): the first ``--ears`` are
the ones to label (their expert planes are withheld: marked deleted), the rest keep the
expert's planes ("the other ears labeled"). The real app serves it in this process; chromium
(Playwright) is the labeler's browser. For each ear the scripted expert drives the tool with
the mouse alone, as a person would, to within 2 mm / 1 deg of the expert's plane, then saves
with Enter. It reads where things are from the server (the browser's camera, the tool's pose),
projects them to the screen, and moves the pointer there: no message is forged.

Two drivers, picked by what the app draws:

- ``gimbal`` (the tool on viser's transform controls, up to 2026-12): drag the xy square in the
  sensor view (1), the z arrow in the left view (2), the x ring in the left view, the tilted y
  ring in whichever of the three preset views shows it most face-on;
- ``handles`` (the tool's own drag handles), the documented way: click where the cut goes,
  Shift+drag the P0 dot (along the line of sight), drag the dot across the view only where P0
  is still off, drag the knob at the tip of nz (aim).

Each mouse press on the tool or the cloud counts as a click (no motion) or a drag; view keys
(1 / 2 / 3), undo and Enter do not. A drag that grabbed the wrong handle is undone (Z) and
counted. Seconds per ear are server-side: from the moment the server shows the ear to the
moment its label is in the store.

    .venv/bin/python benchmarks/bench_expert.py [--ears 10] [--json]
    .venv/bin/python benchmarks/bench_expert.py --click-study --ears 70   # no browser: the click alone
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from _common import with_machine  # benchmarks/ is the script's folder, first on sys.path

ROOT = Path(__file__).resolve().parent.parent
TOL_MM, TOL_DEG = 2.0, 1.0
# The gimbal driver aims tighter than the tolerance so that the later steps keep the earlier
# ones in; the handles driver stops a step once it is within this (no later step undoes it).
AIM_MM, AIM_DEG = 0.8, 0.4
STOP_MM, STOP_DEG = 1.5, 0.8


def shared_data() -> Path:
    return Path(os.environ.get("ANNOTATOR_SHARED_DATA", ROOT.parent / "shared" / "data")).resolve()


def build_store(path: Path, n_targets: int) -> list[tuple[str, np.ndarray, np.ndarray]]:
    """Import every real ear; the first ``n_targets`` lose their expert label (a "deleted"
    version). Returns (frame id, expert P0, expert nz) of those."""
    from annotator.store import LabelStore
    from annotator.store.cloud_import import import_clouds
    from annotator.store.status import Status

    plys = sorted((shared_data() / "real_ears").glob("ear_*.ply"))
    if len(plys) <= n_targets:
        raise SystemExit(f"need more than {n_targets} ears in {shared_data() / 'real_ears'}")
    with contextlib.redirect_stdout(sys.stderr):
        rep = import_clouds(plys, path, annotator="expert")
    targets = []
    with LabelStore(path) as s:
        order = s.frame_ids()
        for fid in order[:n_targets]:
            (d,) = s.demonstrations(frame_id=fid, annotator="expert")
            targets.append((fid, np.asarray(d.p0, float), np.asarray(d.nz, float)))
            s.add_demonstration(fid, d.roi_id, None, None, annotator="expert", round=1, status=Status.DELETED,
                                comment="withheld for bench_expert", provenance="bench_expert")
    assert rep.n_frames == len(plys)
    return targets


def angle_deg(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.degrees(np.arctan2(np.linalg.norm(np.cross(a, b)), float(np.dot(a, b)))))


def rot(axis: np.ndarray, angle: float) -> np.ndarray:
    """Rotation matrix about the unit ``axis`` by ``angle`` rad (Rodrigues)."""
    k = np.asarray(axis, float) / np.linalg.norm(axis)
    kx = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + np.sin(angle) * kx + (1 - np.cos(angle)) * kx @ kx


class Expert:
    """The mouse, the keyboard and the eyes of the scripted expert on one page."""

    def __init__(self, page, desk, box: dict) -> None:
        self.page, self.desk, self.box = page, desk, box
        self.clicks = self.drags = self.wasted = 0

    # ---- what the expert sees ---------------------------------------------------------------
    def camera(self) -> tuple[np.ndarray, np.ndarray, float]:
        from annotator.geometry import quaternion_to_matrix

        cam = self.desk.client.camera
        return np.asarray(cam.position, float), quaternion_to_matrix(np.asarray(cam.wxyz, float)), float(cam.fov)

    def px(self, point: np.ndarray) -> np.ndarray:
        """World point -> page pixel (CSS), through the camera the browser reported."""
        pos, r, fov = self.camera()
        pc = r.T @ (np.asarray(point, float) - pos)
        f = (self.box["height"] / 2.0) / np.tan(fov / 2.0)
        return np.array([self.box["x"] + self.box["width"] / 2.0 + f * pc[0] / pc[2],
                         self.box["y"] + self.box["height"] / 2.0 + f * pc[1] / pc[2]])

    def ray(self, pixel: np.ndarray) -> np.ndarray:
        """The unit direction of the ray through ``pixel`` (from the camera's position)."""
        pos, r, fov = self.camera()
        f = (self.box["height"] / 2.0) / np.tan(fov / 2.0)
        d = r @ np.array([(pixel[0] - self.box["x"] - self.box["width"] / 2.0) / f,
                          (pixel[1] - self.box["y"] - self.box["height"] / 2.0) / f, 1.0])
        return d / np.linalg.norm(d)

    def ray_point(self, pixel: np.ndarray, plane_point: np.ndarray, plane_normal: np.ndarray) -> np.ndarray:
        """Where the ray through ``pixel`` meets a plane."""
        pos = self.camera()[0]
        d = self.ray(pixel)
        t = float((plane_point - pos) @ plane_normal) / float(d @ plane_normal)
        return pos + t * d

    def pose(self) -> tuple[np.ndarray, np.ndarray]:
        self.settle()
        st = self.desk.state
        return st.tool_p0.copy(), st.tool_nz.copy()

    def settle(self, pause: float = 0.15) -> None:
        self.desk.wait_idle()
        time.sleep(pause)
        self.desk.wait_idle()

    def view(self, key: str) -> None:
        """A preset view (1 / 2 / 3): not counted. Waits until the browser reports it."""
        want = {"1": "sensor", "2": "left", "3": "right"}[key]
        self.page.keyboard.press(key)
        deadline = time.monotonic() + 5
        while time.monotonic() < deadline:
            self.desk.wait_idle()
            v = self.desk.camera.last_view
            if v is not None and np.linalg.norm(np.asarray(self.desk.client.camera.position) - v.position) < 1e-4:
                break
            time.sleep(0.05)
        self.current_view = want
        time.sleep(0.35)

    # ---- what the expert does -----------------------------------------------------------------
    def click(self, pixel: np.ndarray) -> None:
        self.clicks += 1
        self.page.mouse.click(float(pixel[0]), float(pixel[1]))
        self.settle(0.3)

    def drag(self, path: list[np.ndarray], modifier: str | None = None) -> None:
        """Press at path[0], move through the rest, release: one drag. A drag shorter than
        viser's motion threshold would be a click: such a small correction first goes 10 px
        away and comes back, as a hand would."""
        self.drags += 1
        if max(float(np.linalg.norm(p - path[0])) for p in path) < 8.0:
            away = path[0] + np.array([0.0, -10.0])
            path = [path[0], away, path[-1]]
        m = self.page.mouse
        if modifier:
            self.page.keyboard.down(modifier)
        m.move(float(path[0][0]), float(path[0][1]))
        time.sleep(0.05)
        m.down()
        for p in path[1:]:
            m.move(float(p[0]), float(p[1]))
            time.sleep(0.03)
        time.sleep(0.12)  # the last move's update (viser sends them every 50 ms)
        m.up()
        if modifier:
            self.page.keyboard.up(modifier)
        self.settle(0.25)
        if os.environ.get("BENCH_EXPERT_DEBUG"):
            st = self.desk.state
            print(f"  drag {[tuple(np.round(p, 1)) for p in (path[0], path[-1])]} {modifier or ''} -> p0 {np.round(st.tool_p0, 4)} nz {np.round(st.tool_nz, 3)}", file=sys.stderr)

    def undo(self) -> None:
        self.wasted += 1
        self.page.keyboard.press("z")
        self.settle(0.3)

    @staticmethod
    def steps(a: np.ndarray, b: np.ndarray, n: int = 4) -> list[np.ndarray]:
        return [a + (b - a) * (k / n) for k in range(n + 1)]


# ---- driver 1: viser's transform controls (the gimbal) ------------------------------------------

def gimbal_angles(desk) -> tuple[float, float]:
    from annotator.geometry import quaternion_to_matrix

    e = desk.editor
    ra = quaternion_to_matrix(np.asarray(e.poses.get("rx").wxyz, float))
    rb = quaternion_to_matrix(np.asarray(e.poses.get("ry").wxyz, float))
    return float(np.arctan2(ra[2, 1], ra[1, 1])), float(np.arctan2(rb[0, 2], rb[2, 2]))


def gimbal_label(ex: Expert, target_p0: np.ndarray, target_nz: np.ndarray) -> None:
    from annotator.geometry import quaternion_to_matrix

    desk = ex.desk
    scale = 0.12  # PlaneEditor's default gizmo scale (m); rx ring 4/3 of it, ry ring 13/12
    for _ in range(4):  # P0: the xy square in the sensor view, the z arrow from the left
        p0, _nz = ex.pose()
        r = target_p0 - p0
        if np.linalg.norm(r) * 1000 <= AIM_MM:
            break
        if np.hypot(r[0], r[1]) * 1000 > AIM_MM / 2:
            ex.view("1")
            grab = p0 + np.array([0.243 * scale, 0.243 * scale, 0.0])
            before = p0
            ex.drag(ex.steps(ex.px(grab), ex.px(grab + np.array([r[0], r[1], 0.0]))))
            p_now, _ = ex.pose()
            if abs((p_now - before)[2]) > 1e-6 or np.allclose(p_now, before):
                ex.undo()
                continue
        p0, _nz = ex.pose()
        r = target_p0 - p0
        if abs(r[2]) * 1000 > AIM_MM / 2:
            ex.view("2")
            grab = p0 + np.array([0.0, 0.0, 0.6 * scale])
            before = p0
            ex.drag(ex.steps(ex.px(grab), ex.px(grab + np.array([0.0, 0.0, r[2]]))))
            p_now, _ = ex.pose()
            if np.linalg.norm((p_now - before)[:2]) > 1e-6 or np.allclose(p_now, before):
                ex.undo()
    # The gimbal's angles of the target: R_x(a) R_y(b) e_z = (sin b, -sin a cos b, cos a cos b).
    b_t = float(np.arcsin(np.clip(target_nz[0], -1.0, 1.0)))
    a_t = float(np.arctan2(-target_nz[1], target_nz[2]))
    for _ in range(4):  # nz: the x ring from the left, then the tilted y ring
        p0, nz = ex.pose()
        if angle_deg(nz, target_nz) <= AIM_DEG:
            break
        a, b = gimbal_angles(desk)
        da = (a_t - a + np.pi) % (2 * np.pi) - np.pi
        if abs(np.degrees(da)) > AIM_DEG / 2:
            ex.view("2")
            r_ring = 0.65 * scale * 4 / 3
            ra = quaternion_to_matrix(np.asarray(desk.editor.poses.get("rx").wxyz, float))
            for theta in (45.0, 30.0, 60.0):
                t = np.radians(theta)
                local = ra @ (r_ring * np.array([0.0, np.cos(t), np.sin(t)]))
                path = [ex.px(p0 + rot(np.array([1.0, 0, 0]), da * k / 6) @ local) for k in range(7)]
                ex.drag(path)
                a2, b2 = gimbal_angles(desk)
                if abs(b2 - b) < 1e-9 and abs(a2 - a) > 1e-6 and np.allclose(ex.pose()[0], p0):
                    break
                ex.undo()
        a, b = gimbal_angles(desk)
        db = (b_t - b + np.pi) % (2 * np.pi) - np.pi
        if abs(np.degrees(db)) > AIM_DEG / 2:
            ra = quaternion_to_matrix(np.asarray(desk.editor.poses.get("rx").wxyz, float))
            rb = quaternion_to_matrix(np.asarray(desk.editor.poses.get("ry").wxyz, float))
            axis = ra @ np.array([0.0, 1.0, 0.0])
            facing = {"1": abs(axis[2]), "2": abs(axis[0]), "3": abs(axis[0])}
            ex.view(max(facing, key=facing.get))
            r_ring = 0.65 * scale * 13 / 12
            for theta in (45.0, 30.0, 60.0):
                t = np.radians(theta)
                local = ra @ rb @ (r_ring * np.array([np.sin(t), 0.0, np.cos(t)]))
                path = [ex.px(p0 + rot(axis, db * k / 6) @ local) for k in range(7)]
                ex.drag(path)
                a2, b2 = gimbal_angles(desk)
                if abs(a2 - a) < 1e-9 and abs(b2 - b) > 1e-6 and np.allclose(ex.pose()[0], p0):
                    break
                ex.undo()


# ---- without a browser: where a click through the expert's P0 leaves P0 ------------------------

def click_study(n_ears: int) -> dict:
    """For each of the first ``n_ears`` real ears, the session's own click through the expert's
    P0 from the sensor view (``fit_sphere`` of the ROI's crop sphere, 16:9), then P0 moved along
    the line of sight through it to the expert's depth (what a perfect Shift+drag does): how far
    from the expert's P0 it ends (mm), with P0 where the click puts it (under the pointer) and
    with P0 on the picked cloud point itself (the rule before 2026-12-24)."""
    from annotator.app.views import fit_sphere
    from annotator.labeling.picking import pick_point
    from annotator.labeling.session import LabelingSession
    from annotator.labeling.workspace import LabelingWorkspace
    from annotator.store.cloud_import import import_clouds

    def along_sight(p0, cam, target, fwd):
        sight = (p0 - cam) / np.linalg.norm(p0 - cam)
        return float(np.linalg.norm(p0 + float((target - p0) @ fwd) / float(sight @ fwd) * sight - target)) * 1000

    plys = sorted((shared_data() / "real_ears").glob("ear_*.ply"))[:n_ears]
    under, snapped = [], []
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "ears.h5"
        with contextlib.redirect_stdout(sys.stderr):
            import_clouds(plys, path, annotator="expert")
        w = LabelingWorkspace(path, prefetch=False)
        try:
            s = LabelingSession(w, "study")
            for i, fid in enumerate(w.order):
                with w.lock:
                    (d,) = w.store.demonstrations(frame_id=fid, annotator="expert")
                st = s.open(i)
                view = fit_sphere(st.crop_center, st.crop_radius_m)
                cam, fwd = view.position, (view.look_at - view.position) / np.linalg.norm(view.look_at - view.position)
                ray = np.asarray(d.p0) - cam
                hit, _ = pick_point(st.frame.points, cam, ray, 3.0 * st.frame.spacing)
                st = s.click(cam, ray)
                if hit is None or not st.tool_placed:
                    under.append(float("inf"))
                    snapped.append(float("inf"))
                else:
                    under.append(along_sight(st.tool_p0, cam, np.asarray(d.p0), fwd))
                    snapped.append(along_sight(st.frame.points[hit].astype(np.float64), cam, np.asarray(d.p0), fwd))
                s.undo()
        finally:
            w.close()
    res = {"ears": len(under)}
    for name, e in (("under_pointer", under), ("snapped_to_point", snapped)):
        a = np.asarray(e)
        res[name] = {"median_mm": round(float(np.median(a)), 2), "max_mm": round(float(a.max()), 2),
                     "within_stop": int((a <= STOP_MM).sum()), "missed": int((~np.isfinite(a)).sum())}
    return res


# ---- the run --------------------------------------------------------------------------------

def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--ears", type=int, default=10, help="ears to label (the first N of real_ears)")
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--shots", type=Path, default=None, help="save a screenshot of each ear, labeled, here")
    ap.add_argument("--click-study", action="store_true", help="no browser: where a click through the expert's P0, then a perfect "
                    "Shift+drag, leaves P0 on each ear (under the pointer, or snapped to the picked point as before)")
    args = ap.parse_args()
    if args.click_study:
        res = click_study(args.ears)
        if args.json:
            print(json.dumps(res, indent=2))
        else:
            print(f"a click through the expert's P0 in the sensor view, then P0 along the line of sight to his depth, {res['ears']} real ears:")
            for name in ("under_pointer", "snapped_to_point"):
                r = res[name]
                print(f"  P0 {name.replace('_', ' ')}: off his P0 by a median {r['median_mm']:.2f} mm, max {r['max_mm']:.2f} mm; "
                      f"{r['within_stop']} within {STOP_MM} mm; {r['missed']} clicks missed")
        return 0
    from playwright.sync_api import sync_playwright

    from annotator._viser_client import CHROMIUM, CHROMIUM_ARGS, dismiss_notices, view_box
    from annotator.app.labeling import LabelingApp
    from annotator.store.status import Status

    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        store = Path(tmp) / "ears.h5"
        targets = build_store(store, args.ears)
        with contextlib.redirect_stdout(sys.stderr):
            app = LabelingApp(store, "alice", 1, port=0)
        try:
            with sync_playwright() as pw:
                browser = pw.chromium.launch(executable_path=str(CHROMIUM), headless=True, args=CHROMIUM_ARGS)
                page = browser.new_page(viewport={"width": 1280, "height": 800})
                page.goto(app.url())
                page.get_by_text("Frame 1 /").first.wait_for(timeout=60_000)
                t_end = time.monotonic() + 30
                while not app.clients and time.monotonic() < t_end:
                    time.sleep(0.05)
                desk = next(iter(app.clients.values()))
                desk.wait_idle()
                time.sleep(1.5)
                dismiss_notices(page)  # the "software WebGL" notice: not part of the app
                box = view_box(page)
                driver = gimbal_label if hasattr(desk.editor, "g_rx") else handles_label
                for fid, t_p0, t_nz in targets:
                    index = app.workspace.order.index(fid)
                    if desk.state.index != index:
                        desk.submit(desk.do, desk.session.open, index)
                    while desk.state is None or desk.state.frame_id != fid:
                        time.sleep(0.005)
                    t_open = time.perf_counter()
                    desk.wait_idle()
                    time.sleep(1.0)  # the first view renders
                    page.mouse.move(5, 400)
                    ex = Expert(page, desk, box)
                    start_p0, start_nz = ex.pose()
                    driver(ex, t_p0, t_nz)
                    page.keyboard.press("Enter")
                    roi = next(iter(desk.state.rois)).roi_id
                    while (d := app.workspace.label(fid, roi, "alice")) is None or d.status != Status.OK:
                        time.sleep(0.005)
                    t_saved = time.perf_counter()
                    if args.shots is not None:
                        args.shots.mkdir(parents=True, exist_ok=True)
                        page.screenshot(path=str(args.shots / f"{fid}.png"))
                    rows.append({
                        "frame": fid, "clicks": ex.clicks, "drags": ex.drags, "undone": ex.wasted,
                        "seconds": round(t_saved - t_open, 2),
                        "start_mm": round(float(np.linalg.norm(start_p0 - t_p0)) * 1000, 1), "start_deg": round(angle_deg(start_nz, t_nz), 1),
                        "err_mm": round(float(np.linalg.norm(d.p0 - t_p0)) * 1000, 2), "err_deg": round(angle_deg(d.nz, t_nz), 2),
                    })
                    print(json.dumps(rows[-1]), file=sys.stderr, flush=True)
                browser.close()
        finally:
            with contextlib.redirect_stdout(sys.stderr):
                app.stop()
    actions = [r["clicks"] + r["drags"] for r in rows]
    ok = [r["err_mm"] <= TOL_MM and r["err_deg"] <= TOL_DEG for r in rows]
    res = {
        "driver": driver.__name__.split("_")[0], "ears": len(rows), "within_tolerance": int(sum(ok)),
        "median_clicks": float(np.median([r["clicks"] for r in rows])), "median_drags": float(np.median([r["drags"] for r in rows])),
        "median_clicks_plus_drags": float(np.median(actions)), "median_seconds": float(np.median([r["seconds"] for r in rows])),
        "median_start_mm": float(np.median([r["start_mm"] for r in rows])), "median_start_deg": float(np.median([r["start_deg"] for r in rows])),
        "rows": rows,
    }
    if args.json:
        print(json.dumps(res, indent=2))
    else:
        print(f"scripted expert ({res['driver']} driver), {res['ears']} real ears, tolerance {TOL_MM} mm / {TOL_DEG} deg: "
              f"{res['within_tolerance']} within")
        print(f"  median clicks {res['median_clicks']:g}, drags {res['median_drags']:g}, clicks + drags {res['median_clicks_plus_drags']:g}")
        print(f"  median seconds per ear (server-side, open -> saved) {res['median_seconds']:.1f}")
        print(f"  median start pose {res['median_start_mm']:.0f} mm / {res['median_start_deg']:.0f} deg from the expert's")
    return 0 if all(ok) else 1


def sphere_hit(cam: np.ndarray, d: np.ndarray, center: np.ndarray, radius: float, front: bool = True) -> np.ndarray | None:
    oc = cam - center
    b = float(oc @ d)
    disc = b * b - (float(oc @ oc) - radius * radius)
    if disc < 0:
        return None
    return cam + (-b - np.sqrt(disc) if front else -b + np.sqrt(disc)) * d


def best_pixel(ideal: np.ndarray, error) -> np.ndarray:
    """The whole pixel near ``ideal`` whose outcome ``error(pixel)`` is least: chromium takes
    the pointer at whole CSS pixels, and a person, too, stops where the plane lines up."""
    base = np.floor(ideal)
    cands = [base + np.array([dx, dy]) for dx in range(-2, 4) for dy in range(-2, 4)]
    return min(cands, key=error)


def handles_label(ex: Expert, target_p0: np.ndarray, target_nz: np.ndarray) -> None:
    """As docs/annotator.md tells a person: in the sensor view, click where the cut goes (the
    whole pixel the expert's P0 projects to: P0 lands under the pointer, on the surface
    behind), Shift+drag the dot out along the line of sight, drag it across the view only if
    it is still off, then drag the knob at nz's tip to turn nz. Each drag's end point is the
    whole pixel that lands nearest the target, as the server will compute it (a person stops
    where the plane lines up); the click's pixel is not chosen by its outcome."""
    from annotator.app.editor import aim

    desk = ex.desk
    e = desk.editor
    r_dot, r_knob, arm = float(e.dot.radius), float(e.knob.radius), float(e.arrow_length)
    ex.view("1")
    p0, _nz = ex.pose()
    if np.linalg.norm(target_p0 - p0) * 1000 > STOP_MM:
        ex.click(np.round(ex.px(target_p0)))
    for _ in range(4):  # P0
        p0, _nz = ex.pose()
        if np.linalg.norm(target_p0 - p0) * 1000 <= STOP_MM:
            break
        cam, rot, _ = ex.camera()
        fwd, up = rot[:, 2], -rot[:, 1]
        sight = (p0 - cam) / np.linalg.norm(p0 - cam)
        start = np.round(ex.px(p0))
        grab = sphere_hit(cam, ex.ray(start), p0, r_dot)
        if grab is None:
            grab = p0
        on_plane = lambda px: ex.ray_point(px, grab, fwd)  # noqa: E731 (the drag plane through the grab)
        r = target_p0 - p0
        depth = float(r @ fwd) / float(sight @ fwd)  # along the line of sight, to the target's depth
        if abs(depth) * 1000 > STOP_MM / 2:
            moved = lambda px: p0 + float((on_plane(px) - grab) @ up) * sight  # noqa: E731
            end = best_pixel(ex.px(grab + depth * up), lambda px: abs(float((target_p0 - moved(px)) @ fwd)))
            ex.drag(ex.steps(start, end), modifier="Shift")
            p0, _nz = ex.pose()
            start = np.round(ex.px(p0))
            grab = sphere_hit(cam, ex.ray(start), p0, r_dot)
            if grab is None:
                grab = p0
        r = target_p0 - p0
        across = r - float(r @ fwd) * fwd
        if np.linalg.norm(r) * 1000 > STOP_MM:
            moved = lambda px: ex.ray_point(px, grab, fwd) + (p0 - grab)  # noqa: E731
            end = best_pixel(ex.px(grab + across), lambda px: float(np.linalg.norm(target_p0 - moved(px))))
            ex.drag(ex.steps(start, end))
    for _ in range(4):  # nz: the knob, turned like a trackball across the view
        p0, nz = ex.pose()
        if angle_deg(nz, target_nz) <= STOP_DEG:
            break
        cam, rot, _ = ex.camera()
        fwd = rot[:, 2]
        knob = p0 + arm * nz
        start = np.round(ex.px(knob))
        grab = sphere_hit(cam, ex.ray(start), knob, r_knob)
        if grab is None:
            grab = knob
        # Of the turns that take nz to the target, the one about an axis across the view.
        axis = np.cross(fwd, nz - target_nz)
        axis /= np.linalg.norm(axis)
        u, v = nz - (nz @ axis) * axis, target_nz - (target_nz @ axis) * axis
        turn = float(np.arctan2(np.cross(u, v) @ axis, u @ v))
        travel = np.cross(fwd, axis) * turn * arm
        aimed = lambda px: aim(nz, fwd, ex.ray_point(px, grab, fwd) - grab, arm)  # noqa: E731
        path = [start] + [ex.px(grab + travel * k / 6) for k in range(1, 7)]
        path[-1] = best_pixel(path[-1], lambda px: angle_deg(aimed(px), target_nz))
        ex.drag(path)


if __name__ == "__main__":
    sys.exit(with_machine(main))
