"""The WebXR front end's server: the VR page, the scissor mesh and one websocket per headset.

It runs beside viser's server in the same process, on its own port, with the ``websockets``
library that viser itself uses (viser's HTTP handler is a closure with no hook for extra paths).
Routes: ``/`` the page, ``/vr.js`` the built page module (three.js inside), ``/scissors.glb`` the
tool mesh, ``/ws`` the websocket. Each websocket gets its own :class:`LabelingSession` (``source="vr"``)
and one worker thread that runs its calls in order, so the rules live in the session, never here.

Messages. Page -> server: JSON ``{"op": NAME, ...}`` (see :data:`OPS`). Server -> page: JSON
``{"type": "state", ...}`` after every call (:func:`state_message`), ``{"type": "error",
"text": ...}`` for a message it cannot run, and, before the state whenever the frame changes,
one binary cloud message (:func:`encode_cloud`): ``b"CLD1"``, uint32 N, uint32 sequence number,
N*3 float32 positions (camera frame, m), N*3 uint8 RGB; little-endian.
"""

from __future__ import annotations

import asyncio
import http
import json
import logging
import secrets
import ssl
import struct
import threading
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any, Callable

import numpy as np

from annotator.app.web.guard import ServerGuard, peer_of
from annotator.app.web.hosts import DEFAULT_HOST, LOCALHOST, LOOPBACK_NAMES, WILDCARD_HOSTS, is_loopback_address
from annotator.app.web.security import MAX_COORD, RejectLog
from annotator.app.vr.wording import vr_text
from annotator.app.vr._limits import ConnectionLimits, SlowReader, send_or_drop
from annotator.errors import AnnotatorError
from annotator.labeling.session import LabelingSession
from annotator.labeling.validate import valid_comment
from annotator.store.status import MARK_STATUSES

__all__ = ["CLOUD_MAGIC", "OPS", "STATIC_DIR", "VRFrontEnd", "decode_cloud", "encode_cloud", "state_message"]

log = logging.getLogger(__name__)

STATIC_DIR = Path(__file__).resolve().parent / "static"
CLOUD_MAGIC = b"CLD1"


def encode_cloud(points: np.ndarray, colors: np.ndarray, seq: int) -> bytes:
    """The binary cloud message: magic, uint32 N, uint32 seq, (N,3) float32 m, (N,3) uint8 RGB."""
    pts = np.ascontiguousarray(points, dtype="<f4").reshape(-1, 3)
    rgb = np.ascontiguousarray(colors, dtype=np.uint8).reshape(-1, 3)
    if len(rgb) != len(pts):
        raise ValueError(f"encode_cloud: {len(pts)} points but {len(rgb)} colours")
    return b"".join((CLOUD_MAGIC, struct.pack("<II", len(pts), seq & 0xFFFFFFFF), pts.tobytes(), rgb.tobytes()))


def decode_cloud(data: bytes) -> tuple[np.ndarray, np.ndarray, int]:
    """Inverse of :func:`encode_cloud`: (points (N,3) float32, colours (N,3) uint8, seq)."""
    if len(data) < 12 or data[:4] != CLOUD_MAGIC:
        raise ValueError("not a cloud message (bad magic)")
    n, seq = struct.unpack_from("<II", data, 4)
    if len(data) != 12 + 15 * n:
        raise ValueError(f"cloud message of {len(data)} bytes does not hold {n} points")
    pts = np.frombuffer(data, dtype="<f4", count=3 * n, offset=12).reshape(n, 3)
    rgb = np.frombuffer(data, dtype=np.uint8, count=3 * n, offset=12 + 12 * n).reshape(n, 3)
    return pts, rgb, seq


def _vec(v: Any) -> list[float] | None:
    return None if v is None else [float(x) for x in np.asarray(v, dtype=np.float64).reshape(-1)]


def state_message(state: Any, cloud_seq: int) -> dict:
    """A SessionState as JSON for the page (vectors as lists, camera frame, metres)."""
    return {
        "type": "state",
        "cloud_seq": cloud_seq,
        "version": int(state.version),
        "annotator": state.annotator,
        "round": int(state.round),
        "index": int(state.index),
        "n_frames": int(state.n_frames),
        "frame_id": state.frame_id,
        "centroid": None if state.frame is None else _vec(state.frame.centroid),
        "rois": [
            {
                "roi_id": r.roi_id,
                "center": _vec(r.center),
                "status": r.status,
                "dirty": bool(r.dirty),
                "comment": r.comment,
                "p0": _vec(r.p0),  # its working plane: placed or saved by this labeler, else None
                "nz": _vec(r.nz),
                "proposed": r.proposal is not None,
            }
            for r in state.rois
        ],
        "selected": state.selected,
        "tool_p0": _vec(state.tool_p0),
        "tool_nz": _vec(state.tool_nz),
        "tool_placed": bool(state.tool_placed),
        "dirty": bool(state.dirty),
        "outside_crop": bool(state.outside_crop),
        "crop_radius_m": float(state.crop_radius_m),
        "crop_center": _vec(state.crop_center),
        "done": int(state.done),
        "total": int(state.total),
        "can_undo": bool(state.can_undo),
        "can_redo": bool(state.can_redo),
        "suggestion": _suggestion(state.suggestion),
        # each message's kind and parameters, and its wording for a headset (annotator.app.vr.wording)
        "messages": [{"level": m.level, "kind": m.kind.value, "params": dict(m.params), "text": vr_text(m)}
                     for m in state.messages],
    }


def _suggestion(s: Any) -> dict | None:
    """The selected ROI's model suggestion, spreads None where unknown (JSON has no NaN)."""
    if s is None:
        return None
    model, spread_m, spread_deg = s
    num = lambda v: None if not np.isfinite(v) else float(v)  # noqa: E731
    return {"model": str(model), "spread_m": num(spread_m), "spread_deg": num(spread_deg)}


def _vec3(msg: dict, key: str) -> np.ndarray:
    v = msg.get(key)
    if not isinstance(v, list) or len(v) != 3 or not all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in v):
        raise ValueError(f"field {key!r} must be a list of 3 numbers, got {v!r}")
    a = np.asarray(v, dtype=np.float64)
    if not np.isfinite(a).all() or np.abs(a).max() > MAX_COORD:
        raise ValueError(f"field {key!r} must be finite and within +-{MAX_COORD:g}, got {v!r}")
    return a


def _int(msg: dict, key: str) -> int:
    v = msg.get(key)
    if not isinstance(v, int) or isinstance(v, bool):
        raise ValueError(f"field {key!r} must be an integer, got {v!r}")
    return v


def _str(msg: dict, key: str, optional: bool = False) -> str | None:
    v = msg.get(key)
    if v is None and optional:
        return None
    if not isinstance(v, str):
        raise ValueError(f"field {key!r} must be a string, got {v!r}")
    return v


def _mark(s: Any, m: dict) -> Any:
    status = _str(m, "status")
    if status not in MARK_STATUSES:
        raise ValueError(f"field 'status' must be 'unsure' or 'skip', got {status!r}")
    comment = _str(m, "comment", optional=True)
    return s.mark(status, comment=None if comment is None else valid_comment(comment))


def _move_tool(s: Any, m: dict) -> Any:
    """A grab moved the tool; ``"end": true`` (the grip was released) closes the undo step."""
    st = s.move_tool(_vec3(m, "p0"), _vec3(m, "nz"))
    if m.get("end", True):
        s.end_move()
    return st


#: The page's operations: op name -> call on the LabelingSession with the message's fields.
OPS: dict[str, Callable[[Any, dict], Any]] = {
    "open": lambda s, m: s.open(_int(m, "index")),
    "next": lambda s, m: s.next_frame(),
    "prev": lambda s, m: s.prev_frame(),
    "next_unlabeled": lambda s, m: s.next_unlabeled(),
    "move_tool": _move_tool,
    "click": lambda s, m: s.click(_vec3(m, "origin"), _vec3(m, "direction")),
    "save": lambda s, m: s.save(),
    "save_and_next": lambda s, m: s.save_and_next(),
    "mark": _mark,
    "delete_label": lambda s, m: s.delete_label(),
    "undo": lambda s, m: s.undo(),
    "redo": lambda s, m: s.redo(),
    "select_roi": lambda s, m: s.select_roi(_str(m, "roi_id")),
    "next_roi": lambda s, m: s.next_roi(),
    "accept_suggestion": lambda s, m: s.accept_suggestion(),
}


def _host_name(host_header: str) -> str:
    """The host part of a Host header or an origin's authority (``[::1]:8080`` -> ``::1``)."""
    h = host_header.strip().lower()
    if h.startswith("["):
        return h[1 : h.find("]")] if "]" in h else h
    return h.rsplit(":", 1)[0] if h.count(":") == 1 else h


class _Client:
    """One headset: its LabelingSession and the worker that runs its calls in order."""

    def __init__(self, front: "VRFrontEnd", session: Any, worker: ThreadPoolExecutor) -> None:
        self.front = front
        self.session = session
        self.worker = worker
        self.frame_sent: Any = None  # the PreparedFrame last sent
        self.cloud_seq = 0
        self.state: Any = None

    def messages_for(self, state: Any) -> list[bytes | str]:
        """The cloud (when the frame changed) and the state, ready to send (runs on the worker)."""
        out: list[bytes | str] = []
        self.state = state
        frame = state.frame
        if frame is not None and frame is not self.frame_sent:
            self.cloud_seq += 1
            out.append(encode_cloud(frame.points, frame.colors("rgb"), self.cloud_seq))
            self.frame_sent = frame
        out.append(json.dumps(state_message(state, self.cloud_seq)))
        return out


class VRFrontEnd:
    """Serves the WebXR page on ``host:port`` (port 0: a free one) for ``workspace``.

    ``workspace``: the server's :class:`~annotator.labeling.workspace.LabelingWorkspace`; every headset
    that connects gets ``LabelingSession(workspace, name, source="vr")``, ``name`` being the one its
    token is bound to, else ``annotator``. ``ssl_context``: a server TLS context (``--https``;
    see :mod:`annotator.app.web.tls`), None for plain http. ``guard``: the viser server's
    :class:`~annotator.app.web.guard.ServerGuard` (from ``secure_server``): this port then asks
    for the same tokens. A websocket whose Origin is not this port's own page is refused (403),
    as are extra origins not in ``allow_origins``; on a loopback bind only loopback Host names
    are answered at all (DNS rebinding). ``limits``: connections in all and per address, and a
    client that does not read is dropped (:class:`~annotator.app.vr._limits.ConnectionLimits`).
    """

    def __init__(
        self,
        workspace: Any,
        annotator: str,
        *,
        host: str = DEFAULT_HOST,
        port: int = 0,
        ssl_context: ssl.SSLContext | None = None,
        guard: ServerGuard | None = None,
        allow_origins: tuple[str, ...] | list[str] = (),
        static_dir: Path = STATIC_DIR,
        limits: ConnectionLimits = ConnectionLimits(),
    ) -> None:
        self.workspace = workspace
        self.annotator = annotator
        self.host = host
        self._req_port = int(port)
        self.port: int | None = None
        self.ssl_context = ssl_context
        self.static_dir = Path(static_dir)
        self.scheme = "https" if ssl_context is not None else "http"
        self._viser_guard = guard
        self._allow_origins = tuple(allow_origins)
        self.guard: ServerGuard | None = None  # this port's, made once it is bound
        self.rejects = guard.log if guard is not None else RejectLog()
        self.clients: list[_Client] = []
        self._loop: asyncio.AbstractEventLoop | None = None
        self._stop: asyncio.Event | None = None
        self._thread: threading.Thread | None = None
        self._ready = threading.Event()
        self._error: BaseException | None = None
        self._files: dict[str, tuple[bytes, str]] = {}
        self._guarded: Callable[..., Any] | None = None
        self.limits = limits
        self._server: Any = None

    # ---- lifecycle -------------------------------------------------------------------------
    def start(self, timeout: float = 10.0) -> "VRFrontEnd":
        """Bind and serve on a background thread; returns once listening (AnnotatorError if not)."""
        self._load_files()
        self._thread = threading.Thread(target=self._run, name="annotator-vr", daemon=True)
        self._thread.start()
        if not self._ready.wait(timeout):
            raise AnnotatorError(f"VR server: not listening on {self.host}:{self._req_port} after {timeout} s")
        if self._error is not None:
            raise AnnotatorError(f"VR server: cannot listen on {self.host}:{self._req_port} ({self._error})")
        return self

    def stop(self, timeout: float = 10.0) -> None:
        """Close every connection (each session autosaves and closes) and stop serving."""
        if self._loop is not None and self._stop is not None and self._thread is not None:
            self._loop.call_soon_threadsafe(self._stop.set)
            self._thread.join(timeout)
        self._thread = None

    def __enter__(self) -> "VRFrontEnd":
        return self.start()

    def __exit__(self, *exc: object) -> None:
        self.stop()

    def url(self, name: str | None = None) -> str:
        """The page's URL (a wildcard bind shown as localhost), with ``?token=`` where this
        server needs one (the token bound to ``name``, else the unbound one)."""
        if self.guard is None:
            raise AnnotatorError("VR server: no URL before start()")
        host = LOCALHOST if self.host in WILDCARD_HOSTS else self.host
        return self.guard.url(name, host=host, scheme=self.scheme)

    def _make_guard(self) -> ServerGuard:
        from annotator.app.web.guard import origin_key

        names = set(LOOPBACK_NAMES)
        if self.host not in WILDCARD_HOSTS:
            names.add(self.host.lower().strip("[]"))
        origins = {(self.scheme, h, self.port) for h in names}
        for o in self._allow_origins:
            key = origin_key(o)
            if key is None:
                raise AnnotatorError(f"allow_origins {o!r}: expected scheme://host[:port]")
            origins.add(key)
        g = self._viser_guard
        tokens = dict(g.tokens) if g is not None else {}
        required = bool(g.token_required) if g is not None else self.host not in LOOPBACK_NAMES
        if required and not tokens:  # a network bind on its own: make a token, as secure_server does
            tokens[secrets.token_urlsafe(24)] = None
        return ServerGuard(host=self.host, port=int(self.port), origins=frozenset(origins),
                           tokens=tokens, token_required=required, log=self.rejects)

    # ---- HTTP ------------------------------------------------------------------------------
    def _load_files(self) -> None:
        from annotator.app.scene import scissor_glb_bytes

        wanted = {
            "/": ("index.html", "text/html; charset=utf-8"),
            "/vr.js": ("vr.js", "text/javascript; charset=utf-8"),
        }
        for route, (name, mime) in wanted.items():
            path = self.static_dir / name
            try:
                self._files[route] = (path.read_bytes(), mime)
            except OSError as exc:
                raise AnnotatorError(
                    f"{path}: the VR page is missing ({exc.strerror}); rebuild it with `make vr`"
                ) from exc
        self._files["/index.html"] = self._files["/"]
        self._files["/scissors.glb"] = (scissor_glb_bytes(), "model/gltf-binary")

    def _host_ok(self, host_header: str | None) -> bool:
        if not host_header:
            return False
        if is_loopback_address(self.host):
            return _host_name(host_header) in LOOPBACK_NAMES
        return True

    def _serve_file(self, connection: Any, request: Any) -> Any:
        """The page's files; None lets a websocket handshake on /ws go on (after the guard)."""
        path = request.path.partition("?")[0]
        if request.headers.get("Upgrade", "").lower() == "websocket":
            return None if path == "/ws" else _reply(http.HTTPStatus.NOT_FOUND, b"not found\n")
        hit = self._files.get(path)
        if hit is None:
            return _reply(http.HTTPStatus.NOT_FOUND, b"not found\n")
        body, mime = hit
        csp = ("default-src 'self'; script-src 'self'; style-src 'self' 'unsafe-inline'; "
               "img-src 'self' data: blob:; connect-src 'self'; object-src 'none'; frame-ancestors 'none'")
        return _reply(http.HTTPStatus.OK, body, mime, extra=[("Content-Security-Policy", csp)])

    def _process_request(self, connection: Any, request: Any) -> Any:
        if not self._host_ok(request.headers.get("Host")):
            self.rejects.reject(peer_of(connection), "VR connection", f"Host {request.headers.get('Host')!r} is not a loopback name")
            return _reply(http.HTTPStatus.FORBIDDEN, b"annotator: refused: this server answers loopback host names only\n")
        if self._guarded is None:  # bound, not ready yet
            return _reply(http.HTTPStatus.SERVICE_UNAVAILABLE, b"starting\n")
        if (why := self.limits.over(self._server, connection)) is not None:
            self.rejects.reject(peer_of(connection), "VR connection", why)
            return _reply(http.HTTPStatus.SERVICE_UNAVAILABLE, b"annotator: too many connections; try again later\n")
        return self._guarded(connection, request)

    # ---- websocket -------------------------------------------------------------------------
    async def _handler(self, ws: Any) -> None:
        loop = asyncio.get_running_loop()
        worker = ThreadPoolExecutor(max_workers=1, thread_name_prefix="annotator-vr-client")
        client: _Client | None = None
        try:
            name = self.annotator
            if self.guard is not None:
                name = self.guard.who(self.guard.request_token(ws.request)) or name
            session = await loop.run_in_executor(worker, lambda: LabelingSession(self.workspace, name, source="vr"))
            client = _Client(self, session, worker)
            self.clients.append(client)
            first = await loop.run_in_executor(worker, lambda: client.messages_for(_current_state(session)))
            for m in first:
                await send_or_drop(ws, m, self.limits, self.rejects, peer_of(ws))
            async for raw in ws:
                out = await loop.run_in_executor(worker, self._run_op, client, raw)
                for m in out:
                    await send_or_drop(ws, m, self.limits, self.rejects, peer_of(ws))
        except Exception as exc:  # the connection dropped, or the session could not open
            if not _is_closed(exc):
                log.exception("VR client failed")
                try:
                    await ws.send(json.dumps({"type": "error", "text": str(exc)}))
                except Exception:
                    pass
        finally:
            if client is not None:
                try:
                    await loop.run_in_executor(worker, client.session.close)  # autosave on disconnect
                except Exception:
                    log.exception("VR client: closing its session failed")
                self.clients.remove(client)
            worker.shutdown(wait=False)

    def _run_op(self, client: _Client, raw: str | bytes) -> list[bytes | str]:
        """Run one page message on the session (worker thread); the replies to send."""
        try:
            if isinstance(raw, bytes):
                raise ValueError("binary messages are not accepted from the page")
            try:
                msg = json.loads(raw)
            except RecursionError:
                raise ValueError("the message is nested too deeply") from None
            if not isinstance(msg, dict) or not isinstance(msg.get("op"), str):
                raise ValueError('a message must be a JSON object with a string "op"')
            op = msg["op"]
            if op == "state":
                return client.messages_for(_current_state(client.session))
            fn = OPS.get(op)
            if fn is None:
                raise ValueError(f"unknown op {op!r} (known: {', '.join(sorted(OPS))}, state)")
            return client.messages_for(fn(client.session, msg))
        except (ValueError, AnnotatorError) as exc:
            self.rejects.reject(client.session.annotator, "VR message", exc)
            return [json.dumps({"type": "error", "text": str(exc)})]
        except Exception as exc:  # a bug, not the page's fault: logged, and the headset stays connected
            log.exception("VR message failed")
            return [json.dumps({"type": "error", "text": f"internal error ({type(exc).__name__})"})]

    def _run(self) -> None:
        try:
            asyncio.run(self._serve())
        except BaseException as exc:  # reported by start()
            self._error = exc
            self._ready.set()

    async def _serve(self) -> None:
        from websockets.asyncio.server import serve

        self._loop = asyncio.get_running_loop()
        self._stop = asyncio.Event()
        async with serve(
            self._handler,
            self.host,
            self._req_port,
            process_request=self._process_request,
            ssl=self.ssl_context,
            compression=None,  # clouds are float32: deflate costs more than it saves on loopback
            max_size=1 << 20,  # the page only sends small JSON
            ping_interval=20,
            # how long a stop waits for a peer's closing handshake; a client holding a refused
            # (403) connection open made every stop wait the 10 s default
            close_timeout=2,
        ) as server:
            self._server = server
            self.port = server.sockets[0].getsockname()[1]
            self.guard = self._make_guard()
            self._guarded = self.guard.process_request(self._serve_file)
            self._ready.set()
            await self._stop.wait()


def _reply(status: http.HTTPStatus, body: bytes, mime: str = "text/plain; charset=utf-8", extra=()) -> Any:
    from websockets.datastructures import Headers
    from websockets.http11 import Response

    headers = Headers([("Content-Type", mime), ("Content-Length", str(len(body))),
                       ("Cache-Control", "no-cache"), ("X-Content-Type-Options", "nosniff"), *extra])
    return Response(status.value, status.phrase, headers, body)


def _current_state(session: Any) -> Any:
    """The session's state now (on a new session: its first frame not fully labeled)."""
    if session.frame_id is None:
        return session.open(session.first_index())
    return session.state


def _is_closed(exc: BaseException) -> bool:
    from websockets.exceptions import ConnectionClosed

    return isinstance(exc, (ConnectionClosed, asyncio.CancelledError, SlowReader))
