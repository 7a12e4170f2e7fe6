"""The web shell both viser apps and the VR page stand on: the viser server with its HTTP hooks
and one ordered worker per browser (``shell``), the app server that binds, prints the URLs,
makes the TLS context and serves until a signal (``server``, ``tls``), the Origin / token gate
(``guard``), the check of every incoming message (``filter``) and the escaping and validators of
text and values (``security``). It imports no front end. Import the submodules directly."""
