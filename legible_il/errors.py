"""Errors that the command line reports as one clear message, without a traceback."""

from __future__ import annotations

__all__ = ["UserError"]


class UserError(Exception):
    """Bad input from the user: the message names the file or field, the value and the fix."""
