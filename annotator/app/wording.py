"""The desktop app's wording of the session's messages (mouse and keyboard: clicks, drags, keys).

Each :class:`~annotator.labeling.state.Say` kind has one template, formatted with the message's
parameters. The VR page words the same kinds for its controllers in
:mod:`annotator.app.vr.wording`; a kind without a template in either is a bug (a test checks)."""

from __future__ import annotations

from typing import Mapping

from annotator.labeling.state import Message, Say

__all__ = ["DESKTOP", "desktop_text", "word"]

#: Say kind -> template (str.format with the message's params).
DESKTOP: dict[Say, str] = {
    Say.OUTSIDE_CROP: "P0 is {mm:.0f} mm from the ROI centre, outside the {radius_m:.2f} m crop sphere the model sees",
    Say.NONE_LEFT: "no frame with an ROI {what} left for {annotator} in round {round}",
    Say.BAD_RAY: "ignored a malformed click ({why})",
    Say.ROI_ADDED: "added {roi}; P0 on the clicked point",
    Say.NO_SELECTION: "select an ROI first",
    Say.PICK_NOTHING_AHEAD: "no cloud point in front of the camera there: nothing moved",
    Say.PICK_MISSED: (
        "the click missed the cloud (nearest point {miss_mm:.0f} mm from the ray, more than "
        "{spacings:g} point spacings = {tol_mm:.1f} mm): nothing moved"
    ),
    Say.NO_ROI_TO_MOVE: "no ROI on this frame: click an ear to add one",
    Say.BAD_POSE: "ignored a malformed tool pose ({why})",
    Say.DRAG_MOVED_P0: "that drag moved P0 of {roi} by {mm:.0f} mm (Z undoes it)",
    Say.POSE_TOO_FAR: "ignored a tool pose more than {max_m:g} m from the cloud",
    Say.COMMENT_REFUSED: "comment not taken: {reason}",
    Say.SAVED: "saved {rois}",
    Say.NOTHING_TO_SAVE_NO_ROI: "nothing to save: this frame has no ROI yet (click an ear to add one)",
    Say.NOTHING_TO_SAVE_UNCHANGED: "nothing to save: {roi} is saved ({status}) and unchanged",
    Say.SUGGESTION_NOT_ACCEPTED: "nothing saved: {roi} shows {model}'s suggestion; accept it (P) or move the tool first",
    Say.NOT_PLACED: "nothing saved: place the tool first (click the ear or drag the tool) on {roi}",
    Say.NO_ROI_SELECTED: "no ROI selected: add or select an ROI first",
    Say.MARK_REFUSED: "not marked {status}: {reason}",
    Say.UNSURE_NEEDS_PLANE: "not marked unsure: place the tool first on {roi} (or mark it skip)",
    Say.MARKED: "{roi} marked {status}",
    Say.LABEL_DELETED: "deleted your label of {roi} (Z undoes)",
    Say.ROI_REMOVED: "removed the empty ROI {roi}",
    Say.NOT_DELETED: "not deleted: {roi} has labels by others or in another state; nothing changed",
    Say.ADD_ROI_ARMED: "click the cloud to place the new ROI",
    Say.NO_SUCH_ROI: "no ROI {roi!r} on this frame",
    Say.LABELING_AS: "labeling as {annotator!r}, round {round}",
    Say.NOTHING_TO_UNDO: "nothing to undo on this frame",
    Say.UNDID: "undid the {what} of {roi}",
    Say.NOTHING_TO_REDO: "nothing to redo on this frame",
    Say.REDID: "redid the {what} of {roi}",
    Say.NO_SUGGESTION: "no model suggestion on this ROI to accept",
    Say.SUGGESTION_MOVED: "{roi}: you moved the suggested tool: save (Enter) keeps your plane",
    Say.SUGGESTION_ACCEPTED: "accepted {model}'s suggestion for {roi}",
    Say.NOT_SAVED_OUTSIDE_CROP: (
        "{roi} not saved: P0 is {mm:.0f} mm from the ROI centre, outside the {radius_m:.2f} m crop sphere; "
        "move the tool inside it"
    ),
    Say.FRAME_SKIPPED: "frame {frame} skipped: {reason}",
    Say.PROPOSAL_KEPT: "kept the proposed {roi} as an ROI; click the ear or drag the tool to label it",
}


def word(message: Message, templates: Mapping[Say, str]) -> str:
    """``message`` in the wording of ``templates`` (KeyError naming the kind if it has none)."""
    try:
        template = templates[message.kind]
    except KeyError:
        raise KeyError(f"no wording for the message kind {message.kind.value!r}") from None
    return template.format(**message.params)


def desktop_text(message: Message) -> str:
    """``message`` as the desktop app shows it."""
    return word(message, DESKTOP)
