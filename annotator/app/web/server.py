"""One app server for the front ends of a process (labeling with its VR page, or review).

:class:`AppServer` prints the exposure warning of a network bind, holds the front ends in the
order they started, prints one URL per person (each carrying that person's token), serves until
SIGINT (Ctrl+C), SIGTERM or SIGHUP, and then stops the front ends in the reverse of their start
order: what started later leans on what started earlier (the VR page on the desktop app's
workspace, an app on its store), so every session autosaves into a store that is still open.
:func:`tls_context` makes the context of ``--https`` (a self-signed certificate, :mod:`.tls`).

    with AppServer(host) as srv:                       # the warning, if host is not loopback
        desk = srv.add(LabelingApp(...))               # stopped last (it closes the store)
        vr = srv.add(VRFrontEnd(...).start())          # stopped first
        srv.announce(desk.guard, [Page(desk.url, "{name}: open {url}", "open {url}")])
        srv.serve(desk.server)                         # returns once stopped

Leaving the ``with`` block (an error while starting, or after :meth:`AppServer.serve`) stops
whatever had started.
"""

from __future__ import annotations

import os
import signal
import sys
from contextlib import ExitStack
from dataclasses import dataclass
from typing import Any, Callable, Sequence, TypeVar

from annotator.app.web.hosts import LOOPBACK_NAMES, WILDCARD_HOSTS

__all__ = ["AppServer", "Page", "certificate_hosts", "people", "serve_until_stopped", "tls_context", "warn_if_exposed"]

T = TypeVar("T")


def warn_if_exposed(host: str) -> None:
    """Print a warning on stderr when ``host`` is not loopback: the app is then on the network."""
    if host not in LOOPBACK_NAMES:
        print(
            f"annotator: warning: binding {host}: the app is reachable from the network, over plain "
            "http. Every page and websocket needs the token in the printed URL (--token NAME=SECRET "
            "binds a name to a token); put TLS in front (docs/security.md) or use an SSH tunnel "
            "(ssh -L 8080:localhost:8080 ...) instead.",
            file=sys.stderr,
        )


def certificate_hosts(host: str) -> list[str]:
    """The names a headset may use for this machine, beyond the loopback ones: the bound host,
    or for a wildcard bind this machine's name and the address it resolves to."""
    import socket

    if host in LOOPBACK_NAMES:
        return []
    if host not in WILDCARD_HOSTS:
        return [host]
    names = [socket.gethostname()]
    try:
        names.append(socket.gethostbyname(names[0]))
    except OSError:
        pass
    return [n for n in dict.fromkeys(names) if n and not n.startswith("127.")]


def tls_context(host: str, *, regenerate: bool = False) -> Any:
    """The server ``ssl.SSLContext`` of ``--https`` for a bind on ``host``: the kept self-signed
    certificate when it is good and covers the host's names (``regenerate``: a new one anyway),
    its path printed so the user knows what the headset's browser will ask to accept."""
    from annotator.app.web.tls import self_signed_certificate, server_ssl_context

    cert, key = self_signed_certificate(hosts=certificate_hosts(host), force=regenerate)
    print(f"annotator: --https: self-signed certificate {cert} (accept it once in the headset's browser)", flush=True)
    return server_ssl_context(cert, key)


def people(guard: Any) -> tuple[list[str], bool]:
    """Whom a :class:`~annotator.app.web.guard.ServerGuard` lets in, for printing URLs: the names
    its tokens bind (sorted; one URL each, with its token) and whether an unbound URL opens the
    app too (no token needed, no names, or a token bound to no name)."""
    names = sorted({n for n in guard.tokens.values() if n})
    unbound = not names or None in guard.tokens.values() or not guard.token_required
    return names, unbound


@dataclass(frozen=True)
class Page:
    """How one front end's URL is printed. ``url(name)``: its URL with the token bound to
    ``name`` (None: the unbound one). ``named`` / ``unbound``: the line for a person / for the
    unbound URL, formats with ``{name}`` and ``{url}`` (``unbound`` None: no such line)."""

    url: Callable[[str | None], str]
    named: str
    unbound: str | None = None


class AppServer:
    """The front ends served by this process on ``host``, stopped in the reverse of the order
    :meth:`add` got them (see the module docstring). Constructing one prints the exposure
    warning when ``host`` is not loopback."""

    def __init__(self, host: str) -> None:
        self.host = host
        self._stops = ExitStack()
        warn_if_exposed(host)

    def add(self, front_end: T, stop: Callable[[], Any] | None = None) -> T:
        """Hold ``front_end`` (started; ``stop`` defaults to its ``stop()``, which autosaves its
        sessions) so that it is stopped before everything added earlier. Returns it."""
        self._stops.callback(stop if stop is not None else front_end.stop)  # type: ignore[attr-defined]
        return front_end

    def announce(self, guard: Any, pages: Sequence[Page]) -> None:
        """Print each person's line of every page (:func:`people` of ``guard``), then the unbound
        lines where an unbound URL opens the app."""
        names, unbound = people(guard)
        for name in names:
            for page in pages:
                print(page.named.format(name=name, url=page.url(name)), flush=True)
        if unbound:
            for page in pages:
                if page.unbound is not None:
                    print(page.unbound.format(url=page.url(None)), flush=True)

    def serve(self, server: Any, ready: Callable[[], None] | None = None) -> None:
        """Serve until a signal (:func:`serve_until_stopped` on the viser ``server``), then
        :meth:`stop`. Call from the main thread."""
        serve_until_stopped(server, self.stop, ready)

    def stop(self) -> None:
        """Stop every front end, the last added first; each one's stop runs even when a later
        one's failed (that error is raised afterwards). A second call does nothing."""
        self._stops.close()

    def __enter__(self) -> "AppServer":
        return self

    def __exit__(self, *exc: object) -> None:
        self.stop()


def serve_until_stopped(server: Any, stop: Callable[[], None], ready: Callable[[], None] | None = None) -> None:
    """Block until SIGINT (Ctrl+C), SIGTERM (``kill``, ``docker stop``, systemd) or SIGHUP (the
    terminal or ssh session closed), then call ``stop`` (the apps autosave there). ``ready`` runs
    once the signals are handled (say "serving" there, so nobody signals too early). Call from
    the main thread."""
    hung_up = []

    def on_signal(signum: int, frame: Any) -> None:
        if signum == signal.SIGHUP:
            hung_up.append(signum)
        raise KeyboardInterrupt

    stops = (signal.SIGTERM, signal.SIGHUP)
    previous = {sig: signal.signal(sig, on_signal) for sig in stops}
    try:
        if ready is not None:
            ready()
        server.sleep_forever()
    except KeyboardInterrupt:
        pass
    finally:
        for sig in stops:  # a second signal must not cut the autosave short
            signal.signal(sig, signal.SIG_IGN)
        if hung_up:
            _detach_closed_terminal()
        try:
            stop()
        finally:
            for sig, old in previous.items():
                signal.signal(sig, old)


def _detach_closed_terminal() -> None:
    """After SIGHUP a write to the closed terminal fails (EIO) and would abort the autosave:
    point stdout and stderr that are terminals at /dev/null (pipes and files stay)."""
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        for fd in (1, 2):
            try:
                if os.isatty(fd):
                    os.dup2(devnull, fd)
            except OSError:
                pass
    finally:
        os.close(devnull)
