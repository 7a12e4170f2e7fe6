"""What the web apps need to be safe to serve: escaping, an Origin/token gate, message checks.

Three jobs, free of the app modules (the apps call these; nothing here imports them):

- **Text.** viser renders markdown with raw HTML and no sanitiser (react-markdown + remark-gfm +
  a raw-HTML pass through the browser's parser), and ``gui.add_html`` sets ``innerHTML``. Every
  string that comes from the store or a client (frame / ROI / model ids, annotator names,
  comments, file names) goes through :func:`md_text` (markdown), :func:`md_code` (an inline code
  span) or :func:`html_text` (HTML) at the one place it is turned into markup.
- **Who may connect.** :func:`secure_server` hooks viser's websocket server (the ``websockets``
  library's ``process_request``) so that a websocket handshake whose ``Origin`` is not this
  server's own page gets ``403`` and no scene data (cross-site websocket hijacking), and, where a
  token is needed (any bind that is not a loopback name, or whenever tokens are given), every
  HTTP request and websocket handshake without a valid token gets ``403``. Tokens may be bound to
  annotator names (``--token NAME=SECRET``): :meth:`ServerGuard.who` /
  :meth:`ServerGuard.annotator_of` say under which name a session may write.
- **Incoming values.** Pure validators for what a browser sends (:func:`valid_pose`,
  :func:`valid_ray`, :func:`valid_point_near`, :func:`valid_name`, :func:`valid_comment`): each
  returns a clean value or raises :class:`BadMessage` with a one-line reason, which
  :class:`RejectLog` logs, rate-limited, one line per rejected message.

See docs/security.md for the threat model, the decisions (e.g. a handshake without ``Origin``)
and TLS behind a reverse proxy.
"""

from __future__ import annotations

import asyncio
import gc
import hmac
import html
import http
import math
import re
import secrets
import sys
import threading
import time
import unicodedata
from dataclasses import dataclass, field
from http.cookies import SimpleCookie
from numbers import Real
from typing import Any, Callable, Iterable, Mapping, Sequence
from urllib.parse import parse_qs, urlsplit

import numpy as np

from annotator.errors import AnnotatorError

__all__ = [
    "LOOPBACK_NAMES",
    "MAX_NAME",
    "MAX_COMMENT",
    "MAX_COORD",
    "BadMessage",
    "SecurityConfigError",
    "md_text",
    "md_code",
    "html_text",
    "valid_pose",
    "valid_ray",
    "valid_point_near",
    "valid_name",
    "valid_comment",
    "RejectLog",
    "parse_token_args",
    "ServerGuard",
    "secure_server",
]

#: Host names that mean "this machine only". A bind to anything else (0.0.0.0, a LAN address,
#: and also 127.0.0.2: it is not one of these names) counts as network use and needs a token.
LOOPBACK_NAMES = ("127.0.0.1", "localhost", "::1")

#: Longest annotator name (characters) a client may send.
MAX_NAME = 64
#: Longest comment (characters) a client may send.
MAX_COMMENT = 2000
#: No coordinate a client sends may exceed this (metres); clouds are a few metres across.
MAX_COORD = 1.0e3


class BadMessage(AnnotatorError, ValueError):
    """A value a client sent was refused; ``str(exc)`` is a one-line reason naming the field."""


class SecurityConfigError(AnnotatorError, ValueError):
    """A bad ``--token`` / ``--allow-origin`` / bind setting; the message names the option."""


# ---------------------------------------------------------------------------------------------
# Text
# ---------------------------------------------------------------------------------------------

_ASCII_PUNCT = frozenset("!\"#$%&'()*+,-./:;<=>?@[\\]^_`{|}~")
# Characters that could break the line / block structure or spoof the text's direction:
# C0/C1 controls, DEL, the Unicode line/paragraph separators and the bidi embedding/override/
# isolate controls.
_BIDI = frozenset("\u200e\u200f\u202a\u202b\u202c\u202d\u202e\u2066\u2067\u2068\u2069\u061c")


def _plain(s: object, max_len: int | None) -> str:
    """``s`` as one line of plain text: whitespace controls -> space, other controls and bidi
    overrides -> U+FFFD, optionally cut to ``max_len`` characters (with an ellipsis)."""
    text = "" if s is None else str(s)
    if max_len is not None and len(text) > max_len:
        text = text[: max(0, max_len - 1)] + "…"
    out = []
    for ch in text:
        if ch in "\t\n\r\x0b\x0c\u2028\u2029\x85":
            out.append(" ")
        elif ch in _BIDI or unicodedata.category(ch) == "Cc":
            out.append("\ufffd")
        else:
            out.append(ch)
    return "".join(out)


# GFM autolink literals are found in the text AFTER escapes are resolved (remark-gfm's
# find-and-replace on text nodes), so no backslash can stop them: a WORD JOINER (U+2060,
# invisible, zero width) at the point each pattern needs breaks them.
_AUTOLINK_BREAKS = (
    (re.compile(r"(?i)(www)(?=\.)"), "\\1\u2060"),
    (re.compile(r"(?i)(https?)(?=:)"), "\\1\u2060"),
    (re.compile(r"(?<=[-.\w+])@"), "\u2060@"),
)


def md_text(s: object, max_len: int | None = None) -> str:
    """``s`` as inline markdown text that viser shows literally: every ASCII punctuation
    character is backslash-escaped (CommonMark allows that for all of them), so no raw HTML,
    code span, link, image, emphasis, table pipe, entity or autolink can start; line breaks
    become spaces, other control characters and bidi overrides U+FFFD. Use it as plain inline
    text (inside ``**bold**``, a heading, a table cell), never inside a code span or raw HTML:
    for a code span use :func:`md_code`.

    GFM turns ``www.x``, ``http://x`` and ``a@b.c`` into links even when escaped, so an invisible
    U+2060 is put before the ``.`` / ``:`` / ``@`` there; text a user may copy (ids for the CLI)
    reads better in :func:`md_code`, which needs no such mark."""
    text = _plain(s, max_len)
    for pattern, repl in _AUTOLINK_BREAKS:
        text = pattern.sub(repl, text)
    return "".join("\\" + ch if ch in _ASCII_PUNCT else ch for ch in text)


def md_code(s: object, max_len: int | None = None, *, in_table: bool = False) -> str:
    """``s`` as a complete inline code span (backticks included) shown literally: the fence is
    one backtick longer than the longest backtick run inside, padded by spaces (CommonMark
    strips one space each side); code span content is never parsed as HTML or markdown. Inside
    a GFM table cell a ``|`` still ends the cell: pass ``in_table=True`` there to write it as
    ``\\|`` (GFM's rule; outside a table that backslash would show)."""
    text = _plain(s, max_len)
    if in_table:
        text = text.replace("|", "\\|")
    if not text:
        return "` `"
    longest = max((len(m) for m in re.findall(r"`+", text)), default=0)
    fence = "`" * (longest + 1)
    return f"{fence} {text} {fence}"


def html_text(s: object, max_len: int | None = None) -> str:
    """``s`` as HTML text (element content or a quoted attribute value) shown literally:
    ``& < > " '`` escaped, controls replaced as in :func:`md_text`. For ``gui.add_html``."""
    return html.escape(_plain(s, max_len), quote=True)


# ---------------------------------------------------------------------------------------------
# Incoming values
# ---------------------------------------------------------------------------------------------


def _vector(value: Any, n: int, what: str, limit: float = MAX_COORD) -> np.ndarray:
    """``value`` as a float64 (n,) array of finite reals with ``|x| <= limit``, else BadMessage."""
    if isinstance(value, (str, bytes)) or not isinstance(value, (Sequence, np.ndarray)):
        raise BadMessage(f"{what}: expected {n} numbers, got {type(value).__name__}")
    if len(value) != n:
        raise BadMessage(f"{what}: expected {n} numbers, got {len(value)}")
    out = np.empty(n, dtype=np.float64)
    for i, v in enumerate(value):
        if isinstance(v, (bool, np.bool_)) or not isinstance(v, (Real, np.integer, np.floating)):
            raise BadMessage(f"{what}[{i}]: expected a number, got {type(v).__name__}")
        f = float(v)
        if not math.isfinite(f):
            raise BadMessage(f"{what}[{i}]: not finite ({f})")
        if abs(f) > limit:
            raise BadMessage(f"{what}[{i}]: {f:g} is beyond +-{limit:g}")
        out[i] = f
    return out


def valid_pose(position: Any, wxyz: Any) -> tuple[np.ndarray, np.ndarray]:
    """A gizmo pose from a client -> (position (3,) metres, unit quaternion (4,) w-x-y-z).

    Refuses anything but exactly 3 / 4 finite real numbers, coordinates beyond ``MAX_COORD`` and
    quaternions whose norm is not within [0.5, 2] (a drag sends unit quaternions up to rounding;
    anything far off is not a rotation). Whether the position is near the cloud is
    :func:`valid_point_near`'s job."""
    p = _vector(position, 3, "position")
    q = _vector(wxyz, 4, "wxyz", limit=2.0)
    norm = float(np.linalg.norm(q))
    if not 0.5 <= norm <= 2.0:
        raise BadMessage(f"wxyz: norm {norm:.3g} is not that of a rotation quaternion")
    return p, q / norm


def valid_ray(origin: Any, direction: Any) -> tuple[np.ndarray, np.ndarray]:
    """A click ray from a client -> (origin (3,) metres, unit direction (3,)); refuses wrong
    shapes, non-finite or huge values and a (near) zero direction."""
    o = _vector(origin, 3, "ray_origin")
    d = _vector(direction, 3, "ray_direction")
    norm = float(np.linalg.norm(d))
    if norm < 1e-9:
        raise BadMessage("ray_direction: zero length")
    return o, d / norm


def valid_point_near(p: Any, cloud_bbox: Any, margin: float) -> np.ndarray:
    """``p`` (3 numbers, metres) if it lies within ``margin`` metres of the axis-aligned box
    ``cloud_bbox`` = (lo (3,), hi (3,)) of the cloud, else BadMessage. The box is the app's
    (e.g. ``np.nanmin/np.nanmax`` of the frame's points)."""
    q = _vector(p, 3, "position")
    box = np.asarray(cloud_bbox, dtype=np.float64)
    if box.shape != (2, 3) or not np.all(np.isfinite(box)):
        raise ValueError(f"cloud_bbox must be finite (lo, hi) of shape (2, 3), got {box.shape}")
    lo, hi = box[0] - margin, box[1] + margin
    if np.any(q < lo) or np.any(q > hi):
        dist = float(np.linalg.norm(np.maximum(0.0, np.maximum(box[0] - q, q - box[1]))))
        raise BadMessage(f"position: {dist:.3g} m away from the cloud (more than {margin:g} m)")
    return q


def _text(value: Any, what: str, cap: int) -> str:
    if not isinstance(value, str):
        raise BadMessage(f"{what}: expected text, got {type(value).__name__}")
    if len(value) > cap:
        raise BadMessage(f"{what}: {len(value)} characters, more than the {cap} allowed")
    return value


def valid_name(value: Any, what: str = "annotator") -> str:
    """An annotator name from a client -> the stripped name: text of 1 to ``MAX_NAME``
    characters, no control or bidi characters."""
    name = _text(value, what, MAX_NAME).strip()
    if not name:
        raise BadMessage(f"{what}: empty")
    bad = next((ch for ch in name if ch in _BIDI or unicodedata.category(ch) in ("Cc", "Cf", "Zl", "Zp")), None)
    if bad is not None:
        raise BadMessage(f"{what}: contains the control character U+{ord(bad):04X}")
    return name


def valid_comment(value: Any, what: str = "comment") -> str:
    """A comment from a client -> the comment with trailing whitespace removed: text of at most
    ``MAX_COMMENT`` characters; control characters other than newline and tab refused."""
    text = _text(value, what, MAX_COMMENT)
    bad = next((ch for ch in text if ch not in "\n\t" and (ch in _BIDI or unicodedata.category(ch) == "Cc")), None)
    if bad is not None:
        raise BadMessage(f"{what}: contains the control character U+{ord(bad):04X}")
    return text.rstrip()


class RejectLog:
    """One line per rejected message, at most ``burst`` lines per ``per`` seconds; lines that
    were held back are counted and reported with the next line that is written.

    ``emit`` gets each line (default: print to stderr); ``clock`` is ``time.monotonic``.
    Thread-safe: the apps call it from their per-client worker threads.

        log = RejectLog()
        try:
            p, q = valid_pose(msg.position, msg.wxyz)
        except BadMessage as exc:
            log.reject(client.client_id, "gizmo drag", exc)
            return
    """

    def __init__(self, burst: int = 10, per: float = 10.0, emit: Callable[[str], None] | None = None,
                 clock: Callable[[], float] = time.monotonic) -> None:
        self.burst, self.per = burst, per
        self._emit = emit or (lambda line: print(line, file=sys.stderr, flush=True))
        self._clock = clock
        self._lock = threading.Lock()
        self._times: list[float] = []
        self.suppressed = 0  # held back since the last line written
        self.total = 0  # every rejection reported to this log

    def reject(self, client: object, what: str, reason: object) -> bool:
        """Record one rejected ``what`` from ``client``; True if a line was written."""
        reason_line = _plain(reason, 300)
        with self._lock:
            self.total += 1
            now = self._clock()
            self._times = [t for t in self._times if now - t < self.per]
            if len(self._times) >= self.burst:
                self.suppressed += 1
                return False
            self._times.append(now)
            held, self.suppressed = self.suppressed, 0
        extra = f" ({held} more rejected messages not shown)" if held else ""
        self._emit(f"annotator: rejected {what} from client {client}: {reason_line}{extra}")
        return True


# ---------------------------------------------------------------------------------------------
# Who may connect: Origin and tokens
# ---------------------------------------------------------------------------------------------

_TOKEN_RE = re.compile(r"^[A-Za-z0-9._~-]{16,256}$")
_WILDCARD_HOSTS = ("", "0.0.0.0", "::")


def _check_secret(secret: str, option: str) -> str:
    if not _TOKEN_RE.match(secret):
        raise SecurityConfigError(
            f"{option}: a token must be 16 to 256 characters of A-Z a-z 0-9 . _ ~ - "
            "(e.g. python -c 'import secrets; print(secrets.token_urlsafe(24))')"
        )
    return secret


def parse_token_args(values: Iterable[str]) -> tuple[dict[str, str], str | None]:
    """``--token`` values -> ({annotator name: secret}, one unbound secret or None).

    ``NAME=SECRET`` binds a secret to an annotator name (a session holding it writes only as
    NAME); a bare ``SECRET`` is one token not bound to a name (its sessions write as
    ``--annotator``). Names follow :func:`valid_name`; secrets are 16-256 URL-safe characters;
    a name or secret given twice, or more than one bare secret, is a SecurityConfigError."""
    named: dict[str, str] = {}
    bare: str | None = None
    seen: set[str] = set()
    for raw in values:
        if "=" in raw:
            name_part, secret = raw.split("=", 1)
            try:
                name = valid_name(name_part, "--token NAME")
            except BadMessage as exc:
                raise SecurityConfigError(str(exc)) from None
            if name in named:
                raise SecurityConfigError(f"--token: annotator {name!r} is given twice")
            _check_secret(secret, f"--token {name}=...")
        else:
            name, secret = None, raw
            _check_secret(secret, "--token")
            if bare is not None:
                raise SecurityConfigError("--token: more than one token without a NAME= (bind each to a name)")
        if secret in seen:
            raise SecurityConfigError("--token: the same secret is given twice")
        seen.add(secret)
        if name is None:
            bare = secret
        else:
            named[name] = secret
    return named, bare


def _origin_key(origin: str) -> tuple[str, str, int] | None:
    """``scheme://host[:port]`` -> (scheme, lower-case host, port), None if not such an origin."""
    try:
        parts = urlsplit(origin.strip())
        host, port = parts.hostname, parts.port
    except ValueError:
        return None
    scheme = parts.scheme.lower()
    if scheme not in ("http", "https") or not host or parts.path not in ("", "/") or parts.query or parts.username:
        return None
    return scheme, host.lower(), port if port is not None else (443 if scheme == "https" else 80)


def _host_key(host_header: str, default_port: int) -> tuple[str, int] | None:
    """A ``Host`` header -> (lower-case host, port)."""
    key = _origin_key("http://" + host_header.strip())
    if key is None:
        return None
    explicit = urlsplit("http://" + host_header.strip()).port
    return key[1], explicit if explicit is not None else default_port


@dataclass
class ServerGuard:
    """The Origin / token gate of one viser server (made by :func:`secure_server`).

    ``tokens`` maps each accepted secret to the annotator name it is bound to (None: unbound).
    ``refused`` counts the HTTP requests and handshakes turned away."""

    host: str
    port: int
    origins: frozenset[tuple[str, str, int]]
    tokens: dict[str, str | None]
    token_required: bool
    log: RejectLog = field(default_factory=RejectLog)
    refused: int = 0
    _server: Any = field(default=None, repr=False)

    @property
    def cookie_name(self) -> str:
        """The cookie that carries the token from the page to its websocket. Cookies are per
        host, not per port, so the port is in the name."""
        return f"annotator_token_{self.port}"

    # ---- tokens ------------------------------------------------------------------------------
    def _match(self, token: str | None) -> str | None:
        """The accepted secret equal to ``token`` (constant-time compare), else None."""
        if not token:
            return None
        found = None
        for secret in self.tokens:
            if hmac.compare_digest(secret.encode(), token.encode()):
                found = secret
        return found

    def who(self, token: str | None) -> str | None:
        """The annotator name ``token`` is bound to; None for an unbound or unknown token (and
        on a server without tokens). A session whose token has a name writes only as that name;
        otherwise as the server's ``--annotator``."""
        secret = self._match(token)
        return None if secret is None else self.tokens[secret]

    def request_token(self, request: Any) -> str | None:
        """The token a websockets ``Request`` carries: ``?token=`` in its path, else the cookie."""
        query = parse_qs(urlsplit(request.path).query)
        if query.get("token"):
            return query["token"][0]
        for raw in request.headers.get_all("Cookie"):
            cookie = SimpleCookie()
            try:
                cookie.load(raw)
            except Exception:  # a malformed cookie header is no token
                continue
            if self.cookie_name in cookie:
                return cookie[self.cookie_name].value
        return None

    def token_of(self, client: Any) -> str | None:
        """The token the websocket of a connected ``viser.ClientHandle`` presented (None if none
        or the client is gone). Read it in ``server.on_client_connect``."""
        ws = getattr(self._server, "_websock_server", None)
        conn = getattr(ws, "_live_connections", {}).get(client.client_id)
        request = getattr(conn, "request", None)
        return None if request is None else self.request_token(request)

    def annotator_of(self, client: Any, default: str) -> str | None:
        """The name a connected client may write under: its token's bound name, else ``default``
        (the server's ``--annotator``); None when the client's connection is already gone (its
        token can no longer be read: give it no session)."""
        ws = getattr(self._server, "_websock_server", None)
        conn = getattr(ws, "_live_connections", {}).get(client.client_id)
        if getattr(conn, "request", None) is None:
            return None
        return self.who(self.request_token(conn.request)) or default

    def url(self, name: str | None = None, host: str | None = None) -> str:
        """The URL to open: ``http://HOST:PORT/`` plus ``?token=`` (the token bound to ``name``,
        else the unbound one) where a token is needed. ``host`` defaults to the bound host, a
        wildcard bind shown as 127.0.0.1."""
        h = host or ({"": "127.0.0.1", "0.0.0.0": "127.0.0.1", "::": "::1"}.get(self.host, self.host))
        base = f"http://[{h}]:{self.port}/" if ":" in h else f"http://{h}:{self.port}/"
        if not self.token_required:
            return base
        secret = next((s for s, n in self.tokens.items() if n == name), None)
        if secret is None:
            raise KeyError(f"no token for {name!r}" if name else "no unbound token (every token is bound to a name)")
        return f"{base}?token={secret}"

    # ---- the hook ----------------------------------------------------------------------------
    def _origin_ok(self, origin: str, request: Any) -> bool:
        key = _origin_key(origin)
        if key is None:
            return False
        if key in self.origins:
            return True
        if self.token_required:
            # Same origin as the page the browser loaded (the Host it asked for): a network bind
            # is reached under names we cannot list (LAN address, DNS name, a proxy). A DNS
            # rebinding page also passes this, but it holds no token (the cookie is not sent to
            # its host), so the token check below still stops it.
            host = _host_key(request.headers.get("Host", ""), key[2])
            return host is not None and host == (key[1], key[2])
        return False

    def refusal(self, request: Any) -> tuple[int, str] | None:
        """Why ``request`` (a websockets ``Request``) is refused, as (HTTP status, reason), or
        None when it may pass."""
        is_ws = request.headers.get("Upgrade", "").lower() == "websocket"
        if is_ws:
            origins = request.headers.get_all("Origin")
            # A browser always sends Origin on a websocket handshake (RFC 6455 4.1, Fetch), so a
            # missing one is not a page in a browser; it is a script or tool, which the Origin
            # check cannot stop anyway (it can send any Origin). Tokens are the defence there.
            if len(origins) > 1:
                return 403, "more than one Origin header"
            if origins and not self._origin_ok(origins[0], request):
                return 403, f"websocket from origin {_plain(origins[0], 100)!r}, not this server's page (see --allow-origin)"
        if self.token_required:
            token = self.request_token(request)
            if self._match(token) is None:
                what = "websocket" if is_ws else f"HTTP {_plain(urlsplit(request.path).path, 100)}"
                return 403, f"{what} {'with a wrong' if token else 'without a'} token"
        return None

    def process_request(self, original: Callable[..., Any] | None) -> Callable[..., Any]:
        """A websockets ``process_request`` hook that refuses with 403 or delegates to viser's
        ``original`` (which serves the page and passes websocket upgrades through)."""

        def hook(connection: Any, request: Any) -> Any:
            why = self.refusal(request)
            if why is not None:
                self.refused += 1
                status, reason = why
                self.log.reject(_peer(connection), "connection", reason)
                return connection.respond(http.HTTPStatus(status), "annotator: refused: " + reason +
                                          ". Open the URL that `annotator serve` printed.\n")
            response = original(connection, request) if original is not None else None
            if response is not None and hasattr(response, "headers"):
                # Nobody may frame the labeler's page (clickjacking); the token in the URL
                # goes into no Referer.
                response.headers["Content-Security-Policy"] = "frame-ancestors 'self'"
                response.headers["Referrer-Policy"] = "no-referrer"
                query = parse_qs(urlsplit(request.path).query)
                if self.token_required and query.get("token") and response.status_code == 200:
                    response.headers["Set-Cookie"] = (
                        f"{self.cookie_name}={query['token'][0]}; Path=/; HttpOnly; SameSite=Strict"
                    )
            return response

        hook.__annotator_guard__ = self  # type: ignore[attr-defined]
        return hook


def _peer(connection: Any) -> str:
    try:
        addr = connection.remote_address
        return f"{addr[0]}:{addr[1]}"
    except Exception:
        return "?"


def _websockets_server_of(server: Any) -> Any:
    """The ``websockets.asyncio.server.Server`` running inside a ``viser.ViserServer``.

    viser builds it in a local variable of its server thread and keeps no reference, so find
    the one Server object whose connection handler is a closure over this viser server's
    ``WebsockServer``. Raises RuntimeError if there is not exactly one (viser changed): better
    no server than an unguarded one."""
    import websockets.asyncio.server as wss

    infra = server._websock_server
    found = []
    for obj in gc.get_objects():
        if type(obj) is wss.Server:
            handler = getattr(obj, "handler", None)
            cells = getattr(handler, "__closure__", None) or ()
            if any(_cell(c) is infra for c in cells):
                found.append(obj)
    if len(found) != 1:
        raise RuntimeError(
            f"annotator: cannot install the Origin/token check in this viser "
            f"(found {len(found)} websocket servers for it); refusing to serve unprotected"
        )
    return found[0]


def _cell(c: Any) -> Any:
    try:
        return c.cell_contents
    except ValueError:  # empty cell
        return None


def secure_server(
    server: Any,
    *,
    host: str | None = None,
    port: int | None = None,
    allow_origins: Iterable[str] = (),
    tokens: Mapping[str, str] | None = None,
    token: str | None = None,
    log: RejectLog | None = None,
) -> ServerGuard:
    """Guard a running ``viser.ViserServer``; call it right after creating the server, before
    adding any scene or GUI content. Returns the :class:`ServerGuard`.

    - Websocket handshakes with an ``Origin`` other than ``http(s)://{127.0.0.1, localhost,
      [::1], host}:port`` or one of ``allow_origins`` (e.g. ``https://label.example.org`` behind
      a proxy) get 403. Without ``Origin`` (not a browser) they pass this check.
    - A token is required on every HTTP request and websocket handshake when ``host`` is not
      one of ``LOOPBACK_NAMES`` or any token is given: ``tokens`` {annotator name: secret}
      (see :func:`parse_token_args`) and / or one unbound ``token``; on a network bind with
      neither, an unbound token is generated with ``secrets``. It travels as ``?token=`` in the
      page URL (:meth:`ServerGuard.url`), then in an HttpOnly cookie to the websocket.

    ``host`` / ``port`` default to the server's bound ones. Connections accepted in the moment
    between creating the server and this call are dropped (their browsers reconnect and are
    checked)."""
    host = server.get_host() if host is None else host
    port = server.get_port() if port is None else port
    named = dict(tokens or {})
    for name, secret in named.items():
        _check_secret(secret, f"--token {name}=...")
    secret_to_name: dict[str, str | None] = {s: n for n, s in named.items()}
    if len(secret_to_name) != len(named):
        raise SecurityConfigError("--token: the same secret is given for two names")
    if token is not None:
        _check_secret(token, "--token")
        if token in secret_to_name:
            raise SecurityConfigError("--token: the unbound token equals a named one")
        secret_to_name[token] = None
    required = bool(secret_to_name) or host not in LOOPBACK_NAMES
    if required and not secret_to_name:
        secret_to_name[secrets.token_urlsafe(24)] = None

    names = {"127.0.0.1", "localhost", "::1"}
    if host not in _WILDCARD_HOSTS:
        names.add(host.lower().strip("[]"))
    origins = {(scheme, h, port) for scheme in ("http", "https") for h in names}
    for o in allow_origins:
        key = _origin_key(o)
        if key is None:
            raise SecurityConfigError(f"--allow-origin {o!r}: expected scheme://host[:port], e.g. https://label.example.org")
        origins.add(key)

    guard = ServerGuard(host=host, port=port, origins=frozenset(origins), tokens=secret_to_name,
                        token_required=required, log=log or RejectLog(), _server=server)
    ws_server = _websockets_server_of(server)

    async def install() -> None:
        # On the server's own event loop, so no handshake can run between the two steps.
        original = ws_server.process_request
        if getattr(original, "__annotator_guard__", None) is not None:
            raise RuntimeError("secure_server: this viser server is already guarded")
        ws_server.process_request = guard.process_request(original)
        # Drop every connection that exists now, open or mid-handshake: none was checked.
        for connection in list(ws_server.handlers):
            connection.transport.abort()

    asyncio.run_coroutine_threadsafe(install(), server._websock_server._background_event_loop).result(timeout=10)
    return guard
