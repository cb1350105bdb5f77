"""The emulator's network side: the command socket (502), the report sockets (30001 normal,
30002 rich, 30003 real-time) and the fault-injection control channel, all on one address.

Each connection has a thread: a command connection reads requests, answers each in order
(:mod:`legible_il.emulator.registers`), a report connection pushes frames at the port's rate
(:mod:`legible_il.emulator.reports`). Several clients may connect at once (as UFACTORY Studio
and a script can); they share the one arm.

The control channel takes one JSON object a line and answers one (``{"ok": true, ...}`` or
``{"ok": false, "error": ...}``); :class:`legible_il.emulator.control.EmulatorControl` is its
client, docs/emulator.md lists the operations.
"""

from __future__ import annotations

import contextlib
import errno
import json
import logging
import os
import signal
import socket
import sys
import threading
import time
from collections import deque
from typing import Any

from legible_il.emulator.config import EmulatorConfig
from legible_il.emulator.controller import CONTROLLER_PRIORITY, Controller
from legible_il.emulator.faults import Faults
from legible_il.emulator.protocol import (
    HEARTBEAT,
    PRIVATE,
    PRIVATE_WITH_HEARTBEAT,
    STANDARD_MODBUS,
    Flag,
    ProtocolError,
    Request,
    RequestReader,
    reply,
    standard_exception,
)
from legible_il.emulator.registers import Identity, describe, handle, register_name
from legible_il.emulator.reports import NORMAL_PORT, REALTIME_PORT, RICH_PORT, build_report
from legible_il.errors import UserError
from legible_il.realtime import promote_current_thread

__all__ = ["COMMAND_PORT", "REPORT_HZ", "EmulatorServer", "run"]

log = logging.getLogger("legible_il.emulator")

COMMAND_PORT = 502
REPORT_HZ = {NORMAL_PORT: 5.0, RICH_PORT: 5.0, REALTIME_PORT: 100.0}
"""Push rates (UFACTORY's "Data Description of TCP port")."""


def _bind(host: str, port: int) -> socket.socket:
    sock = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    try:
        sock.bind((host, port))
    except OSError as err:
        sock.close()
        if err.errno in (errno.EACCES, errno.EPERM):
            raise UserError(
                f"cannot listen on {host}:{port}: ports below 1024 (the xArm's command port is "
                "502) need root or CAP_NET_BIND_SERVICE; run as root, or grant the capability "
                "to this Python: sudo setcap cap_net_bind_service=+ep "
                f"{os.path.realpath(sys.executable)}"
            ) from None
        if err.errno == errno.EADDRINUSE:
            raise UserError(
                f"cannot listen on {host}:{port}: the address is in use (another emulator or "
                "controller); pick another loopback address, e.g. --host 127.0.0.2"
            ) from None
        raise UserError(f"cannot listen on {host}:{port}: {err.strerror}") from None
    sock.listen(16)
    sock.settimeout(0.2)
    return sock


class EmulatorServer:
    """An emulated xArm controller; :meth:`start` binds its ports and starts the arm."""

    def __init__(self, cfg: EmulatorConfig) -> None:
        self.cfg = cfg
        self.controller = Controller(cfg)
        self.faults = Faults()
        self.identity = Identity(cfg.sn, cfg.arm_type, cfg.firmware)
        self._listeners: list[tuple[socket.socket, int]] = []
        self._clients: dict[socket.socket, str] = {}
        self._clients_lock = threading.Lock()
        self._threads: list[threading.Thread] = []
        self._stopping = threading.Event()
        self.commands_served = 0
        self.connections = 0
        self.command_log: deque[str] = deque(maxlen=10_000)
        """The private-protocol commands answered since the last reset, e.g. SET_STATE(4)."""

    # -- life cycle ----------------------------------------------------------------------

    def start(self) -> None:
        try:
            self.cfg.validate()
        except ValueError as err:
            raise UserError(str(err)) from None
        ports = [COMMAND_PORT, NORMAL_PORT, RICH_PORT, REALTIME_PORT, self.cfg.control_port]
        try:
            for port in ports:
                self._listeners.append((_bind(self.cfg.host, port), port))
        except BaseException:
            self._close_listeners()
            raise
        self.controller.start()
        for sock, port in self._listeners:
            self._spawn(self._accept, sock, port, name=f"xarm-emulator-accept-{port}")

    def stop(self) -> None:
        self._stopping.set()
        self._close_listeners()
        self.close_clients("all")
        for thread in list(self._threads):
            thread.join(timeout=2.0)
        self.controller.stop()

    def __enter__(self) -> EmulatorServer:
        self.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self.stop()

    def _close_listeners(self) -> None:
        for sock, _ in self._listeners:
            sock.close()
        self._listeners.clear()

    def _spawn(self, target: Any, *args: Any, name: str) -> None:
        thread = threading.Thread(target=target, args=args, name=name, daemon=True)
        self._threads = [t for t in self._threads if t.is_alive()]
        self._threads.append(thread)
        thread.start()

    # -- connections ---------------------------------------------------------------------

    def _accept(self, listener: socket.socket, port: int) -> None:
        while not self._stopping.is_set():
            try:
                conn, peer = listener.accept()
            except TimeoutError:
                continue
            except OSError:
                return  # closed by stop()
            conn.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
            who = f"{peer[0]}:{peer[1]}"
            if port == self.cfg.control_port:
                self._spawn(self._control, conn, name="xarm-emulator-control")
                continue
            kind = "command" if port == COMMAND_PORT else "reports"
            with self._clients_lock:
                self._clients[conn] = kind
                self.connections += 1
            log.info("%s connection from %s on port %d", kind, who, port)
            if port == COMMAND_PORT:
                self._spawn(self._commands, conn, who, name="xarm-emulator-commands")
            else:
                self._spawn(self._reports, conn, port, who, name=f"xarm-emulator-report-{port}")

    def close_clients(self, which: str) -> int:
        """Close the clients' command and/or report connections; how many were closed."""
        with self._clients_lock:
            chosen = [s for s, k in self._clients.items() if which in ("all", k)]
            for sock in chosen:
                del self._clients[sock]
        for sock in chosen:
            with contextlib.suppress(OSError):
                sock.shutdown(socket.SHUT_RDWR)
            sock.close()
        if chosen:
            log.info("closed %d %s connection(s)", len(chosen), which)
        return len(chosen)

    def _forget(self, conn: socket.socket) -> None:
        with self._clients_lock:
            self._clients.pop(conn, None)
        conn.close()

    def _wait_out_stall(self) -> None:
        while (left := self.faults.stall_left()) > 0 and not self._stopping.is_set():
            time.sleep(min(left, 0.02))

    def _promote(self) -> None:
        if self.cfg.realtime:
            promote_current_thread(CONTROLLER_PRIORITY)  # refused: the cycle's note says so

    def _commands(self, conn: socket.socket, who: str) -> None:
        self._promote()
        reader = RequestReader()
        conn.settimeout(0.2)
        try:
            while not self._stopping.is_set():
                self._wait_out_stall()
                try:
                    data = conn.recv(65536)
                except TimeoutError:
                    continue
                if not data:
                    break
                for request in reader.feed(data):
                    self._wait_out_stall()
                    which = self.faults.closes_at(request.register)
                    if which is not None:
                        log.info(
                            "closing the %s connection(s) at register %d (%s), as asked",
                            which,
                            request.register,
                            register_name(request.register),
                        )
                        self.close_clients(which)
                        if which != "reports":
                            return
                    answer = self._answer(request, who)
                    if answer:
                        conn.sendall(answer)
                    self.commands_served += 1
        except ProtocolError as err:
            log.warning("closing the command connection from %s: malformed frame, %s", who, err)
        except OSError:
            pass  # the client went away or the connection was closed on purpose
        finally:
            self._forget(conn)

    def _answer(self, request: Request, who: str) -> bytes | None:
        if request.protocol in (PRIVATE, PRIVATE_WITH_HEARTBEAT):
            self.command_log.append(describe(request.register, request.payload))
            flags, data = handle(
                self.controller, self.identity, request.register, request.payload, who
            )
            return reply(request, flags, data)
        if request.protocol == HEARTBEAT:
            return None  # the SDK's keep-alive (enable_heartbeat=True) expects no answer
        if request.protocol == STANDARD_MODBUS:
            function = request.payload[0] if request.payload else 0
            log.warning(
                "standard Modbus-TCP function 0x%02x (unit %d) from %s is not implemented by the "
                "emulator: replied with exception 1 (illegal function)",
                function,
                request.register,
                who,
            )
            return standard_exception(request)
        log.warning(
            "protocol %d (register %d) from %s is unknown: replied with the invalid-result flag",
            request.protocol,
            request.register,
            who,
        )
        return reply(request, self.controller.flags() | Flag.INVALID)

    def _reports(self, conn: socket.socket, port: int, who: str) -> None:
        self._promote()
        period = 1.0 / REPORT_HZ[port]
        pending: deque[tuple[float, bytes]] = deque()
        conn.settimeout(2.0)
        next_t = time.perf_counter()
        try:
            while not self._stopping.is_set():
                with self._clients_lock:
                    if conn not in self._clients:
                        return
                next_t += period
                pause = next_t - time.perf_counter()
                if pause > 0:
                    time.sleep(pause)
                else:
                    next_t = time.perf_counter()
                now = time.monotonic()
                if not self.faults.reports_dropped:
                    ident = self.identity
                    frame = build_report(
                        port, self.controller.snapshot, ident.version, ident.arm_type
                    )
                    pending.append((now + self.faults.report_delay, frame))
                while pending and pending[0][0] <= now:
                    conn.sendall(pending.popleft()[1])
        except OSError:
            pass
        finally:
            self._forget(conn)

    # -- the control channel -------------------------------------------------------------

    def _control(self, conn: socket.socket) -> None:
        conn.settimeout(None)
        with conn, conn.makefile("rwb") as stream:
            for line in stream:
                if not line.strip():
                    continue
                try:
                    request = json.loads(line)
                    if not isinstance(request, dict):
                        raise ValueError("send a JSON object with an 'op'")
                    answer: dict[str, Any] = {"ok": True, **self.control(request)}
                except Exception as err:
                    answer = {"ok": False, "error": f"{type(err).__name__}: {err}"}
                try:
                    stream.write(json.dumps(answer).encode() + b"\n")
                    stream.flush()
                except OSError:
                    return

    def control(self, request: dict[str, Any]) -> dict[str, Any]:
        """Carry out one control-channel operation (see docs/emulator.md)."""
        op = request.get("op")
        c, f = self.controller, self.faults
        if op == "status":
            with self._clients_lock:
                kinds = list(self._clients.values())
            return {
                **c.status(),
                **f.status(),
                "command_clients": kinds.count("command"),
                "report_clients": kinds.count("reports"),
                "commands_served": self.commands_served,
                "connections": self.connections,
            }
        if op == "reset":
            f.clear()
            self.close_clients("all")
            sn = request.get("sn")
            arm_type = request.get("arm_type")
            c.reset(request.get("qpos"), sn, arm_type)
            self.identity = Identity(c.sn, c.arm_type, self.cfg.firmware)
            self.command_log.clear()
            return {}
        if op == "error":
            c.inject_error(int(request["code"]))
        elif op == "warn":
            c.inject_warning(int(request["code"]))
        elif op == "estop":
            c.set_emergency_stop(bool(request.get("pressed", True)))
        elif op == "stall":
            f.stall(float(request["seconds"]))
        elif op == "reports":
            delay = request.get("delay")
            f.set_reports(request.get("drop"), None if delay is None else float(delay))
        elif op == "close":
            which = str(request.get("which", "all"))
            register = request.get("register")
            after = request.get("after")
            if register is None and after is None:
                return {"closed": self.close_clients(which)}
            f.close_on(None if register is None else int(register), int(after or 1), which)
        elif op == "servo_log":
            log_ = list(c.servo_log)
            if request.get("clear"):
                c.servo_log.clear()
            return {"times": [t for t, _ in log_], "targets": [list(q) for _, q in log_]}
        elif op == "command_log":
            return {"commands": list(self.command_log)}
        else:
            raise ValueError(
                f"unknown op {op!r}: status, reset, error, warn, estop, stall, reports, close, "
                "servo_log, command_log"
            )
        return {}


def run(cfg: EmulatorConfig) -> dict[str, Any]:
    """Serve until SIGTERM or Ctrl-C (or the viewer closes); a summary of what was served."""
    handler = logging.StreamHandler(sys.stderr)
    handler.setFormatter(logging.Formatter("legible-il emulator: %(message)s"))
    log.addHandler(handler)
    log.setLevel(logging.INFO)
    log.propagate = False
    if cfg.viewer and not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
        raise UserError("--viewer needs a display (DISPLAY is unset); run without --viewer")
    server = EmulatorServer(cfg)
    server.start()
    done = threading.Event()
    if threading.current_thread() is threading.main_thread():
        signal.signal(signal.SIGTERM, lambda *_: done.set())
    print(
        f"legible-il emulator: xArm6 controller at {cfg.host} (commands 502, reports 30001 to "
        f"30003, control {cfg.control_port}); connect with XArmAPI({cfg.host!r})",
        file=sys.stderr,
        flush=True,
    )
    try:
        if cfg.viewer:
            _view(server, done)
        else:
            while not done.wait(0.5):
                if server.controller.crashed:
                    raise RuntimeError(
                        f"the emulated controller failed: {server.controller.crashed}"
                    )
    except KeyboardInterrupt:
        pass
    finally:
        server.stop()
    return {
        "host": cfg.host,
        "connections": server.connections,
        "commands_served": server.commands_served,
        "servo_commands": server.controller.servo_count,
        "late_cycles": server.controller.late_cycles,
    }


def _view(server: EmulatorServer, done: threading.Event) -> None:
    import mujoco.viewer

    sim = server.controller.sim
    assert sim is not None
    with mujoco.viewer.launch_passive(sim.model, sim.data) as viewer:
        while viewer.is_running() and not done.is_set():
            with server.controller.lock:
                viewer.sync()
            time.sleep(1 / 30)
