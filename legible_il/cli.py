"""The ``legible-il`` command: a thin ``main()`` over one plain function per subcommand.

Only light modules are imported here, so ``legible-il --help`` answers at once; each command
imports MuJoCo, torch or LeRobot when it runs.
"""

from __future__ import annotations

import gc
import json
import os
import signal
import sys
import threading
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Annotated, Any, Union

import tyro

from legible_il.bc.config import TrainConfig
from legible_il.datasets.config import GenerateConfig, MigrateConfig, ValidateConfig
from legible_il.deploy.config import RolloutConfig
from legible_il.emulator.config import EmulatorConfig
from legible_il.errors import UserError
from legible_il.eval.config import EvalConfig, ScoreConfig
from legible_il.hub.config import (
    DatasetPullConfig,
    DatasetPushConfig,
    InfoConfig,
    PolicyPullConfig,
    PolicyPushConfig,
)
from legible_il.render import RenderConfig
from legible_il.rl.config import RLExportConfig, RLSweepConfig, RLTrainConfig
from legible_il.study.config import (
    CreateConfig,
    ExportConfig,
    FitConfig,
    ReportConfig,
    ServeConfig,
    SimulateConfig,
)
from legible_il.teleop.config import RecordConfig

__all__ = ["COMMANDS", "GROUPS", "Entry", "command_type", "entry", "main"]


def json_safe(value: Any) -> Any:
    """``value`` with every NaN or infinity made null: what is printed is JSON (Python's
    ``NaN`` is not), so that ``jq`` and every other reader can take it."""
    if isinstance(value, float):
        return value if value == value and value not in (float("inf"), float("-inf")) else None
    if isinstance(value, dict):
        return {k: json_safe(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [json_safe(v) for v in value]
    return value


def _train(result: dict[str, Any], cfg: TrainConfig) -> dict[str, Any] | None:
    # Under `accelerate launch` every process runs the command; one summary is enough.
    return result if os.environ.get("RANK", "0") == "0" else None


def _dataset_validate(report: dict[str, Any], cfg: ValidateConfig) -> dict[str, Any]:
    if not report["ok"]:
        print(json.dumps(report, indent=2))  # the full report, then one line and exit 2
        named = "; ".join(f"{f['kind']} ({f['where']})" for f in report["faults"])
        raise UserError(f"{cfg.dataset}: {len(report['faults'])} fault(s): {named}")
    return report


@dataclass(frozen=True)
class Entry:
    """One command: its name under its group, its config and the plain function it runs."""

    name: str
    """The command ('eval'), or the group and the command ('dataset push')."""
    config: type
    """Its config, parsed from the command line by tyro (its docstring is the help)."""
    run: str
    """``module:function`` that runs it, imported only when it does (``--help`` stays
    instant): the function takes the config and returns what is printed as JSON."""
    result: Callable[[Any, Any], Any] | None = None
    """What to print instead of the function's return, given it and the config."""


COMMANDS: tuple[Entry, ...] = (
    Entry("render", RenderConfig, "legible_il.render:render"),
    Entry("score", ScoreConfig, "legible_il.eval.score:score"),
    Entry("generate", GenerateConfig, "legible_il.datasets.generate:generate"),
    Entry("train", TrainConfig, "legible_il.bc.train:train", _train),
    Entry("eval", EvalConfig, "legible_il.eval.evaluate:evaluate"),
    Entry(
        "record", RecordConfig, "legible_il.teleop.panel:record", lambda d, _: {"dataset": str(d)}
    ),
    Entry("rollout", RolloutConfig, "legible_il.deploy.rollout:run_rollout"),
    Entry("emulate-xarm", EmulatorConfig, "legible_il.emulator.server:run"),
    Entry("dataset push", DatasetPushConfig, "legible_il.hub.dataset:push_dataset"),
    Entry("dataset pull", DatasetPullConfig, "legible_il.hub.dataset:pull_dataset"),
    Entry("dataset info", InfoConfig, "legible_il.hub.info:dataset_info"),
    Entry(
        "dataset validate",
        ValidateConfig,
        "legible_il.datasets.validate:validate",
        _dataset_validate,
    ),
    Entry("dataset migrate", MigrateConfig, "legible_il.datasets.migrate:migrate"),
    Entry("policy push", PolicyPushConfig, "legible_il.hub.policy:push_policy"),
    Entry("policy pull", PolicyPullConfig, "legible_il.hub.policy:pull_policy"),
    Entry("rl train", RLTrainConfig, "legible_il.rl.train:train"),
    Entry(
        "rl export",
        RLExportConfig,
        "legible_il.rl.export:export_run",
        lambda p, _: {"policy": str(p)},
    ),
    Entry(
        "rl sweep",
        RLSweepConfig,
        "legible_il.sweep.runner:sweep",
        lambda folder, _: {"summary": str(folder / "summary.md")},
    ),
    Entry("study create", CreateConfig, "legible_il.study.create:create_study"),
    Entry("study serve", ServeConfig, "legible_il.study.serve:serve"),
    Entry("study simulate", SimulateConfig, "legible_il.study.simulate:simulate"),
    Entry("study report", ReportConfig, "legible_il.study.report:report"),
    Entry("study export", ExportConfig, "legible_il.study.export:export"),
    Entry("study fit", FitConfig, "legible_il.study.fit:fit"),
)
"""Every command, once: the command line and what runs are both built from this table."""

GROUPS = {
    "dataset": "Datasets: push, pull, info, validate, migrate.",
    "policy": "Policies: push, pull.",
    "rl": "Reinforcement learning of legible reaching (SAC on joint torques).",
    "study": "The human legibility study: create, serve, simulate, report, export, fit.",
}
"""The help line of each group of commands."""


def _subcommand(name: str, config: type) -> Any:
    return Annotated[config, tyro.conf.subcommand(name, description=config.__doc__)]


def command_type() -> Any:
    """The tyro union of every command of :data:`COMMANDS`, groups nested."""
    top: dict[str, Any] = {}
    grouped: dict[str, list[Any]] = {}
    for entry in COMMANDS:
        group, _, name = entry.name.rpartition(" ")
        if group:
            grouped.setdefault(group, []).append(_subcommand(name, entry.config))
        else:
            top[name] = _subcommand(name, entry.config)
    for group, members in grouped.items():
        union = Union[tuple(members)]  # noqa: UP007 (a union built at run time)
        if group == "rl":  # no prefixes: `legible-il rl train --output DIR --reach3d 1`
            union = tyro.conf.OmitArgPrefixes[union]  # type: ignore[misc]
        top[group] = Annotated[union, tyro.conf.subcommand(group, description=GROUPS[group])]
    return Union[tuple(top.values())]  # noqa: UP007


def _run(cfg: Any) -> Any:
    """Run the command ``cfg`` is the config of; what it prints."""
    import importlib

    entry = next(e for e in COMMANDS if type(cfg) is e.config)
    module, _, function = entry.run.partition(":")
    result = getattr(importlib.import_module(module), function)(cfg)
    if entry.result is None:
        return result
    return entry.result(result, cfg)


class Terminated(KeyboardInterrupt):
    """SIGTERM, raised where Ctrl-C would be: every command finalises what it wrote on the
    way out (a dataset, a run folder) as it does for Ctrl-C, instead of dying mid-write."""


def _terminate(signum: int, frame: object) -> None:
    raise Terminated


def main(argv: Sequence[str] | None = None) -> int:
    """Parse ``argv``, run the command, print its result as JSON; 2 on bad input; 130 after
    Ctrl-C and 143 after SIGTERM, each said in one line."""
    if threading.current_thread() is threading.main_thread():
        signal.signal(signal.SIGTERM, _terminate)
    try:
        cfg = tyro.cli(
            command_type(),
            args=argv,
            prog="legible-il",
            description="Viewpoint-aware legible motion for the xArm6: simulate, record, score.",
        )
        try:
            result = _run(cfg)
        except UserError as err:
            print(f"legible-il: error: {err}", file=sys.stderr)
            return 2
        except Terminated:
            print("legible-il: interrupted (SIGTERM); what was saved is kept", file=sys.stderr)
            return 143
        except KeyboardInterrupt:
            print("legible-il: interrupted", file=sys.stderr)
            return 130
        if result is not None:
            print(json.dumps(json_safe(result), indent=2, allow_nan=False))
            sys.stdout.flush()
    except BrokenPipeError:
        # The reader left (`legible-il eval --help | head`): not an error of ours. Point
        # stdout at /dev/null so that the interpreter's own flush at exit cannot raise again.
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 141  # 128 + SIGPIPE, as a shell reports a command its pipe's reader left
    return 0


def entry() -> None:
    """The ``legible-il`` program: :func:`main`, then the process's exit with its code."""
    code = main()
    # The interpreter's last garbage collections would walk every object that LeRobot, torch
    # and MuJoCo made (half a million): 1.5 s of a command's exit (benchmarks/bench_imports.py).
    # Frozen, they are left to the exit: atexit handlers and the modules' teardown run as
    # before; only garbage in reference cycles is not collected first.
    gc.freeze()
    sys.exit(code)


if __name__ == "__main__":
    entry()
