"""Host names: the one list of the names that mean "this machine only", the wildcard binds, the
default bind, and how a browser on this machine reaches a bind. Every server, guard, URL and
certificate takes them from here."""

from __future__ import annotations

import ipaddress

__all__ = [
    "DEFAULT_HOST",
    "LOCALHOST",
    "LOOPBACK_NAMES",
    "LOOPBACK_V4",
    "LOOPBACK_V6",
    "WILDCARD_HOSTS",
    "is_loopback_address",
    "local_host",
]

LOCALHOST = "localhost"
LOOPBACK_V4 = "127.0.0.1"
LOOPBACK_V6 = "::1"
#: Host names that mean "this machine only". A bind to anything else (0.0.0.0, a LAN address,
#: and also 127.0.0.2: it is not one of these names) counts as network use and needs a token.
LOOPBACK_NAMES = (LOOPBACK_V4, LOCALHOST, LOOPBACK_V6)
#: Binds to every interface (IPv4 and IPv6; empty: what the socket library takes as all).
WILDCARD_HOSTS = ("", "0.0.0.0", "::")
#: What every server binds unless told otherwise: this machine only.
DEFAULT_HOST = LOOPBACK_V4


def local_host(host: str) -> str:
    """The host a browser on this machine uses for a server bound to ``host``: a wildcard bind
    through loopback (IPv6 for an IPv6 wildcard), any other host as it is."""
    return {"": LOOPBACK_V4, "0.0.0.0": LOOPBACK_V4, "::": LOOPBACK_V6, "[::]": LOOPBACK_V6}.get(host, host)


def is_loopback_address(host: str) -> bool:
    """True for ``localhost`` and any loopback IP address (127.0.0.0/8, ::1, IPv4-mapped too): a
    bind that no other machine can reach, or a peer on this machine, whatever its name."""
    if host.lower() == LOCALHOST:
        return True
    try:
        ip = ipaddress.ip_address(host.split("%")[0])
    except ValueError:
        return False
    return (getattr(ip, "ipv4_mapped", None) or ip).is_loopback
