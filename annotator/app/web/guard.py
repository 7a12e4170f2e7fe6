"""Who may connect to a web app: the Origin check against cross-site websocket
hijacking and the tokens a network bind needs, bound to annotator names where given.
:func:`secure_server` installs both (and :mod:`annotator.app.web.filter`) on a running server; see
docs/security.md."""

from __future__ import annotations

import asyncio
import hmac
import http
import inspect
import re
import secrets
from dataclasses import dataclass, field
from http.cookies import SimpleCookie
from typing import Any, Callable, Iterable, Mapping
from urllib.parse import parse_qs, urlsplit



from annotator.app.web.filter import MessageFilter, _websockets_server_of, filter_messages
from annotator.app.web.hosts import LOOPBACK_NAMES, WILDCARD_HOSTS, local_host
from annotator.app.web.security import RejectLog, SecurityConfigError, _plain
from annotator.labeling.validate import BadMessage, valid_name

__all__ = ["ServerGuard", "origin_key", "parse_token_args", "peer_of", "secure_server"]


# ---------------------------------------------------------------------------------------------
# Who may connect: Origin and tokens
# ---------------------------------------------------------------------------------------------

_TOKEN_RE = re.compile(r"^[A-Za-z0-9._~-]{16,256}$")


def _check_secret(secret: str, option: str) -> str:
    if not _TOKEN_RE.match(secret):
        raise SecurityConfigError(
            f"{option}: a token must be 16 to 256 characters of A-Z a-z 0-9 . _ ~ - "
            "(e.g. python -c 'import secrets; print(secrets.token_urlsafe(24))')"
        )
    return secret


def parse_token_args(values: Iterable[str]) -> tuple[dict[str, str], str | None]:
    """``--token`` values -> ({annotator name: secret}, one unbound secret or None).

    ``NAME=SECRET`` binds a secret to an annotator name (a session holding it writes only as
    NAME); a bare ``SECRET`` is one token not bound to a name (its sessions write as
    ``--annotator``). Names follow :func:`valid_name`; secrets are 16-256 URL-safe characters;
    a name or secret given twice, or more than one bare secret, is a SecurityConfigError."""
    named: dict[str, str] = {}
    bare: str | None = None
    seen: set[str] = set()
    for raw in values:
        if "=" in raw:
            name_part, secret = raw.split("=", 1)
            try:
                name = valid_name(name_part, "--token NAME")
            except BadMessage as exc:
                raise SecurityConfigError(str(exc)) from None
            if name in named:
                raise SecurityConfigError(f"--token: annotator {name!r} is given twice")
            _check_secret(secret, f"--token {name}=...")
        else:
            name, secret = None, raw
            _check_secret(secret, "--token")
            if bare is not None:
                raise SecurityConfigError("--token: more than one token without a NAME= (bind each to a name)")
        if secret in seen:
            raise SecurityConfigError("--token: the same secret is given twice")
        seen.add(secret)
        if name is None:
            bare = secret
        else:
            named[name] = secret
    return named, bare


def origin_key(origin: str) -> tuple[str, str, int] | None:
    """``scheme://host[:port]`` -> (scheme, lower-case host, port), None if not such an origin."""
    try:
        parts = urlsplit(origin.strip())
        host, port = parts.hostname, parts.port
    except ValueError:
        return None
    scheme = parts.scheme.lower()
    if scheme not in ("http", "https") or not host or parts.path not in ("", "/") or parts.query or parts.username:
        return None
    return scheme, host.lower(), port if port is not None else (443 if scheme == "https" else 80)


def _host_key(host_header: str, default_port: int) -> tuple[str, int] | None:
    """A ``Host`` header -> (lower-case host, port)."""
    key = origin_key("http://" + host_header.strip())
    if key is None:
        return None
    explicit = urlsplit("http://" + host_header.strip()).port
    return key[1], explicit if explicit is not None else default_port


@dataclass
class ServerGuard:
    """The Origin / token gate of one viser server (made by :func:`secure_server`).

    ``tokens`` maps each accepted secret to the annotator name it is bound to (None: unbound).
    ``refused`` counts the HTTP requests and handshakes turned away."""

    host: str
    port: int
    origins: frozenset[tuple[str, str, int]]
    tokens: dict[str, str | None] = field(repr=False)  # secrets: never in a repr or traceback
    token_required: bool = False
    log: RejectLog = field(default_factory=RejectLog)
    refused: int = 0
    messages: "MessageFilter | None" = None
    _server: Any = field(default=None, repr=False)

    @property
    def cookie_name(self) -> str:
        """The cookie that carries the token from the page to its websocket. Cookies are per
        host, not per port, so the port is in the name."""
        return f"annotator_token_{self.port}"

    # ---- tokens ------------------------------------------------------------------------------
    def _match(self, token: str | None) -> str | None:
        """The accepted secret equal to ``token`` (constant-time compare), else None."""
        if not token:
            return None
        try:
            given = token.encode("utf-8")
        except UnicodeError:  # undecodable header bytes: no token of ours
            return None
        found = None
        for secret in self.tokens:
            if hmac.compare_digest(secret.encode("utf-8"), given):
                found = secret
        return found

    def who(self, token: str | None) -> str | None:
        """The annotator name ``token`` is bound to; None for an unbound or unknown token (and
        on a server without tokens). A session whose token has a name writes only as that name;
        otherwise as the server's ``--annotator``."""
        secret = self._match(token)
        return None if secret is None else self.tokens[secret]

    def request_token(self, request: Any) -> str | None:
        """The token a websockets ``Request`` carries: ``?token=`` in its path, else the cookie."""
        query = parse_qs(urlsplit(request.path).query)
        if query.get("token"):
            return query["token"][0]
        for raw in request.headers.get_all("Cookie"):
            cookie = SimpleCookie()
            try:
                cookie.load(raw)
            except Exception:  # a malformed cookie header is no token
                continue
            if self.cookie_name in cookie:
                return cookie[self.cookie_name].value
        return None

    def token_of(self, client: Any) -> str | None:
        """The token the websocket of a connected ``viser.ClientHandle`` presented (None if none
        or the client is gone). Read it in ``server.on_client_connect``."""
        ws = getattr(self._server, "_websock_server", None)
        conn = getattr(ws, "_live_connections", {}).get(client.client_id)
        request = getattr(conn, "request", None)
        return None if request is None else self.request_token(request)

    def device_pixel_ratio(self, client: Any) -> float:
        """The device pixel ratio the page of a connected client renders at (``page.js`` pins
        it and says so in the ``annotator_dpr`` cookie, sent with the websocket handshake);
        1.0 where it said nothing (or nonsense). Camera image sizes are in device pixels."""
        ws = getattr(self._server, "_websock_server", None)
        conn = getattr(ws, "_live_connections", {}).get(client.client_id)
        request = getattr(conn, "request", None)
        for raw in request.headers.get_all("Cookie") if request is not None else ():
            cookie = SimpleCookie()
            try:
                cookie.load(raw)
                value = float(cookie["annotator_dpr"].value) if "annotator_dpr" in cookie else None
            except Exception:  # a malformed cookie says nothing
                continue
            if value is not None and 0.25 <= value <= 8.0:
                return value
        return 1.0

    def annotator_of(self, client: Any, default: str) -> str | None:
        """The name a connected client may write under: its token's bound name, else ``default``
        (the server's ``--annotator``); None when the client's connection is already gone (its
        token can no longer be read: give it no session)."""
        ws = getattr(self._server, "_websock_server", None)
        conn = getattr(ws, "_live_connections", {}).get(client.client_id)
        if getattr(conn, "request", None) is None:
            return None
        return self.who(self.request_token(conn.request)) or default

    @property
    def bound_names(self) -> frozenset[str]:
        """The annotator names tokens are bound to: reserved for their tokens' browsers."""
        return frozenset(n for n in self.tokens.values() if n)

    def check_default(self, default: str, option: str = "--annotator") -> None:
        """Refuse a default name that is bound to a token while browsers without a bound token
        (a bare ``--token``, or none needed) would write under it."""
        unbound = None in self.tokens.values() or not self.token_required
        if default in self.bound_names and unbound:
            raise SecurityConfigError(
                f"{option} {default!r} is bound to a token (--token {default}=...), but browsers with the unbound "
                f"token would label under it too: give {option} another name")

    def url(self, name: str | None = None, host: str | None = None, scheme: str = "http") -> str:
        """The URL to open: ``SCHEME://HOST:PORT/`` plus ``?token=`` (the token bound to ``name``,
        else the unbound one) where a token is needed. ``host`` defaults to the bound host, a
        wildcard bind shown as 127.0.0.1."""
        h = host or local_host(self.host)
        base = f"{scheme}://[{h}]:{self.port}/" if ":" in h else f"{scheme}://{h}:{self.port}/"
        if not self.token_required:
            return base
        secret = next((s for s, n in self.tokens.items() if n == name), None)
        if secret is None:
            raise KeyError(f"no token for {name!r}" if name else "no unbound token (every token is bound to a name)")
        return f"{base}?token={secret}"

    # ---- the hook ----------------------------------------------------------------------------
    def _origin_ok(self, origin: str, request: Any) -> bool:
        key = origin_key(origin)
        if key is None:
            return False
        if key in self.origins:
            return True
        if self.token_required:
            # Same origin as the page the browser loaded (the Host it asked for): a network bind
            # is reached under names we cannot list (LAN address, DNS name, a proxy). A DNS
            # rebinding page also passes this, but it holds no token (the cookie is not sent to
            # its host), so the token check below still stops it.
            host = _host_key(request.headers.get("Host", ""), key[2])
            return host is not None and host == (key[1], key[2])
        return False

    def refusal(self, request: Any) -> tuple[int, str] | None:
        """Why ``request`` (a websockets ``Request``) is refused, as (HTTP status, reason), or
        None when it may pass."""
        is_ws = request.headers.get("Upgrade", "").lower() == "websocket"
        if is_ws:
            origins = request.headers.get_all("Origin")
            # A browser always sends Origin on a websocket handshake (RFC 6455 4.1, Fetch), so a
            # missing one is not a page in a browser; it is a script or tool, which the Origin
            # check cannot stop anyway (it can send any Origin). Tokens are the defence there.
            if len(origins) > 1:
                return 403, "more than one Origin header"
            if origins and not self._origin_ok(origins[0], request):
                return 403, f"websocket from origin {_plain(origins[0], 100)!r}, not this server's page (see --allow-origin)"
        if self.token_required:
            token = self.request_token(request)
            if self._match(token) is None:
                what = "websocket" if is_ws else f"HTTP {_plain(urlsplit(request.path).path, 100)}"
                return 403, f"{what} {'with a wrong' if token else 'without a'} token"
        return None

    def process_request(self, original: Callable[..., Any] | None) -> Callable[..., Any]:
        """A websockets ``process_request`` hook (a coroutine) that refuses with 403 or
        delegates to ``original`` (viser's, or a chain around it such as
        ``annotator.app.web.shell.make_server``'s; plain or async), which serves the page and passes
        websocket upgrades through."""

        async def hook(connection: Any, request: Any) -> Any:
            why = self.refusal(request)
            if why is not None:
                self.refused += 1
                status, reason = why
                self.log.reject(peer_of(connection), "connection", reason)
                return connection.respond(http.HTTPStatus(status), "annotator: refused: " + reason +
                                          ". Open the URL that `annotator serve` printed.\n")
            response = original(connection, request) if original is not None else None
            if inspect.isawaitable(response):  # e.g. annotator.app.web.shell's hook chain
                response = await response
            if response is not None and hasattr(response, "headers"):
                # Nobody may frame the labeler's page (clickjacking); the token in the URL
                # goes into no Referer.
                response.headers["Content-Security-Policy"] = "frame-ancestors 'self'"
                response.headers["Referrer-Policy"] = "no-referrer"
                query = parse_qs(urlsplit(request.path).query)
                if self.token_required and query.get("token") and response.status_code == 200:
                    response.headers["Set-Cookie"] = (
                        f"{self.cookie_name}={query['token'][0]}; Path=/; HttpOnly; SameSite=Strict"
                    )
            return response

        hook.__annotator_guard__ = self  # type: ignore[attr-defined]
        return hook


def peer_of(connection: Any) -> str:
    """``HOST:PORT`` of a connection's peer (for log lines), ``?`` if unknown."""
    try:
        addr = connection.remote_address
        return f"{addr[0]}:{addr[1]}"
    except Exception:
        return "?"


def secure_server(
    server: Any,
    *,
    host: str | None = None,
    port: int | None = None,
    allow_origins: Iterable[str] = (),
    tokens: Mapping[str, str] | None = None,
    token: str | None = None,
    log: RejectLog | None = None,
    messages: bool = True,
) -> ServerGuard:
    """Guard a running ``viser.ViserServer``; call it right after creating the server, before
    adding any scene or GUI content. Returns the :class:`ServerGuard`.

    - Websocket handshakes with an ``Origin`` other than ``http(s)://{127.0.0.1, localhost,
      [::1], host}:port`` or one of ``allow_origins`` (e.g. ``https://label.example.org`` behind
      a proxy) get 403. Without ``Origin`` (not a browser) they pass this check.
    - A token is required on every HTTP request and websocket handshake when ``host`` is not
      one of ``LOOPBACK_NAMES``, or ``allow_origins`` is not empty (a proxy or tunnel in
      front), or any token is given: ``tokens`` {annotator name: secret}
      (see :func:`parse_token_args`) and / or one unbound ``token``; on a network bind with
      neither, an unbound token is generated with ``secrets``. It travels as ``?token=`` in the
      page URL (:meth:`ServerGuard.url`), then in an HttpOnly cookie to the websocket.

    - With ``messages`` (default), every incoming message is checked by a :class:`MessageFilter`
      (``guard.messages``) before viser handles it.

    ``host`` / ``port`` default to the server's bound ones. Connections accepted in the moment
    between creating the server and this call are dropped (their browsers reconnect and are
    checked)."""
    host = server.get_host() if host is None else host
    port = server.get_port() if port is None else port
    named = dict(tokens or {})
    for name, secret in named.items():
        _check_secret(secret, f"--token {name}=...")
    secret_to_name: dict[str, str | None] = {s: n for n, s in named.items()}
    if len(secret_to_name) != len(named):
        raise SecurityConfigError("--token: the same secret is given for two names")
    if token is not None:
        _check_secret(token, "--token")
        if token in secret_to_name:
            raise SecurityConfigError("--token: the unbound token equals a named one")
        secret_to_name[token] = None
    names = set(LOOPBACK_NAMES)
    if host not in WILDCARD_HOSTS:
        names.add(host.lower().strip("[]"))
    origins = {(scheme, h, port) for scheme in ("http", "https") for h in names}
    extra = list(allow_origins)
    for o in extra:
        key = origin_key(o)
        if key is None:
            raise SecurityConfigError(f"--allow-origin {o!r}: expected scheme://host[:port], e.g. https://label.example.org")
        origins.add(key)

    # Another origin means the page is reached some other way (a reverse proxy, a tunnel):
    # the loopback bind no longer says "this machine only", so a token is needed too.
    required = bool(secret_to_name) or host not in LOOPBACK_NAMES or bool(extra)
    if required and not secret_to_name:
        secret_to_name[secrets.token_urlsafe(24)] = None

    guard = ServerGuard(host=host, port=port, origins=frozenset(origins), tokens=secret_to_name,
                        token_required=required, log=log or RejectLog(), _server=server)
    ws_server = _websockets_server_of(server)
    if getattr(ws_server.process_request, "__annotator_guard__", None) is not None:
        raise RuntimeError("secure_server: this viser server is already guarded")
    if messages:
        guard.messages = filter_messages(server, guard.log)

    async def install() -> None:
        # On the server's own event loop, so no handshake can run between the two steps.
        original = ws_server.process_request
        if getattr(original, "__annotator_guard__", None) is not None:
            raise RuntimeError("secure_server: this viser server is already guarded")
        ws_server.process_request = guard.process_request(original)
        # Drop every connection that exists now, open or mid-handshake: none was checked.
        for connection in list(ws_server.handlers):
            connection.transport.abort()

    asyncio.run_coroutine_threadsafe(install(), server._websock_server._background_event_loop).result(timeout=10)
    return guard
