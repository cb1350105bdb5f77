"""viser's event loop as the one thread that writes to the panel's pages.

viser 1.1 queues each update on the thread that makes it, and from a thread other than its
event loop's it also sets the queue's ``asyncio.Event`` there, which is not thread-safe: under
load the loop adds or drops a waiter while the other thread walks them, and that thread dies
of "deque mutated during iteration" (it once ended a recording session). So the panel's
threads (control, display, viser's callback workers) hand their page writes to the loop:
:meth:`UiLoop.run` waits for the write, :meth:`UiLoop.post` does not. Writes made on the loop
itself run at once; after the server stops, writes are dropped (nobody is left to see them).
"""

from __future__ import annotations

import asyncio
import contextlib
import copy
import logging
import threading
from collections.abc import Callable
from concurrent.futures import Future
from typing import Any, TypeVar

from legible_il.errors import LegibleILError

__all__ = ["Posted", "UiClosed", "UiLoop"]

T = TypeVar("T")
_log = logging.getLogger(__name__)


class UiClosed(LegibleILError, RuntimeError):
    """viser's event loop is closed: the server stopped."""


class UiLoop:
    """Hands page writes to ``loop`` (viser's: ``server.get_event_loop()``); the constructor
    only stores. ``on_error`` hears of an error raised by a posted write (nobody waits for
    it); by default it is logged."""

    def __init__(
        self,
        loop: asyncio.AbstractEventLoop,
        on_error: Callable[[BaseException], None] | None = None,
    ) -> None:
        self.loop = loop
        self._on_error = on_error
        self._lock = threading.Lock()
        self.failed_posts = 0
        """Posted writes that raised."""

    def on_loop(self) -> bool:
        """Whether the caller runs on the loop's own thread."""
        try:
            return asyncio.get_running_loop() is self.loop
        except RuntimeError:
            return False

    def run(self, fn: Callable[[], T], timeout: float | None = 5.0) -> T:
        """Run ``fn`` on the loop and return its result (its exception is raised here).
        Raises TimeoutError (and ``fn`` will not run) if the loop does not get to it within
        ``timeout`` seconds, UiClosed if the server has stopped."""
        if self.on_loop():
            return fn()
        done: Future[T] = Future()

        def call() -> None:
            if not done.set_running_or_notify_cancel():
                return  # the caller gave up waiting
            try:
                done.set_result(fn())
            except BaseException as err:  # handed to the caller, who raises it
                done.set_exception(err)

        self._schedule(call)
        try:
            return done.result(timeout)
        except TimeoutError:
            done.cancel()
            raise

    def post(self, fn: Callable[[], Any]) -> None:
        """Run ``fn`` on the loop soon, in the order posted; do not wait. Dropped if the
        server has stopped."""
        if self.on_loop():
            self._guarded(fn)
            return
        with contextlib.suppress(UiClosed):
            self._schedule(lambda: self._guarded(fn))

    def _guarded(self, fn: Callable[[], Any]) -> None:
        try:
            fn()
        except Exception as err:  # a write of a page that went away, say: not fatal
            with self._lock:
                self.failed_posts += 1
            if self._on_error is not None:
                self._on_error(err)
            else:
                _log.warning("a page update failed: %r", err)

    def _schedule(self, call: Callable[[], None]) -> None:
        try:
            self.loop.call_soon_threadsafe(call)
        except RuntimeError as err:  # "Event loop is closed"
            raise UiClosed(str(err)) from None


class Posted:
    """A viser handle whose attribute writes are posted to the loop (``ui.post``); reads are
    the handle's own. A value is copied when written, so that the caller may change its
    array afterwards."""

    __slots__ = ("_handle", "_ui")

    def __init__(self, handle: Any, ui: UiLoop) -> None:
        object.__setattr__(self, "_handle", handle)
        object.__setattr__(self, "_ui", ui)

    def __getattr__(self, name: str) -> Any:
        return getattr(self._handle, name)

    def __setattr__(self, name: str, value: Any) -> None:
        handle, value = self._handle, copy.copy(value)
        self._ui.post(lambda: setattr(handle, name, value))
