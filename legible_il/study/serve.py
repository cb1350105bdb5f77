"""``legible-il study serve``: the participant web app on uvicorn.

:class:`StudyServer` runs it on a thread (tests, benchmarks and ``serve`` itself):
``start()`` opens the database and binds, ``stop()`` ends both. The server binds 127.0.0.1
unless told otherwise; another address is reachable from other machines, so ``serve`` warns.
"""

from __future__ import annotations

import ipaddress
import socket
import sys
import threading
import time
from pathlib import Path
from typing import Any

from legible_il.errors import UserError
from legible_il.study.app import make_app
from legible_il.study.config import ServeConfig
from legible_il.study.database import safe_url
from legible_il.study.folder import Study, load_study
from legible_il.study.store import Store

__all__ = ["StudyServer", "is_loopback", "serve"]


def is_loopback(host: str) -> bool:
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


class StudyServer:
    """The study app on a uvicorn server in a thread of this process."""

    def __init__(
        self,
        study: Study | Path,
        *,
        host: str = "127.0.0.1",
        port: int = 0,
        database: str | None = None,
        public_url: str | None = None,
    ) -> None:
        self._study = study
        self.host = host
        self.port = port
        self.database = database
        self.public_url = public_url.rstrip("/") if public_url else None
        self._server: Any = None
        self._thread: threading.Thread | None = None
        self.store: Any = None
        self.participant_token = ""
        self.results_token = ""

    @property
    def base_url(self) -> str:
        if self.public_url:
            return self.public_url
        host = f"[{self.host}]" if ":" in self.host else self.host
        shown = "127.0.0.1" if self.host in ("0.0.0.0", "::") else host
        return f"http://{shown}:{self.port}"

    @property
    def participant_url(self) -> str:
        return f"{self.base_url}/s/{self.participant_token}/"

    @property
    def results_url(self) -> str:
        return f"{self.base_url}/r/{self.results_token}/"

    def start(self, timeout: float = 30.0) -> StudyServer:
        """Open the database, bind, and serve on a thread; return once it answers."""
        import uvicorn

        study = self._study if isinstance(self._study, Study) else load_study(self._study)
        self.store = Store(study, self.database).connect()
        try:
            self.participant_token, self.results_token = self.store.tokens()
            family = socket.AF_INET6 if ":" in self.host else socket.AF_INET
            sock = socket.socket(family, socket.SOCK_STREAM)
            sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
            try:
                sock.bind((self.host, self.port))
            except OSError as err:
                sock.close()
                raise UserError(
                    f"--host {self.host} --port {self.port}: cannot bind ({err})"
                ) from None
            self.port = sock.getsockname()[1]
            origins = (self.public_url,) if self.public_url else ()
            app = make_app(
                study, self.store, self.participant_token, self.results_token, origins=origins
            )
            config = uvicorn.Config(
                app,
                log_level="warning",
                access_log=False,
                timeout_graceful_shutdown=5,
                # The same loop whether or not uvloop is installed (a JAX extra brings it).
                loop="asyncio",
            )
            self._server = uvicorn.Server(config)
            self._thread = threading.Thread(
                target=self._server.run,
                kwargs={"sockets": [sock]},
                name="study-server",
                daemon=True,
            )
            self._thread.start()
            deadline = time.monotonic() + timeout
            while not self._server.started:
                if not self._thread.is_alive() or time.monotonic() > deadline:
                    raise RuntimeError("the study server did not start")
                time.sleep(0.02)
        except BaseException:
            self.stop()
            raise
        return self

    def stop(self) -> None:
        if self._server is not None:
            self._server.should_exit = True
        if self._thread is not None:
            self._thread.join(timeout=10)
            self._thread = None
        self._server = None
        if self.store is not None:
            self.store.close()
            self.store = None

    def wait(self) -> None:
        """Block until the server stops (Ctrl-C or SIGTERM end it)."""
        while self._thread is not None and self._thread.is_alive():
            self._thread.join(timeout=0.5)

    def __enter__(self) -> StudyServer:
        return self.start()

    def __exit__(self, *exc: object) -> None:
        self.stop()


def serve(cfg: ServeConfig) -> dict[str, Any]:
    """Serve until interrupted (Ctrl-C or SIGTERM); return what was served."""
    import signal

    if not 0 <= cfg.port <= 65535:
        raise UserError(f"--port {cfg.port}: it must lie in [0, 65535]")
    study = load_study(cfg.study)
    server = StudyServer(
        study, host=cfg.host, port=cfg.port, database=cfg.database, public_url=cfg.public_url
    )
    stop = threading.Event()

    def _exit(_sig: int, _frame: object) -> None:
        stop.set()

    previous = {s: signal.signal(s, _exit) for s in (signal.SIGINT, signal.SIGTERM)}
    try:
        server.start()
        if not is_loopback(cfg.host):
            print(
                f"legible-il: warning: --host {cfg.host} serves the study to other machines; "
                "anyone who has a URL below can take part or read the results (give "
                "--public-url with the address participants use, behind HTTPS)",
                file=sys.stderr,
            )
        print(
            f"study:           {study.root} ({len(study.trials)} clips, "
            f"{len(study.practice)} practice)",
            flush=True,
        )
        print(f"database:        {_shown(server.store.url)}", flush=True)
        print(f"participant URL: {server.participant_url}", flush=True)
        print(f"results URL:     {server.results_url}", flush=True)
        print("(Ctrl-C to stop)", flush=True)
        while not stop.is_set() and server._thread is not None and server._thread.is_alive():
            stop.wait(0.5)
        progress = server.store.progress()
    finally:
        server.stop()
        for s, handler in previous.items():
            signal.signal(s, handler)
    return {"study": str(study.root), "served": progress}


def _shown(url: str) -> str:
    return safe_url(url)
