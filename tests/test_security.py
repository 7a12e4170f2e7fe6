"""annotator.app.web.security: escaping, the Origin / token gate, validators of incoming values.

Real parts throughout: real viser servers on free ports guarded by ``secure_server``, websocket
clients that speak viser's protocol (the ``websockets`` library, with and without an ``Origin``
header), plain HTTP requests, and Debian chromium (Playwright) for what only a browser shows:
whether hostile ids run script or restyle the page, and whether a page on another site can open
the labeler's websocket. Each attack is also run against the unprotected version (raw markdown,
an unguarded viser) to show that the test detects it.
"""

from __future__ import annotations

import http.server
import threading
import time
import urllib.error
import urllib.request
from typing import Any

import numpy as np
import pytest
import viser
from viser import _messages as vm
from websockets.exceptions import ConnectionClosed, InvalidStatus
from websockets.sync.client import connect
from websockets.typing import Origin

from annotator.app.web.filter import BLOCKED_MESSAGES
from annotator.app.web.guard import parse_token_args, secure_server
from annotator.app.web.hosts import LOOPBACK_NAMES
from annotator.app.web.security import (
    RejectLog,
    SecurityConfigError,
    html_text,
    md_code,
    md_text,
    valid_point_near,
    valid_pose,
    valid_ray,
)
from annotator.labeling.validate import MAX_COMMENT, MAX_NAME, BadMessage, valid_comment, valid_name
from annotator.errors import AnnotatorError
from viser_client import CHROMIUM, CHROMIUM_ARGS, ViserTestClient, decode_frame, eventually

HOSTILE = [
    '<iframe srcdoc="<img src=x onerror=parent.alert(1)>"></iframe>',
    "frame`<img src=x onerror=alert(2)>`.pcd",
    "<style>body{display:none}</style>",
    "<style>*{color:rgb(1, 2, 3) !important}</style>",
    "[click](javascript:alert(3)) ![x](http://127.0.0.1:9/beacon.png) www.example.com a@b.co",
    "| a | b |\n|---|---|\n| <b>c</b> | d |",
    "&lt;script&gt;alert(4)&lt;/script&gt; **bold** _it_ # head <!-- x",
]


# ---------------------------------------------------------------------------------------------
# Escaping
# ---------------------------------------------------------------------------------------------

def _unescape_md(s: str) -> str:
    out, i = [], 0
    while i < len(s):
        if s[i] == "\\" and i + 1 < len(s):
            out.append(s[i + 1])
            i += 2
        else:
            out.append(s[i])
            i += 1
    return "".join(out)


@pytest.mark.parametrize("s", HOSTILE)
def test_md_text_escapes_every_markdown_and_html_character(s):
    out = md_text(s)
    # Every ASCII punctuation character in the output is escaped by the backslash before it.
    i = 0
    while i < len(out):
        if out[i] == "\\":
            assert out[i + 1] in "!\"#$%&'()*+,-./:;<=>?@[\\]^_`{|}~"
            i += 2
            continue
        assert not (out[i].isascii() and not out[i].isalnum() and out[i] != " "), (out, i)
        i += 1
    # ... and it says exactly the input (line breaks as spaces; the invisible word joiners that
    # break GFM autolinks aside).
    assert _unescape_md(out).replace("\u2060", "") == s.replace("\n", " ")


def test_md_text_flattens_controls_and_bidi_overrides():
    assert md_text("a\nb\r\nc\td") == "a b  c d"
    assert md_text("x\x00y\u202ez\x1b") == "x\ufffdy\ufffdz\ufffd"
    assert md_text("abcdefghij", max_len=5) == "abcd…"
    assert md_text(None) == ""


def test_md_text_breaks_gfm_autolinks_with_a_word_joiner():
    assert md_text("www.a.org") == "www\u2060\\.a\\.org"
    assert md_text("HTTPS://a") == "HTTPS\u2060\\:\\/\\/a"
    assert md_text("alice@lab.org") == "alice\u2060\\@lab\\.org"
    assert md_text("frame_0001") == "frame\\_0001"


def test_md_code_fence_is_longer_than_any_backtick_run():
    out = md_code("a`b``c")
    assert out.startswith("``` ") and out.endswith(" ```")
    assert out[4:-4] == "a`b``c"
    assert md_code("x|y") == "` x|y `"
    assert md_code("x|y", in_table=True) == "` x\\|y `"
    assert md_code("") == "` `"


def test_html_text_escapes_tags_and_quotes():
    assert html_text('<a href="x" onclick=\'y\'>&</a>') == "&lt;a href=&quot;x&quot; onclick=&#x27;y&#x27;&gt;&amp;&lt;/a&gt;"


# ---------------------------------------------------------------------------------------------
# Validators
# ---------------------------------------------------------------------------------------------

def test_valid_pose_accepts_a_drag_and_normalises_the_quaternion():
    p, q = valid_pose([0.1, -0.2, 0.9], (1.0, 0.0, 0.0, 1e-4))
    assert p.tolist() == [0.1, -0.2, 0.9]
    assert abs(np.linalg.norm(q) - 1.0) < 1e-12
    p, q = valid_pose(np.array([1, 2, 3]), [0.0, 0.0, 0.0, 2.0])  # numpy, ints, a norm of 2
    assert q.tolist() == [0.0, 0.0, 0.0, 1.0]


@pytest.mark.parametrize(
    "position, wxyz, reason",
    [
        ([1e308, -1e308, 1e308], (1, 0, 0, 0), "position[0]: 1e+308 is beyond"),
        ([0.1], (1, 0, 0, 0), "position: expected 3 numbers, got 1"),
        ([0.1, 0.2, 0.3, 0.4], (1, 0, 0, 0), "position: expected 3 numbers, got 4"),
        ([float("nan"), 0, 0], (1, 0, 0, 0), "position[0]: not finite"),
        ([0, float("inf"), 0], (1, 0, 0, 0), "position[1]: not finite"),
        ("0.1,0.2,0.3", (1, 0, 0, 0), "position: expected 3 numbers, got str"),
        (None, (1, 0, 0, 0), "position: expected 3 numbers, got NoneType"),
        ([0, "1", 0], (1, 0, 0, 0), "position[1]: expected a number, got str"),
        ([0, None, 0], (1, 0, 0, 0), "position[1]: expected a number, got NoneType"),
        ([True, 0, 0], (1, 0, 0, 0), "position[0]: expected a number, got bool"),
        ([[0], 0, 0], (1, 0, 0, 0), "position[0]: expected a number, got list"),
        ([0, 0, 0], (0, 0, 0, 0), "wxyz: norm 0"),
        ([0, 0, 0], (1, 0, 0), "wxyz: expected 4 numbers, got 3"),
        ([0, 0, 0], (1, float("nan"), 0, 0), "wxyz[1]: not finite"),
        ([0, 0, 0], (100, 0, 0, 0), "wxyz[0]: 100 is beyond"),
    ],
)
def test_valid_pose_refuses_malformed_values(position, wxyz, reason):
    with pytest.raises(BadMessage) as exc:
        valid_pose(position, wxyz)
    assert str(exc.value).startswith(reason)
    assert "\n" not in str(exc.value)
    assert isinstance(exc.value, AnnotatorError)


def test_valid_ray():
    o, d = valid_ray((0, 0, 0), (0, 0, 2.0))
    assert d.tolist() == [0.0, 0.0, 1.0]
    for origin, direction, reason in [
        ((0, 0, 0), (float("nan"), 0, 1), "ray_direction[0]: not finite"),
        ((0, 0, 0), (0, 0, 0), "ray_direction: zero length"),
        ((0, 0), (0, 0, 1), "ray_origin: expected 3 numbers, got 2"),
        ((0, 0, 0), "up", "ray_direction: expected 3 numbers, got str"),
    ]:
        with pytest.raises(BadMessage, match=reason.replace("[", r"\[").replace("]", r"\]")):
            valid_ray(origin, direction)


def test_valid_point_near_the_cloud():
    pts = np.random.default_rng(0).uniform([-0.2, -0.1, 0.8], [0.2, 0.1, 1.1], size=(500, 3))
    bbox = (pts.min(axis=0), pts.max(axis=0))
    assert valid_point_near([0.0, 0.0, 0.9], bbox, 0.3).tolist() == [0.0, 0.0, 0.9]
    assert valid_point_near([0.0, 0.0, 1.3], bbox, 0.3)[2] == 1.3  # inside the margin
    with pytest.raises(BadMessage, match=r"position: 3.9 m away from the cloud \(more than 0.3 m\)"):
        valid_point_near([0.0, 0.0, 5.0], bbox, 0.3)
    with pytest.raises(BadMessage, match="not finite"):
        valid_point_near([0.0, float("nan"), 1.0], bbox, 0.3)


def test_name_and_comment_caps():
    assert valid_name("  alice ") == "alice"
    assert valid_name("x" * MAX_NAME) == "x" * MAX_NAME
    for bad, reason in [
        ("x" * (MAX_NAME + 1), f"annotator: {MAX_NAME + 1} characters, more than the {MAX_NAME} allowed"),
        ("x" * 5_000_000, "annotator: 5000000 characters"),
        ("   ", "annotator: empty"),
        ("al\nice", "annotator: contains the control character U+000A"),
        ("ali\u202ece", "annotator: contains the control character U+202E"),
        (None, "annotator: expected text, got NoneType"),
        (42, "annotator: expected text, got int"),
    ]:
        with pytest.raises(BadMessage) as exc:
            valid_name(bad)
        assert str(exc.value).startswith(reason)
    assert valid_comment("two\nlines\twith tab  \n") == "two\nlines\twith tab"
    assert valid_comment("c" * MAX_COMMENT) == "c" * MAX_COMMENT
    with pytest.raises(BadMessage, match="comment: 30000000 characters, more than the 2000 allowed"):
        valid_comment("c" * 30_000_000)
    with pytest.raises(BadMessage, match="U\\+0000"):
        valid_comment("nul\x00")


def test_reject_log_writes_one_line_per_message_and_holds_back_floods():
    lines: list[str] = []
    now = [0.0]
    log = RejectLog(burst=3, per=10.0, emit=lines.append, clock=lambda: now[0])
    for i in range(50):
        log.reject(7, "gizmo drag", BadMessage(f"position[0]: not finite (nan) #{i}\nsecond line"))
    assert len(lines) == 3
    assert lines[0] == "annotator: rejected gizmo drag from client 7: position[0]: not finite (nan) #0 second line"
    assert log.suppressed == 47 and log.total == 50
    now[0] = 11.0
    log.reject(7, "click", "ray_direction: zero length")
    assert lines[-1] == "annotator: rejected click from client 7: ray_direction: zero length (47 more rejected messages not shown)"
    assert all("\n" not in line for line in lines)


def test_parse_token_args():
    named, bare = parse_token_args(["alice=" + "a" * 20, " bob =" + "b" * 20, "c" * 16])
    assert named == {"alice": "a" * 20, "bob": "b" * 20}
    assert bare == "c" * 16
    for args, reason in [
        (["alice=short"], "--token alice=...: a token must be 16 to 256 characters"),
        (["alice=" + "a" * 20, "alice=" + "b" * 20], "--token: annotator 'alice' is given twice"),
        (["alice=" + "a" * 20, "bob=" + "a" * 20], "--token: the same secret is given twice"),
        (["c" * 16, "d" * 16], "--token: more than one token without a NAME="),
        (["=" + "a" * 20], "--token NAME: empty"),
        (["a b c d e f g h i j k l"], "--token: a token must be"),
        (["bob=" + "b" * 20 + "=x"], "--token bob=...: a token must be"),
    ]:
        with pytest.raises(SecurityConfigError) as exc:
            parse_token_args(args)
        assert str(exc.value).startswith(reason), str(exc.value)


def test_parse_token_args_refuses_url_unsafe_secrets():
    with pytest.raises(SecurityConfigError):
        parse_token_args(["alice=" + "a" * 15 + ";"])


# ---------------------------------------------------------------------------------------------
# A real server: Origin and tokens
# ---------------------------------------------------------------------------------------------

class Server:
    """A viser server on a free port with one point cloud (the "scene data"), guarded or not."""

    def __init__(self, host: str = "127.0.0.1", secured: bool = True, **guard_kw: Any) -> None:
        self.server = viser.ViserServer(host=host, port=0, verbose=False)
        self.port = self.server.get_port()
        self.host = host
        self.guard = secure_server(self.server, **guard_kw) if secured else None
        self.connected: list[Any] = []
        self.server.on_client_connect(self.connected.append)
        pts = np.random.default_rng(1).normal(size=(200, 3)).astype(np.float32)
        self.server.scene.add_point_cloud("/cloud", points=pts, colors=(255, 0, 0), point_size=0.01)

    def close(self) -> None:
        self.server.stop()


@pytest.fixture
def servers():
    made: list[Server] = []

    def make(*args: Any, **kw: Any) -> Server:
        made.append(Server(*args, **kw))
        return made[-1]

    yield make
    for s in made:
        s.close()


def ws_open(port: int, host: str = "127.0.0.1", origin: str | None = None, path: str = "/", cookie: str | None = None):
    """A websocket to viser as its client opens one (subprotocol, first camera message)."""
    ws = connect(
        f"ws://{host}:{port}{path}", subprotocols=[f"viser-v{viser.__version__}"], max_size=None, open_timeout=10,
        origin=None if origin is None else Origin(origin),
        additional_headers=None if cookie is None else {"Cookie": cookie},
    )
    ws.send(vm_camera())
    return ws


def vm_camera() -> bytes:
    import msgspec

    msg = vm.ViewerCameraMessage(
        wxyz=(1.0, 0.0, 0.0, 0.0), position=(0.0, 0.0, 0.0), fov=1.0, near=0.01, far=100.0,
        image_height=720, image_width=1280, look_at=(0.0, 0.0, 1.0), up_direction=(0.0, -1.0, 0.0),
    )
    return msgspec.msgpack.encode(msg.as_serializable_dict())


def got_scene(ws, timeout: float = 10.0) -> bool:
    """True once the point cloud arrives on ``ws``."""
    deadline = time.monotonic() + timeout
    try:
        while time.monotonic() < deadline:
            raw = ws.recv(timeout=max(0.01, deadline - time.monotonic()))
            if isinstance(raw, bytes) and any(m.get("type") == "PointCloudMessage" for m in decode_frame(raw)):
                return True
    except (TimeoutError, ConnectionClosed):
        return False
    finally:
        ws.close()
    return False


def refused(**kw: Any) -> int:
    """The HTTP status a refused handshake got (fails if the handshake was accepted)."""
    with pytest.raises(InvalidStatus) as exc:
        ws = ws_open(**kw)
        ws.close()
    return exc.value.response.status_code


def http_status(url: str, cookie: str | None = None) -> tuple[int, Any]:
    req = urllib.request.Request(url, headers={"Cookie": cookie} if cookie else {})
    try:
        with urllib.request.urlopen(req, timeout=10) as r:
            r.read()
            return r.status, r.headers
    except urllib.error.HTTPError as e:
        return e.code, e.headers


def test_unguarded_viser_serves_a_foreign_origin(servers):
    """The hole itself: without secure_server a page from any site gets the scene."""
    s = servers(secured=False)
    assert got_scene(ws_open(s.port, origin="http://evil.example"))


def test_foreign_origin_gets_no_scene_data(servers):
    s = servers()
    for origin in ["http://evil.example", f"http://evil.example:{s.port}", f"http://127.0.0.1:{s.port + 1}",
                   f"http://127.0.0.1.evil.example:{s.port}", "null", "file://", f"ws://127.0.0.1:{s.port}"]:
        assert refused(port=s.port, origin=origin) == 403, origin
    assert s.guard.refused == 7
    time.sleep(0.3)
    assert s.connected == [] and s.server.get_clients() == {}


def test_own_origin_and_no_origin_get_the_scene(servers):
    s = servers()
    for origin in [f"http://127.0.0.1:{s.port}", f"http://localhost:{s.port}", f"http://LOCALHOST:{s.port}",
                   f"http://[::1]:{s.port}", None]:
        assert got_scene(ws_open(s.port, origin=origin)), origin
    assert s.guard.refused == 0 and not s.guard.token_required


def test_allow_origin_admits_a_proxy_origin(servers):
    """Behind a TLS proxy the page's origin is the proxy's; another origin also means the page
    is reachable from elsewhere, so a token is required although the bind is loopback."""
    s = servers(allow_origins=["https://label.example.org"])
    assert s.guard.token_required
    tok = "/?token=" + next(iter(s.guard.tokens))
    assert got_scene(ws_open(s.port, origin="https://label.example.org", path=tok))
    assert got_scene(ws_open(s.port, origin="https://label.example.org:443", path=tok))
    assert refused(port=s.port, origin="https://label.example.org") == 403  # no token
    assert refused(port=s.port, origin="http://label.example.org", path=tok) == 403  # other scheme, other origin
    with pytest.raises(SecurityConfigError, match="--allow-origin 'label.example.org'"):
        secure_server(viser.ViserServer(host="127.0.0.1", port=0, verbose=False), allow_origins=["label.example.org"])


def test_loopback_bind_needs_no_token(servers):
    s = servers()
    assert http_status(f"http://127.0.0.1:{s.port}/")[0] == 200
    assert s.guard.url() == f"http://127.0.0.1:{s.port}/"


def test_host_names_have_one_home():
    """Loopback names, wildcard binds and how a browser here reaches a bind: app/web/hosts.py."""
    from annotator.app.web.hosts import WILDCARD_HOSTS, is_loopback_address, local_host
    from annotator.app.web.shell import browser_url

    assert [local_host(h) for h in (*WILDCARD_HOSTS, "[::]", "10.0.0.5")] == ["127.0.0.1", "127.0.0.1", "::1", "::1", "10.0.0.5"]
    assert browser_url("::", 8080) == "http://[::1]:8080" and browser_url("0.0.0.0", 80) == "http://127.0.0.1:80"
    assert all(is_loopback_address(h) for h in ("localhost", "LOCALHOST", "127.0.0.2", "::1"))
    assert not any(is_loopback_address(h) for h in ("0.0.0.0", "10.0.0.5", "example.org", ""))


def test_network_bind_needs_the_token_on_http_and_websocket(servers):
    """127.0.0.2 is loopback-range but not a loopback name: it counts as network use."""
    assert "127.0.0.2" not in LOOPBACK_NAMES
    s = servers(host="127.0.0.2")
    g = s.guard
    assert g.token_required and len(g.tokens) == 1 and list(g.tokens.values()) == [None]
    token = next(iter(g.tokens))
    assert len(token) >= 32
    assert token not in repr(g)  # no secret in a log line or traceback
    url = g.url()
    assert url == f"http://127.0.0.2:{s.port}/?token={token}"

    base = f"http://127.0.0.2:{s.port}"
    assert http_status(base + "/")[0] == 403
    assert http_status(base + "/?token=" + "x" * 32)[0] == 403
    assert http_status(base + "/index.html")[0] == 403
    status, headers = http_status(url)
    assert status == 200
    cookie = headers["Set-Cookie"]
    assert cookie.startswith(f"annotator_token_{s.port}={token};") and "HttpOnly" in cookie and "SameSite=Strict" in cookie
    assert http_status(base + "/", cookie=cookie.split(";")[0])[0] == 200  # later requests carry the cookie

    own = f"http://127.0.0.2:{s.port}"
    assert refused(port=s.port, host="127.0.0.2", origin=own) == 403
    assert refused(port=s.port, host="127.0.0.2") == 403
    assert refused(port=s.port, host="127.0.0.2", origin=own, path="/?token=wrong-wrong-wrong-wrong") == 403
    assert refused(port=s.port, host="127.0.0.2", origin="http://evil.example", path=f"/?token={token}") == 403
    assert got_scene(ws_open(s.port, host="127.0.0.2", origin=own, path=f"/?token={token}"))
    assert got_scene(ws_open(s.port, host="127.0.0.2", origin=own, cookie=cookie.split(";")[0]))
    assert got_scene(ws_open(s.port, host="127.0.0.2", path=f"/?token={token}"))  # a script with the token


def test_guard_composes_with_the_shell_hook_chain():
    """annotator.app.web.shell.make_server serves its own page through an async hook chain around
    viser's: the guard runs before it, and its cookie still lands on the page response."""
    from annotator.app.web.shell import PAGE_SCRIPT, make_server

    srv = make_server("127.0.0.2", 0)
    try:
        g = secure_server(srv)
        base = f"http://127.0.0.2:{srv.get_port()}"
        assert http_status(base + "/")[0] == 403
        assert http_status(base + PAGE_SCRIPT)[0] == 403
        status, headers = http_status(g.url())
        assert status == 200 and headers["Set-Cookie"].startswith(g.cookie_name + "=")
        cookie = headers["Set-Cookie"].split(";")[0]
        assert http_status(base + PAGE_SCRIPT, cookie=cookie)[0] == 200
        srv.scene.add_point_cloud("/cloud", points=np.zeros((10, 3), np.float32), colors=(0, 0, 0))
        assert got_scene(ws_open(srv.get_port(), host="127.0.0.2", origin=base, cookie=cookie))
        assert refused(port=srv.get_port(), host="127.0.0.2", origin="http://evil.example", cookie=cookie) == 403
    finally:
        srv.stop()


def test_wildcard_bind_accepts_the_page_it_served_under_any_host_name(servers):
    s = servers(host="0.0.0.0")
    token = next(iter(s.guard.tokens))
    # The browser asked for 127.0.0.3:PORT (Host), its page's origin is the same: accepted with
    # the token; without the token, or from another origin, refused.
    assert got_scene(ws_open(s.port, host="127.0.0.3", origin=f"http://127.0.0.3:{s.port}", path=f"/?token={token}"))
    assert refused(port=s.port, host="127.0.0.3", origin=f"http://127.0.0.3:{s.port}") == 403
    assert refused(port=s.port, host="127.0.0.3", origin=f"http://127.0.0.4:{s.port}", path=f"/?token={token}") == 403


def test_named_tokens_say_who_may_write(servers):
    alice, bob = "alice-" + "a" * 20, "bob-" + "b" * 20
    s = servers(tokens={"alice": alice, "bob": bob})
    g = s.guard
    assert g.token_required  # tokens given: required even on loopback
    assert g.who(alice) == "alice" and g.who(bob) == "bob" and g.who("nobody-" + "x" * 20) is None and g.who(None) is None
    assert g.url("bob") == f"http://127.0.0.1:{s.port}/?token={bob}"
    with pytest.raises(KeyError):
        g.url()  # every token is bound to a name

    names: list[str | None] = []
    clients: list[Any] = []
    s.server.on_client_connect(lambda client: (clients.append(client), names.append(g.annotator_of(client, "server-default"))))
    for n, kw in enumerate([dict(origin=f"http://127.0.0.1:{s.port}", path=f"/?token={alice}"),
                            dict(cookie=f"annotator_token_{s.port}={bob}")]):
        ws = ws_open(s.port, **kw)
        deadline = time.monotonic() + 10
        while len(names) <= n and time.monotonic() < deadline:
            time.sleep(0.02)
        ws.close()
    assert names == ["alice", "bob"]
    assert refused(port=s.port) == 403
    # Once a connection is gone its token can no longer be read: no name, no session.
    eventually(lambda: g.annotator_of(clients[0], "server-default") is None, what="closed connection forgotten")


def test_secure_server_refuses_bad_settings():
    srv = viser.ViserServer(host="127.0.0.1", port=0, verbose=False)
    try:
        with pytest.raises(SecurityConfigError, match="a token must be 16 to 256"):
            secure_server(srv, token="short")
        with pytest.raises(SecurityConfigError, match="the same secret is given for two names"):
            secure_server(srv, tokens={"a": "s" * 20, "b": "s" * 20})
        secure_server(srv)
        with pytest.raises(RuntimeError, match="already guarded"):
            secure_server(srv)
    finally:
        srv.stop()


def test_connection_made_before_the_guard_is_closed():
    srv = viser.ViserServer(host="127.0.0.1", port=0, verbose=False)
    try:
        early = ws_open(srv.get_port(), origin="http://evil.example")
        deadline = time.monotonic() + 5
        while not srv._websock_server._live_connections and time.monotonic() < deadline:
            time.sleep(0.02)
        secure_server(srv)
        srv.scene.add_point_cloud("/cloud", points=np.zeros((10, 3), np.float32), colors=(0, 0, 0))
        assert not got_scene(early, timeout=3)
        assert refused(port=srv.get_port(), origin="http://evil.example") == 403
    finally:
        srv.stop()


# ---------------------------------------------------------------------------------------------
# Incoming messages: malformed ones are dropped before viser handles them
# ---------------------------------------------------------------------------------------------

class Widgets:
    """A server with a gizmo, a click handler and GUI inputs, recording what the app would see."""

    def __init__(self, secured: bool) -> None:
        self.server = viser.ViserServer(host="127.0.0.1", port=0, verbose=False)
        self.lines: list[str] = []
        self.guard = secure_server(self.server, log=RejectLog(burst=1000, emit=self.lines.append)) if secured else None
        self.poses: list[tuple] = []
        self.rays: list[tuple] = []
        self.values: dict[str, list] = {"comment": [], "size": [], "mode": []}
        tool = self.server.scene.add_transform_controls("/tool", position=(0.0, 0.0, 0.9))
        tool.on_update(lambda ev: ev.phase == "update" and self.poses.append(
            (np.asarray(ev.target.position).tolist(), np.asarray(ev.target.wxyz).tolist())))
        self.server.scene.on_click()(
            lambda ev: self.rays.append((np.asarray(ev.ray_origin).tolist(), np.asarray(ev.ray_direction).tolist())))
        self.drags: list[tuple] = []  # a node drag (the labeling tool's handles are such nodes)
        knob = self.server.scene.add_icosphere("/knob", radius=0.01, position=(0.0, 0.0, 0.9))
        knob.on_drag("left")(lambda ev: self.drags.append((ev.phase, np.asarray(ev.end_position).tolist())))
        gui = self.server.gui
        gui.add_text("comment", "").on_update(lambda ev: self.values["comment"].append(ev.target.value))
        gui.add_slider("size", 0.0, 1.0, 0.1, 0.5).on_update(lambda ev: self.values["size"].append(ev.target.value))
        gui.add_dropdown("mode", ("ok", "skip")).on_update(lambda ev: self.values["mode"].append(ev.target.value))

    def close(self) -> None:
        self.server.stop()


def _raw(c: ViserTestClient, **msg: Any) -> None:
    import msgspec

    c._ws.send(msgspec.msgpack.encode(msg))


def _send_bad_and_good(w: Widgets, fatal: bool = True) -> ViserTestClient:
    """Malformed messages, then good ones. ``fatal``: include those that make unguarded viser
    drop the connection (a string where it casts to float, a missing field) or go online."""
    c = ViserTestClient(w.server.get_port())
    owner = c.wait_for(lambda: c.node("/tool"), what="gizmo")["owner"]
    c.wait_for(lambda: c.gui_by_label("comment") and c.gui_by_label("mode"), what="gui")
    eventually(lambda: w.server.get_clients(), what="client registered")
    tu = dict(type="TransformControlsUpdateMessage", name="/tool", owner=owner)
    for position, wxyz in [([1e308, -1e308, 1e308], [1, 0, 0, 0]), ([0.1], [1, 0, 0, 0]),
                           ([0, 0, 1], [0, 0, 0, 0])]:
        _raw(c, **tu, position=position, wxyz=wxyz)
    if fatal:
        _raw(c, **tu, position=["a", None, 1], wxyz=[1, 0, 0, 0])
        _raw(c, type="TransformControlsUpdateMessage", name="/tool")
        _raw(c, type="NoSuchMessage")
        _raw(c, **tu, position=None, wxyz=None)
        _raw(c, type="ShareUrlRequest")  # unguarded, viser would try to open a public tunnel
    nan = float("nan")
    _raw(c, type="ScenePointerMessage", event_type="click", ray_origin=[0, 0, 0], ray_direction=[nan, nan, nan],
         screen_pos=[[0.5, 0.5]], modifier=None)
    _raw(c, type="ScenePointerMessage", event_type="click", ray_origin="x", ray_direction=None, screen_pos=[], modifier=None)
    knob = c.wait_for(lambda: c.node("/knob"), what="knob")["owner"]
    _raw(c, type="SceneNodeDragMessage", phase="update", name="/knob", instance_index=None, start_position=[0, 0, 0.9],
         start_screen_pos=[0.5, 0.5], end_position=[nan, 0, 0.9], end_screen_pos=[0.5, 0.5], button="left", modifier=None,
         owner=knob)
    uid = {label: c.gui_by_label(label) for label in ("comment", "size", "mode")}
    _raw(c, type="GuiUpdateMessage", uuid=uid["comment"], updates={"value": "c" * 3_000_000})
    _raw(c, type="GuiUpdateMessage", uuid=uid["comment"], updates={"value": None})
    _raw(c, type="GuiUpdateMessage", uuid=uid["size"], updates={"value": "nan"})
    _raw(c, type="GuiUpdateMessage", uuid=uid["size"], updates={"value": 7.0})
    _raw(c, type="GuiUpdateMessage", uuid=uid["mode"], updates={"value": "<script>"})
    _raw(c, type="GuiUpdateMessage", uuid=uid["mode"], updates={"label": "renamed"})
    # ... and then what a real browser sends: all of it must still arrive.
    c.drag("/tool", position=(0.01, 0.02, 0.93), wxyz=(1.0, 0.0, 0.0, 0.0))
    c.drag_node("/knob", (0.0, 0.0, 0.9), [(0.01, 0.0, 0.9)])
    c.click_scene((0.0, 0.0, 0.0), (0.0, 0.0, 1.0))
    c.set_value("comment", "fine")
    c.set_value("size", 0.25)
    c.set_value("mode", "skip")
    return c


@pytest.mark.filterwarnings("ignore:.*does not match annotation")  # viser's own decoder, before the filter
def test_malformed_messages_are_dropped_and_the_connection_stays(capfd):
    w = Widgets(secured=True)
    try:
        c = _send_bad_and_good(w)
        with c:
            eventually(lambda: all(w.values.values()) and w.rays and w.poses and len(w.drags) == 2, what="the good messages")
            time.sleep(0.3)
            assert w.poses == [([0.01, 0.02, 0.93], [1.0, 0.0, 0.0, 0.0])]
            assert w.drags == [("start", [0.0, 0.0, 0.9]), ("end", [0.01, 0.0, 0.9])]  # the NaN drag never arrived
            assert w.rays == [([0.0, 0.0, 0.0], [0.0, 0.0, 1.0])]
            assert w.values == {"comment": ["fine"], "size": [0.25], "mode": ["skip"]}
            assert w.guard.messages.rejected == 17
            assert len(w.lines) == 17 and all(line.startswith("annotator: rejected ") and "\n" not in line for line in w.lines)
            assert any("TransformControlsUpdateMessage" in line and "position[0]: 1e+308 is beyond" in line for line in w.lines)
            assert any("position: expected 3 numbers, got 1" in line for line in w.lines)
            assert any("SceneNodeDragMessage" in line and "end_position[0]: not finite" in line for line in w.lines)
            assert any("comment" not in line and "value: 3000000 characters" in line for line in w.lines)
            assert any("ShareUrlRequest is not accepted" in line for line in w.lines)
            assert w.server._share_tunnel is None
        assert "Traceback" not in capfd.readouterr().err
    finally:
        w.close()


def test_booleans_are_no_coordinates():
    """Issue 24 item 10. Before: viser's decoder turned ``true`` into 1.0 before the filter
    looked, so a gizmo position [true, 0, 0.9] or a click ray of booleans reached the app."""
    w = Widgets(secured=True)
    try:
        c = ViserTestClient(w.server.get_port())
        with c:
            owner = c.wait_for(lambda: c.node("/tool"), what="gizmo")["owner"]
            eventually(lambda: w.server.get_clients(), what="client registered")
            _raw(c, type="TransformControlsUpdateMessage", name="/tool", owner=owner, position=[True, 0, 0.9],
                 wxyz=[1, 0, 0, 0])
            _raw(c, type="ScenePointerMessage", event_type="click", ray_origin=[False, 0, 0], ray_direction=[0, 0, True],
                 screen_pos=[[0.5, 0.5]], modifier=None)
            c.drag("/tool", position=(0.01, 0.02, 0.93), wxyz=(1.0, 0.0, 0.0, 0.0))
            c.click_scene((0.0, 0.0, 0.0), (0.0, 0.0, 1.0))
            eventually(lambda: w.poses and w.rays, what="the good messages")
            time.sleep(0.3)
            assert w.poses == [([0.01, 0.02, 0.93], [1.0, 0.0, 0.0, 0.0])]
            assert w.rays == [([0.0, 0.0, 0.0], [0.0, 0.0, 1.0])]
            assert w.guard.messages.rejected == 2
            assert sum("a boolean where a number belongs" in line for line in w.lines) == 2, w.lines
    finally:
        w.close()


@pytest.mark.filterwarnings("ignore:.*does not match annotation")
def test_unguarded_viser_passes_malformed_messages_to_the_app():
    """The hole: without the filter the app sees a position of 1e308 m, a zero quaternion, a
    slider value outside its range, a dropdown value none of its options, null as "None"."""
    w = Widgets(secured=False)
    try:
        c = _send_bad_and_good(w, fatal=False)
        with c:
            eventually(lambda: w.values["mode"], what="the good messages")
            assert ([1e308, -1e308, 1e308], [1.0, 0.0, 0.0, 0.0]) in w.poses
            assert ([0.0, 0.0, 1.0], [0.0, 0.0, 0.0, 0.0]) in w.poses
            eventually(lambda: all(w.values.values()), what="every input's callback")
            time.sleep(0.5)
            assert 7.0 in w.values["size"]  # outside the slider's [0, 1]
            assert "<script>" in w.values["mode"]  # none of the dropdown's options
            assert "None" in w.values["comment"]  # null became the text "None"
    finally:
        w.close()


def test_blocked_messages_include_the_share_tunnel():
    assert "ShareUrlRequest" in BLOCKED_MESSAGES


# ---------------------------------------------------------------------------------------------
# Chromium
# ---------------------------------------------------------------------------------------------

def _chromium(extra_args: list[str] = ()):  # type: ignore[assignment]
    if not CHROMIUM.exists():
        pytest.skip("/usr/bin/chromium is missing: install Debian's chromium (make test does, with apt)")
    sync_api = pytest.importorskip("playwright.sync_api", reason="playwright (python) is not installed")
    return sync_api


def _hostile_page(server: viser.ViserServer, escaped: bool) -> None:
    gui = server.gui
    for i, h in enumerate(HOSTILE):
        if escaped:
            gui.add_markdown(f"**ROI {md_text(h)}** · frame {md_code(h)}")
            gui.add_html(f"<table><tr><td>id</td><td>{html_text(h)}</td></tr></table>")
            gui.add_markdown(f"| frame | roi |\n|---|---|\n| {md_text(h)} | {md_code(h, in_table=True)} |")
        else:  # what the apps did: ids straight into markdown and HTML
            gui.add_markdown(f"**ROI {h}** · frame `{h}`")
            gui.add_html(f"<table><tr><td>id</td><td>{h}</td></tr></table>")
            gui.add_markdown(f"| frame | roi |\n|---|---|\n| {h} | `{h}` |")
    gui.add_markdown("READY MARKER")


_PROBE = """() => {
  const marker = [...document.querySelectorAll('p')].find(p => p.innerText.includes('READY MARKER'));
  return {
    bodyDisplay: getComputedStyle(document.body).display,
    markerColor: marker ? getComputedStyle(marker).color : null,
    iframes: document.querySelectorAll('iframe').length,
    imgs: document.querySelectorAll('img[src="x"], img[src*="beacon"]').length,
    links: [...document.querySelectorAll("a")].map(a => a.href + " " + a.outerHTML.slice(0, 200)).filter(h => h.startsWith("javascript") || h.includes("example")),
    text: document.body.innerText,
  };
}"""


def _load_hostile(sync_api, url: str) -> tuple[dict[str, Any], list[str]]:
    dialogs: list[str] = []
    with sync_api.sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=str(CHROMIUM), headless=True, args=CHROMIUM_ARGS)
        try:
            page = browser.new_page(viewport={"width": 1280, "height": 900})
            page.on("dialog", lambda d: (dialogs.append(d.message), d.dismiss()))
            page.goto(url)
            page.get_by_text("READY MARKER").first.wait_for(state="attached", timeout=60_000)
            page.wait_for_timeout(1500)  # time for onerror handlers and srcdoc frames to run
            return page.evaluate(_PROBE), dialogs
        finally:
            browser.close()


@pytest.mark.browser
@pytest.mark.timeout(400)
def test_hostile_ids_run_no_script_and_keep_the_style_in_chromium(servers):
    """A token-guarded network bind (127.0.0.2), opened as the printed URL, so the token cookie
    reaching the websocket is checked too; the raw version shows the attacks are real."""
    sync_api = _chromium()
    raw = servers(host="127.0.0.2")
    _hostile_page(raw.server, escaped=False)
    probe, dialogs = _load_hostile(sync_api, raw.guard.url())
    assert dialogs, "control: raw hostile ids should fire a dialog"
    assert probe["bodyDisplay"] == "none", "control: raw <style> should hide the page"

    s = servers(host="127.0.0.2")
    _hostile_page(s.server, escaped=True)
    probe, dialogs = _load_hostile(sync_api, s.guard.url())
    assert dialogs == []
    assert probe["bodyDisplay"] == "block"
    assert probe["markerColor"] not in (None, "rgb(1, 2, 3)")
    assert probe["iframes"] == 0 and probe["imgs"] == 0 and probe["links"] == []
    text = probe["text"].replace("\u2060", "")  # md_text's invisible autolink breakers
    for h in HOSTILE:
        literal = h.replace("\n", " ")
        # bold text, code span, HTML cell, markdown table: text cell and code cell
        assert text.count(literal) >= 5, (literal, text[:3000])


_ATTACK_JS = """async ([url, proto]) => new Promise(resolve => {
  const got = {opened: false, messages: 0, code: null};
  const ws = new WebSocket(url, [proto]);
  ws.binaryType = 'arraybuffer';
  ws.onopen = () => { got.opened = true; };
  ws.onmessage = () => { got.messages += 1; if (got.messages >= 2) { ws.close(); } };
  ws.onclose = (e) => { got.code = e.code; resolve(got); };
  setTimeout(() => resolve(got), 8000);
})"""


@pytest.mark.browser
@pytest.mark.timeout(400)
def test_page_on_another_site_cannot_open_the_websocket_in_chromium(servers):
    """Cross-site websocket hijacking from a real browser: a page served by http://evil.example
    (resolved to this machine) opens ws://127.0.0.1:PORT. Unguarded viser sends it the scene;
    guarded, the handshake fails and nothing arrives."""
    sync_api = _chromium()

    class Evil(http.server.BaseHTTPRequestHandler):
        def do_GET(self):  # noqa: N802
            body = b"<html><body>evil</body></html>"
            self.send_response(200)
            self.send_header("Content-Type", "text/html")
            self.send_header("Content-Length", str(len(body)))
            self.end_headers()
            self.wfile.write(body)

        def log_message(self, *args):
            pass

    evil = http.server.ThreadingHTTPServer(("127.0.0.1", 0), Evil)
    threading.Thread(target=evil.serve_forever, daemon=True).start()
    plain, guarded = servers(secured=False), servers()
    proto = f"viser-v{viser.__version__}"
    try:
        with sync_api.sync_playwright() as pw:
            browser = pw.chromium.launch(
                executable_path=str(CHROMIUM), headless=True,
                args=CHROMIUM_ARGS + ["--host-resolver-rules=MAP evil.example 127.0.0.1"],
            )
            try:
                page = browser.new_page()
                page.goto(f"http://evil.example:{evil.server_address[1]}/")
                assert page.evaluate("location.origin") == f"http://evil.example:{evil.server_address[1]}"
                before = page.evaluate(_ATTACK_JS, [f"ws://127.0.0.1:{plain.port}", proto])
                after = page.evaluate(_ATTACK_JS, [f"ws://127.0.0.1:{guarded.port}", proto])
            finally:
                browser.close()
    finally:
        evil.shutdown()
    assert before["opened"] and before["messages"] >= 1, before
    assert not after["opened"] and after["messages"] == 0 and after["code"] == 1006, after
    assert guarded.guard.refused == 1 and guarded.connected == []
