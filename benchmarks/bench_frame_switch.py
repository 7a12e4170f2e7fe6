"""Frame-switch and click speed, bytes and memory of the labeling app (targets: p90 <= 50 ms
server-side per switch of a 512x424 RGB frame and per click, with a second browser connected;
RSS does not grow across 300 switches), and the error of the positions as the browser gets
them (float16 relative to the cloud's box centre: <= 1 mm within 2 m of it).

Builds a temporary store of full 512x424 frames (every pixel valid, with colours: the worst
case), starts the real app on a free port, connects a websocket client that speaks viser's
protocol, and presses "Next frame" 300 times, cycling through more frames than the app caches
so every switch reads its frame from the store (unless --prefetch). Per switch it records the
server-side time (read frame + prepare + queue every scene/GUI message, measured inside the
app), the time until the client has received the new cloud, and the bytes: on the wire (read
from the client's TCP socket: websocket frame headers and the permessage-deflate payloads, as
the server compresses for a browser that offers it, with --compress always by default: what a
browser on another machine gets; annotator.app.web.shell.make_server) and
the messages' size once inflated (what viser sends). The deflate runs on viser's event loop
after the switch has queued its messages: its CPU time per switch is taken around every
outgoing frame's compression and reported on its own (it is in "until the client has the
cloud", not in the server-side switch).
Then it clicks the cloud 100 times and records the server-side time from the click message to
the queued tool-pose update. A second, idle client stays connected throughout. RSS (of this
process: server and clients) is taken after a warm-up and after the switches.

    .venv/bin/python benchmarks/bench_frame_switch.py [--switches 300] [--prefetch --think-ms 300] [--compress always|remote|never] [--json]
    .venv/bin/python benchmarks/bench_frame_switch.py --what-to-drop   # what "fewer points" could leave out

Exits 1 if the p90 server-side switch or click exceeds 50 ms, the median switch puts more than
1.8 MB on the wire, RSS grows by more than max(32 MiB, 10 %), or the positions' error within
2 m of the centre exceeds 1 mm.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import multiprocessing as mp
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from _common import rss_mib, with_machine  # benchmarks/ is the script's folder, first on sys.path

TARGET_MS = 50.0
WIRE_TARGET_BYTES = 1.8e6  # per switch of a 512x424 RGB frame, on the wire
QUANT_TARGET_MM = 1.0  # the positions' error within 2 m of the cloud's centre




def kinect_frame(seed: int):
    from annotator.clouds.camera import KINECT_V2, depth_to_points
    from annotator.clouds.frame import Frame

    rng = np.random.default_rng(seed)
    h, w = KINECT_V2.height, KINECT_V2.width
    v, u = np.mgrid[0:h, 0:w]
    depth = 1.2 + 0.15 * np.sin(u / 40.0 + seed) * np.cos(v / 30.0) + 0.002 * rng.standard_normal((h, w))
    pts = depth_to_points(depth.astype(np.float32), KINECT_V2)
    cols = rng.integers(0, 255, size=(h * w, 3), dtype=np.uint8)
    return Frame(np.asarray(pts, dtype=np.float32).reshape(-1, 3), cols, shape=(h, w), intrinsics=KINECT_V2)


def quantisation_error(frames: list) -> dict:
    """The positions' error as the browser gets them (float16 relative to the cloud's box
    centre, annotator.app.scene.draw_cloud): the max over the bench frames, and the max within
    2 m of the centre over a cube of +-2.5 m (the worst a Kinect frame can reach there)."""
    from annotator.labeling.frames import cloud_origin, relative_float16

    worst = 0.0
    for f in frames:
        pts = f.points[f.valid].astype(np.float64)
        origin = cloud_origin(pts)
        worst = max(worst, float(np.abs(relative_float16(pts, origin).astype(np.float64) + origin - pts).max()))
    cube = np.random.default_rng(0).uniform(-2.5, 2.5, size=(2_000_000, 3)) + [0.0, 0.0, 2.5]
    origin = np.array([0.0, 0.0, 2.5])
    err = np.abs(relative_float16(cube, origin).astype(np.float64) + origin - cube.astype(np.float32).astype(np.float64)).max(axis=1)
    near = np.linalg.norm(cube - origin, axis=1) <= 2.0
    return {"frames_max_mm": worst * 1000, "within_2m_max_mm": float(err[near].max()) * 1000,
            "beyond_2m_max_mm": float(err[~near].max()) * 1000}


BYTES_PER_POINT = 9  # float16 x, y, z + uint8 r, g, b
#: The depth step (a fraction of the depth) that separates two surfaces in --what-to-drop.
STEP = 0.03


def droppable(frame) -> dict:
    """Points the browser gets that a labeler might not need, by kind (counts; --what-to-drop).
    Only finite points are sent today. For an organized frame, with 8-neighbours (the image
    border is not a hole) and ``STEP`` of the depth as the step between two surfaces:
    ``duplicates`` (the same float16 position twice), ``isolated`` (no neighbour on its
    surface), ``mixed`` (between two opposite neighbours, a step from both: a flying pixel),
    ``hole_edge`` (a missing neighbour: a hole's or the silhouette's rim), ``step_edge`` (a
    neighbour a step away: both sides of every depth edge, the near side being the outline of
    whatever stands in front); ``either_edge`` (one or the other)."""
    from annotator.app.scene import cloud_origin, relative_float16

    pts = np.asarray(frame.points, dtype=np.float32)
    valid = np.all(np.isfinite(pts), axis=1)
    sent = pts[valid]
    q = relative_float16(sent, cloud_origin(sent)).view(np.uint16).reshape(-1, 3)
    out = {"sent": int(valid.sum()), "duplicates": int(valid.sum()) - len(np.unique(q, axis=0))}
    if frame.shape is None:
        return out
    h, w = frame.shape
    z = np.where(valid, pts[:, 2], np.nan).reshape(h, w)
    pad = np.pad(z, 1, mode="edge")
    nb = np.stack([pad[1 + dy:1 + dy + h, 1 + dx:1 + dx + w] for dy in (-1, 0, 1) for dx in (-1, 0, 1) if (dy, dx) != (0, 0)])
    fin = np.isfinite(z)
    with np.errstate(invalid="ignore"):
        step = STEP * z
        near = np.abs(nb - z) <= step
        mixed = np.zeros_like(fin)
        for a, b in ((3, 4), (1, 6), (0, 7), (2, 5)):  # left-right, up-down, the two diagonals
            lo, hi = np.fmin(nb[a], nb[b]), np.fmax(nb[a], nb[b])
            mixed |= (z - lo > step) & (hi - z > step)
        out.update(isolated=int((fin & ~near.any(axis=0)).sum()), mixed=int((fin & mixed).sum()),
                   hole_edge=int((fin & np.isnan(nb).any(axis=0)).sum()),
                   step_edge=int((fin & (np.abs(nb - z) > step).any(axis=0)).sum()),
                   either_edge=int((fin & (np.isnan(nb) | (np.abs(nb - z) > step)).any(axis=0)).sum()))
    return out


def what_to_drop(frames: list) -> list[dict]:
    """``droppable`` on the bench's frames and the real frames of ../shared/data (kinect_frames,
    real_ears as one row), with the bytes each kind would save at BYTES_PER_POINT."""
    import os

    from annotator.clouds import read_cloud
    from annotator.clouds.camera import CameraIntrinsics

    rows = [{"frame": f"bench kinect_frame({i})", **droppable(f)} for i, f in enumerate(frames[:2])]
    shared = Path(os.environ.get("ANNOTATOR_SHARED_DATA", Path(__file__).resolve().parents[2] / "shared" / "data"))
    tum = CameraIntrinsics(525.0, 525.0, 319.5, 239.5, 640, 480, 5000.0)  # the TUM format (../shared/data/README.md)
    for name in ("office1.pcd", "milk_cartoon_all_small_clorox.pcd", "tum_depth.png"):
        path = shared / "kinect_frames" / name
        if path.exists():
            rows.append({"frame": name, **droppable(read_cloud(path, **({"intrinsics": tum} if name.endswith(".png") else {})))})
    ears = sorted((shared / "real_ears").glob("ear_*.ply"))
    if ears:
        per = [droppable(read_cloud(p)) for p in ears]
        rows.append({"frame": f"real_ears ({len(ears)} crops, unorganized)", "sent": sum(r["sent"] for r in per),
                     "duplicates": sum(r["duplicates"] for r in per)})
    for r in rows:
        r["bytes_sent"] = r["sent"] * BYTES_PER_POINT
    return rows


class DeflateClock:
    """The server's permessage-deflate work, timed around ``PerMessageDeflate.encode`` (every
    outgoing data frame of every connection of this process): calls, bytes in and out, wall
    and thread-CPU seconds."""

    def __init__(self) -> None:
        from websockets.extensions.permessage_deflate import PerMessageDeflate

        self.cls, self.original = PerMessageDeflate, PerMessageDeflate.encode
        self.reset()
        clock = self

        def encode(ext, frame):
            t0, c0 = time.perf_counter(), time.thread_time()
            out = clock.original(ext, frame)
            clock.wall += time.perf_counter() - t0
            clock.cpu += time.thread_time() - c0
            clock.calls += 1
            clock.bytes_in += len(frame.data)
            clock.bytes_out += len(out.data)
            return out

        PerMessageDeflate.encode = encode

    def reset(self) -> None:
        self.calls, self.bytes_in, self.bytes_out, self.wall, self.cpu = 0, 0, 0, 0.0, 0.0

    def close(self) -> None:
        self.cls.encode = self.original


def idle_browser(port: int, seconds: float) -> None:
    """A second browser: connected, receiving, doing nothing."""
    from annotator._viser_client import ViserTestClient

    c = ViserTestClient(port, record=False)
    time.sleep(seconds)
    c.close()


def drive_browser(port: int, n_frames: int, switches: int, clicks: int, think_ms: float, results, go) -> None:
    """The labeler's browser: 20 warm-up switches, then ``switches`` switches (time until the
    new cloud is in, bytes received) and ``clicks`` clicks on the cloud."""
    from annotator._viser_client import ViserTestClient

    c = ViserTestClient(port, record=False)
    c.wait_for(lambda: c.node("/cloud") and c.command_by_label("Next frame"), timeout=60, what="first frame")
    state = {"index": 0}

    def step() -> tuple[float, int, int]:
        before, b0, w0 = c.count("PointCloudMessage"), c.bytes_received, c.wire_bytes
        t0 = time.perf_counter()
        if state["index"] + 1 < n_frames:
            c.hotkey("Next frame")
            state["index"] += 1
        else:
            c.set_value("Go to #", 1)
            state["index"] = 0
        c.wait_for(lambda: c.count("PointCloudMessage") > before, timeout=60, what="new cloud")
        dt = (time.perf_counter() - t0) * 1000.0
        time.sleep(0.05)  # the switch's last messages
        if think_ms > 0:
            time.sleep(think_ms / 1000.0)
        return dt, c.bytes_received - b0, c.wire_bytes - w0

    for _ in range(20):
        step()
    results.put("warm")
    go.get(timeout=600)  # the parent has reset its counters
    e2e, sent, wire = zip(*[step() for _ in range(switches)])
    pts = c.cloud_points("/cloud")  # float16 relative to the node, plus its position
    rng = np.random.default_rng(0)
    for i in rng.choice(len(pts), size=min(clicks, len(pts)), replace=False):
        before = c.bytes_received
        c.click_scene((0.0, 0.0, 0.0), tuple(float(v) for v in pts[i]))
        c.wait_for(lambda: c.bytes_received > before, timeout=30, what="the click's answer")
        time.sleep(0.03)
    results.put({"e2e": list(e2e), "bytes": list(sent), "wire": list(wire), "deflate": c.deflate})
    c.close()


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--switches", type=int, default=300)
    ap.add_argument("--frames", type=int, default=6, help="distinct frames cycled through (more than the app caches)")
    ap.add_argument("--clicks", type=int, default=100, help="clicks on the cloud to time")
    ap.add_argument("--suggestions", action="store_true", help="serve with a model suggestion for every ROI (as --suggest does, computed before serving)")
    ap.add_argument("--json", action="store_true", help="print the figures as JSON")
    ap.add_argument("--prefetch", action="store_true", help="let the app prefetch the next frame (as `serve` does); off by default so every switch reads from the store")
    ap.add_argument("--think-ms", type=float, default=0.0, help="pause between switches, as a labeler would (lets a prefetch finish)")
    ap.add_argument("--compress", choices=("always", "remote", "never"), default="always",
                    help="which browsers the server deflates for (serve --compress). The bench's browsers are on this "
                         "machine: `always` (default) measures what a browser on another machine gets on the wire, "
                         "`remote` what one here gets (no deflate), `never` viser's own websocket")
    ap.add_argument("--what-to-drop", action="store_true", help="only count the points a switch could leave out, by kind, on these and the real frames (no server)")
    args = ap.parse_args()
    if args.what_to_drop:
        rows = what_to_drop([kinect_frame(i) for i in range(2)])
        if args.json:
            print(json.dumps(rows, indent=2))
        else:
            kinds = ("duplicates", "isolated", "mixed", "hole_edge", "step_edge", "either_edge")
            print(f"points sent per switch and those of each kind ({BYTES_PER_POINT} bytes a point; depth step {STEP:.0%})")
            print(f"  {'frame':42s} {'sent':>8s} {'MB':>6s} " + " ".join(f"{k:>10s}" for k in kinds))
            for r in rows:
                print(f"  {r['frame']:42s} {r['sent']:8d} {r['bytes_sent'] / 1e6:6.3f} " + " ".join(f"{r.get(k, '-'):>10}" for k in kinds))
        return 0

    from annotator.app.labeling import LabelingApp
    from annotator.store import LabelStore

    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "bench.h5"
        ids, frames = [], [kinect_frame(i) for i in range(args.frames)]
        quant = quantisation_error(frames)
        with LabelStore(path) as s:
            for i in range(args.frames):
                fid = s.add_frame(frames[i])
                ids.append(fid)
                s.add_roi(fid, "ear_left", center=(-0.1, -0.05, 1.2))
                s.add_roi(fid, "ear_right", center=(0.1, -0.05, 1.2))
        with contextlib.redirect_stdout(sys.stderr):  # viser's banner: keep stdout for the figures
            sug = None
            if args.suggestions:
                from annotator.model.suggest import Suggestion

                sug = {(fid, roi): Suggestion(np.array([x, -0.05, 1.15]), np.array([0.0, 0.0, -1.0]), 0.004, 3.0, "bench")
                       for fid in ids for roi, x in (("ear_left", -0.1), ("ear_right", 0.1))}
            app = LabelingApp(path, "bench", 1, port=0, cache_frames=2, prefetch=args.prefetch, suggestions=sug,
                              compress=args.compress)
        deflate = DeflateClock()
        # The "browsers" run in their own processes, as real ones do: a client decoding 3 MB
        # clouds in this process would hold the GIL the server needs, and time itself in.
        ctx = mp.get_context("spawn")
        results, go = ctx.Queue(), ctx.Queue()
        idle = ctx.Process(target=idle_browser, args=(app.port, args.switches * 2), daemon=True)
        idle.start()
        driver = ctx.Process(target=drive_browser, args=(app.port, len(ids), args.switches, args.clicks, args.think_ms, results, go), daemon=True)
        try:
            t_end = time.monotonic() + 30
            while len(app.clients) < 1 and time.monotonic() < t_end:
                time.sleep(0.01)
            driver.start()
            while len(app.clients) < 2 and time.monotonic() < t_end:
                time.sleep(0.01)
            results.get(timeout=600)  # the driver's warm-up is done
            desk = app.clients[max(app.clients)]  # the driven browser connected after the idle one
            n_points = len(desk.state.frame.points)
            rss_before = rss_mib()
            desk.switch_ms.clear()
            desk.click_ms.clear()
            deflate.reset()
            go.put(True)
            out = results.get(timeout=1800)
            deflated = (deflate.calls, deflate.bytes_in, deflate.bytes_out, deflate.wall, deflate.cpu)
            rss_after = rss_mib()
            server = np.asarray(desk.switch_ms[-args.switches:])
            clicks = np.asarray(desk.click_ms)
            e2e, sent, wire = out["e2e"], out["bytes"], out["wire"]
        finally:
            deflate.close()
            driver.join(timeout=30)
            idle.terminate()
            with contextlib.redirect_stdout(sys.stderr):
                app.stop()

    e2e_a = np.asarray(e2e)
    res = {
        "frame": "512x424 (217088 valid points, RGB)",
        "prefetch": bool(args.prefetch),
        "suggestions": bool(args.suggestions),
        "think_ms": float(args.think_ms),
        "points_per_frame": n_points,
        "switches": int(len(server)),
        "server_median_ms": float(np.median(server)),
        "server_p90_ms": float(np.percentile(server, 90)),
        "server_max_ms": float(server.max()),
        "compression": "permessage-deflate, zlib level 1" if out["deflate"] else "none",
        "wire_bytes_per_switch_median": int(np.median(wire)),
        "wire_bytes_per_switch_max": int(np.max(wire)),
        "bytes_per_switch_median": int(np.median(sent)),
        # over the switches and the clicks after them, both browsers (the idle one gets little)
        "deflate_calls": deflated[0],
        "deflate_ms_per_switch": deflated[3] * 1000 / max(len(server), 1),
        "deflate_cpu_ms_per_switch": deflated[4] * 1000 / max(len(server), 1),
        "deflate_mb_per_s": deflated[1] / 1e6 / deflated[3] if deflated[3] else None,
        "positions": "float16, relative to the cloud's box centre",
        "quantisation_frames_max_mm": round(quant["frames_max_mm"], 3),
        "quantisation_within_2m_max_mm": round(quant["within_2m_max_mm"], 3),
        "quantisation_beyond_2m_max_mm": round(quant["beyond_2m_max_mm"], 3),
        "click_to_pose_median_ms": float(np.median(clicks)),
        "click_to_pose_p90_ms": float(np.percentile(clicks, 90)),
        "clicks": int(len(clicks)),
        "client_received_median_ms": float(np.median(e2e_a)),
        "client_received_p90_ms": float(np.percentile(e2e_a, 90)),
        "rss_before_mib": round(rss_before, 1),
        "rss_after_mib": round(rss_after, 1),
        "rss_growth_mib": round(rss_after - rss_before, 1),
        "target_ms": TARGET_MS,
    }
    growth_limit = max(32.0, 0.10 * rss_before)
    res["ok"] = bool(res["server_p90_ms"] <= TARGET_MS and res["wire_bytes_per_switch_median"] <= WIRE_TARGET_BYTES and res["click_to_pose_p90_ms"] <= TARGET_MS and res["rss_growth_mib"] < growth_limit
                     and res["quantisation_within_2m_max_mm"] <= QUANT_TARGET_MM)
    if args.json:
        print(json.dumps(res, indent=2))
    else:
        print(f"frame switch, {res['frame']}, {res['switches']} switches, prefetch {'on' if args.prefetch else 'off (every switch reads the store)'}, think time {args.think_ms:.0f} ms"
              f"{', a model suggestion on every ROI' if args.suggestions else ''}")
        print(f"  server-side (read + prepare + queue): median {res['server_median_ms']:.1f} ms, p90 {res['server_p90_ms']:.1f} ms, max {res['server_max_ms']:.1f} ms (target < {TARGET_MS:.0f} ms)")
        print(f"  until the client has the new cloud:   median {res['client_received_median_ms']:.1f} ms, p90 {res['client_received_p90_ms']:.1f} ms")
        print(f"  bytes on the wire per switch:         median {res['wire_bytes_per_switch_median'] / 1e6:.3f} MB, max {res['wire_bytes_per_switch_max'] / 1e6:.3f} MB"
              f" (compression: {res['compression']}; target <= {WIRE_TARGET_BYTES / 1e6:.1f} MB)")
        print(f"  the messages, inflated:               median {res['bytes_per_switch_median'] / 1e6:.3f} MB (positions {res['positions']})")
        if res["deflate_calls"]:
            print(f"  server deflate (viser's event loop):  {res['deflate_ms_per_switch']:.1f} ms wall, {res['deflate_cpu_ms_per_switch']:.1f} ms CPU per switch"
                  f" ({res['deflate_mb_per_s']:.0f} MB/s; both browsers, clicks included)")
        print(f"  positions' quantisation error:        max {res['quantisation_frames_max_mm']:.3f} mm on these frames, "
              f"{res['quantisation_within_2m_max_mm']:.3f} mm within 2 m of the centre, {res['quantisation_beyond_2m_max_mm']:.3f} mm beyond")
        print(f"  click -> tool pose (server-side):     median {res['click_to_pose_median_ms']:.1f} ms, p90 {res['click_to_pose_p90_ms']:.1f} ms over {res['clicks']} clicks (target <= {TARGET_MS:.0f} ms)")
        print("  a second browser stays connected throughout")
        print(f"  RSS before {res['rss_before_mib']} MiB, after {res['rss_after_mib']} MiB, growth {res['rss_growth_mib']} MiB (limit {growth_limit:.0f} MiB)")
        print("  OK" if res["ok"] else "  FAILED")
    return 0 if res["ok"] else 1


if __name__ == "__main__":
    sys.exit(with_machine(main))
