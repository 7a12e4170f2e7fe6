"""Responsiveness of review mode on 2,000 samples (target: < 150 ms server-side per sample
switch; the table page is built and sent in < 150 ms; RSS does not grow across switches).

Builds a temporary store: 2,000 cloud-less samples imported with ``annotator import-planes``
(demonstrated + predicted arrays, train/val/test) plus 20 full 512x424 Kinect-sized frames with
clouds (every pixel valid, with colours: the worst case for a switch). Starts the real review
app on a free port, connects a websocket client that speaks viser's protocol, and measures:

- ``switch``: server-side time of one sample switch (select + info panel + table page + planes + camera fit
  + scene nodes queued), 300 steps through the 2,000 cloud-less samples,
- ``switch_cloud``: the same for samples on 512x424 frames (reads the cloud from the store and
  sends it), 60 steps,
- ``roundtrip``: websocket "next" click until the client has the new info panel (300 clicks),
- ``table``: build the table page HTML, and re-sort/re-filter all 2,000 rows,
- ``startup``: ReviewData (compare + samples) and a client's GUI.

    .venv/bin/python benchmarks/bench_review.py [--samples 2000] [--json]

Exits 1 when a median or p90 switch exceeds 150 ms, the table build or a re-sort exceeds
150 ms, or RSS grows by more than max(32 MiB, 10 %) over the switches.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from _common import rss_mib, with_machine  # benchmarks/ is the script's folder, first on sys.path

TARGET_MS = 150.0




def stats(ms: list[float]) -> dict[str, float]:
    a = np.asarray(ms)
    return {"median_ms": float(np.median(a)), "p90_ms": float(np.percentile(a, 90)), "max_ms": float(a.max()), "n": len(a)}


def build_store(path: Path, n: int, n_cloud: int) -> None:
    from annotator.cli import main
    from annotator.clouds.frame import Frame
    from annotator.store import LabelStore, PredictionIn

    rng = np.random.default_rng(0)
    tmp = path.parent
    sizes = {"train": int(n * 0.7), "val": int(n * 0.15)}
    sizes["test"] = n - sizes["train"] - sizes["val"]
    for split, k in sizes.items():
        p0 = rng.normal(0, 0.05, (k, 3)) + [0, 0, 0.9]
        nz = rng.normal(0, 1, (k, 3))
        nz /= np.linalg.norm(nz, axis=1, keepdims=True)
        demo = np.hstack([p0, nz])
        pred = demo + np.hstack([rng.normal(0, 0.006, (k, 3)), rng.normal(0, 0.05, (k, 3))])
        np.save(tmp / f"bench_{split}_demonstrated.npy", demo)
        np.save(tmp / f"bench_{split}_predicted.npy", pred)
        for kind, flag in (("demonstrated", ["--annotator", "expert"]), ("predicted", ["--model-id", "m1"])):
            rc = main(["import-planes", str(tmp / f"bench_{split}_{kind}.npy"), "--store", str(path), *flag,
                       "--split", split, "--roi", "ear"])
            if rc not in (0, None):
                raise SystemExit(f"import-planes failed ({rc})")
    h, w = 424, 512
    v, u = np.mgrid[0:h, 0:w]
    with LabelStore(path) as s:
        preds = []
        for i in range(n_cloud):
            z = 1.2 + 0.1 * np.sin(u / 40.0 + i) * np.cos(v / 50.0)
            pts = np.stack([(u - 257) / 365.5 * z, (v - 211) / 365.5 * z, z], -1).reshape(-1, 3).astype(np.float32)
            cols = rng.integers(0, 255, (h * w, 3), dtype=np.uint8)
            fid = s.add_frame(Frame(pts, cols, shape=(h, w)), frame_id=f"cloud{i:03d}", split="test")
            c = np.array([0.0, 0.0, 1.1])
            s.add_roi(fid, "ear", center=tuple(c))
            s.add_demonstration(fid, "ear", c, np.array([0.0, 0.0, 1.0]), annotator="expert", round=1)
            preds.append(PredictionIn(fid, "ear", c + rng.normal(0, 0.005, 3), np.array([0.05, 0.0, 1.0]), 5.0, c))
        s.add_predictions("m1", preds)


def main_() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--samples", type=int, default=2000)
    ap.add_argument("--clouds", type=int, default=20)
    ap.add_argument("--switches", type=int, default=300)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    # With --json, stdout carries only the JSON: the importer's and viser's messages go to stderr.
    stdout = sys.stdout
    if args.json:
        sys.stdout = sys.stderr

    from annotator._viser_client import ViserTestClient

    from annotator.app.review import ReviewApp, ReviewData
    from annotator.store import LabelStore

    with tempfile.TemporaryDirectory() as td:
        path = Path(td) / "review_bench.h5"
        t0 = time.perf_counter()
        build_store(path, args.samples, args.clouds)
        build_s = time.perf_counter() - t0
        store = LabelStore(path)
        t0 = time.perf_counter()
        data = ReviewData(store, "m1", ["expert/1"], reviewer="bench")
        data_s = time.perf_counter() - t0
        app = ReviewApp(data, port=0, verbose=False)
        try:
            t0 = time.perf_counter()
            client = ViserTestClient(app.port, keep_binary=False)
            client.wait_for(lambda: client.gui_by_label("Accept prediction"), timeout=60, what="GUI")
            while not app.clients:
                time.sleep(0.01)
            gui_s = time.perf_counter() - t0
            ui = next(iter(app.clients.values()))
            view = ui.view

            # table: build the page, re-sort and re-filter all rows
            table_ms, sort_ms = [], []
            for _ in range(50):
                t = time.perf_counter()
                html = view.table_html()
                table_ms.append((time.perf_counter() - t) * 1000)
            for key in ("position", "angle", "frame", "score") * 5:
                t = time.perf_counter()
                view.set_sort(key, descending=True)
                view.set_filter(split=None)
                sort_ms.append((time.perf_counter() - t) * 1000)
            table_bytes = len(html.encode())

            # warm-up: both kinds of sample, then the RSS baseline
            view.set_filter(frame="cloud")
            for k in range(2 * app.frames.size + 2):
                ui._do(lambda: view.step(1))
            view.set_filter(frame="/")  # the imported samples (frame ids KEY/iiii)
            for _ in range(20):
                ui._do(lambda: view.step(1))
            time.sleep(0.5)
            rss0 = rss_mib()
            # cloud-less switches, server side
            switch_ms = []
            for _ in range(args.switches):
                ui._do(lambda: view.step(1))
                switch_ms.append(ui.last_switch_ms)
            # clouds: every step reads a 512x424 frame from the store and sends it
            view.set_filter(frame="cloud")
            cloud_ms = []
            n_rows = len(view.rows)
            sweep = [p for _ in range(4) for p in (*range(n_rows), *range(n_rows - 2, 0, -1))][:60]
            for p in sweep:  # step forward and back through the cloud samples: every step switches
                ui._do(lambda: view.select_row(p))
                cloud_ms.append(ui.last_switch_ms)
            # cold: cache emptied before each switch (a jump to a frame not read yet)
            cold_ms = []
            for k in range(20):
                app.frames.clear()  # after a running prefetch
                ui._do(lambda: view.select_row((k * 7) % n_rows))  # jumps, each to another frame
                cold_ms.append(ui.last_switch_ms)
            time.sleep(0.5)
            rss1 = rss_mib()
            # websocket round trips: click "next" until the new info panel arrives
            view.set_filter(frame="/")
            ui.render()
            rt_ms = []
            for _ in range(args.switches):
                before = view.current
                t = time.perf_counter()
                client.set_value("Step", "next ▶")
                client.wait_for(lambda: view.current != before, timeout=10, what="switch")
                rt_ms.append((time.perf_counter() - t) * 1000)
            client.close()
        finally:
            app.stop()
            store.close()

    res = {
        "samples": len(data.samples),
        "store_build_s": build_s,
        "review_data_s": data_s,
        "client_gui_s": gui_s,
        "switch": stats(switch_ms),
        "switch_cloud_512x424": stats(cloud_ms),
        "switch_cloud_cold": stats(cold_ms),
        "roundtrip": stats(rt_ms),
        "table_build": stats(table_ms),
        "table_page_bytes": table_bytes,
        "resort_refilter": stats(sort_ms),
        "rss_before_mib": rss0,
        "rss_after_mib": rss1,
        "target_ms": TARGET_MS,
    }
    grow = rss1 - rss0
    fails = []
    for key in ("switch", "switch_cloud_512x424", "switch_cloud_cold"):
        if res[key]["median_ms"] > TARGET_MS or res[key]["p90_ms"] > TARGET_MS:
            fails.append(f"{key} median/p90 {res[key]['median_ms']:.1f}/{res[key]['p90_ms']:.1f} ms > {TARGET_MS:.0f} ms")
    for key in ("table_build", "resort_refilter"):
        if res[key]["p90_ms"] > TARGET_MS:
            fails.append(f"{key} p90 {res[key]['p90_ms']:.1f} ms > {TARGET_MS:.0f} ms")
    if grow > max(32.0, 0.1 * rss0):
        fails.append(f"RSS grew {grow:.0f} MiB over the switches")
    res["ok"] = not fails
    res["failures"] = fails
    if args.json:
        print(json.dumps(res), file=stdout)
    else:
        print(f"review of {res['samples']} samples (+ store build {build_s:.1f} s, ReviewData {data_s:.2f} s, "
              f"client GUI {gui_s:.2f} s)")
        for key in ("switch", "switch_cloud_512x424", "switch_cloud_cold", "roundtrip", "table_build", "resort_refilter"):
            s = res[key]
            print(f"  {key:<22} median {s['median_ms']:7.2f} ms  p90 {s['p90_ms']:7.2f} ms  max {s['max_ms']:7.2f} ms  (n={s['n']})")
        print(f"  table page {table_bytes / 1024:.1f} KiB; RSS {rss0:.0f} -> {rss1:.0f} MiB")
        print("OK" if not fails else "FAILED: " + "; ".join(fails))
    return 0 if not fails else 1


if __name__ == "__main__":
    sys.exit(with_machine(main_))
