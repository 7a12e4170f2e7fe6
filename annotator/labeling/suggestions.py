"""A model's suggestions as a labeling session sees them (:class:`Suggestions`, a part the
session owns): an ROI the labeler has not labelled opens at the model's plane; the plane is a
label only when accepted or moved, with provenance saying which."""

from __future__ import annotations

from typing import Any, Mapping

import numpy as np

from annotator.labeling.undo import Working
from annotator.store.provenance import suggestion_provenance

__all__ = ["Suggestions"]


class Suggestions:
    """The starting planes of one workspace: ``by_roi`` maps (frame id, ROI id) to a
    suggestion (``.p0`` (3,) m, ``.nz`` (3,), ``.model``, ``.spread_m``, ``.spread_deg``; an
    :class:`annotator.model.suggest.Suggestion`). Read, never changed."""

    def __init__(self, by_roi: Mapping[tuple[str, str], Any]) -> None:
        self._by_roi = by_roi

    def __bool__(self) -> bool:
        return bool(self._by_roi)

    def opening(self, frame_id: str, roi_id: str, start: Working) -> Working:
        """What ROI ``roi_id``, which its labeler has not labelled, opens at: the model's plane,
        else ``start`` (the starting pose)."""
        sug = self._by_roi.get((frame_id, roi_id))
        if sug is None:
            return start
        return Working(np.asarray(sug.p0, dtype=np.float64).copy(), np.asarray(sug.nz, dtype=np.float64).copy(),
                       suggested=str(sug.model))

    def shown(self, frame_id: str, roi_id: str | None, w: Working | None) -> tuple[str, float, float] | None:
        """(model, spread m, spread deg) of the suggestion the selected ROI shows, None where it
        shows none (no suggestion, or the labeler placed the tool)."""
        if w is None or not w.suggested or w.placed:
            return None
        sug = self._by_roi.get((frame_id, roi_id))
        return None if sug is None else (str(sug.model), float(sug.spread_m), float(sug.spread_deg))

    @staticmethod
    def provenance(w: Working, accepted: bool) -> str | None:
        """The provenance of a label whose plane started at a suggestion (``accepted`` as it was,
        else adjusted); None for one that did not."""
        if not w.suggested:
            return None
        return suggestion_provenance(w.suggested, accepted)
