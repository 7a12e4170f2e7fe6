"""Model suggestions in a labeling session (private to :mod:`annotator.app.session`): an ROI
the labeler has not labelled opens at the model's plane; accepting it is an explicit act."""

from __future__ import annotations

from typing import TYPE_CHECKING

from annotator.app._undo import Working
from annotator.app.state import Say

if TYPE_CHECKING:  # pragma: no cover
    from annotator.app.state import SessionState

__all__ = ["Suggestions"]


class Suggestions:
    """Mixed into :class:`~annotator.app.session.LabelingSession` (it uses the session's frame,
    selection, working planes and writes)."""

    def _suggestion_info(self, w: Working | None) -> tuple[str, float, float] | None:
        if w is None or not w.suggested or w.placed:
            return None
        sug = self.ws.suggestions.get((self.frame_id, self.selected))
        return None if sug is None else (str(sug.model), float(sug.spread_m), float(sug.spread_deg))

    def accept_suggestion(self) -> SessionState:
        """Save the selected ROI's model suggestion as it is (status ok, provenance
        ``suggest:NAME accepted``): the explicit act that a suggestion needs to become a label.
        On a detector's proposed ROI without a suggestion: make it a real ROI (no label)."""
        self._require_frame()
        self.end_move()
        w = self.working.get(self.selected) if self.selected else None
        proposed = w is not None and self.ws.proposal(self.frame_id, self.selected) is not None
        if w is not None and not w.suggested and proposed:  # a detector's ROI: accepting makes it real
            self.ws.make_real(self.frame_id, self.selected)
            self._say(Say.PROPOSAL_KEPT, roi=self.selected)
            return self._publish()
        if w is None or not w.suggested:
            self._say(Say.NO_SUGGESTION, "warning")
            return self._publish()
        if w.placed:
            self._say(Say.SUGGESTION_MOVED, "warning", roi=self.selected)
            return self._publish()
        if self._write(self.selected, "ok", accepted=True) is None:  # refused (outside the crop sphere)
            return self._publish()
        w.placed = True
        self._say(Say.SUGGESTION_ACCEPTED, model=w.suggested, roi=self.selected)
        return self._publish()
