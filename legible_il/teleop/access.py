"""Who may reach the teleop panel: a random token in the printed URL, and the Host and Origin
of every request checked before viser answers it.

A browser lets any web page open a websocket to any address, the operator's own loopback
included (cross-site websocket hijacking), and a name the attacker controls can be made to
resolve to 127.0.0.1 (DNS rebinding). Either would let a page in the operator's browser
become the driver or press stop. So every HTTP request and every websocket handshake must:

- name this machine in ``Host``: an IP address, ``localhost``, the bound host or this
  machine's host name (a rebound attacker's name is refused);
- come from the panel's own page when it carries an ``Origin`` (browsers always send one on
  a websocket): the origin must be ``http(s)://`` + ``Host``;
- carry the token: ``?token=...`` (the printed URL), or the cookie the page's first load
  sets from it (``HttpOnly``, ``SameSite=Strict``, one per port), which the browser then
  sends with the websocket handshake and every asset, as Jupyter does.

Anything else gets 403 before viser serves a byte or opens a connection. viser 1.x has no
hook for this: it hands its own ``process_request`` to ``websockets.asyncio.server.serve``;
:func:`serve_panel` wraps that one call while viser starts, and refuses to serve at all if
viser did not go through it (tests/test_access.py pins it).
"""

from __future__ import annotations

import contextlib
import hmac
import http
import inspect
import io
import ipaddress
import secrets
import socket
import threading
from collections.abc import Awaitable, Callable
from typing import Any
from urllib.parse import parse_qs, urlsplit

import viser

__all__ = ["COOKIE_PREFIX", "AccessGuard", "new_token", "panel_url", "serve_panel"]

COOKIE_PREFIX = "legible_il_panel_"
"""The token cookie's name, followed by the panel's port (cookies ignore ports)."""

_SERVE_LOCK = threading.Lock()

ProcessRequest = Callable[[Any, Any], Any]


def new_token() -> str:
    """A fresh random access token (192 bits, hex)."""
    return secrets.token_hex(24)


def _split_host(value: str) -> tuple[str, str]:
    """``Host`` header -> (lower-case name without brackets or trailing dot, port or '')."""
    value = value.strip().lower()
    if value.startswith("["):  # [::1]:8080
        name, _, rest = value[1:].partition("]")
        return name, rest.removeprefix(":")
    name, sep, port = value.rpartition(":")
    if not sep or not port.isdigit():
        name, port = value, ""
    return name.rstrip("."), port


def _is_ip(name: str) -> bool:
    try:
        ipaddress.ip_address(name)
    except ValueError:
        return False
    return True


class AccessGuard:
    """Checks each request to the panel (see the module's docstring); the constructor only
    stores."""

    def __init__(self, token: str, host: str) -> None:
        if len(token) < 16:
            raise ValueError("the panel's access token must be at least 16 characters")
        self.token = token
        names = {"localhost", socket.gethostname().lower()}
        if not _is_ip(host):
            names.add(host.lower().rstrip("."))
        self.names = frozenset(names)
        """Host names (besides IP addresses) this machine answers to."""
        self.installed = False
        """Whether viser's server went through :meth:`wrap` (see :func:`serve_panel`)."""
        self.refused: list[str] = []
        """Why each refused request was refused, in order."""

    def refusal(self, path: str, headers: Any) -> tuple[str | None, bool]:
        """(why the request is refused, or None; whether the token came in the query)."""
        hosts = headers.get_all("Host")
        if len(hosts) != 1:
            return "the request must name this machine in one Host header", False
        host_header = hosts[0].strip()
        name, port = _split_host(host_header)
        if not (_is_ip(name) or name in self.names):
            return (
                f"Host {host_header!r} is not this machine's address (a rebound name?); open "
                "the panel by IP address or localhost",
                False,
            )
        origins = headers.get_all("Origin")
        if origins:
            origin = urlsplit(origins[0].strip().lower())
            if (
                len(origins) != 1
                or origin.scheme not in ("http", "https")
                or origin.netloc != host_header.lower()
            ):
                return (
                    f"a page from another site (Origin {origins[0]!r}) may not use the panel",
                    False,
                )
        query = parse_qs(urlsplit(path).query).get("token", [])
        if any(hmac.compare_digest(t.encode(), self.token.encode()) for t in query):
            return None, True
        cookie = f"{COOKIE_PREFIX}{port or '80'}"
        for value in headers.get_all("Cookie"):
            for part in value.split(";"):
                key, _, given = part.strip().partition("=")
                if key == cookie and hmac.compare_digest(given.encode(), self.token.encode()):
                    return None, False
        return (
            "this address needs the panel's access token: open the URL that "
            "`legible-il record` printed (it ends in ?token=...)",
            False,
        )

    def _cookie(self, headers: Any) -> str:
        _, port = _split_host(headers.get_all("Host")[0])
        return f"{COOKIE_PREFIX}{port or '80'}={self.token}; Path=/; HttpOnly; SameSite=Strict"

    def wrap(self, inner: ProcessRequest | None) -> ProcessRequest:
        """A websockets ``process_request`` that refuses (403) what :meth:`refusal` refuses
        and hands the rest to ``inner`` (viser's, which serves its page's files); a page
        loaded with the token in its query also gets the token's cookie."""
        self.installed = True

        def finish(response: Any, headers: Any, from_query: bool) -> Any:
            if response is not None:  # an HTTP answer (None: the websocket handshake)
                response.headers["Referrer-Policy"] = "no-referrer"  # the URL holds the token
                response.headers["X-Frame-Options"] = "DENY"
                if from_query and response.status_code == http.HTTPStatus.OK:
                    response.headers["Set-Cookie"] = self._cookie(headers)
            return response

        def process_request(connection: Any, request: Any) -> Any:
            why, from_query = self.refusal(request.path, request.headers)
            if why is not None:
                self.refused.append(why)
                return connection.respond(http.HTTPStatus.FORBIDDEN, f"legible-il panel: {why}\n")
            response = inner(connection, request) if inner is not None else None
            if inspect.isawaitable(response):
                pending: Awaitable[Any] = response

                async def later() -> Any:
                    return finish(await pending, request.headers, from_query)

                return later()
            return finish(response, request.headers, from_query)

        return process_request


def panel_url(host: str, port: int, token: str) -> str:
    """The panel's address, with its access token (a tab without it is refused)."""
    try:  # a wildcard bind is reached as localhost from this machine
        wildcard = ipaddress.ip_address(host).is_unspecified
    except ValueError:  # a host name
        wildcard = False
    shown = "localhost" if wildcard else f"[{host}]" if ":" in host else host
    return f"http://{shown}:{port}/?token={token}"


def serve_panel(
    host: str,
    port: int,
    guard: AccessGuard,
    page: Callable[[ProcessRequest | None], ProcessRequest] | None = None,
) -> viser.ViserServer:
    """A viser server on ``host:port`` whose every request passes ``guard`` first (and,
    once passed, ``page``'s wrapping of viser's own handler, if given).

    viser builds its websockets server inside ``ViserServer()`` (which returns once it
    serves), through ``websockets.asyncio.server.serve``; that name is wrapped for the
    duration, under a lock, and restored. If viser stops going through it, the guard is
    never installed and this refuses to serve rather than serve unchecked.
    """
    import websockets.asyncio.server as ws_server

    original = ws_server.serve

    def serve(*args: Any, **kwargs: Any) -> Any:
        inner = kwargs.get("process_request")
        kwargs["process_request"] = guard.wrap(page(inner) if page is not None else inner)
        return original(*args, **kwargs)

    with _SERVE_LOCK:
        ws_server.serve = serve  # type: ignore[misc]
        try:
            # viser prints its address on stdout, without the token (refused if opened), and
            # stdout is the command's JSON: the panel prints its own URL instead.
            with contextlib.redirect_stdout(io.StringIO()):
                server = viser.ViserServer(host=host, port=port, verbose=False)
        finally:
            ws_server.serve = original  # type: ignore[misc]
    if not guard.installed:
        server.stop()
        raise RuntimeError(
            "viser no longer serves through websockets.asyncio.server.serve, so the panel "
            "cannot check who connects; refusing to serve (see legible_il/teleop/access.py)"
        )
    return server
