"""The VR page's wording of the session's messages: a headset has a trigger, a grip, the A/B/X/Y
buttons and two thumbsticks, never a mouse or a keyboard, so no message speaks of clicks,
drags or keys. The controls named here are the page's (``src/main.js``, docs/vr.md)."""

from __future__ import annotations

from annotator.labeling.state import Message, Say
from annotator.app.wording import DESKTOP, word

__all__ = ["VR", "vr_text"]

_SAME = (  # kinds whose desktop wording names no control
    Say.OUTSIDE_CROP, Say.NONE_LEFT, Say.BAD_POSE, Say.POSE_TOO_FAR, Say.COMMENT_REFUSED, Say.SAVED,
    Say.NOTHING_TO_SAVE_UNCHANGED, Say.MARK_REFUSED, Say.MARKED, Say.ROI_REMOVED, Say.NOT_DELETED,
    Say.NO_SUCH_ROI, Say.LABELING_AS, Say.NOTHING_TO_UNDO, Say.UNDID, Say.NOTHING_TO_REDO, Say.REDID,
    Say.NO_SUGGESTION, Say.SUGGESTION_ACCEPTED, Say.NOT_SAVED_OUTSIDE_CROP, Say.FRAME_SKIPPED,
)

#: Say kind -> template (str.format with the message's params).
VR: dict[Say, str] = {
    **{k: DESKTOP[k] for k in _SAME},
    Say.BAD_RAY: "ignored a malformed controller ray ({why})",
    Say.ROI_ADDED: "added {roi}; P0 where the ray met the cloud",
    Say.NO_SELECTION: "select an ROI first (right thumbstick left / right)",
    Say.PICK_NOTHING_AHEAD: "the controller's ray meets no cloud point: nothing moved",
    Say.PICK_MISSED: (
        "the ray missed the cloud (nearest point {miss_mm:.0f} mm from it, more than "
        "{spacings:g} point spacings = {tol_mm:.1f} mm): nothing moved"
    ),
    Say.PROPOSAL_KEPT: "kept the proposed {roi} as an ROI; grab the tool or aim at the ear and pull the trigger to label it",
    Say.NO_ROI_TO_MOVE: "no ROI on this frame: aim at an ear and pull the trigger to add one",
    Say.NOTHING_TO_SAVE_NO_ROI: "nothing to save: this frame has no ROI yet (aim at an ear and pull the trigger)",
    Say.SUGGESTION_NOT_ACCEPTED: (
        "nothing saved: {roi} shows {model}'s suggestion: pull the trigger to accept it, "
        "or grab the scissors (grip) and move them"
    ),
    Say.NOT_PLACED: "nothing saved: place the tool on {roi} first (grab the scissors with the grip)",
    Say.NO_ROI_SELECTED: "no ROI selected: select one with the right thumbstick",
    Say.UNSURE_NEEDS_PLANE: "not marked unsure: place the tool on {roi} first (grip), or mark it skip (Y)",
    Say.LABEL_DELETED: "deleted your label of {roi} (pressing the right thumbstick undoes it)",
    Say.ADD_ROI_ARMED: "aim at the cloud and pull the trigger to place the new ROI",
    Say.SUGGESTION_MOVED: "{roi}: you moved the suggested tool: the trigger saves your plane",
    Say.DRAG_MOVED_P0: "that grab moved P0 of {roi} by {mm:.0f} mm (pressing the right thumbstick undoes it)",
}


def vr_text(message: Message) -> str:
    """``message`` as the VR panel shows it."""
    return word(message, VR)
