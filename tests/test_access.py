"""Who may reach the panel (legible_il.teleop.access): a real viser server behind the guard,
real websocket handshakes (the websockets client, and raw HTTP for a forged Host), and a real
Chromium: a page from another site, a rebound name and a URL without the token are refused
with 403 before they get a page or a connection; the token URL works."""

from __future__ import annotations

import http.client
import http.server
import os
import socket
import threading
import urllib.error
import urllib.request
from collections.abc import Iterator
from types import SimpleNamespace

import pytest
import viser
import websockets.exceptions
from playwright.sync_api import sync_playwright
from test_panel import CHROMIUM, FLAGS, PAGE_TIMEOUT, TIMEOUT
from websockets.sync.client import connect

from legible_il.teleop.access import COOKIE_PREFIX, AccessGuard, new_token, serve_panel

PROTOCOL = f"viser-v{viser.__version__}"


def free_port(host: str = "127.0.0.1") -> int:
    with socket.socket() as s:
        s.bind((host, 0))
        return s.getsockname()[1]


@pytest.fixture
def guarded() -> Iterator[SimpleNamespace]:
    guard = AccessGuard(new_token(), "127.0.0.1")
    server = serve_panel("127.0.0.1", free_port(), guard)
    server.gui.add_button("Drive")  # something a connected page shows
    port = server.get_port()
    try:
        yield SimpleNamespace(server=server, guard=guard, port=port, token=guard.token)
    finally:
        server.stop()


def handshake(port: int, path: str = "/", **headers: str) -> int:
    """The status of a raw websocket upgrade request (headers as given, Host included)."""
    conn = http.client.HTTPConnection("127.0.0.1", port, timeout=TIMEOUT)
    try:
        conn.request(
            "GET",
            path,
            headers={
                "Upgrade": "websocket",
                "Connection": "Upgrade",
                "Sec-WebSocket-Key": "dGhlIHNhbXBsZSBub25jZQ==",
                "Sec-WebSocket-Version": "13",
                "Sec-WebSocket-Protocol": PROTOCOL,
                **{k.replace("_", "-"): v for k, v in headers.items()},
            },
        )
        return conn.getresponse().status
    finally:
        conn.close()


def refused_status(uri: str, **kw) -> int:
    with (
        pytest.raises(websockets.exceptions.InvalidStatus) as err,
        connect(uri, subprotocols=[PROTOCOL], open_timeout=TIMEOUT, **kw),  # type: ignore[list-item]
    ):
        pass
    return err.value.response.status_code


def test_websocket_without_the_token_from_another_site_or_by_a_rebound_name_is_refused(guarded):
    port, token = guarded.port, guarded.token
    own = f"http://127.0.0.1:{port}"
    # No token, a wrong one, or the right one from a page of another site: 403.
    assert refused_status(f"ws://127.0.0.1:{port}/", origin=own) == 403
    assert refused_status(f"ws://127.0.0.1:{port}/?token=x{token[1:]}", origin=own) == 403
    for foreign in ("http://evil.example", f"http://127.0.0.1:{port + 1}", "null"):
        assert refused_status(f"ws://127.0.0.1:{port}/?token={token}", origin=foreign) == 403
    # DNS rebinding: the browser sends the attacker's name as Host (and as Origin).
    rebound = f"rebind.example:{port}"
    assert handshake(port, f"/?token={token}", Host=rebound, Origin=f"http://{rebound}") == 403
    assert handshake(port, f"/?token={token}", Host=rebound) == 403
    assert len(guarded.guard.refused) == 7
    assert any("Host 'rebind.example" in why for why in guarded.guard.refused)
    assert any("another site" in why for why in guarded.guard.refused)
    assert not guarded.server.get_clients()  # none of them ever became a client

    # The token, in the query or in the page's cookie, from the panel's own origin: accepted.
    assert handshake(port, f"/?token={token}", Host=f"127.0.0.1:{port}", Origin=own) == 101
    with connect(
        f"ws://localhost:{port}/", origin=f"http://localhost:{port}",  # type: ignore[arg-type]
        subprotocols=[PROTOCOL],  # type: ignore[list-item]
        additional_headers={"Cookie": f"other=1; {COOKIE_PREFIX}{port}={token}"},
        open_timeout=TIMEOUT,
    ) as ws:  # fmt: skip
        assert ws.recv(timeout=TIMEOUT)  # viser's first message
    # A cookie for another port (another panel on this machine) is not this panel's token.
    assert (
        refused_status(
            f"ws://127.0.0.1:{port}/",
            origin=own,
            additional_headers={"Cookie": f"{COOKIE_PREFIX}{port + 1}={token}"},
        )
        == 403
    )


def test_the_page_itself_needs_the_token_and_its_first_load_sets_the_cookie(guarded):
    port, token = guarded.port, guarded.token
    with pytest.raises(urllib.error.HTTPError) as err:
        urllib.request.urlopen(f"http://127.0.0.1:{port}/", timeout=TIMEOUT)
    assert err.value.code == 403 and b"?token=" in err.value.read()
    with urllib.request.urlopen(f"http://127.0.0.1:{port}/?token={token}", timeout=TIMEOUT) as r:
        assert r.status == 200 and b"<html" in r.read(2000).lower()
        cookie = r.headers["Set-Cookie"]
        assert r.headers["Referrer-Policy"] == "no-referrer"
    assert cookie.startswith(f"{COOKIE_PREFIX}{port}={token};")
    assert "HttpOnly" in cookie and "SameSite=Strict" in cookie
    request = urllib.request.Request(
        f"http://127.0.0.1:{port}/", headers={"Cookie": cookie.split(";")[0]}
    )
    with urllib.request.urlopen(request, timeout=TIMEOUT) as r:
        assert r.status == 200 and "Set-Cookie" not in r.headers
    # The page by a rebound name, even with the token: refused.
    conn = http.client.HTTPConnection("127.0.0.1", port, timeout=TIMEOUT)
    conn.request("GET", f"/?token={token}", headers={"Host": f"rebind.example:{port}"})
    assert conn.getresponse().status == 403
    conn.close()


def test_every_host_gets_a_token_and_names_are_checked():
    with pytest.raises(ValueError, match="16 characters"):
        AccessGuard("", "0.0.0.0")
    guard = AccessGuard(new_token(), "0.0.0.0")
    assert new_token() != guard.token and len(guard.token) == 48
    headers = websockets.datastructures.Headers
    for host, ok in (
        ("192.168.1.20:8080", True),
        ("[::1]:8080", True),
        ("LOCALHOST:8080", True),
        (f"{socket.gethostname()}:8080", True),
        ("evil.example:8080", False),
        ("localhost.evil.example:8080", False),
    ):
        why, _ = guard.refusal(f"/?token={guard.token}", headers({"Host": host}))
        assert (why is None) is ok, (host, why)
    why, _ = guard.refusal("/", headers({"Host": "192.168.1.20:8080"}))
    assert why is not None and "token" in why


def test_the_panel_refuses_to_serve_unchecked_if_viser_bypasses_the_hook(monkeypatch):
    import viser.infra._infra as infra
    import websockets.asyncio.server as ws_server

    # viser reaching websockets' serve some other way than the module attribute wrapped.
    bypass = SimpleNamespace(
        asyncio=SimpleNamespace(server=SimpleNamespace(serve=ws_server.serve)),
        exceptions=websockets.exceptions,
        datastructures=websockets.datastructures,
    )
    monkeypatch.setattr(infra, "websockets", bypass)
    guard = AccessGuard(new_token(), "127.0.0.1")
    port = free_port()
    with pytest.raises(RuntimeError, match="refusing to serve"):
        serve_panel("127.0.0.1", port, guard)
    with socket.socket() as s:  # the port was let go
        s.bind(("127.0.0.1", port))


class _Attacker(http.server.BaseHTTPRequestHandler):
    """A page of another site that opens a websocket to the panel (with the right token)."""

    target = ""

    def do_GET(self) -> None:
        body = (
            "<html><body><p id=s>pending</p><script>"
            f"const ws = new WebSocket({self.target!r}, [{PROTOCOL!r}]);"
            "ws.onopen = () => { document.getElementById('s').textContent = 'OPEN'; };"
            "ws.onclose = () => { if (document.getElementById('s').textContent !== 'OPEN')"
            " document.getElementById('s').textContent = 'REFUSED'; };"
            "</script></body></html>"
        ).encode()
        self.send_response(200)
        self.send_header("Content-Type", "text/html")
        self.send_header("Content-Length", str(len(body)))
        self.end_headers()
        self.wfile.write(body)

    def log_message(self, format: str, *args: object) -> None:
        pass


def test_in_chromium_the_token_url_connects_and_other_sites_or_names_are_refused(guarded):
    if not os.path.exists(CHROMIUM):
        pytest.skip(f"{CHROMIUM} is missing: scripts/setup.sh installs Debian's chromium")
    port, token = guarded.port, guarded.token
    _Attacker.target = f"ws://127.0.0.1:{port}/?token={token}"
    evil = http.server.ThreadingHTTPServer(("127.0.0.1", 0), _Attacker)
    threading.Thread(target=evil.serve_forever, daemon=True).start()
    # rebind.test resolves to this machine, as a DNS rebinding attack makes it.
    args = [*FLAGS, "--host-resolver-rules=MAP rebind.test 127.0.0.1"]
    try:
        with sync_playwright() as pw:
            browser = pw.chromium.launch(executable_path=CHROMIUM, args=args, headless=True)
            page = browser.new_page()
            # Without the token: a 403 and no page.
            answer = page.goto(f"http://127.0.0.1:{port}/", wait_until="commit")
            assert answer is not None and answer.status == 403
            # By a rebound name, even with the token: refused.
            answer = page.goto(f"http://rebind.test:{port}/?token={token}", wait_until="commit")
            assert answer is not None and answer.status == 403
            # Another site's page, even knowing the token: its websocket never opens.
            page.goto(f"http://127.0.0.1:{evil.server_address[1]}/")
            page.locator("#s", has_text="REFUSED").wait_for(timeout=TIMEOUT * 1000)
            assert not guarded.server.get_clients()
            # The printed URL: the page loads, its websocket (by the cookie) connects.
            answer = page.goto(f"http://127.0.0.1:{port}/?token={token}", wait_until="commit")
            assert answer is not None and answer.status == 200
            page.get_by_role("button", name="Drive").wait_for(timeout=PAGE_TIMEOUT * 1000)
            assert len(guarded.server.get_clients()) == 1
            browser.close()
    finally:
        evil.shutdown()
        evil.server_close()
