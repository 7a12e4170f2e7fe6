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
import inspect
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
    "BLOCKED_MESSAGES",
    "MessageFilter",
    "UndecodableMessage",
    "filter_messages",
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
# Incoming websocket messages, before viser handles them
# ---------------------------------------------------------------------------------------------

#: Client messages the apps never want: a share request makes viser open a public tunnel to
#: share.viser.studio (any connected client could publish the labeler to the internet); the
#: apps have no upload buttons.
BLOCKED_MESSAGES = frozenset({"ShareUrlRequest", "ShareUrlDisconnect", "FileTransferStartUpload", "FileTransferPart"})
_MAX_ITEMS = 10_000
_MAX_STR = 10 * MAX_COMMENT


def _short_str(value: Any, what: str, cap: int = 1000) -> None:
    if not isinstance(value, str):
        raise BadMessage(f"{what}: expected text, got {type(value).__name__}")
    if len(value) > cap:
        raise BadMessage(f"{what}: {len(value)} characters, more than the {cap} allowed")


def _walk(value: Any, what: str, depth: int = 0) -> None:
    """Generic bounds on any field: finite numbers, strings and containers of sane size."""
    if depth > 6:
        raise BadMessage(f"{what}: nested too deep")
    if isinstance(value, float) and not math.isfinite(value):
        raise BadMessage(f"{what}: not finite ({value})")
    elif isinstance(value, str):
        if len(value) > _MAX_STR:
            raise BadMessage(f"{what}: {len(value)} characters, more than the {_MAX_STR} allowed")
    elif isinstance(value, (list, tuple)):
        if len(value) > _MAX_ITEMS:
            raise BadMessage(f"{what}: {len(value)} items, more than {_MAX_ITEMS}")
        for i, v in enumerate(value):
            _walk(v, f"{what}[{i}]", depth + 1)
    elif isinstance(value, dict):
        if len(value) > _MAX_ITEMS:
            raise BadMessage(f"{what}: {len(value)} items, more than {_MAX_ITEMS}")
        for k, v in value.items():
            if not isinstance(k, str):
                raise BadMessage(f"{what}: a key is {type(k).__name__}, not text")
            _walk(v, f"{what}.{k}", depth + 1)


def _screen_pos(value: Any, what: str) -> None:
    _vector(value, 2, what, limit=1e6)


def _check_transform_update(m: Any, _ctx: Any) -> None:
    _short_str(m.name, "name")
    _short_str(m.owner, "owner")
    p, q = valid_pose(m.position, m.wxyz)
    m.position, m.wxyz = tuple(float(v) for v in p), tuple(float(v) for v in q)


def _check_drag(m: Any, _ctx: Any) -> None:
    _short_str(m.name, "name")
    _short_str(m.owner, "owner")


def _check_pointer(m: Any, _ctx: Any) -> None:
    _short_str(m.event_type, "event_type", 32)
    if m.modifier is not None:
        _short_str(m.modifier, "modifier", 32)
    if m.ray_origin is None and m.ray_direction is None:
        pass
    else:
        o, d = valid_ray(m.ray_origin, m.ray_direction)
        m.ray_origin, m.ray_direction = tuple(float(v) for v in o), tuple(float(v) for v in d)
    if isinstance(m.screen_pos, (str, bytes)) or not isinstance(m.screen_pos, (list, tuple)) or len(m.screen_pos) > 16:
        raise BadMessage("screen_pos: expected up to 16 (x, y) pairs")
    for i, sp in enumerate(m.screen_pos):
        _screen_pos(sp, f"screen_pos[{i}]")


def _check_node_click(m: Any, _ctx: Any) -> None:
    _check_drag(m, _ctx)
    if m.instance_index is not None and (isinstance(m.instance_index, bool) or not isinstance(m.instance_index, int)):
        raise BadMessage(f"instance_index: expected an integer, got {type(m.instance_index).__name__}")
    if m.modifier is not None:
        _short_str(m.modifier, "modifier", 32)
    o, d = valid_ray(m.ray_origin, m.ray_direction)
    m.ray_origin, m.ray_direction = tuple(float(v) for v in o), tuple(float(v) for v in d)
    _screen_pos(m.screen_pos, "screen_pos")


def _check_camera(m: Any, _ctx: Any) -> None:
    _vector(m.wxyz, 4, "wxyz", limit=2.0)
    for f in ("position", "look_at", "up_direction"):
        _vector(getattr(m, f), 3, f, limit=1e6)
    for f in ("fov", "near", "far"):
        _vector([getattr(m, f)], 1, f, limit=1e9)
    for f in ("image_height", "image_width"):
        v = getattr(m, f)
        if isinstance(v, bool) or not isinstance(v, int) or not 0 <= v <= 100_000:
            raise BadMessage(f"{f}: expected an integer in [0, 100000]")


def _compatible(new: Any, old: Any, what: str) -> None:
    """``new`` has the type of the GUI value ``old`` (numbers interchangeable, not bools)."""
    if isinstance(old, bool):
        if not isinstance(new, bool):
            raise BadMessage(f"{what}: expected true/false, got {type(new).__name__}")
    elif isinstance(old, (int, float)):
        _vector([new], 1, what, limit=1e300)
    elif isinstance(old, str):
        if not isinstance(new, str):
            raise BadMessage(f"{what}: expected text, got {type(new).__name__}")
        if len(new) > MAX_COMMENT:
            raise BadMessage(f"{what}: {len(new)} characters, more than the {MAX_COMMENT} allowed")
    elif isinstance(old, tuple):
        if isinstance(new, (str, bytes)) or not isinstance(new, (list, tuple)):
            raise BadMessage(f"{what}: expected a list, got {type(new).__name__}")
        if old and len(new) != len(old):
            raise BadMessage(f"{what}: expected {len(old)} items, got {len(new)}")
        for i, v in enumerate(new):
            _compatible(v, old[0] if old else v, f"{what}[{i}]")


def _check_gui_update(m: Any, ctx: Any) -> None:
    _short_str(m.uuid, "uuid", 200)
    if not isinstance(m.updates, dict) or set(m.updates) != {"value"}:
        keys = sorted(map(str, m.updates)) if isinstance(m.updates, dict) else type(m.updates).__name__
        raise BadMessage(f"updates: a browser only sends {{'value': ...}}, got {keys}")
    handle = ctx.gui_handle(m.uuid)
    if handle is None:
        return  # viser ignores unknown uuids too
    state = handle._impl
    props = getattr(state, "props", None)
    if getattr(props, "disabled", False):
        raise BadMessage(f"value: the element {_plain(getattr(props, 'label', ''), 60)!r} is disabled")
    new = m.updates["value"]
    _compatible(new, state.value, "value")
    options = getattr(props, "options", None)
    if isinstance(options, tuple) and options and not isinstance(state.value, tuple) and new not in options:
        raise BadMessage(f"value: {_plain(new, 60)!r} is not one of the element's options")
    lo, hi = getattr(props, "min", None), getattr(props, "max", None)
    if isinstance(new, (int, float)) and not isinstance(new, bool):
        if (isinstance(lo, (int, float)) and new < lo) or (isinstance(hi, (int, float)) and new > hi):
            raise BadMessage(f"value: {new:g} is outside [{lo}, {hi}]")


def _check_uuid(m: Any, _ctx: Any) -> None:
    _short_str(m.uuid, "uuid", 200)


_MESSAGE_CHECKS: dict[str, Callable[[Any, Any], None]] = {
    "TransformControlsUpdateMessage": _check_transform_update,
    "TransformControlsDragStartMessage": _check_drag,
    "TransformControlsDragEndMessage": _check_drag,
    "ScenePointerMessage": _check_pointer,
    "SceneNodeClickMessage": _check_node_click,
    "ViewerCameraMessage": _check_camera,
    "GuiUpdateMessage": _check_gui_update,
    "CommandTriggerMessage": _check_uuid,
    "GuiButtonHoldMessage": _check_uuid,
    "GuiFormSubmitMessage": _check_uuid,
    "GuiFormDirtyMessage": _check_uuid,
}


class UndecodableMessage:
    """Stands in for a websocket frame viser could not decode into a message (unknown type,
    missing field, a string where viser casts to float, ...), so it is dropped and logged
    instead of ending the connection with a traceback."""

    def __init__(self, reason: str) -> None:
        self.reason = reason


class _SafeDecoder:
    """What viser's consumer loop calls ``deserialize`` on, for one server."""

    def __init__(self, inner: Any) -> None:
        self.inner = inner

    def deserialize(self, raw: bytes) -> Any:
        try:
            return self.inner.deserialize(raw)
        except Exception as exc:
            return UndecodableMessage(_plain(f"{type(exc).__name__}: {exc}", 200))


class MessageFilter:
    """Checks every message a client sends before viser (and so the app) sees it; a bad one is
    dropped, logged as one line, and the connection stays open. Made by :func:`filter_messages`.

    viser itself trusts what arrives: ``position=[0.1]`` becomes a (1,) array that it
    broadcasts to the other clients, a string where a number belongs raises inside viser's
    handlers (a traceback per message), a ``ShareUrlRequest`` opens a public tunnel."""

    def __init__(self, server: Any, log: RejectLog, blocked: Iterable[str] = BLOCKED_MESSAGES) -> None:
        self._server = server
        self.log = log
        self.blocked = frozenset(blocked)
        self.rejected = 0

    def gui_handle(self, uuid: str) -> Any:
        """The GUI input handle ``uuid`` (server-wide, else of any connected client)."""
        handle = self._server.gui._gui_input_handle_from_uuid.get(uuid)
        if handle is None:
            for client in list(self._server._connected_clients.values()):
                handle = client.gui._gui_input_handle_from_uuid.get(uuid)
                if handle is not None:
                    break
        return handle

    def check(self, message: Any) -> None:
        """Raise BadMessage if ``message`` (a decoded viser message) must not be handled;
        may replace fields by clean values (tuples of floats, a unit quaternion)."""
        if isinstance(message, UndecodableMessage):
            raise BadMessage(message.reason)
        name = type(message).__name__
        if name in self.blocked:
            raise BadMessage(f"{name} is not accepted by this server")
        fields = getattr(message, "__dataclass_fields__", None)
        if fields is not None:
            for f in fields:
                _walk(getattr(message, f, None), f)
        check = _MESSAGE_CHECKS.get(name)
        if check is not None:
            try:
                check(message, self)
            except BadMessage:
                raise
            except Exception as exc:  # a field of a type the check did not expect
                raise BadMessage(f"malformed ({type(exc).__name__})") from None

    def ok(self, client_id: Any, message: Any, log: bool) -> bool:
        try:
            self.check(message)
            return True
        except BadMessage as exc:
            if log:
                self.rejected += 1
                self.log.reject(client_id, type(message).__name__, exc)
            return False


def filter_messages(server: Any, log: RejectLog | None = None, blocked: Iterable[str] = BLOCKED_MESSAGES) -> MessageFilter:
    """Check every incoming message of a running ``viser.ViserServer`` before its handlers
    run (see :class:`MessageFilter`). :func:`secure_server` calls this; call it yourself only
    without ``secure_server``. Like it, call before any client connects."""
    ws = server._websock_server
    filt = MessageFilter(server, log or RejectLog(), blocked)
    # viser's connection handler decodes frames with the message class it closed over; give
    # it one whose failures become UndecodableMessage (only for this server).
    handler = _websockets_server_of(server).handler
    names = handler.__code__.co_freevars
    if "message_class" not in names:
        raise RuntimeError("annotator: cannot install the message filter in this viser (no message_class)")
    cell = handler.__closure__[names.index("message_class")]
    if not isinstance(cell.cell_contents, _SafeDecoder):
        cell.cell_contents = _SafeDecoder(cell.cell_contents)
    server_level = ws._handle_incoming_message

    async def checked_server(client_id: Any, message: Any) -> None:
        if filt.ok(client_id, message, log=True):
            await server_level(client_id, message)

    ws._handle_incoming_message = checked_server

    def wrap_connection(conn: Any) -> None:
        # Runs before the connection's first message is read (viser awaits connect
        # callbacks before it starts the consumer).
        client_level = conn._handle_incoming_message

        async def checked_client(client_id: Any, message: Any) -> None:
            if filt.ok(client_id, message, log=False):  # logged once, by the server level
                await client_level(client_id, message)

        conn._handle_incoming_message = checked_client

    ws.on_client_connect(wrap_connection)
    return filt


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
    tokens: dict[str, str | None] = field(repr=False)  # secrets: never in a repr or traceback
    token_required: bool = False
    log: RejectLog = field(default_factory=RejectLog)
    refused: int = 0
    messages: "MessageFilter | None" = None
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
        try:
            given = token.encode("utf-8")
        except UnicodeError:  # undecodable header bytes: no token of ours
            return None
        found = None
        for secret in self.tokens:
            if hmac.compare_digest(secret.encode("utf-8"), given):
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
        """A websockets ``process_request`` hook (a coroutine) that refuses with 403 or
        delegates to ``original`` (viser's, or a chain around it such as
        ``annotator.app.shell.make_server``'s; plain or async), which serves the page and passes
        websocket upgrades through."""

        async def hook(connection: Any, request: Any) -> Any:
            why = self.refusal(request)
            if why is not None:
                self.refused += 1
                status, reason = why
                self.log.reject(_peer(connection), "connection", reason)
                return connection.respond(http.HTTPStatus(status), "annotator: refused: " + reason +
                                          ". Open the URL that `annotator serve` printed.\n")
            response = original(connection, request) if original is not None else None
            if inspect.isawaitable(response):  # e.g. annotator.app.shell's hook chain
                response = await response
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
    messages: bool = True,
) -> ServerGuard:
    """Guard a running ``viser.ViserServer``; call it right after creating the server, before
    adding any scene or GUI content. Returns the :class:`ServerGuard`.

    - Websocket handshakes with an ``Origin`` other than ``http(s)://{127.0.0.1, localhost,
      [::1], host}:port`` or one of ``allow_origins`` (e.g. ``https://label.example.org`` behind
      a proxy) get 403. Without ``Origin`` (not a browser) they pass this check.
    - A token is required on every HTTP request and websocket handshake when ``host`` is not
      one of ``LOOPBACK_NAMES``, or ``allow_origins`` is not empty (a proxy or tunnel in
      front), or any token is given: ``tokens`` {annotator name: secret}
      (see :func:`parse_token_args`) and / or one unbound ``token``; on a network bind with
      neither, an unbound token is generated with ``secrets``. It travels as ``?token=`` in the
      page URL (:meth:`ServerGuard.url`), then in an HttpOnly cookie to the websocket.

    - With ``messages`` (default), every incoming message is checked by a :class:`MessageFilter`
      (``guard.messages``) before viser handles it.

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
    names = {"127.0.0.1", "localhost", "::1"}
    if host not in _WILDCARD_HOSTS:
        names.add(host.lower().strip("[]"))
    origins = {(scheme, h, port) for scheme in ("http", "https") for h in names}
    extra = list(allow_origins)
    for o in extra:
        key = _origin_key(o)
        if key is None:
            raise SecurityConfigError(f"--allow-origin {o!r}: expected scheme://host[:port], e.g. https://label.example.org")
        origins.add(key)

    # Another origin means the page is reached some other way (a reverse proxy, a tunnel):
    # the loopback bind no longer says "this machine only", so a token is needed too.
    required = bool(secret_to_name) or host not in LOOPBACK_NAMES or bool(extra)
    if required and not secret_to_name:
        secret_to_name[secrets.token_urlsafe(24)] = None

    guard = ServerGuard(host=host, port=port, origins=frozenset(origins), tokens=secret_to_name,
                        token_required=required, log=log or RejectLog(), _server=server)
    ws_server = _websockets_server_of(server)
    if getattr(ws_server.process_request, "__annotator_guard__", None) is not None:
        raise RuntimeError("secure_server: this viser server is already guarded")
    if messages:
        guard.messages = filter_messages(server, guard.log)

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
