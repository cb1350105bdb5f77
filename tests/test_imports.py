"""Dependencies inside ``legible_il`` run one way: no module imports, through any chain of
imports, a module that imports it back.

The graph is read from the source with :mod:`ast` (nothing is imported, so no import side
effects and no heavy imports). What counts as an edge:

- imports at a module's top level, including those inside ``try``/``if`` blocks there, and
  those under ``if TYPE_CHECKING:``: a type-only import still ties the two modules together
  (each must be read to understand the other, and the day one of them is needed at run time
  the circle is a real one), so it must run the same way as the others;
- not imports inside a function or method body: those are the project's lazy imports (the
  command line imports a command's heavy code only when that command runs), executed after
  every module has loaded, so they cannot make a partly initialised module; a lazy import
  that goes against the layers is still a smell, but not a circle.

A package's ``__init__`` is the package's own name; ``from a.b import c`` counts as an edge to
the module ``a.b.c`` where there is one, else to ``a.b``.

The floors (docs/architecture.md) are stricter, and count lazy imports too: a subpackage (or
top-level module) of ``legible_il`` imports only those on floors below its own.
"""

from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parent.parent / "legible_il"


def module_name(path: Path, root: Path) -> str:
    parts = list(path.relative_to(root.parent).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def _module_level_imports(
    tree: ast.Module, lazy: bool = False
) -> list[ast.Import | ast.ImportFrom]:
    """The import statements not inside a function (or lambda) body (with ``lazy``: those
    too)."""
    found: list[ast.Import | ast.ImportFrom] = []
    todo: list[ast.AST] = [tree]
    while todo:
        node = todo.pop()
        for child in ast.iter_child_nodes(node):
            if not lazy and isinstance(child, ast.FunctionDef | ast.AsyncFunctionDef | ast.Lambda):
                continue  # a lazy import: runs after every module has loaded
            if isinstance(child, ast.Import | ast.ImportFrom):
                found.append(child)
            todo.append(child)
    return found


def import_graph(root: Path = PACKAGE, lazy: bool = False) -> dict[str, set[str]]:
    """Module name -> the package's modules it imports at module level (with ``lazy``: or
    inside a function)."""
    paths = {module_name(p, root): p for p in sorted(root.rglob("*.py"))}
    graph: dict[str, set[str]] = {m: set() for m in paths}
    for module, path in paths.items():
        tree = ast.parse(path.read_text(), filename=str(path))
        is_package = path.name == "__init__.py"
        for node in _module_level_imports(tree, lazy):
            if isinstance(node, ast.Import):
                targets = [alias.name for alias in node.names]
            else:
                # Relative imports count from the package: for an __init__, itself.
                here = module if is_package else module.rpartition(".")[0]
                if node.level:
                    base = here.split(".")
                    base = base[: len(base) - (node.level - 1)]
                    source = ".".join([*base, node.module] if node.module else base)
                else:
                    source = node.module or ""
                targets = [f"{source}.{alias.name}" for alias in node.names]
            for target in targets:
                # `import a.b.c` and `from a.b import c` reach the deepest module named (a
                # name that is no module, `from a.b import function`, reaches a.b).
                while target and target not in graph:
                    target = target.rpartition(".")[0]
                if target and target != module:
                    graph[module].add(target)
    return graph


def circles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components with more than one module (Tarjan, iterative)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    found: list[list[str]] = []
    for root in sorted(graph):
        if root in index:
            continue
        work = [(root, iter(sorted(graph[root])))]
        index[root] = low[root] = len(index)
        stack.append(root)
        on_stack.add(root)
        while work:
            node, edges = work[-1]
            for nxt in edges:
                if nxt not in index:
                    index[nxt] = low[nxt] = len(index)
                    stack.append(nxt)
                    on_stack.add(nxt)
                    work.append((nxt, iter(sorted(graph[nxt]))))
                    break
                if nxt in on_stack:
                    low[node] = min(low[node], index[nxt])
            else:
                work.pop()
                if work:
                    parent = work[-1][0]
                    low[parent] = min(low[parent], low[node])
                if low[node] == index[node]:
                    component = []
                    while True:
                        member = stack.pop()
                        on_stack.discard(member)
                        component.append(member)
                        if member == node:
                            break
                    if len(component) > 1:
                        found.append(sorted(component))
    return found


def _describe(graph: dict[str, set[str]], component: list[str]) -> str:
    members = set(component)
    edges = [f"{a} -> {b}" for a in component for b in sorted(graph[a] & members)]
    return f"{', '.join(component)} ({'; '.join(edges)})"


def test_no_import_circles() -> None:
    graph = import_graph()
    assert "legible_il.teleop.panel_app" in graph and len(graph) > 50  # it read the package
    found = circles(graph)
    assert not found, "import circles (untie each so dependencies run one way):\n" + "\n".join(
        _describe(graph, c) for c in found
    )


def _write(root: Path, files: dict[str, str]) -> Path:
    package = root / "pkg"
    for name, text in files.items():
        path = package / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)
    return package


def test_it_finds_a_circle_through_type_checking_and_relative_imports(tmp_path: Path) -> None:
    package = _write(
        tmp_path,
        {
            "__init__.py": "",
            "a.py": "from pkg.b import thing\n",
            "b.py": "from typing import TYPE_CHECKING\nif TYPE_CHECKING:\n    from .sub import c\n",
            "sub/__init__.py": "",
            "sub/c.py": "import pkg.a\n",
            "d.py": "def lazy():\n    from pkg import a\n",  # function-local: not an edge
        },
    )
    graph = import_graph(package)
    assert graph["pkg.b"] == {"pkg.sub.c"} and graph["pkg.d"] == set()
    assert circles(graph) == [["pkg.a", "pkg.b", "pkg.sub.c"]]


@pytest.mark.parametrize("lazy", [False, True])
def test_a_lazy_import_back_is_no_circle(tmp_path: Path, lazy: bool) -> None:
    back = "def f():\n    import pkg.high\n" if lazy else "import pkg.high\n"
    package = _write(tmp_path, {"__init__.py": "", "high.py": "import pkg.low\n", "low.py": back})
    assert circles(import_graph(package)) == ([] if lazy else [["pkg.high", "pkg.low"]])


ARCHITECTURE = PACKAGE.parent / "docs" / "architecture.md"


def floors(doc: Path = ARCHITECTURE) -> dict[str, int]:
    """Each subpackage's (or top-level module's) floor, from the table in ``doc``: rows
    ``| N | `a`, `b` | ... |``."""
    found: dict[str, int] = {}
    for line in doc.read_text().splitlines():
        row = re.match(r"\|\s*(\d+)\s*\|([^|]*)\|", line)
        if row:
            for name in re.findall(r"`([a-z_]+)`", row.group(2)):
                found[name] = int(row.group(1))
    return found


def part_of(module: str) -> str:
    """The subpackage (or top-level module) of ``legible_il`` that ``module`` belongs to."""
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else parts[0]


def upward_imports(graph: dict[str, set[str]], floor: dict[str, int]) -> list[str]:
    """Every import from one part to another on the same floor or a higher one, and every
    part the floors leave out."""
    wrong = sorted({f"{part_of(m)} has no floor" for m in graph if part_of(m) not in floor})
    for module, targets in sorted(graph.items()):
        a = part_of(module)
        for target in sorted(targets):
            b = part_of(target)
            if a != b and a in floor and b in floor and floor[b] >= floor[a]:
                wrong.append(f"{module} -> {target} (floor {floor[a]} -> {floor[b]})")
    return wrong


def test_every_import_runs_down_the_floors() -> None:
    floor = floors()
    assert {"errors", "arm", "task", "legibility", "robots", "eval", "cli"} <= set(floor)
    graph = {m: t for m, t in import_graph(lazy=True).items() if m != "legible_il"}
    wrong = upward_imports(graph, floor)
    assert not wrong, "imports up or across the floors of docs/architecture.md:\n" + "\n".join(
        wrong
    )


def test_the_floor_check_finds_a_lazy_import_up_and_one_across(tmp_path: Path) -> None:
    package = _write(
        tmp_path,
        {
            "__init__.py": "",
            "low/__init__.py": "",
            "low/a.py": "def f():\n    from pkg.high import b\n",  # lazy, and up
            "high/__init__.py": "",
            "high/b.py": "import pkg.low.a\nimport pkg.side\n",  # down; across
            "side.py": "",
            "stray/__init__.py": "",
        },
    )
    floor = {"low": 0, "high": 1, "side": 1}
    graph = {m: t for m, t in import_graph(package, lazy=True).items() if m != "pkg"}
    assert upward_imports(graph, floor) == [
        "stray has no floor",
        "pkg.high.b -> pkg.side (floor 1 -> 1)",
        "pkg.low.a -> pkg.high.b (floor 0 -> 1)",
    ]
    eager = {m: t for m, t in import_graph(package).items() if m != "pkg"}
    assert upward_imports(eager, floor) == [  # without lazy: only the across
        "stray has no floor",
        "pkg.high.b -> pkg.side (floor 1 -> 1)",
    ]


MAX_LAZY = 60
"""At most this many function-level imports of the package's own modules."""


def lazy_imports(root: Path = PACKAGE) -> list[tuple[str, int, bool]]:
    """Every import of the package's own modules inside a function: (file, line, whether a
    ``# lazy:`` comment stands on the line above it or above the block of imports it is in)."""
    found = []
    for path in sorted(root.rglob("*.py")):
        text = path.read_text()
        lines = text.splitlines()
        tree = ast.parse(text, filename=str(path))
        eager = {id(n) for n in _module_level_imports(tree)}
        every = _module_level_imports(tree, lazy=True)
        in_imports = {i for n in every for i in range(n.lineno - 1, (n.end_lineno or n.lineno))}
        for node in every:
            if id(node) in eager:
                continue
            named = [a.name for a in node.names] if isinstance(node, ast.Import) else [node.module]
            own = isinstance(node, ast.ImportFrom) and node.level > 0
            if not (own or any((n or "").split(".")[0] == root.name for n in named)):
                continue
            above = node.lineno - 2  # the line above, 0-based
            while above >= 0 and above in in_imports:
                above -= 1  # up the block of imports
            reason = above >= 0 and lines[above].strip().startswith("# lazy:")
            found.append((str(path.relative_to(root.parent)), node.lineno, reason))
    return sorted(found)


def test_lazy_imports_are_few_and_each_says_why() -> None:
    found = lazy_imports()
    assert len(found) <= MAX_LAZY, f"{len(found)} function-level imports; at most {MAX_LAZY}"
    unexplained = [f"{path}:{line}" for path, line, reason in found if not reason]
    assert not unexplained, "a lazy import without a '# lazy: why' above it: " + ", ".join(
        unexplained
    )


def test_the_lazy_import_count_sees_reasons_and_their_absence(tmp_path: Path) -> None:
    package = _write(
        tmp_path,
        {
            "__init__.py": "",
            "a.py": (
                "import pkg.b\n\n\ndef f():\n    # lazy: heavy\n    from pkg import b\n"
                "    from pkg.b import (\n        c,\n    )\n    from pkg import b\n\n\n"
                "def g():\n    import json\n    from . import b\n"
            ),
            "b.py": "",
        },
    )
    assert lazy_imports(package) == [
        ("pkg/a.py", 6, True),
        ("pkg/a.py", 7, True),  # the same block
        ("pkg/a.py", 10, True),
        ("pkg/a.py", 15, False),  # json is not the package's, and says no more
    ]
