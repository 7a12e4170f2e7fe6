"""The WebXR front end: a VR page (three.js) on the labeling session, served beside viser.

:class:`~annotator.app.vr.server.VRFrontEnd` serves it; :mod:`annotator.app.web.tls` makes the
self-signed certificate for ``--https``. See docs/vr.md.
"""

from annotator.app.vr.server import VRFrontEnd

__all__ = ["VRFrontEnd"]
