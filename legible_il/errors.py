"""The one exception root: every error legible-il raises is a :class:`LegibleILError`.

:class:`UserError` is bad input, which the command line reports as one clear message without a
traceback; the others (a viewpoint that does not parse, a dataset another writer holds, an arm
that stopped, ...) keep the built-in base a caller may already catch them by, and add this one,
so that ``except LegibleILError`` catches whatever legible-il raised.
"""

from __future__ import annotations

__all__ = ["LegibleILError", "UserError"]


class LegibleILError(Exception):
    """Any error raised by legible-il."""


class UserError(LegibleILError):
    """Bad input from the user: the message names the file or field, the value and the fix."""
