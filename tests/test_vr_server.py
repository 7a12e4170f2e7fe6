"""The VR server without a browser: a real store, the real server on a free port, websocket
clients speaking its protocol (JSON ops in, binary cloud + JSON state out), the Origin/Host/token
gate, autosave on disconnect, the self-signed certificate and https, and that the committed page
bundle is what its source builds to."""

from __future__ import annotations

import dataclasses
import json
import re
import shutil
import ssl
import string
import subprocess
import urllib.error
import urllib.request
from pathlib import Path

import numpy as np
import pytest
from websockets.exceptions import InvalidStatus
from websockets.sync.client import connect

from annotator.labeling.workspace import LabelingWorkspace
from annotator.app.vr.server import STATIC_DIR, VRFrontEnd, decode_cloud, encode_cloud
from annotator.app.web.tls import self_signed_certificate, server_ssl_context
from annotator.store import LabelStore

REPO = Path(__file__).resolve().parent.parent
SAMPLE = REPO / "datasets" / "sample" / "sample.h5"


def _store(path: Path, n: int = 2, crop_m: float | None = None) -> list[str]:
    """The first ``n`` frames of the committed sample dataset with their ROIs, no labels;
    with ``crop_m``, each frame cut to that radius round its ROIs (:func:`cropped`)."""
    with LabelStore(path) as out, LabelStore(SAMPLE, readonly=True) as src:
        ids = src.frame_ids()[:n]
        for fid in ids:
            frame, rois = src.load_frame(fid), src.rois(fid)
            if crop_m is not None:
                frame = cropped(frame, [r.center for r in rois], crop_m)
            out.add_frame(frame, frame_id=fid)
            for roi in rois:
                out.add_roi(fid, roi.roi_id, center=tuple(roi.center))
    return ids


def cropped(frame, centers, radius_m: float):
    """``frame`` with every point further than ``radius_m`` from all ``centers`` set to NaN (it
    stays organized). The browser tests draw a few thousand points instead of the whole cloud:
    in the emulated headset, chromium renders every XR frame on the CPU (SwiftShader)."""
    c = np.asarray(centers, dtype=np.float64).reshape(-1, 3)
    far = np.min(np.linalg.norm(frame.points[:, None, :] - c[None], axis=2), axis=1) > radius_m  # NaN: False
    pts = frame.points.copy()
    pts[far] = np.nan
    return dataclasses.replace(frame, points=pts)


@pytest.fixture
def served(tmp_path):
    path = tmp_path / "s.h5"
    ids = _store(path)
    ws = LabelingWorkspace(path)
    vr = VRFrontEnd(ws, "alice").start()
    yield ws, vr, ids
    vr.stop()
    ws.close()


def _client(vr: VRFrontEnd, **kw):
    return connect(f"ws://127.0.0.1:{vr.port}/ws", max_size=None, open_timeout=10, **kw)


def _recv_state(c) -> dict:
    while True:
        m = c.recv(timeout=20)
        if isinstance(m, str):
            return json.loads(m)


def test_cloud_message_roundtrip():
    rng = np.random.default_rng(0)
    pts = rng.normal(size=(1001, 3)).astype(np.float32)
    rgb = rng.integers(0, 256, size=(1001, 3), dtype=np.uint8)
    data = encode_cloud(pts, rgb, 7)
    assert len(data) == 12 + 15 * 1001
    p, c, seq = decode_cloud(data)
    np.testing.assert_array_equal(p, pts)
    np.testing.assert_array_equal(c, rgb)
    assert seq == 7
    with pytest.raises(ValueError, match="colours"):
        encode_cloud(pts, rgb[:5], 1)
    with pytest.raises(ValueError, match="does not hold"):
        decode_cloud(data[:-1])


def test_protocol_label_save_next_and_errors(served):
    ws, vr, ids = served
    with _client(vr) as c:
        cloud = c.recv(timeout=20)
        pts, rgb, seq = decode_cloud(cloud)
        prep = ws.frames.prepared(ids[0])
        np.testing.assert_array_equal(pts, prep.points)
        np.testing.assert_array_equal(rgb, prep.colors("rgb"))
        st = json.loads(c.recv(timeout=20))
        assert st["type"] == "state" and st["cloud_seq"] == seq == 1
        assert st["frame_id"] == ids[0] and st["annotator"] == "alice" and st["n_frames"] == len(ids)
        roi = st["selected"]

        # saving an untouched ROI writes nothing, and the page is told why
        c.send(json.dumps({"op": "save"}))
        st = _recv_state(c)
        (m,) = st["messages"]
        assert m["kind"] == "not_placed" and m["params"] == {"roi": roi} and m["level"] == "warning"
        assert m["text"] == f"nothing saved: place the tool on {roi} first (grab the scissors with the grip)"
        with ws.lock:
            assert ws.store.latest(ids[0], roi, "alice", 1) is None

        p0 = np.asarray(st["tool_p0"]) + [0.01, 0.0, -0.005]
        nz = np.array([0.0, -0.6, -0.8])
        c.send(json.dumps({"op": "move_tool", "p0": p0.tolist(), "nz": nz.tolist(), "end": True}))
        st = _recv_state(c)
        assert st["dirty"] and st["tool_placed"]
        c.send(json.dumps({"op": "save"}))
        st = _recv_state(c)
        with ws.lock:
            d = ws.store.latest(ids[0], roi, "alice", 1)
        assert d.status == "ok" and d.provenance == "annotator serve (vr)"
        np.testing.assert_allclose(d.p0, p0, atol=1e-12)
        np.testing.assert_allclose(d.nz, nz, atol=1e-12)

        # malformed messages get an error naming the field; the connection stays usable
        for bad, what in [
            ("not json", "Expecting value"),
            (json.dumps([1, 2]), '"op"'),
            (json.dumps({"op": "rm -rf"}), "unknown op"),
            (json.dumps({"op": "move_tool", "p0": [0, 0], "nz": [0, 0, 1]}), "'p0'"),
            (json.dumps({"op": "move_tool", "p0": [0, 0, 1e9], "nz": [0, 0, 1]}), "'p0'"),
            (json.dumps({"op": "open", "index": "3"}), "'index'"),
            (json.dumps({"op": "mark", "status": "ok"}), "'status'"),
        ]:
            c.send(bad)
            err = json.loads(c.recv(timeout=20))
            assert err["type"] == "error" and what in err["text"], (bad, err)
        c.send(b"\x00\x01")
        assert "binary" in json.loads(c.recv(timeout=20))["text"]

        # next frame: a new cloud first, then the state
        c.send(json.dumps({"op": "next"}))
        m = c.recv(timeout=20)
        assert isinstance(m, bytes) and decode_cloud(m)[2] == 2
        st = json.loads(c.recv(timeout=20))
        assert st["index"] == 1 and st["cloud_seq"] == 2 and st["frame_id"] == ids[1]
        # an op that stays on the frame sends no cloud again
        c.send(json.dumps({"op": "state"}))
        assert isinstance(c.recv(timeout=20), str)


def test_disconnect_autosaves(served):
    ws, vr, ids = served
    with _client(vr) as c:
        st = _recv_state(c)
        roi = st["selected"]
        p0 = (np.asarray(st["tool_p0"]) + [0.0, 0.02, 0.0]).tolist()
        c.send(json.dumps({"op": "move_tool", "p0": p0, "nz": st["tool_nz"]}))
        assert _recv_state(c)["dirty"]
    # the handler closes the session (autosave) once it sees the close
    import time

    deadline = time.monotonic() + 10
    d = None
    while time.monotonic() < deadline and d is None:
        with ws.lock:
            d = ws.store.latest(ids[0], roi, "alice", 1)
        time.sleep(0.05)
    assert d is not None and d.status == "ok"
    np.testing.assert_allclose(d.p0, p0, atol=1e-12)


def test_vr_obeys_the_crop_sphere_rule_too(served):
    """Issue 24 item 9: the same session rule refuses a headset's P0 outside the crop sphere."""
    ws, vr, ids = served
    with _client(vr) as c:
        st = _recv_state(c)
        center = next(r["center"] for r in st["rois"] if r["roi_id"] == st["selected"])
        c.send(json.dumps({"op": "move_tool", "p0": (np.asarray(center) + [0.3, 0.0, 0.0]).tolist(), "nz": st["tool_nz"]}))
        _recv_state(c)
        c.send(json.dumps({"op": "save"}))
        st = _recv_state(c)
        assert any("outside the" in m["text"] and "crop sphere" in m["text"] for m in st["messages"]), st["messages"]
    with ws.lock:
        assert ws.store.demonstrations(include_deleted=True) == []


def test_busy_port_is_a_clear_error(served):
    import socket

    from annotator.errors import AnnotatorError

    ws, vr, _ = served
    with socket.socket() as busy:
        busy.bind(("127.0.0.1", 0))
        busy.listen()
        port = busy.getsockname()[1]
        with pytest.raises(AnnotatorError, match=f"cannot listen on 127.0.0.1:{port}"):
            VRFrontEnd(ws, "bob", port=port).start()


def test_server_stop_autosaves_connected_headsets(tmp_path):
    path = tmp_path / "stop.h5"
    ids = _store(path, 1)
    ws = LabelingWorkspace(path)
    vr = VRFrontEnd(ws, "alice").start()
    try:
        c = _client(vr)
        st = _recv_state(c)
        p0 = (np.asarray(st["tool_p0"]) + [0.015, 0.0, 0.0]).tolist()
        c.send(json.dumps({"op": "move_tool", "p0": p0, "nz": st["tool_nz"]}))
        assert _recv_state(c)["dirty"]
        vr.stop()  # returns once every session has closed
        with ws.lock:
            d = ws.store.latest(ids[0], st["selected"], "alice", 1)
        assert d is not None and d.status == "ok"
        np.testing.assert_allclose(d.p0, p0, atol=1e-12)
        c.close()
    finally:
        vr.stop()
        ws.close()


def test_only_own_origin_and_loopback_host(served):
    ws, vr, ids = served
    for origin in ("http://evil.example", f"http://127.0.0.1:{vr.port + 1}", f"https://127.0.0.1:{vr.port}"):
        with pytest.raises(InvalidStatus) as e:
            _client(vr, origin=origin).close()
        assert e.value.response.status_code == 403
    for origin in (f"http://127.0.0.1:{vr.port}", f"http://localhost:{vr.port}"):
        with _client(vr, origin=origin) as c:
            assert isinstance(c.recv(timeout=20), bytes)
    # DNS rebinding: a page of evil.example resolving to 127.0.0.1 asks with its own Host
    req = urllib.request.Request(vr.url(), headers={"Host": f"evil.example:{vr.port}"})
    with pytest.raises(urllib.error.HTTPError) as e:
        urllib.request.urlopen(req, timeout=10)
    assert e.value.code == 403
    # the page and the mesh are served; nothing else is
    with urllib.request.urlopen(vr.url(), timeout=10) as r:
        assert b"vr.js" in r.read() and "default-src 'self'" in r.headers["Content-Security-Policy"]
    with urllib.request.urlopen(vr.url() + "scissors.glb", timeout=10) as r:
        assert r.read()[:4] == b"glTF"
    for bad in ("../server.py", "static/vr.js", "nope"):
        with pytest.raises(urllib.error.HTTPError) as e:
            urllib.request.urlopen(vr.url() + bad, timeout=10)
        assert e.value.code == 404


def test_network_bind_needs_a_token(tmp_path):
    path = tmp_path / "t.h5"
    _store(path, 1)
    ws = LabelingWorkspace(path)
    vr = VRFrontEnd(ws, "alice", host="0.0.0.0").start()
    try:
        assert vr.guard.token_required
        url = vr.url()
        assert "?token=" in url
        with pytest.raises(urllib.error.HTTPError) as e:
            urllib.request.urlopen(f"http://127.0.0.1:{vr.port}/", timeout=10)
        assert e.value.code == 403
        with pytest.raises(InvalidStatus):
            _client(vr).close()
        token = url.split("?token=", 1)[1]
        with connect(f"ws://127.0.0.1:{vr.port}/ws?token={token}", max_size=None) as c:
            assert isinstance(c.recv(timeout=20), bytes)
    finally:
        vr.stop()
        ws.close()


def test_self_signed_certificate_and_https(tmp_path):
    x509 = pytest.importorskip("cryptography.x509", reason="cryptography is not installed")
    cert, key = self_signed_certificate(tmp_path / "tls", hosts=("192.168.1.20",))
    assert (key.stat().st_mode & 0o777) == 0o600
    c = x509.load_pem_x509_certificate(cert.read_bytes())
    san = c.extensions.get_extension_for_class(x509.SubjectAlternativeName).value
    assert "localhost" in san.get_values_for_type(x509.DNSName)
    assert {str(a) for a in san.get_values_for_type(x509.IPAddress)} == {"127.0.0.1", "::1", "192.168.1.20"}
    # reused while valid and covering the hosts; remade for a new host
    again = self_signed_certificate(tmp_path / "tls")
    assert again[0].read_bytes() == cert.read_bytes()
    first = cert.read_bytes()
    self_signed_certificate(tmp_path / "tls", hosts=("quest.lan",))
    assert cert.read_bytes() != first
    c2 = x509.load_pem_x509_certificate(cert.read_bytes())
    assert "quest.lan" in c2.extensions.get_extension_for_class(x509.SubjectAlternativeName).value.get_values_for_type(x509.DNSName)

    path = tmp_path / "h.h5"
    ids = _store(path, 1)
    ws = LabelingWorkspace(path)
    vr = VRFrontEnd(ws, "alice", ssl_context=server_ssl_context(cert, key)).start()
    try:
        assert vr.url().startswith("https://")
        client_ctx = ssl.create_default_context(cafile=str(cert))
        with urllib.request.urlopen(vr.url(), context=client_ctx, timeout=10) as r:
            assert b"vr.js" in r.read()
        with connect(f"wss://localhost:{vr.port}/ws", ssl=client_ctx, max_size=None,
                     origin=f"https://localhost:{vr.port}") as c:
            pts, _, _ = decode_cloud(c.recv(timeout=20))
            assert len(pts) == len(ws.frames.prepared(ids[0]).points)
        # a client that does not trust the certificate is refused by TLS
        with pytest.raises(urllib.error.URLError):
            urllib.request.urlopen(vr.url(), context=ssl.create_default_context(), timeout=10)
    finally:
        vr.stop()
        ws.close()


def test_a_damaged_mismatched_or_symlinked_key_is_remade(tmp_path):
    """Issue 24 item 12. Before: a damaged key, or a key that is not the certificate's, was
    reused, so --https refused to start until someone deleted the files by hand; and the key
    was written through a symlink at its path (the private key landed wherever it pointed)."""
    pytest.importorskip("cryptography.x509", reason="cryptography is not installed")
    d = tmp_path / "tls"
    cert, key = self_signed_certificate(d)
    good = key.read_bytes()
    key.write_bytes(good[:40] + b"garbage" + good[47:])  # damaged
    cert2, key2 = self_signed_certificate(d)
    server_ssl_context(cert2, key2)  # loads: the pair was remade
    other = tmp_path / "other"
    _, other_key = self_signed_certificate(other)
    key.write_bytes(other_key.read_bytes())  # a valid key, but not the certificate's
    server_ssl_context(*self_signed_certificate(d))
    elsewhere = tmp_path / "elsewhere.pem"
    elsewhere.write_text("someone else's file\n")
    key.unlink()
    key.symlink_to(elsewhere)
    cert3, key3 = self_signed_certificate(d)
    assert elsewhere.read_text() == "someone else's file\n" and not key3.is_symlink()
    assert (key3.stat().st_mode & 0o777) == 0o600
    server_ssl_context(cert3, key3)
    before = cert3.read_bytes()
    assert self_signed_certificate(d)[0].read_bytes() == before  # a good pair is kept ...
    assert self_signed_certificate(d, force=True)[0].read_bytes() != before  # ... unless --regenerate-cert


def test_bad_certificate_is_a_clear_error(tmp_path):
    from annotator.errors import AnnotatorError

    (tmp_path / "c.pem").write_text("not a certificate")
    (tmp_path / "k.pem").write_text("not a key")
    with pytest.raises(AnnotatorError, match="cannot load the TLS certificate"):
        server_ssl_context(tmp_path / "c.pem", tmp_path / "k.pem")


def test_committed_bundle_is_built_from_source(tmp_path):
    """static/vr.js is what `make vr` builds from src/main.js with the pinned packages."""
    esbuild = REPO / "node_modules" / ".bin" / "esbuild"
    if not esbuild.exists():
        if shutil.which("node") is None:
            pytest.skip("node is missing: cannot rebuild the VR page to compare")
        pytest.fail(f"{esbuild} is missing: run `npm ci` in the repository (make test does)")
    out = tmp_path / "vr.js"
    cmd = json.loads((REPO / "package.json").read_text())["scripts"]["build"].split()
    cmd = [str(esbuild)] + [a if not a.startswith("--outfile=") else f"--outfile={out}" for a in cmd[1:]]
    subprocess.run(cmd, cwd=REPO, check=True, capture_output=True, timeout=120)
    assert out.read_bytes() == (STATIC_DIR / "vr.js").read_bytes(), "static/vr.js is stale: run `make vr` and commit it"


# ---- messages worded for the headset, suggestions, ROI switching, skip / unsure ------------------

_DESKTOP_WORDS = re.compile(r"\bclick|\bkey|\bdrag|\bmouse|\bEnter\b|\(P\)|\(Z\b|\bZ undoes|\bpress P\b", re.I)


def _sample_params(template: str) -> dict:
    """A value for every field of a str.format template (numbers where a format spec asks)."""
    out = {}
    for _, name, spec, _ in string.Formatter().parse(template):
        if name:
            out[name] = 1.5 if spec else "x"
    return out


def test_every_message_kind_is_worded_for_each_front_end():
    """Each kind of session message has a desktop and a VR wording; the VR one names the
    headset's controls and never a click, a drag or a key."""
    from annotator.labeling.state import Message, Say
    from annotator.app.vr.wording import VR, vr_text
    from annotator.app.wording import DESKTOP, desktop_text

    assert set(DESKTOP) == set(Say) and set(VR) == set(Say)
    for kind in Say:
        params = _sample_params(DESKTOP[kind]) | _sample_params(VR[kind])
        m = Message("info", kind, params)
        assert desktop_text(m)
        assert not _DESKTOP_WORDS.search(vr_text(m)), (kind, vr_text(m))
    # where the desktop names a click, a drag or a key, the headset names its own controls
    for kind in Say:
        if _DESKTOP_WORDS.search(DESKTOP[kind]):
            assert re.search(r"trigger|grip|thumbstick|\b[ABXY]\b|\bray\b|controller", VR[kind]), (kind, VR[kind])
    # the desktop keeps its words
    m = Message("warning", Say.SUGGESTION_NOT_ACCEPTED, {"roi": "ear_left", "model": "m1"})
    assert desktop_text(m) == "nothing saved: ear_left shows m1's suggestion; accept it (P) or move the tool first"
    assert "pull the trigger to accept it" in vr_text(m)


def _suggesting(tmp_path: Path, spread: float = float("nan")):
    from annotator.model.suggest import Suggestion

    path = tmp_path / "sug.h5"
    ids = _store(path)
    sug = {}
    with LabelStore(path, readonly=True) as s:
        for fid in ids:
            for r in s.rois(fid):
                sug[(fid, r.roi_id)] = Suggestion(np.asarray(r.center, float), np.array([0.0, 0.0, -1.0]), spread, spread, "m1")
    return path, ids, LabelingWorkspace(path, suggestions=sug)


def test_protocol_suggestion_roi_switch_skip_and_messages(tmp_path):
    """The state carries the suggestion (no NaN in the JSON), each message's kind, parameters
    and VR wording; accept_suggestion saves it as accepted; select_roi / next_roi switch ROIs;
    mark skip / unsure answer in the headset's words."""
    path, ids, ws = _suggesting(tmp_path)
    vr = VRFrontEnd(ws, "alice").start()
    try:
        with _client(vr) as c:
            c.recv(timeout=20)  # the cloud
            raw = c.recv(timeout=20)
            st = json.loads(raw, parse_constant=lambda s: pytest.fail(f"{s} in the state JSON"))
            first, second = [r["roi_id"] for r in st["rois"]]
            assert st["selected"] == first and not st["tool_placed"]
            assert st["suggestion"] == {"model": "m1", "spread_m": None, "spread_deg": None}

            c.send(json.dumps({"op": "save"}))  # an untouched suggestion is not saved by save
            st = _recv_state(c)
            (m,) = st["messages"]
            assert m["kind"] == "suggestion_not_accepted" and m["params"] == {"roi": first, "model": "m1"}
            assert "trigger" in m["text"] and "(P)" not in m["text"]
            c.send(json.dumps({"op": "mark", "status": "unsure"}))  # unsure needs a plane someone gave
            m = _recv_state(c)["messages"][0]
            assert m["kind"] == "unsure_needs_plane" and "(Y)" in m["text"] and "grip" in m["text"]
            with ws.lock:
                assert ws.store.latest(ids[0], first, "alice", 1) is None

            c.send(json.dumps({"op": "accept_suggestion"}))
            st = _recv_state(c)
            assert st["messages"][0]["kind"] == "suggestion_accepted" and st["suggestion"] is None
            r0 = next(r for r in st["rois"] if r["roi_id"] == first)
            assert r0["status"] == "ok" and r0["p0"] is not None
            with ws.lock:
                d = ws.store.latest(ids[0], first, "alice", 1)
            assert d.status == "ok" and d.provenance == "suggest:m1 accepted"

            c.send(json.dumps({"op": "next_roi"}))
            st = _recv_state(c)
            assert st["selected"] == second and st["suggestion"]["model"] == "m1"
            c.send(json.dumps({"op": "mark", "status": "skip"}))
            st = _recv_state(c)
            assert st["messages"][0]["kind"] == "marked" and st["messages"][0]["params"] == {"roi": second, "status": "skip"}
            with ws.lock:
                d = ws.store.latest(ids[0], second, "alice", 1)
            assert d.status == "skip" and not d.has_plane
            c.send(json.dumps({"op": "select_roi", "roi_id": first}))
            assert _recv_state(c)["selected"] == first
            c.send(json.dumps({"op": "select_roi", "roi_id": "nope"}))
            m = _recv_state(c)["messages"][0]
            assert m["kind"] == "no_such_roi" and m["level"] == "warning"
    finally:
        vr.stop()
        ws.close()


def _raw_ws(port: int, source: str = "127.0.0.1") -> tuple[object, bytes]:
    """A websocket handshake from ``source`` on a socket that then never reads (a 4 KB receive
    buffer): (socket, the status line the server answered)."""
    import base64
    import os
    import socket

    s = socket.socket()
    s.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)
    s.bind((source, 0))
    s.connect(("127.0.0.1", port))
    key = base64.b64encode(os.urandom(16)).decode()
    s.sendall((f"GET /ws HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
               f"Sec-WebSocket-Key: {key}\r\nSec-WebSocket-Version: 13\r\n\r\n").encode())
    head = b""
    s.settimeout(10)
    while b"\r\n\r\n" not in head:
        chunk = s.recv(1)
        if not chunk:
            break
        head += chunk
    return s, head.split(b"\r\n", 1)[0]


@pytest.fixture(scope="module")
def big_cloud_ws(tmp_path_factory):
    """A workspace on one frame of 700,000 points (a 10.5 MB cloud message: more than loopback's
    socket buffers hold, so a client that does not read blocks the send)."""
    from annotator.clouds import Frame

    path = tmp_path_factory.mktemp("big") / "big.h5"
    pts = np.random.default_rng(0).uniform((-0.3, -0.3, 0.8), (0.3, 0.3, 1.0), (700_000, 3)).astype(np.float32)
    with LabelStore(path) as s:
        s.add_frame(Frame(points=pts), "big")
        s.add_roi("big", "ear", (0.0, 0.0, 0.9))
    ws = LabelingWorkspace(path, prefetch=False)
    yield ws
    ws.close()


def test_connections_are_capped_per_address_and_in_all(big_cloud_ws):
    """Issue 24 item 10. Before: 80 connections that never read grew the server from 77 to
    483 MB with 85 threads. Beyond the limits a handshake gets 503."""
    from annotator.app.vr._limits import ConnectionLimits

    vr = VRFrontEnd(big_cloud_ws, "alice", limits=ConnectionLimits(max_connections=3, max_per_address=2, send_timeout_s=60)).start()
    import time

    socks = []
    try:
        for source, want in (("127.0.0.1", b"101"), ("127.0.0.1", b"101"), ("127.0.0.1", b"503"),
                             ("127.0.0.2", b"101"), ("127.0.0.2", b"503")):
            s, status = _raw_ws(vr.port, source)
            assert want in status, (source, status)
            if want == b"503":  # refused: it counts until it is gone
                s.close()
                deadline = time.monotonic() + 10
                while len(vr._server.handlers) > len(socks) and time.monotonic() < deadline:
                    time.sleep(0.02)
            else:
                socks.append(s)
    finally:
        for s in socks:
            s.close()
        vr.stop()


def test_a_client_that_does_not_read_is_dropped(big_cloud_ws):
    lines = []
    from annotator.app.web.security import RejectLog

    from annotator.app.vr._limits import ConnectionLimits

    vr = VRFrontEnd(big_cloud_ws, "alice", limits=ConnectionLimits(send_timeout_s=0.5))
    vr.rejects = RejectLog(emit=lines.append)
    vr.start()
    try:
        s, status = _raw_ws(vr.port)
        assert b"101" in status
        import time

        deadline = time.monotonic() + 15
        while (not lines or vr.clients) and time.monotonic() < deadline:
            time.sleep(0.05)
        assert vr.clients == [] and any("did not read for 0.5 s: dropped" in x for x in lines), lines
        s.close()
        with _client(vr) as c:  # a client that reads is served as before
            assert _recv_state(c)["frame_id"] == "big"
    finally:
        vr.stop()


def test_malformed_messages_leave_the_headset_connected(served):
    """Issue 24 item 10. Before: a deeply nested message (an array or an object) raised inside
    the handler, which logged a traceback and closed the connection; a boolean was a number."""
    ws, vr, ids = served
    with _client(vr) as c:
        st = _recv_state(c)
        for raw in ("[" * 100_000 + "]" * 100_000, '{"op": "next", "x": ' + '{"a": ' * 5000 + "1" + "}" * 5000 + "}"):
            c.send(raw)
            reply = _recv_state(c)
            assert reply["type"] == "error" and "nested too deeply" in reply["text"], reply
        c.send(json.dumps({"op": "move_tool", "p0": [True, 0, 0.9], "nz": st["tool_nz"]}))
        reply = _recv_state(c)
        assert reply["type"] == "error" and "list of 3 numbers" in reply["text"], reply
        c.send(json.dumps({"op": "next"}))
        assert _recv_state(c)["index"] == 1  # still connected, still served
