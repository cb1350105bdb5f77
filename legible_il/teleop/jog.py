"""Jogging the flange from the keyboard or a gamepad, as LeRobot's keyboard and gamepad
teleoperators do.

The keys are viser commands of each page (its hotkeys, which viser ignores while a text field
has the focus), so only the driving tab's keys move the arm. viser has no gamepad API: the
page gets a small script (:func:`with_gamepad`, added to viser's ``index.html`` as it is
served) that reads the browser's Gamepad API 20 times a second and presses the same jog keys,
more often the further a stick is pushed: a standard gamepad's left stick moves the flange in
the table's plane, the right stick up and down.
"""

from __future__ import annotations

import dataclasses
import gzip
import inspect
import json
from collections.abc import Callable
from typing import Any

__all__ = ["GAMEPAD_SCRIPT", "JOG_KEYS", "JOG_STEP_M", "with_gamepad"]

JOG_STEP_M = 0.01
"""How far one key press (or one auto-repeat of a held key) moves the flange target, m."""

JOG_KEYS: tuple[tuple[str, str, tuple[float, float, float]], ...] = (
    ("W", "forward (+x, away from the base)", (1.0, 0.0, 0.0)),
    ("S", "back (-x, towards the base)", (-1.0, 0.0, 0.0)),
    ("A", "left (+y)", (0.0, 1.0, 0.0)),
    ("D", "right (-y)", (0.0, -1.0, 0.0)),
    ("E", "up (+z)", (0.0, 0.0, 1.0)),
    ("Q", "down (-z)", (0.0, 0.0, -1.0)),
)
"""Key, what it does, direction in the robot's base frame. Clear of the recording keys
(the arrows save and re-record, Escape stops)."""

STICK_DEAD_ZONE = 0.25
"""A stick pushed less than this (of full travel) moves nothing: sticks rest a little off 0."""
PRESSES_PER_S = 20.0
"""Key presses a second at full deflection: 0.2 m/s of target, the panel's drag speed cap
rate-limits the arm behind it."""

# The standard mapping (https://w3c.github.io/gamepad/#remapping): axes 0 and 1 are the left
# stick (right and down positive), axis 3 the right stick's vertical.
GAMEPAD_SCRIPT = """
(() => {
  const KEYS = %(keys)s;  // [positive key, negative key] per axis: x, y, z
  const DEAD = %(dead)s, RATE = %(rate)s, PERIOD_MS = 50;
  const owed = [0, 0, 0];
  const press = (key) => {
    if (["INPUT", "TEXTAREA", "SELECT"].includes(document.activeElement?.tagName)) return;
    const init = {key: key.toLowerCase(), code: "Key" + key, bubbles: true};
    document.body.dispatchEvent(new KeyboardEvent("keydown", init));
    document.body.dispatchEvent(new KeyboardEvent("keyup", init));
  };
  setInterval(() => {
    const pads = navigator.getGamepads ? Array.from(navigator.getGamepads()) : [];
    const pad = pads.find((p) => p && p.connected && p.mapping === "standard");
    if (!pad || !document.body) return;
    const a = pad.axes;
    const axes = [-(a[1] || 0), -(a[0] || 0), -(a[3] || 0)];  // x forward, y left, z up
    axes.forEach((v, i) => {
      if (Math.abs(v) < DEAD) { owed[i] = 0; return; }
      owed[i] += (RATE * PERIOD_MS / 1000) * (Math.abs(v) - DEAD) / (1 - DEAD);
      for (; owed[i] >= 1; owed[i] -= 1) press(KEYS[i][v > 0 ? 0 : 1]);
    });
  }, PERIOD_MS);
})();
"""


def _script() -> str:
    by_axis = [["", ""], ["", ""], ["", ""]]
    for key, _, direction in JOG_KEYS:
        axis = next(i for i, c in enumerate(direction) if c != 0)
        by_axis[axis][0 if direction[axis] > 0 else 1] = key
    values = {"keys": json.dumps(by_axis), "dead": STICK_DEAD_ZONE, "rate": PRESSES_PER_S}
    return GAMEPAD_SCRIPT % values


ProcessRequest = Callable[[Any, Any], Any]


def with_gamepad(inner: ProcessRequest | None) -> ProcessRequest:
    """A websockets ``process_request`` that serves what ``inner`` (viser's) serves, with
    the gamepad script added to its HTML page."""
    tag = f"<script>{_script()}</script></head>".encode()
    cache: dict[tuple[int, bool], bytes] = {}  # viser caches its page: so does this

    def add_script(response: Any) -> Any:
        if response is None:  # the websocket handshake
            return None
        headers = response.headers
        if response.status_code != 200 or not headers.get("Content-Type", "").startswith(
            "text/html"
        ):
            return response
        zipped = headers.get("Content-Encoding") == "gzip"
        key = (hash(response.body), zipped)
        if key not in cache:
            html = gzip.decompress(response.body) if zipped else response.body
            html = html.replace(b"</head>", tag, 1)
            cache[key] = gzip.compress(html) if zipped else html
        body = cache[key]
        del headers["Content-Length"]  # websockets' headers add a value on assignment
        headers["Content-Length"] = str(len(body))
        return dataclasses.replace(response, body=body)

    def process_request(connection: Any, request: Any) -> Any:
        response = inner(connection, request) if inner is not None else None
        if inspect.isawaitable(response):
            pending = response

            async def later() -> Any:
                return add_script(await pending)

            return later()
        return add_script(response)

    return process_request
