"""annotator.app.web.server: the one app server of labeling, review and VR (docs/architecture.md):
the front ends stop in the reverse of their start order, each one even when another fails; the
printed URLs, one per person with that person's token; the exposure warning; the certificate's
host names. The serve loop itself is run by the CLI tests (test_app_labeling, test_review_app)
on real servers under SIGINT, SIGTERM and SIGHUP."""

from __future__ import annotations

import socket
from pathlib import Path

import pytest

from annotator.app.web.guard import ServerGuard, parse_token_args
from annotator.app.web.server import AppServer, Page, certificate_hosts, people, warn_if_exposed
from annotator.store import LabelStore
from toy_frames import make_store


def _guard(*tokens: str, host: str = "127.0.0.1") -> ServerGuard:
    named, bare = parse_token_args(tokens)
    secrets = {s: n for n, s in named.items()} | ({bare: None} if bare else {})
    return ServerGuard(host=host, port=8080, origins=frozenset(), tokens=secrets,
                       token_required=bool(secrets) or host not in ("127.0.0.1", "localhost", "::1"))


class _FrontEnd:
    def __init__(self, name: str, stopped: list[str], fail: bool = False) -> None:
        self.name, self.stopped, self.fail = name, stopped, fail

    def stop(self) -> None:
        self.stopped.append(self.name)
        if self.fail:
            raise RuntimeError(f"{self.name} failed to stop")


def test_front_ends_stop_last_started_first_and_all_of_them(tmp_path: Path) -> None:
    """The store (added first) closes last, after the desktop app and the VR page, which stops
    first; a failing stop does not skip the others and its error is raised afterwards; a second
    stop does nothing."""
    path = tmp_path / "s.h5"
    make_store(path, 1)
    stopped: list[str] = []
    srv = AppServer("127.0.0.1")
    store = LabelStore(path)
    srv.add(store, stop=lambda: (stopped.append("store"), store.close()))
    desk = srv.add(_FrontEnd("desktop", stopped))
    assert desk.name == "desktop"  # add returns the front end
    srv.add(_FrontEnd("vr", stopped, fail=True))
    with pytest.raises(RuntimeError, match="vr failed"):
        srv.stop()
    assert stopped == ["vr", "desktop", "store"]
    srv.stop()
    assert stopped == ["vr", "desktop", "store"]
    with LabelStore(path):  # closed: it opens again (the lock is free)
        pass


def test_leaving_the_block_on_an_error_stops_what_started() -> None:
    stopped: list[str] = []
    with pytest.raises(OSError):
        with AppServer("127.0.0.1") as srv:
            srv.add(_FrontEnd("desktop", stopped))
            raise OSError("the VR port is taken")
    assert stopped == ["desktop"]


def test_one_url_per_person_then_the_unbound_one(capsys: pytest.CaptureFixture[str]) -> None:
    alice, bob, spare = "alices-secret-0123456789", "bobs-secret-0123456789ab", "unbound-secret-0123456789"
    pages = [Page(lambda n: f"desk:{n}", "{name}: open {url}", "open {url} in a browser"),
             Page(lambda n: f"vr:{n}", "{name}: VR {url}", "VR: {url}")]
    cases = [
        ((), [], True, ["open desk:None in a browser", "VR: vr:None"]),
        ((f"bob={bob}", f"alice={alice}"), ["alice", "bob"], False,
         ["alice: open desk:alice", "alice: VR vr:alice", "bob: open desk:bob", "bob: VR vr:bob"]),
        ((f"alice={alice}", spare), ["alice"], True,
         ["alice: open desk:alice", "alice: VR vr:alice", "open desk:None in a browser", "VR: vr:None"]),
    ]
    for tokens, names, unbound, lines in cases:
        guard = _guard(*tokens)
        assert people(guard) == (names, unbound), tokens
        AppServer("127.0.0.1").announce(guard, pages)
        assert capsys.readouterr().out.splitlines() == lines, tokens
    AppServer("127.0.0.1").announce(_guard(), [Page(lambda n: "x", "{name}: open {url}")])  # no unbound line
    assert capsys.readouterr().out == ""


def test_real_urls_carry_each_persons_token() -> None:
    alice = "alices-secret-0123456789"
    guard = _guard(f"alice={alice}", host="0.0.0.0")
    assert guard.url("alice") == f"http://127.0.0.1:8080/?token={alice}"
    assert guard.url("alice", host="localhost", scheme="https") == f"https://localhost:8080/?token={alice}"
    with pytest.raises(KeyError, match="no unbound token"):
        guard.url()


def test_the_warning_is_for_network_binds_only(capsys: pytest.CaptureFixture[str]) -> None:
    for host in ("127.0.0.1", "localhost", "::1"):
        AppServer(host)
        assert capsys.readouterr().err == "", host
    warn_if_exposed("0.0.0.0")
    err = capsys.readouterr().err
    assert "binding 0.0.0.0" in err and "reachable from the network" in err and "token" in err


def test_certificate_hosts() -> None:
    assert certificate_hosts("127.0.0.1") == [] and certificate_hosts("::1") == []
    assert certificate_hosts("192.168.1.20") == ["192.168.1.20"]
    names = certificate_hosts("0.0.0.0")
    assert socket.gethostname() in names and not any(n.startswith("127.") for n in names)
