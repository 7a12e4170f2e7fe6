"""The web front ends on viser: the desktop labeling app (``labeling``, with ``camera``,
``editor``, ``frame_list``, ``agreement``, ``wording``), the review app (``review``,
``review_data``), the VR page (``vr``), what they share for drawing (``scene``, ``views``,
``palette``) and the web shell that serves them (``web``: the app server, the Origin/token gate,
the message filter, escaping, TLS). The labeling rules they draw live below, in
:mod:`annotator.labeling`. Import the submodules directly; this package imports nothing heavy."""
