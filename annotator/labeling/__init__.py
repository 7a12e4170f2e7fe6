"""The labeling rules, free of any UI: what a labeling session shows, what a click, a drag, a
save or an undo does, and what is written to the store. The front ends (the desktop app
:mod:`annotator.app.labeling`, the VR page :mod:`annotator.app.vr`) only draw a session's state
and turn their events into its calls; scripts and tests drive it the same way.

Modules: ``workspace`` (:class:`LabelingWorkspace`, the store side shared by every session of a
server: frame order, ROI and label indices, the frame cache), ``session``
(:class:`LabelingSession`, one labeler's rules), ``state`` (:class:`SessionState`, what a front
end draws, and the :class:`Say` kinds of its messages), ``undo`` (the session's undo / redo
history), ``suggestions`` (a model's starting planes as the session shows them), ``frames``
(prepared frames and their cache), ``picking`` (which point a click ray means), ``validate``
(annotator names and comments). Nothing here imports viser, torch, matplotlib or websockets.
"""

from annotator.labeling.session import LabelingSession
from annotator.labeling.state import Message, Say, SessionState
from annotator.labeling.workspace import LabelingWorkspace

__all__ = ["LabelingSession", "LabelingWorkspace", "Message", "Say", "SessionState"]
