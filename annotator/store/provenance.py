"""Provenance, where a stored label or ROI came from: the one vocabulary, its builders and its
parser. Every module that writes or reads a provenance string goes through here; the strings
on disk are exactly these (docs/store.md).

| Provenance (stored)                         | Written by                                   | Kind                |
|---------------------------------------------|----------------------------------------------|---------------------|
| empty                                       | a store from before provenance was recorded  | ``unrecorded``      |
| ``annotator serve``, ``annotator serve (vr)`` | a person in the labeling app (desktop, VR) | ``annotator serve`` |
| ``model:ID``                                | a model's ROI; as a label: a reviewer accepted prediction ID unchanged | ``model`` |
| ``model:ID corrected``                      | a reviewer's correction of prediction ID     | ``model corrected`` |
| ``suggest:ID accepted`` / ``suggest:ID adjusted`` | a labeler took model ID's suggestion as it was / moved it | ``suggest accepted`` / ``suggest adjusted`` |
| ``import:NAME``                             | ``annotator import`` of the file NAME        | ``import``          |
| ``import-planes:NAME#i``                    | ``annotator import-planes``, row i of NAME   | ``import-planes``   |
| ``cli:label``                               | ``annotator label``                          | ``cli``             |
| ``synthetic``                               | a simulated annotator (``annotator.synth``)  | ``synthetic``       |

Anything else (a script's own text) has the kind of its part before ``:`` or `` (``.
"""

from __future__ import annotations

import re
from typing import NamedTuple

__all__ = [
    "CLI_LABEL",
    "IMPORT",
    "IMPORT_PLANES",
    "MODEL",
    "MODEL_CORRECTED",
    "SERVE",
    "SUGGEST_ACCEPTED",
    "SUGGEST_ADJUSTED",
    "SYNTHETIC",
    "UNRECORDED",
    "Provenance",
    "import_provenance",
    "is_model_made",
    "is_model_provenance",
    "model_provenance",
    "parse_provenance",
    "plane_row_provenance",
    "provenance_kind",
    "serve_provenance",
    "suggestion_provenance",
]

# The kinds (what provenance_kind returns; the "provenance kind" column of selection tables and
# a training set's label_counts).
MODEL = "model"
MODEL_CORRECTED = "model corrected"
SUGGEST_ACCEPTED = "suggest accepted"
SUGGEST_ADJUSTED = "suggest adjusted"
IMPORT = "import"
IMPORT_PLANES = "import-planes"
SERVE = "annotator serve"
UNRECORDED = "unrecorded"

#: The provenance of ``annotator label`` and of a simulated annotator's labels (stored as is).
CLI_LABEL = "cli:label"
SYNTHETIC = "synthetic"

_MODEL_PREFIX = MODEL + ":"
_SUGGEST_PREFIX = "suggest:"
_CORRECTED = " corrected"
_ACCEPTED = " accepted"
_ADJUSTED = " adjusted"


class Provenance(NamedTuple):
    """A parsed provenance: its ``kind`` (one of the kinds above, or a script's own head) and
    ``source``: the model ID of a ``model`` / ``suggest`` kind, the file name of an import (with
    ``#i`` for a plane row), the front end of ``annotator serve`` (``vr``; empty for the
    desktop), else empty."""

    kind: str
    source: str


# ---- builders --------------------------------------------------------------------------------

def model_provenance(model_id: str, corrected: bool = False) -> str:
    """``model:ID`` (a model's ROI, or its prediction a reviewer accepted as it was), or
    ``model:ID corrected`` (a reviewer's correction of it)."""
    return f"{_MODEL_PREFIX}{model_id}{_CORRECTED if corrected else ''}"


def suggestion_provenance(model_id: str, accepted: bool) -> str:
    """``suggest:ID accepted`` (a suggestion taken as it was) or ``suggest:ID adjusted`` (moved
    before saving)."""
    return f"{_SUGGEST_PREFIX}{model_id}{_ACCEPTED if accepted else _ADJUSTED}"


def import_provenance(name: str) -> str:
    """``import:NAME``: a label read with the cloud file ``NAME``."""
    return f"{IMPORT}:{name}"


def plane_row_provenance(name: str, row: int) -> str:
    """``import-planes:NAME#i``: row ``row`` of the plane-row file ``NAME``."""
    return f"{IMPORT_PLANES}:{name}#{int(row)}"


def serve_provenance(front_end: str = "desktop") -> str:
    """``annotator serve`` for the desktop app, ``annotator serve (FRONT_END)`` for another."""
    return SERVE if front_end == "desktop" else f"{SERVE} ({front_end})"


# ---- parsing ---------------------------------------------------------------------------------

def is_model_provenance(provenance: str) -> bool:
    """True for a model's plane a person accepted as it was: a reviewed prediction
    (``model:ID``) or a suggestion accepted in the labeling app (``suggest:ID accepted``). A
    person's correction (``model:ID corrected``) or an adjusted suggestion
    (``suggest:ID adjusted``) is a human demonstration."""
    return provenance_kind(provenance) in (MODEL, SUGGEST_ACCEPTED)


def is_model_made(provenance: str) -> bool:
    """True for anything a model wrote, corrected or not (``model:...``): e.g. an ROI a
    detector proposed."""
    return provenance.startswith(_MODEL_PREFIX)


def parse_provenance(provenance: str) -> Provenance:
    """The kind and source of ``provenance`` (see :class:`Provenance` and the module table)."""
    if provenance.startswith(_MODEL_PREFIX):
        rest = provenance[len(_MODEL_PREFIX):]
        if rest.endswith(_CORRECTED):
            return Provenance(MODEL_CORRECTED, rest[: -len(_CORRECTED)])
        return Provenance(MODEL, rest)
    if provenance.startswith(_SUGGEST_PREFIX):
        rest = provenance[len(_SUGGEST_PREFIX):]
        if rest.endswith(_ACCEPTED):
            return Provenance(SUGGEST_ACCEPTED, rest[: -len(_ACCEPTED)])
        return Provenance(SUGGEST_ADJUSTED, rest[: -len(_ADJUSTED)] if rest.endswith(_ADJUSTED) else rest)
    head, sep, rest = (x.strip() for x in _split_head(provenance))
    if not head:
        return Provenance(UNRECORDED, "")
    return Provenance(head, rest.rstrip(")") if sep == "(" else rest)


def provenance_kind(provenance: str) -> str:
    """The kind of a demonstration's provenance: ``model`` (an accepted prediction, not human),
    ``model corrected`` (a person's correction of one), ``suggest accepted`` / ``suggest
    adjusted`` (a model suggestion in the labeling app, taken as it was / moved before saving),
    else the part before ``:`` or `` (``
    (``import``, ``import-planes``, ``cli``, ``annotator serve``, ``synthetic``), ``unrecorded``
    when empty."""
    return parse_provenance(provenance).kind


def _split_head(provenance: str) -> tuple[str, str, str]:
    m = re.search(r":| \(", provenance)
    if m is None:
        return provenance, "", ""
    return provenance[: m.start()], m.group().strip(), provenance[m.end():]
