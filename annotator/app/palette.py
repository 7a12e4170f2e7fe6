"""The one palette of the front ends: what each colour means, the same in the desktop app, the
review app and the VR page (free of viser; the VR page's ``annotator/app/vr/src/palette.js`` holds
the same values, :func:`js_palette` reads them back for the test that keeps the two alike).

A plane's disc, rim and nz arrow take the colour of what the plane is; P0 and the tool's grab
handles are always :data:`PALETTE` ``["p0"]`` (amber: what you can drag).

========================  ================================================================
``placed``                the plane the labeler placed or moved (and a reviewer's correction)
``start``                 a starting pose nobody placed yet (saved only once moved)
``suggested``             a model's suggestion nobody acted on (labeling, round 1)
``predicted``             a model's prediction (review); the same hue as a suggestion
``demonstrated``          a person's saved plane shown beside the one being edited (other ROIs,
                          review's demonstration)
``p0``                    P0 and the drag handles (the dot at P0, the knob at the tip of nz)
``proposed``              a detector's proposed ROI (``serve --detect``), not in the store yet
``warning``               P0 outside the crop sphere
``crop``                  the crop sphere the model sees
========================  ================================================================
"""

from __future__ import annotations

import re

__all__ = ["PALETTE", "RIM_DARKEN", "hex_color", "js_palette", "rim_color"]

PALETTE: dict[str, tuple[int, int, int]] = {
    "placed": (226, 38, 38),
    "start": (140, 140, 140),
    "suggested": (40, 110, 235),
    "predicted": (40, 110, 235),
    "demonstrated": (25, 160, 85),
    "p0": (255, 170, 0),
    "proposed": (255, 150, 40),
    "warning": (255, 100, 0),
    "crop": (120, 170, 255),
}
#: The disc's rim: its colour times this (darker, so it shows against the points and the disc).
RIM_DARKEN = 0.6


def rim_color(color: tuple[int, int, int]) -> tuple[int, int, int]:
    """The outline colour of a disc of ``color``."""
    return tuple(int(round(c * RIM_DARKEN)) for c in color)  # type: ignore[return-value]


def hex_color(name: str) -> str:
    """``#rrggbb`` of a palette entry (for CSS, three.js and markdown)."""
    r, g, b = PALETTE[name]
    return f"#{r:02x}{g:02x}{b:02x}"


def js_palette(text: str) -> dict[str, tuple[int, int, int]]:
    """The ``name: 0xRRGGBB`` entries of a JavaScript palette (the VR page's ``palette.js``)."""
    return {m[1]: (int(m[2][0:2], 16), int(m[2][2:4], 16), int(m[2][4:6], 16))
            for m in re.finditer(r"^\s*(\w+):\s*0x([0-9a-fA-F]{6})", text, re.M)}
