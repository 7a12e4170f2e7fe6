"""Limits of the VR port (private to :mod:`annotator.app.vr`): how many connections it holds, in
all and per client address, and how long a send may wait for a client that does not read.

A headset needs one websocket and a few page loads. Each websocket holds a session, a worker
thread and, while the client has not read it, up to one cloud (~3 MB for 512x424) of unsent data:
before these limits, 80 connections that never read grew the server from 77 to 483 MB with 85
threads. ``VRFrontEnd(limits=ConnectionLimits(...))`` overrides the defaults.
"""

from __future__ import annotations

import asyncio
from dataclasses import dataclass
from typing import Any

__all__ = ["ConnectionLimits", "SlowReader", "send_or_drop"]


class SlowReader(Exception):
    """A client did not read what it was sent in time; its connection was aborted."""


def _address(connection: Any) -> str:
    addr = getattr(connection, "remote_address", None)
    return str(addr[0]) if addr else "?"


@dataclass(frozen=True)
class ConnectionLimits:
    """``max_connections`` in all, ``max_per_address`` from one client address (beyond them a
    request gets 503), ``send_timeout_s``: a send (a cloud, a state) the client has not taken in
    this many seconds drops it."""

    max_connections: int = 64
    max_per_address: int = 16
    send_timeout_s: float = 15.0

    def over(self, server: Any, connection: Any) -> str | None:
        """Why ``connection`` (being handshaken on the websockets ``server``) is one too many, or
        None. Counts every connection the server holds, handshakes and page loads included (its
        ``handlers``; ``connections`` lists only open websockets), this one too."""
        conns = list(getattr(server, "handlers", None) or ())
        same = sum(1 for c in conns if _address(c) == _address(connection))
        if len(conns) > self.max_connections or same > self.max_per_address:
            return (f"too many connections ({same} from this address, {len(conns)} in all; limits "
                    f"{self.max_per_address} and {self.max_connections})")
        return None


async def send_or_drop(ws: Any, message: bytes | str, limits: ConnectionLimits, rejects: Any, who: str) -> None:
    """Send ``message``; when the client has not taken it within ``limits.send_timeout_s``,
    abort the connection (its unsent data and its thread are freed), log it on ``rejects`` and
    raise SlowReader."""
    try:
        await asyncio.wait_for(ws.send(message), limits.send_timeout_s)
    except asyncio.TimeoutError:
        ws.transport.abort()
        why = f"did not read for {limits.send_timeout_s:g} s: dropped"
        rejects.reject(who, "VR connection", why)
        raise SlowReader(why) from None
