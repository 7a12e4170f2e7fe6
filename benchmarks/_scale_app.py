"""The labeling app's part of bench_scale.py: start-up and the server-side time of a frame
switch, a jump, a frame-list page turn and filter change, and "next unlabeled", on a store of
any size (the real app, prefetch on as ``serve`` runs it, a websocket client in its own
process as a browser is).

Server-side times are taken by wrapping the handlers the GUI events run on the browser's worker
thread (``DesktopClient.do`` for "Next frame" and "Go to #": read + prepare + queue every
message, as the app's own ``switch_ms``; ``FrameList.turn``, ``FrameList._refilter``,
``DesktopClient.next_unlabeled``); the real code runs unchanged. Each is recorded as wall time
and as the worker thread's CPU time (``time.thread_time``): on a machine shared with other jobs
the wall time mostly measures the wait for a core, the CPU time the app's own work.
The store's labeler has labelled almost every ROI (about 5 % of the frames keep one she left
unlabelled), so "next unlabeled" finds its frame in the workspace's index and opens it: where
those frames no longer fit the frame cache (from about 100 frames on) each U is a frame read,
as a jump is. The filter "unlabeled" lists those few frames and "all" lists every frame.
"""

from __future__ import annotations

import functools
import multiprocessing as mp
import random
import re
import time
from pathlib import Path

import numpy as np

FILTER_VALUES = ("unlabeled", "ok", "all", "unsure or skip")


def _timed(fn, sink: list):
    @functools.wraps(fn)
    def wrapper(*args, **kwargs):
        t0, c0 = time.perf_counter(), time.thread_time()
        try:
            return fn(*args, **kwargs)
        finally:
            sink.append(((time.perf_counter() - t0) * 1000.0, (time.thread_time() - c0) * 1000.0))

    return wrapper


def _driver(port: int, n_frames: int, counts: dict, think_ms: float, to_server, from_server) -> None:
    """The labeler's browser: each phase is announced to the server (which notes where its
    timings stand) and then played, one action at a time, each waited for."""
    import traceback

    try:
        _drive(port, n_frames, counts, think_ms, to_server, from_server)
    except BaseException:
        to_server.put(("error", traceback.format_exc()))
        raise


def _drive(port: int, n_frames: int, counts: dict, think_ms: float, to_server, from_server) -> None:
    from annotator._viser_client import ViserTestClient

    t0 = time.perf_counter()
    c = ViserTestClient(port, record=False)
    c.wait_for(lambda: c.node("/cloud") and c.command_by_label("Next frame"), timeout=120, what="first frame")
    to_server.put(("first_frame_ms", (time.perf_counter() - t0) * 1000.0))
    rng = random.Random(0)

    def total() -> int:
        return sum(c.type_counts.values())

    def act(send, cloud: bool = False) -> None:
        before, clouds = total(), c.type_counts["PointCloudMessage"]
        send()
        if cloud:
            c.wait_for(lambda: c.type_counts["PointCloudMessage"] > clouds, timeout=60, what="the new cloud")
        else:
            c.wait_for(lambda: total() > before, timeout=60, what="an answer")
        time.sleep(think_ms / 1000.0)

    def page_text() -> tuple[int, int]:
        for m in c.markdown():
            hit = re.search(r"page (\d+) / (\d+)", m)
            if hit:
                return int(hit.group(1)), int(hit.group(2))
        return 1, 1

    def phase(name: str) -> None:
        to_server.put(("phase", name))
        from_server.get(timeout=60)

    forward = [True]

    def step() -> None:  # forward to the last frame (where "Next frame" stops), then back to the first
        here = int(c.gui_value("Go to #"))
        if here in (1, n_frames):
            forward[0] = here == 1
        act(lambda: c.hotkey("Next frame" if forward[0] else "Previous frame"), cloud=True)

    for _ in range(3):  # warm-up
        step()
    phase("switch")
    for _ in range(counts["switch"]):
        step()
    phase("jump")
    for _ in range(counts["jump"]):
        here = int(c.gui_value("Go to #"))
        to = rng.choice([k for k in range(1, n_frames + 1) if k != here])
        act(lambda: c.set_value("Go to #", to), cloud=True)
    phase("page")
    for _ in range(counts["page"]):
        page, pages = page_text()
        if pages > 1:
            act(lambda: c.click_button("page ▶" if page < pages else "◀ page"))
    phase("filter")
    for k in range(counts["filter"]):
        act(lambda: c.set_value("Show", FILTER_VALUES[k % len(FILTER_VALUES)]))
    c.set_value("Show", "unlabeled")  # U seeks the filter's statuses
    time.sleep(0.5)
    phase("seek")
    for _ in range(counts["seek"]):
        act(lambda: c.hotkey("Next unlabeled"))
    phase("done")
    c.close()


def measure_app(store: Path, annotator: str, *, switches: int = 30, jumps: int = 10, pages: int = 20,
                filters: int = 12, seeks: int = 20, think_ms: float = 100.0) -> dict:
    """Start the app on ``store`` for ``annotator`` (round 1), drive it; the figures (ms, s)."""
    import contextlib
    import sys

    from annotator.app import labeling
    from annotator.app.frame_list import FrameList

    sinks: dict[str, list[tuple[float, float]]] = {"do": [], "page": [], "filter": [], "seek": []}
    labeling.DesktopClient.do = _timed(labeling.DesktopClient.do, sinks["do"])
    FrameList.turn = _timed(FrameList.turn, sinks["page"])
    FrameList._refilter = _timed(FrameList._refilter, sinks["filter"])
    labeling.DesktopClient.next_unlabeled = _timed(labeling.DesktopClient.next_unlabeled, sinks["seek"])
    t0 = time.perf_counter()
    with contextlib.redirect_stdout(sys.stderr):
        app = labeling.LabelingApp(store, annotator, 1, port=0, prefetch=True)
    out: dict = {"startup_s": time.perf_counter() - t0}
    ctx = mp.get_context("spawn")
    to_server, from_server = ctx.Queue(), ctx.Queue()
    counts = {"switch": switches, "jump": jumps, "page": pages, "filter": filters, "seek": seeks}
    n_frames = len(app.workspace.order)
    driver = ctx.Process(target=_driver, args=(app.port, n_frames, counts, think_ms, to_server, from_server), daemon=True)
    driver.start()
    marks: list[tuple[str, int, dict]] = []
    try:
        while True:
            kind, value = to_server.get(timeout=600)
            if kind == "error":
                raise RuntimeError(f"the benchmark's browser failed:\n{value}")
            if kind == "first_frame_ms":
                out["first_frame_ms"] = value
                continue
            marks.append((value, {k: len(v) for k, v in sinks.items()}))
            from_server.put(True)
            if value == "done":
                break
        driver.join(timeout=30)
    finally:
        if driver.is_alive():
            driver.terminate()
        with contextlib.redirect_stdout(sys.stderr):
            app.stop()
    for (name, k0), (_, k1) in zip(marks, marks[1:]):
        sink = "do" if name in ("switch", "jump") else name
        xs = np.asarray(sinks[sink][k0[sink]:k1[sink]]).reshape(-1, 2)
        if len(xs):
            for col, what in ((0, ""), (1, "cpu_")):
                out[f"{name}_{what}median_ms"] = float(np.median(xs[:, col]))
                out[f"{name}_{what}p90_ms"] = float(np.percentile(xs[:, col], 90))
    return out
