"""Store-derived text (ids, names, comments) made safe for viser markdown, which renders raw
HTML. Placeholder until annotator.app._security lands; every app module calls md_text."""

from __future__ import annotations

import html
import re

__all__ = ["md_text"]

# Markdown that could make links, images, code, tables or emphasis out of an id; "_" is left
# alone (CommonMark does not emphasise inside words, and ids like ear_left are common).
_MD_SPECIAL = re.compile(r"([\\`*\[\]()|~])")


def md_text(text: object, *, code: bool = False) -> str:
    """``text`` as literal markdown: HTML escaped, markdown punctuation backslash-escaped.
    ``code=True``: for use inside a backtick code span (backticks replaced)."""
    s = html.escape(str(text), quote=True)
    if code:
        return s.replace("`", "'")
    return _MD_SPECIAL.sub(r"\\\1", s)
