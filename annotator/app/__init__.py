"""The front ends: the desktop labeling app (``labeling``, with ``frame_list`` and
``agreement``), the review app (``review``, over the UI-free ``review_data``) and the WebXR page
(``vr``); the labeling rules they share (``session``, ``workspace``, ``state``, ``frames``,
``tool``); what they draw with (``scene``, ``editor``, ``views``, ``camera``, ``palette``,
``wording``); and the web shell that serves them (``web``: server, gate, message filter,
escaping). Import the submodules directly; this package imports nothing heavy."""
