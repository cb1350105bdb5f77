"""Jogging the flange from the keyboard or a gamepad (legible_il.teleop.jog): the jog keys, the
gamepad script made from them, and the page it is added to as viser serves it (websockets'
own Response objects, as viser's ``process_request`` returns them)."""

from __future__ import annotations

import asyncio
import gzip
import json
import re
from typing import Any

import pytest
from websockets.datastructures import Headers
from websockets.http11 import Response

from legible_il.teleop import jog
from legible_il.teleop.jog import GAMEPAD_SCRIPT, JOG_KEYS, JOG_STEP_M, with_gamepad

PAGE = b"<html><head><title>viser</title></head><body><div id=root></div></body></html>"


def _response(body: bytes, content_type: str = "text/html", status: int = 200, **extra: str):
    headers = Headers()
    headers["Content-Type"] = content_type
    headers["Content-Length"] = str(len(body))
    for k, v in extra.items():
        headers[k.replace("_", "-")] = v
    return Response(status, "OK", headers, body)


def _serving(response: Any):
    """viser's process_request, answering every request with ``response``."""
    return lambda connection, request: response


def _keys_in_script() -> list[list[str]]:
    match = re.search(r"const KEYS = (\[.*?\]\]);", jog._script())
    assert match is not None
    return json.loads(match.group(1))


def test_each_direction_has_one_letter_key_clear_of_the_recording_keys() -> None:
    directions = sorted(d for _, _, d in JOG_KEYS)
    assert directions == sorted(
        tuple(s * (i == axis) * 1.0 for i in range(3)) for axis in range(3) for s in (1, -1)
    )
    keys = [k for k, _, _ in JOG_KEYS]
    assert len(set(keys)) == 6 and all(len(k) == 1 and k.isupper() for k in keys)
    assert not {k.lower() for k in keys} & {"arrowright", "arrowleft", "escape"}
    assert JOG_STEP_M == 0.01


def test_the_gamepad_presses_the_jog_keys_of_each_axis() -> None:
    """Per axis x, y, z: [the key of +, the key of -], from the key table."""
    by_direction = {d: k for k, _, d in JOG_KEYS}
    want = [
        [by_direction[(1.0, 0.0, 0.0)], by_direction[(-1.0, 0.0, 0.0)]],
        [by_direction[(0.0, 1.0, 0.0)], by_direction[(0.0, -1.0, 0.0)]],
        [by_direction[(0.0, 0.0, 1.0)], by_direction[(0.0, 0.0, -1.0)]],
    ]
    assert _keys_in_script() == want == [["W", "S"], ["A", "D"], ["E", "Q"]]


def test_the_script_has_its_settings_filled_in() -> None:
    script = jog._script()
    assert "%(" not in script and "%%" not in script
    assert f"const DEAD = {jog.STICK_DEAD_ZONE}, RATE = {jog.PRESSES_PER_S}," in script
    assert script.count("(") == script.count(")") and script.count("{") == script.count("}")
    assert GAMEPAD_SCRIPT.count("%(") == 3  # keys, dead, rate: nothing else to fill


def test_the_page_gets_the_script_in_its_head_and_a_matching_length() -> None:
    served = with_gamepad(_serving(_response(PAGE)))(None, None)
    body = bytes(served.body)
    head, rest = body.split(b"</head>", 1)
    assert head.startswith(b"<html><head><title>viser</title><script>")
    assert head.endswith(b"</script>") and jog._script().encode() in head
    assert rest == b"<body><div id=root></div></body></html>"
    assert served.headers.get_all("Content-Length") == [str(len(body))]  # one, and right
    assert served.status_code == 200 and served.headers["Content-Type"] == "text/html"


def test_a_gzipped_page_is_unpacked_changed_and_packed_again() -> None:
    zipped = gzip.compress(PAGE)
    response = _response(zipped, "text/html; charset=utf-8", Content_Encoding="gzip")
    served = with_gamepad(_serving(response))(None, None)
    html = gzip.decompress(bytes(served.body))
    assert html.count(b"<script>") == 1
    assert html.endswith(b"</head><body><div id=root></div></body></html>")
    assert served.headers["Content-Length"] == str(len(served.body))
    assert served.headers["Content-Encoding"] == "gzip"


@pytest.mark.parametrize(
    "response",
    [
        _response(b"console.log('viser')", "application/javascript"),
        _response(b"<html><head></head></html>", "text/html", status=404),
        _response(b"\x89PNG", "image/png"),
    ],
)
def test_other_responses_pass_unchanged(response: Response) -> None:
    assert with_gamepad(_serving(response))(None, None) is response


def test_the_websocket_handshake_and_no_inner_handler_pass_through() -> None:
    assert with_gamepad(_serving(None))(None, None) is None  # None: go on with the handshake
    assert with_gamepad(None)(None, None) is None


def test_the_page_is_changed_once_however_often_it_is_served() -> None:
    """viser serves one cached page: the second request gets the same bytes, and the script
    is not added twice."""
    response = _response(PAGE)
    process = with_gamepad(_serving(response))
    first, second = process(None, None), process(None, None)
    assert first.body == second.body and first.body.count(b"<script>") == 1
    assert second.headers.get_all("Content-Length") == [str(len(second.body))]


def test_an_async_inner_handler_is_awaited_and_its_page_changed() -> None:
    requests: list[tuple[Any, Any]] = []

    async def inner(connection: Any, request: Any) -> Response:
        requests.append((connection, request))
        return _response(PAGE)

    pending = with_gamepad(inner)("conn", "req")
    served = asyncio.run(pending)
    assert requests == [("conn", "req")]
    assert b"<script>" in served.body and served.headers["Content-Length"] == str(len(served.body))
