"""What the web apps need to be safe to serve: escaping, an Origin/token gate, message checks.

Three jobs, free of the app modules (the apps call these; nothing here imports them); this
module holds the text and the validators, :mod:`annotator.app.web.guard` who may connect, and
:mod:`annotator.app.web.filter` the check of every incoming message:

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
  :func:`valid_ray`, :func:`valid_point_near`; names and comments:
  :mod:`annotator.labeling.validate`): each returns a clean value or raises
  :class:`~annotator.labeling.validate.BadMessage` with a one-line reason, which
  :class:`RejectLog` logs, rate-limited, one line per rejected message.

See docs/security.md for the threat model, the decisions (e.g. a handshake without ``Origin``)
and TLS behind a reverse proxy.
"""

from __future__ import annotations

import html
import math
import re
import sys
import threading
import time
import unicodedata
from numbers import Real
from typing import Any, Callable, Sequence

import numpy as np

from annotator.errors import AnnotatorError
from annotator.labeling.validate import BIDI_CONTROLS, BadMessage

__all__ = [
    "MAX_COORD",
    "SecurityConfigError",
    "md_text",
    "md_code",
    "html_text",
    "valid_pose",
    "valid_ray",
    "valid_point_near",
    "RejectLog",
]

#: No coordinate a client sends may exceed this (metres); clouds are a few metres across.
MAX_COORD = 1.0e3


class SecurityConfigError(AnnotatorError, ValueError):
    """A bad ``--token`` / ``--allow-origin`` / bind setting; the message names the option."""


# ---------------------------------------------------------------------------------------------
# Text
# ---------------------------------------------------------------------------------------------

_ASCII_PUNCT = frozenset("!\"#$%&'()*+,-./:;<=>?@[\\]^_`{|}~")
# Characters that could break the line / block structure or spoof the text's direction:
# C0/C1 controls, DEL, the Unicode line/paragraph separators and the bidi embedding/override/
# isolate controls (BIDI_CONTROLS).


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
        elif ch in BIDI_CONTROLS or unicodedata.category(ch) == "Cc":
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
