"""What the labeling and the review app share around viser: the server, its URL, one ordered
worker per browser, and a hook into viser's HTTP handling (serving until a signal, the exposure
warning and the printed URLs are the app server's, :mod:`annotator.app.web.server`).

HTTP hooks. viser serves its page and its websocket from one ``websockets`` server and offers
no hook into that server's ``process_request``. :func:`make_server` wraps it while viser starts,
so the apps can answer some requests themselves before viser does: a small script in the page
(:data:`PAGE_SCRIPT`: Escape leaves a text box, and the click that leaves it does not reach the
scene), and the checks and endpoints other modules register (:class:`HttpHook`).

Compression. viser turns the websocket's permessage-deflate off ("too slow for our use
cases") and sends a point cloud's positions and colours as raw bytes. :func:`make_server` turns
it back on, tuned for speed (:func:`deflate_extension`: zlib level 1), for the browsers that
gain from it: ``compress="remote"`` (the default) deflates for a browser on another machine
that offers it (Chromium and Firefox do) and not for one on this machine, where the bytes cost
nothing and the deflate only delays the cloud; ``"always"`` deflates for every browser that
offers it, ``"never"`` serves viser's uncompressed websocket (``serve --compress``). Measured in
docs/annotator.md ("Performance"): 12 % fewer bytes a switch on the bench's 512x424 frame of
random colours, half on real Kinect frames, for ~30-45 ms of CPU a switch on the event loop.
"""

from __future__ import annotations

import asyncio
import http
import inspect
import threading
from concurrent.futures import Future, ThreadPoolExecutor
from pathlib import Path
from typing import Any, Callable, Protocol, Sequence

from annotator.app.web.hosts import is_loopback_address, local_host
from annotator.errors import AnnotatorError

__all__ = [
    "ClientWorker",
    "HttpHook",
    "browser_url",
    "deflate_extension",
    "make_server",
    "on_event",
]

STATIC = Path(__file__).resolve().parent / "static"
#: Served at this path and loaded by viser's page (see the module docstring).
PAGE_SCRIPT = "/annotator/page.js"


def browser_url(host: str, port: int) -> str:
    """The URL a browser on this machine opens for a server bound to ``host:port``: a wildcard
    bind (0.0.0.0, ::) is reached through loopback, and IPv6 literals get brackets."""
    host = local_host(host).strip("[]")
    return f"http://[{host}]:{port}" if ":" in host else f"http://{host}:{port}"


class HttpHook(Protocol):
    """``hook(connection, request)`` -> a ``websockets`` Response to answer with, or None to
    pass the request on (to the next hook, then to viser). It runs for websocket handshakes
    too (``request.headers["Upgrade"] == "websocket"``)."""

    def __call__(self, connection: Any, request: Any) -> Any: ...


def _page_hook(connection: Any, request: Any) -> Any:
    """viser's index.html with our page script, and the script itself."""
    from websockets.datastructures import Headers
    from websockets.http11 import Response

    if request.headers.get("Upgrade") == "websocket":
        return None
    path = request.path.partition("?")[0]
    if path == PAGE_SCRIPT:
        body = (STATIC / "page.js").read_bytes()
        return Response(http.HTTPStatus.OK, "OK", Headers({"Content-Type": "application/javascript", "Content-Length": str(len(body))}), body)
    if path in ("/", "/index.html"):
        import viser

        index = Path(viser.__file__).resolve().parent / "client" / "build" / "index.html"
        html = index.read_bytes()
        tag = f'<script src="{PAGE_SCRIPT}"></script>'.encode()
        html = html.replace(b"</head>", tag + b"</head>", 1) if b"</head>" in html else tag + html
        headers = Headers({"Content-Type": "text/html; charset=utf-8", "Content-Length": str(len(html)), "Cache-Control": "no-store"})
        return Response(http.HTTPStatus.OK, "OK", headers, html)
    return None


_SERVE_LOCK = threading.Lock()

#: The server's deflate: zlib level 1 (the fastest that still finds repeats: the float16
#: positions' high bytes are what compresses) with a 4 KiB window (2**12), which on a 512x424
#: frame deflated as small as the 32 KiB default, in about 20 % less CPU time; 144 KiB of zlib
#: state per browser. Measured in docs/annotator.md ("Performance").
DEFLATE_LEVEL, DEFLATE_WINDOW_BITS, DEFLATE_MEM_LEVEL = 1, 12, 8


def deflate_extension() -> Any:
    """The permessage-deflate (RFC 7692) the server accepts from a browser that offers it."""
    from websockets.extensions.permessage_deflate import ServerPerMessageDeflateFactory

    return ServerPerMessageDeflateFactory(server_max_window_bits=DEFLATE_WINDOW_BITS,
                                          compress_settings={"level": DEFLATE_LEVEL, "memLevel": DEFLATE_MEM_LEVEL})


#: Who gets a deflated websocket: "remote" (browsers on other machines), "always", "never".
COMPRESS_MODES = ("remote", "always", "never")


def _peer_is_local(connection: Any) -> bool:
    """Whether the websocket's other end is on this machine (a loopback address)."""
    try:
        return is_loopback_address(str(connection.remote_address[0]))
    except (TypeError, IndexError, AttributeError):
        return False


def make_server(host: str, port: int, *, verbose: bool = False, hooks: Sequence[HttpHook] = (),
                compress: str = "remote") -> Any:
    """A started ``viser.ViserServer`` on ``host:port`` (0 = a free port) whose HTTP requests
    pass through ``hooks``, then the page hook, before viser answers them. ``compress`` (one of
    :data:`COMPRESS_MODES`): which browsers that offer permessage-deflate get it
    (:func:`deflate_extension`; viser itself turns it off)."""
    import viser
    import websockets.asyncio.server as ws_server

    if compress not in COMPRESS_MODES:
        raise AnnotatorError(f"compress: {compress!r} is not one of {', '.join(COMPRESS_MODES)}")

    chain = [*hooks, _page_hook]
    original = ws_server.serve

    def serve(handler: Any, *args: Any, process_request: Any = None, **kw: Any) -> Any:
        async def hooked(connection: Any, request: Any) -> Any:
            if compress == "remote" and "Sec-WebSocket-Extensions" in request.headers and _peer_is_local(connection):
                del request.headers["Sec-WebSocket-Extensions"]  # the handshake then accepts no deflate
            for hook in chain:
                response = hook(connection, request)
                if inspect.isawaitable(response):
                    response = await response
                if response is not None:
                    return response
            if process_request is None:
                return None
            response = process_request(connection, request)
            return await response if inspect.isawaitable(response) else response

        if compress != "never":
            kw["extensions"] = [*(kw.get("extensions") or ()), deflate_extension()]
        return original(handler, *args, process_request=hooked, **kw)

    with _SERVE_LOCK:  # the patch lives only while viser's thread starts its server
        ws_server.serve = serve
        try:
            server = viser.ViserServer(host=host, port=port, verbose=verbose)
        except OSError as exc:
            raise AnnotatorError(f"cannot bind {host}:{port}: {exc.strerror or exc}") from exc
        finally:
            ws_server.serve = original
    if port and server.get_port() != int(port):  # viser moves on to the next free port silently
        bound = server.get_port()
        server.stop()
        raise AnnotatorError(f"cannot bind {host}:{port}: the port is in use (viser would have taken {bound}); "
                             "stop what holds it, or pick another --port (0: a free one)")
    return server


class ClientWorker:
    """One browser's actions, run one at a time on their own thread in the order they were
    submitted (viser runs callbacks on a thread pool, so two events of one browser could
    otherwise run out of order). Errors are shown to that browser, not raised."""

    def __init__(self, client: Any, name: str) -> None:
        self.client = client
        self.executor = ThreadPoolExecutor(max_workers=1, thread_name_prefix=name)
        self.closed = False
        self.disconnected = False
        self._lock = threading.RLock()
        self._toast: Any = None  # the toast shown last (a new one replaces it)

    def submit(self, fn: Callable[..., Any], *args: Any, always: bool = False) -> Future:
        """Run ``fn(*args)`` after everything submitted before it. Once the browser has gone,
        only ``always`` work (the autosave) still runs."""
        if self.closed:
            fut: Future = Future()
            fut.set_result(None)
            return fut
        try:
            return self.executor.submit(self._guarded, fn, always, *args)
        except RuntimeError:  # shut down meanwhile
            fut = Future()
            fut.set_result(None)
            return fut

    def _guarded(self, fn: Callable[..., Any], always: bool, *args: Any) -> Any:
        if self.closed or (self.disconnected and not always):
            return None
        try:
            with self._lock:
                return fn(*args)
        except AnnotatorError as exc:
            self.notify("Error", str(exc), color="red")
        except Exception as exc:  # keep the session alive; report it to the user and the console
            if self.closed:
                return None
            import traceback

            traceback.print_exc()
            self.notify("Internal error", f"{type(exc).__name__}: {exc}", color="red")
        return None

    def wait_idle(self, timeout: float = 10.0) -> None:
        """Block until every queued action has run (tests, benchmarks)."""
        self.submit(lambda: None).result(timeout=timeout)

    def notify(self, title: str, body: str, color: str = "blue") -> None:
        """A toast in the browser; it replaces the previous one, so toasts never stack."""
        old, self._toast = self._toast, None
        if old is not None:
            try:
                old.remove()
            except Exception:  # closed already
                pass
        try:
            self._toast = self.client.add_notification(title, body, auto_close_seconds=4.0, color=color)
        except Exception:
            pass

    def end(self, final: Callable[[], Any] | None = None, timeout: float = 10.0) -> None:
        """The browser went away or the server stops: skip queued GUI work, run ``final``
        (the autosave) after what is running now, then shut down."""
        self.disconnected = True
        if final is not None:
            try:
                self.submit(final, always=True).result(timeout=timeout)
            except Exception:
                pass
        self.closed = True
        self.executor.shutdown(wait=False, cancel_futures=True)


def on_event(worker: ClientWorker, fn: Callable[..., Any], *args: Any) -> Callable[[Any], Any]:
    """A viser callback (a coroutine, so it runs on viser's event loop in message order) that
    queues ``fn(*args)`` on ``worker``; events the server itself caused (client_id None) are
    ignored."""

    async def callback(event: Any) -> None:
        if getattr(event, "client_id", 0) is not None:
            worker.submit(fn, *args)

    return callback


def on_value(worker: ClientWorker, fn: Callable[[Any], Any]) -> Callable[[Any], Any]:
    """Like :func:`on_event` for an input: queues ``fn(value)`` with the value the labeler set,
    read when the event arrives. Read later on the worker, a redraw queued before the event
    (one that writes the input back to the session's state) would replace the choice."""

    async def callback(event: Any) -> None:
        if getattr(event, "client_id", 0) is not None:
            worker.submit(fn, getattr(event.target, "value", None))

    return callback


def run_coroutine(loop: asyncio.AbstractEventLoop, coro: Any) -> Any:  # pragma: no cover - helper for hooks
    return asyncio.run_coroutine_threadsafe(coro, loop).result()
