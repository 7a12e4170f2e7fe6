"""What a labeler types, checked: annotator names and comments. Each validator returns the clean
value or raises :class:`BadMessage` with a one-line reason naming the field; the web apps use
the same error for every value a client sends (:mod:`annotator.app.web.security`)."""

from __future__ import annotations

import unicodedata
from typing import Any

from annotator.errors import AnnotatorError

__all__ = ["BIDI_CONTROLS", "MAX_COMMENT", "MAX_NAME", "BadMessage", "check_annotator", "valid_comment", "valid_name"]

#: Longest annotator name (characters) a client may send.
MAX_NAME = 64
#: Longest comment (characters) a client may send.
MAX_COMMENT = 2000
#: The Unicode controls that embed, override or isolate the text's direction (a name or comment
#: holding one could spoof what is shown around it).
BIDI_CONTROLS = frozenset("\u200e\u200f\u202a\u202b\u202c\u202d\u202e\u2066\u2067\u2068\u2069\u061c")


class BadMessage(AnnotatorError, ValueError):
    """A value a client sent was refused; ``str(exc)`` is a one-line reason naming the field."""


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
    bad = next((ch for ch in name if ch in BIDI_CONTROLS or unicodedata.category(ch) in ("Cc", "Cf", "Zl", "Zp")), None)
    if bad is not None:
        raise BadMessage(f"{what}: contains the control character U+{ord(bad):04X}")
    return name


def valid_comment(value: Any, what: str = "comment") -> str:
    """A comment from a client -> the comment with trailing whitespace removed: text of at most
    ``MAX_COMMENT`` characters; control characters other than newline and tab refused."""
    text = _text(value, what, MAX_COMMENT)
    bad = next((ch for ch in text if ch not in "\n\t" and (ch in BIDI_CONTROLS or unicodedata.category(ch) == "Cc")), None)
    if bad is not None:
        raise BadMessage(f"{what}: contains the control character U+{ord(bad):04X}")
    return text.rstrip()


def check_annotator(name: object) -> str:
    """A clean annotator name (:func:`valid_name`), else AnnotatorError."""
    try:
        return valid_name(name)
    except BadMessage as exc:
        raise AnnotatorError(f"annotator name: {exc}") from None
