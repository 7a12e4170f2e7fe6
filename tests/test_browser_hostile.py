"""The labeling app against hostile store text and foreign pages (issue 14, items 1 and 2), end
to end: the real app, a real store holding hostile ids, names and comments, Debian chromium.
"""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
import pytest

from annotator.app.labeling import LabelingApp
from annotator.store import LabelStore
from test_app_labeling import bump_frame
from viser_client import CHROMIUM, CHROMIUM_ARGS, eventually

pytestmark = [pytest.mark.timeout(400)]  # a hang guard; includes waiting for the browser lock (conftest)

IFRAME = '<iframe srcdoc="<img src=x onerror=parent.alert(1)>"></iframe>'
STYLE = "<style>body{display:none !important}</style>"
IMG = "`<img src=x onerror=alert(2)>`"


def hostile_store(path: Path) -> str:
    with LabelStore(path) as s:
        fid = s.add_frame(bump_frame(0), frame_id=f"frame{IMG}")
        s.add_roi(fid, IFRAME, center=(-0.05, 0.0, 0.92))
        s.add_roi(fid, STYLE, center=(0.05, 0.0, 0.92))
        s.add_demonstration(fid, STYLE, (0.05, 0.0, 0.9), (0, 0, -1), annotator="alice", round=1, status="unsure",
                            comment="<script>alert(3)</script><b onmouseover=alert(4)>x</b>")
    return fid


@pytest.mark.browser
def test_hostile_ids_and_comments_run_no_script_and_keep_the_style(tmp_path: Path):
    if not CHROMIUM.exists():
        pytest.skip("/usr/bin/chromium is missing: install Debian's chromium (make test does, with apt)")
    sync_api = pytest.importorskip("playwright.sync_api", reason="playwright (python) is not installed")
    path = tmp_path / "hostile.h5"
    hostile_store(path)
    app = LabelingApp(path, "alice", 1, port=0)
    dialogs: list[str] = []
    try:
        with sync_api.sync_playwright() as pw:
            browser = pw.chromium.launch(executable_path=str(CHROMIUM), headless=True, args=CHROMIUM_ARGS)
            page = browser.new_page(viewport={"width": 1280, "height": 800})
            page.on("dialog", lambda d: (dialogs.append(d.message), d.dismiss()))
            page.goto(app.url())
            page.get_by_text("Frame 1 / 1").first.wait_for(timeout=30_000)
            desk = eventually(lambda: next(iter(app.clients.values()), None), what="browser")
            desk.wait_idle()
            # Select the ROI whose saved comment is hostile, so the comment is drawn too.
            desk.submit(desk.do, desk.session.select_roi, STYLE).result(timeout=10)
            time.sleep(2.0)
            body = page.evaluate("getComputedStyle(document.body).display")
            text = page.inner_text("body")
            frames = page.evaluate(
                "document.querySelectorAll('iframe, img[src=x]').length"
                " + Array.from(document.querySelectorAll('style')).filter(s => s.textContent.includes('body{display:none')).length"
            )
            browser.close()
    finally:
        app.stop()
    assert dialogs == [], f"store text ran script: {dialogs}"
    assert body != "none", "an ROI id restyled the page"
    assert "<iframe srcdoc=" in text and "<style>body" in text, "the hostile ids are not shown as text"
    assert frames == 0, "store text became elements"


def test_a_foreign_page_gets_no_websocket(tmp_path: Path):
    """Cross-site websocket hijacking: a page on another site opening ws://127.0.0.1:PORT."""
    import viser
    from websockets.exceptions import InvalidStatus
    from websockets.sync.client import connect

    path = tmp_path / "s.h5"
    with LabelStore(path) as s:
        s.add_frame(bump_frame(0))
    app = LabelingApp(path, "alice", 1, port=0)
    try:
        proto = [f"viser-v{viser.__version__}"]
        with pytest.raises(InvalidStatus, match="403"):
            connect(f"ws://127.0.0.1:{app.port}", subprotocols=proto, origin="http://evil.example", open_timeout=5)
        with connect(f"ws://127.0.0.1:{app.port}", subprotocols=proto, origin=f"http://127.0.0.1:{app.port}", open_timeout=5) as ws:
            assert ws.protocol.state.name == "OPEN"  # the app's own page still connects
    finally:
        app.stop()
    assert np.isfinite(app.port)
