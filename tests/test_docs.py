"""The README and docs/ as a reader follows them: every relative link and image resolves, every
``#anchor`` into a Markdown page names a heading there, and every ``legible-il COMMAND
[SUBCOMMAND]`` they show in code is a command that ``legible-il --help`` lists."""

from __future__ import annotations

import contextlib
import io
import re
from dataclasses import dataclass
from pathlib import Path
from urllib.parse import unquote

import pytest

from legible_il import cli

ROOT = Path(__file__).resolve().parents[1]
PAGES = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
RESULTS = sorted((ROOT / "docs" / "results").glob("*.md"))
"""Measured results and run logs: their links must resolve too, and the commands they ran
still exist."""

_FENCE = re.compile(r"^ {0,3}(`{3,}|~{3,})")
_LIST_ITEM = re.compile(r"^\s*(?:[-*+]|\d+[.)])\s")
_INLINE_CODE = re.compile(r"(?<!`)(`+)(?!`)(.+?)(?<!`)\1(?!`)", re.DOTALL)
# [text](target "title") and ![alt](target); the text may hold one level of brackets.
_LINK = re.compile(r"!?\[(?:[^\[\]]|\[[^\[\]]*\])*\]\(\s*(<[^>]*>|[^)\s]+)(?:\s+\"[^\"]*\")?\s*\)")
_REF_DEF = re.compile(r"^ {0,3}\[[^\]]+\]:\s*(\S+)", re.MULTILINE)
_HTML_LINK = re.compile(r"""<(?:a|img)\b[^>]*?\b(?:href|src)=["']([^"']+)["']""", re.IGNORECASE)
_HEADING = re.compile(r"^ {0,3}(#{1,6})\s+(.*?)(?:\s+#+)?\s*$")
_SCHEME = re.compile(r"^[A-Za-z][A-Za-z0-9+.-]*:")
# `legible-il CMD [SUB]` (not `.NAME.legible-il/` or a repo called legible-il-x), or the
# module form `-m legible_il.cli CMD [SUB]`.
_COMMAND = re.compile(
    r"(?:(?<![\w./-])legible-il|-m legible_il\.cli)(?![\w-])((?:[ \t]+[^\s`]+){0,2})"
)
_ANSI = re.compile(r"\x1b\[[0-9;]*m")
_USAGE_GROUP = re.compile(r"^usage: legible-il(?: [\w-]+)* \[-h\] \{([\w,-]+)\}", re.MULTILINE)


@dataclass(frozen=True)
class Page:
    path: Path
    code: list[tuple[int, str]]
    """Code, with the line it starts on: each line of a fenced or indented block, each inline
    code span."""
    prose: str
    """The text without code (code blanked out, line breaks kept, so offsets give lines)."""
    headings: list[str]


def parse(path: Path) -> Page:
    lines = path.read_text(encoding="utf-8").splitlines()
    code: list[tuple[int, str]] = []
    prose_lines: list[str] = []
    headings: list[str] = []
    fence: str | None = None
    in_list = False
    previous_blank = True
    for number, line in enumerate(lines, 1):
        opening = _FENCE.match(line)
        if fence is not None:  # inside a fenced block, until a fence as long, of the same char
            if opening and opening.group(1)[0] == fence[0] and len(opening.group(1)) >= len(fence):
                fence = None
            else:
                code.append((number, line))
            prose_lines.append("")
            continue
        if opening:
            fence = opening.group(1)
            prose_lines.append("")
            continue
        blank = not line.strip()
        indented_code = line.startswith("    ") and not blank and previous_blank and not in_list
        if indented_code or (line.startswith("    ") and code and code[-1][0] == number - 1):
            code.append((number, line))
            prose_lines.append("")
            continue
        if not blank and not line.startswith(" "):
            in_list = bool(_LIST_ITEM.match(line))
        heading = _HEADING.match(line)
        if heading:
            headings.append(heading.group(2))
        prose_lines.append(line)
        previous_blank = blank
    text = "\n".join(prose_lines)
    prose_chars = list(text)
    for span in _INLINE_CODE.finditer(text):
        line = text.count("\n", 0, span.start()) + 1
        code.append((line, span.group(2).replace("\n", " ")))
        for i in range(span.start(), span.end()):
            if prose_chars[i] != "\n":
                prose_chars[i] = " "
    return Page(path, code, "".join(prose_chars), headings)


def slugs(headings: list[str]) -> set[str]:
    """GitHub's heading anchors: the rendered text, lower-cased, punctuation dropped, spaces
    to hyphens; a repeated slug gets -1, -2, ..."""
    seen: dict[str, int] = {}
    result = set()
    for heading in headings:
        text = re.sub(r"!?\[([^\]]*)\]\([^)]*\)", r"\1", heading)  # links: their text
        text = re.sub(r"[`*]", "", text)
        slug = re.sub(r"[^\w\- ]", "", text.strip().lower()).replace(" ", "-")
        count = seen.get(slug, 0)
        seen[slug] = count + 1
        result.add(slug if count == 0 else f"{slug}-{count}")
    return result


def link_problems(page: Page) -> list[str]:
    targets = [
        (m.start(1), m.group(1))
        for pattern in (_LINK, _REF_DEF, _HTML_LINK)
        for m in pattern.finditer(page.prose)
    ]
    problems = []
    for offset, raw in targets:
        where = f"{page.path.relative_to(ROOT)}:{page.prose.count(chr(10), 0, offset) + 1}"
        target = raw.strip("<>")
        if _SCHEME.match(target):
            continue  # https:, mailto: ...: not checked here (no machine reaches them)
        path_part, _, anchor = target.partition("#")
        file = (page.path.parent / unquote(path_part)).resolve() if path_part else page.path
        if not file.is_relative_to(ROOT):
            problems.append(f"{where}: link {raw} leaves the repository")
        elif not file.exists():
            problems.append(f"{where}: link {raw}: no such file {file.relative_to(ROOT)}")
        elif (
            anchor
            and file.suffix == ".md"
            and unquote(anchor).lower() not in slugs(parse(file).headings)
        ):
            problems.append(f"{where}: link {raw}: no heading #{anchor} in {file.name}")
    return problems


def _help(argv: list[str]) -> str:
    out = io.StringIO()
    with contextlib.redirect_stdout(out), pytest.raises(SystemExit) as exited:
        cli.main([*argv, "--help"])
    assert exited.value.code == 0, f"legible-il {' '.join(argv)} --help failed"
    return _ANSI.sub("", out.getvalue())


def _choices(argv: list[str]) -> list[str]:
    group = _USAGE_GROUP.search(_help(argv))
    return group.group(1).split(",") if group else []


@pytest.fixture(scope="module")
def commands() -> dict[str, set[str]]:
    """Each command of `legible-il --help`, with the subcommands its own --help lists."""
    return {name: set(_choices([name])) for name in _choices([])}


def _is_argument(token: str) -> bool:
    """An option or a placeholder (--flag, [--flag], (--a | --b), <command>, COMMAND)."""
    return token[:1] in "-[(<{\\" or token == "|" or token.isupper()


def command_problems(page: Page, commands: dict[str, set[str]]) -> list[str]:
    problems = []
    for line, code in page.code:
        for match in _COMMAND.finditer(code):
            tokens = [token.rstrip(",;:.)") for token in match.group(1).split()]
            where = f"{page.path.relative_to(ROOT)}:{line}: {match.group(0).strip()!r}"
            if not tokens or _is_argument(tokens[0]):
                continue
            names = tokens[0].split("|")
            for name in names:
                if name not in commands:
                    problems.append(f"{where}: no command {name!r} in legible-il --help")
            if len(names) != 1 or names[0] not in commands or not commands[names[0]]:
                continue
            if len(tokens) < 2 or _is_argument(tokens[1]):
                continue
            for sub in tokens[1].split("|"):
                if sub not in commands[names[0]]:
                    problems.append(
                        f"{where}: no subcommand {sub!r} in legible-il {names[0]} --help"
                    )
    return problems


def test_the_help_lists_commands_and_subcommands(commands):
    # The collector reads both levels, else the command check below would pass anything.
    assert {"record", "train", "eval", "dataset", "rl"} <= commands.keys()
    assert {"push", "validate"} <= commands["dataset"]
    assert {"train", "export"} <= commands["rl"]
    assert commands["train"] == set()


@pytest.mark.parametrize("path", PAGES + RESULTS, ids=lambda p: str(p.relative_to(ROOT)))
def test_links_and_images_resolve(path):
    problems = link_problems(parse(path))
    assert not problems, "\n".join(problems)


@pytest.mark.parametrize("path", PAGES + RESULTS, ids=lambda p: str(p.relative_to(ROOT)))
def test_named_commands_exist(path, commands):
    problems = command_problems(parse(path), commands)
    assert not problems, "\n".join(problems)


def test_readme_table_has_a_line_for_every_command(commands):
    """The README's command table: one row for each command and each subcommand."""
    rows = [line for line in (ROOT / "README.md").read_text().splitlines() if line[:3] == "| `"]
    listed = set()
    for row in rows:
        match = _COMMAND.search(row.split("|")[1])
        if match:
            listed.add(" ".join(match.group(1).split()))
    expected = {
        f"{name} {sub}".strip() for name, subs in commands.items() for sub in (subs or {""})
    }
    assert listed == expected, f"missing: {expected - listed}; not commands: {listed - expected}"
