"""Sending a 512x424 RGB frame to the VR page (target: < 0.5 s on loopback).

Builds a temporary store of full 512x424 frames (every pixel valid, with colours: 217,088
points, 3.3 MB per cloud message), starts the real VR server on a free port and switches
frames ``--switches`` times in three ways, timing from the "open" message to the moment the
cloud and the new state are in:

- ``python cold``: a websocket client in this process; the workspace caches 2 frames and does
  not prefetch, so every switch reads its frame from the store (read + prepare + encode + send).
- ``python warm``: the same with every frame already prepared (encode + send + receive).
- ``chromium cold`` / ``chromium warm``: Debian chromium's own WebSocket on the VR page (same
  origin; the page itself idle beside it), decoding each message into the typed arrays and
  linear colours as the page does.

    .venv/bin/python benchmarks/bench_vr.py [--switches 20] [--json]

Exits 1 if a median exceeds 500 ms.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import tempfile
import time
from pathlib import Path

from bench_frame_switch import kinect_frame

from _common import with_machine  # benchmarks/ is the script's folder, first on sys.path

TARGET_MS = 500.0
CHROMIUM = Path("/usr/bin/chromium")
CHROMIUM_ARGS = ["--headless", "--no-sandbox", "--enable-unsafe-swiftshader", "--disable-gpu",
                 "--disable-background-networking", "--no-first-run"]

# Runs in the page: its own socket to /ws, `n` frame switches, each timed until the cloud is
# decoded (as main.js showCloud does) and the state has arrived.
BROWSER_SWITCHES = """
async ([n, frames]) => {
  const lin = new Float32Array(256).map((_, i) => { const c = i / 255;
    return c <= 0.04045 ? c / 12.92 : Math.pow((c + 0.055) / 1.055, 2.4); });
  const ws = new WebSocket(`ws://${location.host}/ws`);
  ws.binaryType = 'arraybuffer';
  const queue = []; let wake = null;
  ws.onmessage = (e) => { queue.push(e.data); if (wake) { wake(); wake = null; } };
  const next = async () => { while (!queue.length) await new Promise((r) => { wake = r; }); return queue.shift(); };
  await new Promise((r) => { ws.onopen = r; });
  await next(); await next();  // the first frame's cloud and state
  const out = [];
  for (let i = 0; i < n; i++) {
    const t0 = performance.now();
    ws.send(JSON.stringify({ op: 'open', index: (i + 1) % frames }));
    const buf = await next();
    const count = new DataView(buf).getUint32(4, true);
    const pos = new Float32Array(buf, 12, 3 * count);
    const rgb = new Uint8Array(buf, 12 + 12 * count, 3 * count);
    const col = new Float32Array(3 * count);
    for (let k = 0; k < 3 * count; k++) col[k] = lin[rgb[k]];
    const st = JSON.parse(await next());
    if (st.type !== 'state' || pos.length !== 3 * count) throw new Error('unexpected message');
    out.push(performance.now() - t0);
  }
  ws.close();
  return out;
}
"""


def _python_switches(port: int, n: int, frames: int) -> list[float]:
    from websockets.sync.client import connect

    from annotator.app.vr.server import decode_cloud

    out = []
    with connect(f"ws://127.0.0.1:{port}/ws", max_size=None, open_timeout=30) as c:
        c.recv(timeout=60)
        c.recv(timeout=60)
        for i in range(n):
            t0 = time.perf_counter()
            c.send(json.dumps({"op": "open", "index": (i + 1) % frames}))
            pts, rgb, _ = decode_cloud(c.recv(timeout=60))
            st = json.loads(c.recv(timeout=60))
            assert st["type"] == "state" and len(pts) == len(rgb)
            out.append((time.perf_counter() - t0) * 1000.0)
    return out


def _browser_switches(url: str, n: int, frames: int) -> list[float]:
    from playwright.sync_api import sync_playwright

    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=str(CHROMIUM), headless=True, args=CHROMIUM_ARGS)
        try:
            page = browser.new_page()
            page.goto(url)  # the VR page itself, idle beside the measuring socket
            page.wait_for_function("() => window.annotatorVR && window.annotatorVR.pointCount > 0")
            return page.evaluate(BROWSER_SWITCHES, [n, frames])
        finally:
            browser.close()


def _summary(ms: list[float]) -> dict:
    ms = sorted(ms)
    return {"n": len(ms), "median_ms": round(statistics.median(ms), 1),
            "p90_ms": round(ms[max(0, int(0.9 * len(ms)) - 1)], 1), "max_ms": round(ms[-1], 1)}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--switches", type=int, default=20)
    ap.add_argument("--frames", type=int, default=4, help="distinct frames cycled through")
    ap.add_argument("--json", action="store_true", help="print the figures as JSON")
    args = ap.parse_args()

    from annotator.labeling.workspace import LabelingWorkspace
    from annotator.app.vr.server import VRFrontEnd, encode_cloud
    from annotator.store import LabelStore

    results: dict[str, dict] = {}
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "bench.h5"
        with LabelStore(path) as s:
            for i in range(args.frames):
                fid = s.add_frame(kinect_frame(i))
                s.add_roi(fid, "ear_left", center=(-0.1, -0.05, 1.2))
        for mode in ("cold", "warm"):
            # cold: 2 frames cached, no prefetch: every switch reads the store; warm: all cached
            ws = LabelingWorkspace(path, cache_frames=2 if mode == "cold" else args.frames + 1, prefetch=False)
            prep = ws.frames.prepared(ws.order[0])
            n_points, msg_mb = len(prep.points), len(encode_cloud(prep.points, prep.colors("rgb"), 0)) / 1e6
            if mode == "warm":
                for fid in ws.order:
                    ws.frames.prepared(fid)
            vr = VRFrontEnd(ws, "bench").start()
            try:
                results[f"python {mode}"] = _summary(_python_switches(vr.port, args.switches, args.frames))
                if CHROMIUM.exists():
                    results[f"chromium {mode}"] = _summary(_browser_switches(vr.url(), args.switches, args.frames))
                else:
                    print(f"{CHROMIUM} missing: browser figure skipped", file=sys.stderr)
            finally:
                vr.stop()
                ws.close()

    if args.json:
        print(json.dumps({"points": n_points, "message_mb": round(msg_mb, 2), "results": results}, indent=2))
    else:
        print(f"VR frame send: {n_points} points (512x424, RGB), {msg_mb:.2f} MB per cloud message, loopback")
        for k, r in results.items():
            print(f"  {k:13s} median {r['median_ms']:7.1f} ms   p90 {r['p90_ms']:7.1f} ms   max {r['max_ms']:7.1f} ms   (n={r['n']})")
    bad = [k for k, r in results.items() if r["median_ms"] > TARGET_MS]
    if bad:
        print(f"FAIL: median above {TARGET_MS:.0f} ms for {', '.join(bad)}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    raise SystemExit(with_machine(main))
