"""One exception root: every exception class legible-il defines is a ``LegibleILError`` (the
command line's stop signal aside), so that ``except LegibleILError`` catches whatever it
raised, and each keeps the built-in base callers may already catch it by."""

import ast
import importlib
from pathlib import Path

import pytest

from legible_il.errors import LegibleILError, UserError

PACKAGE = Path(__file__).resolve().parents[1] / "legible_il"
NOT_ERRORS = {"legible_il.cli.Terminated"}
"""SIGTERM raised as a KeyboardInterrupt: a way out, not an error."""


def _exception_classes() -> list[tuple[str, str]]:
    """(module, class) of every class whose bases name an exception, read from the source."""
    found = []
    for path in sorted(PACKAGE.rglob("*.py")):
        module = ".".join(path.relative_to(PACKAGE.parent).with_suffix("").parts)
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.ClassDef):
                bases = [ast.unparse(b) for b in node.bases]
                if any(b.endswith(("Error", "Exception", "Interrupt", "Closed")) for b in bases):
                    found.append((module.removesuffix(".__init__"), node.name))
    return found


def test_the_source_defines_exceptions_to_check():
    names = {f"{m}.{c}" for m, c in _exception_classes()}
    assert {"legible_il.errors.UserError", "legible_il.task.viewpoint.ViewpointError"} <= names


@pytest.mark.parametrize(("module", "name"), _exception_classes(), ids=lambda x: x)
def test_every_exception_is_a_legible_il_error(module, name):
    cls = getattr(importlib.import_module(module), name)
    assert issubclass(cls, BaseException)
    if f"{module}.{name}" in NOT_ERRORS:
        assert not issubclass(cls, Exception)
        return
    assert issubclass(cls, LegibleILError), f"{module}.{name} does not derive LegibleILError"


def test_user_errors_are_legible_il_errors_and_keep_their_built_in_bases():
    from legible_il.datasets.writer_lock import DatasetBusyError
    from legible_il.task.viewpoint import ViewpointError

    assert issubclass(UserError, LegibleILError) and issubclass(DatasetBusyError, UserError)
    assert issubclass(ViewpointError, ValueError)
