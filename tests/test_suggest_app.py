"""Model suggestions in the labeling app (issue 16): where they appear, what accepting or
adjusting one saves, the blind-round refusal, the uncertainty order, the export's counts, and
the hotkey in a real browser. Suggestions are built here directly (annotator.model.suggest's
own tests train a model); the rules under test are the session's.
"""

from __future__ import annotations

import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from annotator.app.labeling import LabelingApp
from annotator.app.wording import desktop_text
from annotator.labeling.session import LabelingSession
from annotator.labeling.workspace import LabelingWorkspace
from annotator.errors import AnnotatorError
from annotator.model.suggest import Suggestion
from annotator.store import LabelStore, PredictionIn

from annotator.store.selection import select_labels
from test_app_labeling import make_store, status_text
from viser_client import CHROMIUM, CHROMIUM_ARGS, ViserTestClient, eventually

NZ = np.array([0.2, -0.1, -0.97]) / np.linalg.norm([0.2, -0.1, -0.97])


def suggestions(ids: list[str], spreads: list[float] | None = None) -> dict:
    out = {}
    for i, fid in enumerate(ids):
        s = (spreads or [0.001] * len(ids))[i]
        for j, roi in enumerate(("ear_left", "ear_right")):
            out[(fid, roi)] = Suggestion(np.array([-0.05 + 0.1 * j, 0.001 * i, 0.91]), NZ.copy(), s, 10 * s, "m1")
    return out


@pytest.fixture
def store(tmp_path: Path):
    path = tmp_path / "s.h5"
    return path, make_store(path)


def demos(path: Path, **kw) -> list:
    with LabelStore(path, readonly=True) as s:
        return s.demonstrations(**kw)


def test_suggestions_open_only_where_the_labeler_has_no_label(store):
    path, ids = store
    with LabelStore(path) as s:
        s.add_demonstration(ids[0], "ear_right", (0.05, 0.0, 0.9), (0, 0, -1), annotator="alice", round=1)
        s.add_demonstration(ids[0], "ear_left", (0.03, 0.0, 0.9), (0, 0, -1), annotator="bob", round=1)
    ws = LabelingWorkspace(path, prefetch=False, suggestions=suggestions(ids))
    try:
        s = LabelingSession(ws, "alice")
        st = s.open(0)
        assert st.selected == "ear_left" and st.suggestion == ("m1", 0.001, 0.01)  # bob's label is not alice's
        np.testing.assert_array_equal(st.tool_p0, [-0.05, 0.0, 0.91])
        np.testing.assert_allclose(st.tool_nz, NZ)
        assert not st.tool_placed
        st = s.select_roi("ear_right")  # alice labelled it: her plane, no suggestion
        assert st.suggestion is None and st.tool_placed
        np.testing.assert_array_equal(st.tool_p0, [0.05, 0.0, 0.9])
    finally:
        ws.close()


def test_a_suggestion_is_saved_only_when_accepted_or_adjusted(store):
    path, ids = store
    ws = LabelingWorkspace(path, prefetch=False, suggestions=suggestions(ids))
    try:
        s = LabelingSession(ws, "alice")
        s.open(0)
        st = s.save()
        assert any("accept it (P)" in desktop_text(m) for m in st.messages) and demos(path) == []
        s.next_frame()  # no autosave of an untouched suggestion
        s.prev_frame()
        assert demos(path) == []
        s.accept_suggestion()
        (d,) = demos(path)
        assert (d.roi_id, d.status, d.provenance) == ("ear_left", "ok", "suggest:m1 accepted")
        np.testing.assert_array_equal(d.p0, [-0.05, 0.0, 0.91])
        s.select_roi("ear_right")
        s.move_tool((0.06, 0.0, 0.9), NZ)
        s.end_move()
        s.close()  # autosave: an adjusted suggestion
        got = {x.roi_id: x for x in demos(path)}
        assert got["ear_right"].provenance == "suggest:m1 adjusted"
        np.testing.assert_array_equal(got["ear_right"].p0, [0.06, 0.0, 0.9])
    finally:
        ws.close()


def test_blind_rounds_refuse_suggestions(store, tmp_path: Path):
    path, ids = store
    with pytest.raises(AnnotatorError, match="blind"):
        LabelingWorkspace(path, round=2, suggestions=suggestions(ids))
    with LabelStore(path) as s:
        s.add_predictions("m1", [PredictionIn(ids[0], "ear_left", (0.0, 0.0, 0.9), (0, 0, -1))])
    exe = Path(sys.executable).parent / "annotator"
    r = subprocess.run([str(exe), "serve", str(path), "--annotator", "bob", "--round", "2", "--suggest-model", "m1", "--port", "0"],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode != 0 and "blind" in r.stderr and "Traceback" not in r.stderr


def test_uncertainty_order_opens_the_most_uncertain_frames_first(store):
    path, ids = store
    ws = LabelingWorkspace(path, prefetch=False, suggestions=suggestions(ids, [0.001, 0.004, 0.002, 0.003]), order="uncertainty")
    try:
        assert ws.order == [ids[1], ids[3], ids[2], ids[0]]
    finally:
        ws.close()
    with pytest.raises(AnnotatorError, match="needs the model"):
        LabelingWorkspace(path, order="uncertainty")


def test_the_export_counts_accepted_and_adjusted_suggestions_apart(store):
    path, ids = store
    ws = LabelingWorkspace(path, prefetch=False, suggestions=suggestions(ids))
    try:
        s = LabelingSession(ws, "alice")
        s.open(0)
        s.accept_suggestion()
        s.select_roi("ear_right")
        s.move_tool((0.06, 0.0, 0.9), NZ)
        s.save()
    finally:
        ws.close()
    with LabelStore(path, readonly=True) as st:
        default = select_labels(st, annotator="alice")
        every = select_labels(st, annotator="alice", include_models=True)
    assert set(default.planes) == {(ids[0], "ear_right")}  # an accepted suggestion is the model's plane
    kinds = {r["kind"]: r["samples"] for r in every.counts()}
    assert kinds == {"suggest accepted": 1, "suggest adjusted": 1}


def test_the_accept_hotkey_over_the_websocket(store):
    path, ids = store
    app = LabelingApp(path, "alice", 1, port=0, suggestions=suggestions(ids))
    c = ViserTestClient(app.port)
    try:
        c.wait_for(lambda: "Suggested by m1" in status_text(c), what="the suggestion in the panel")
        c.hotkey("Accept suggestion")
        (d,) = eventually(lambda: demos(path), what="accepted")
        assert d.provenance == "suggest:m1 accepted"
        c.wait_for(lambda: "Suggested by" not in status_text(c), what="the panel after accepting")
    finally:
        c.close()
        app.stop()


def test_frame_switch_with_suggestions_costs_little(store):
    """Suggestions are computed before serving; opening a frame only looks them up."""
    path, ids = store
    times = {}
    for name, sug in (("without", None), ("with", suggestions(ids))):
        ws = LabelingWorkspace(path, prefetch=False, suggestions=sug)
        try:
            s = LabelingSession(ws, "alice")
            for i in range(len(ids)):
                s.open(i)  # warm the frame cache
            t0 = time.perf_counter()
            for k in range(40):
                s.open(k % len(ids))
            times[name] = (time.perf_counter() - t0) / 40
        finally:
            ws.close()
    assert times["with"] - times["without"] < 0.010, times


@pytest.mark.browser
@pytest.mark.timeout(400)
def test_accept_a_suggestion_with_the_hotkey_in_chromium(store):
    if not CHROMIUM.exists():
        pytest.skip("/usr/bin/chromium is missing: install Debian's chromium (make test does, with apt)")
    sync_api = pytest.importorskip("playwright.sync_api", reason="playwright (python) is not installed")
    path, ids = store
    app = LabelingApp(path, "alice", 1, port=0, suggestions=suggestions(ids))
    try:
        with sync_api.sync_playwright() as pw:
            browser = pw.chromium.launch(executable_path=str(CHROMIUM), headless=True, args=CHROMIUM_ARGS)
            page = browser.new_page(viewport={"width": 1280, "height": 800})
            page.goto(app.url())
            page.get_by_text("Suggested by m1").first.wait_for(timeout=30_000)
            page.mouse.move(5, 400)
            page.keyboard.press("p")
            (d,) = eventually(lambda: demos(path), what="accepted in the store")
            browser.close()
    finally:
        app.stop()
    assert (d.frame_id, d.roi_id, d.provenance) == (ids[0], "ear_left", "suggest:m1 accepted")


def test_scoring_a_model_leaves_out_labels_accepted_from_its_own_suggestions(store, tmp_path: Path):
    from annotator.compare import compare_model
    from annotator.model.evaluate import _warn_accepted_suggestions
    from annotator.model.export import export_store

    path, ids = store
    with LabelStore(path) as s:
        rows = []
        for i, fid in enumerate(ids):
            for roi, x in (("ear_left", -0.05), ("ear_right", 0.05)):
                prov = "suggest:m1 accepted" if i == 0 and roi == "ear_left" else "annotator serve"
                s.add_demonstration(fid, roi, (x, 0.0, 0.9), (0, 0, -1), annotator="alice", round=1, provenance=prov)
                rows.append(PredictionIn(fid, roi, (x + 0.002, 0.0, 0.9), (0, 0, -1)))
        s.add_predictions("m1", rows)
        with pytest.warns(UserWarning, match="1 of the 8 labels .* accepted unchanged from 'm1'"):
            left_out = compare_model(s, "m1", "annotator=alice,round=1")
        with pytest.warns(UserWarning, match="kept"):
            kept = compare_model(s, "m1", "annotator=alice,round=1", include_own_suggestions=True)
    assert (left_out.n, kept.n) == (7, 8)
    out = tmp_path / "train.h5"
    export_store(path, out, annotator="alice", round=1, include_models=True)
    with pytest.warns(UserWarning, match="1 samples are model suggestions accepted unchanged"):
        _warn_accepted_suggestions(out)
