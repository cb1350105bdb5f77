"""The ``legible-il`` command: a thin ``main()`` over one plain function per subcommand.

Only light modules are imported here, so ``legible-il --help`` answers at once; each command
imports MuJoCo, torch or LeRobot when it runs.
"""

from __future__ import annotations

import json
import os
import signal
import sys
import threading
from collections.abc import Sequence
from typing import Annotated, Any

import tyro

from legible_il.datasets.generate import GenerateConfig
from legible_il.datasets.migrate import MigrateConfig
from legible_il.datasets.validate import ValidateConfig
from legible_il.emulator.config import EmulatorConfig
from legible_il.errors import UserError
from legible_il.eval.evaluate import EvalConfig
from legible_il.eval.score import ScoreConfig
from legible_il.hub.dataset import DatasetPullConfig, DatasetPushConfig
from legible_il.hub.info import InfoConfig
from legible_il.hub.policy import PolicyPullConfig, PolicyPushConfig
from legible_il.policies.deploy import RolloutConfig
from legible_il.policies.train import TrainConfig
from legible_il.render import RenderConfig
from legible_il.rl.config import RLCommand, RLSweepConfig, RLTrainConfig
from legible_il.study.config import (
    CreateConfig,
    ExportConfig,
    FitConfig,
    ReportConfig,
    ServeConfig,
    SimulateConfig,
)
from legible_il.teleop.panel import RecordConfig

__all__ = ["main"]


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


def _render(cfg: RenderConfig) -> dict[str, Any]:
    from legible_il.render import render

    return render(cfg)


def _generate(cfg: GenerateConfig) -> dict[str, Any]:
    from legible_il.datasets.generate import generate

    return generate(cfg)


def _train(cfg: TrainConfig) -> dict[str, Any] | None:
    import os

    from legible_il.policies.train import train

    result = train(cfg)
    # Under `accelerate launch` every process runs this; one summary is enough.
    return result if os.environ.get("RANK", "0") == "0" else None


def _eval(cfg: EvalConfig) -> dict[str, Any]:
    from legible_il.eval.evaluate import evaluate

    return evaluate(cfg)


def _score(cfg: ScoreConfig) -> dict[str, Any]:
    from legible_il.eval.score import score

    return score(cfg)


def _record(cfg: RecordConfig) -> dict[str, Any]:
    from legible_il.teleop.panel import record

    return {"dataset": str(record(cfg))}


def _rollout(cfg: RolloutConfig) -> dict[str, Any]:
    from legible_il.policies.deploy import run_rollout

    return run_rollout(cfg)


def _emulate_xarm(cfg: EmulatorConfig) -> dict[str, Any]:
    from legible_il.emulator.server import run

    return run(cfg)


def _dataset_push(cfg: DatasetPushConfig) -> dict[str, Any]:
    from legible_il.hub.dataset import push_dataset

    return push_dataset(cfg)


def _dataset_pull(cfg: DatasetPullConfig) -> dict[str, Any]:
    from legible_il.hub.dataset import pull_dataset

    return pull_dataset(cfg)


def _dataset_info(cfg: InfoConfig) -> dict[str, Any]:
    from legible_il.hub.info import dataset_info

    return dataset_info(cfg)


def _dataset_validate(cfg: ValidateConfig) -> dict[str, Any]:
    from legible_il.datasets.validate import validate

    report = validate(cfg)
    if not report["ok"]:
        print(json.dumps(report, indent=2))  # the full report, then one line and exit 2
        named = "; ".join(f"{f['kind']} ({f['where']})" for f in report["faults"])
        raise UserError(f"{cfg.dataset}: {len(report['faults'])} fault(s): {named}")
    return report


def _dataset_migrate(cfg: MigrateConfig) -> dict[str, Any]:
    from legible_il.datasets.migrate import migrate

    return migrate(cfg)


def _policy_push(cfg: PolicyPushConfig) -> dict[str, Any]:
    from legible_il.hub.policy import push_policy

    return push_policy(cfg)


def _policy_pull(cfg: PolicyPullConfig) -> dict[str, Any]:
    from legible_il.hub.policy import pull_policy

    return pull_policy(cfg)


DatasetCommand = (
    Annotated[
        DatasetPushConfig, tyro.conf.subcommand("push", description=DatasetPushConfig.__doc__)
    ]
    | Annotated[
        DatasetPullConfig, tyro.conf.subcommand("pull", description=DatasetPullConfig.__doc__)
    ]
    | Annotated[InfoConfig, tyro.conf.subcommand("info", description=InfoConfig.__doc__)]
    | Annotated[
        ValidateConfig, tyro.conf.subcommand("validate", description=ValidateConfig.__doc__)
    ]
    | Annotated[MigrateConfig, tyro.conf.subcommand("migrate", description=MigrateConfig.__doc__)]
)
PolicyCommand = (
    Annotated[PolicyPushConfig, tyro.conf.subcommand("push", description=PolicyPushConfig.__doc__)]
    | Annotated[
        PolicyPullConfig, tyro.conf.subcommand("pull", description=PolicyPullConfig.__doc__)
    ]
)


def _study_create(cfg: CreateConfig) -> dict[str, Any]:
    from legible_il.study.create import create_study

    return create_study(cfg)


def _study_serve(cfg: ServeConfig) -> dict[str, Any]:
    from legible_il.study.serve import serve

    return serve(cfg)


def _study_simulate(cfg: SimulateConfig) -> dict[str, Any]:
    from legible_il.study.simulate import simulate

    return simulate(cfg)


def _study_report(cfg: ReportConfig) -> dict[str, Any]:
    from legible_il.study.report import report

    return report(cfg)


def _study_export(cfg: ExportConfig) -> dict[str, Any]:
    from legible_il.study.export import export

    return export(cfg)


def _study_fit(cfg: FitConfig) -> dict[str, Any]:
    from legible_il.study.fit import fit

    return fit(cfg)


StudyCommand = (
    Annotated[CreateConfig, tyro.conf.subcommand("create", description=CreateConfig.__doc__)]
    | Annotated[ServeConfig, tyro.conf.subcommand("serve", description=ServeConfig.__doc__)]
    | Annotated[
        SimulateConfig, tyro.conf.subcommand("simulate", description=SimulateConfig.__doc__)
    ]
    | Annotated[ReportConfig, tyro.conf.subcommand("report", description=ReportConfig.__doc__)]
    | Annotated[ExportConfig, tyro.conf.subcommand("export", description=ExportConfig.__doc__)]
    | Annotated[FitConfig, tyro.conf.subcommand("fit", description=FitConfig.__doc__)]
)


def _rl(cfg: RLCommand) -> dict[str, Any]:
    if isinstance(cfg.command, RLTrainConfig):
        from legible_il.rl.train import train as rl_train

        return rl_train(cfg.command)
    if isinstance(cfg.command, RLSweepConfig):
        from legible_il.sweep.runner import sweep

        return {"summary": str(sweep(cfg.command) / "summary.md")}
    from legible_il.rl.export import export_run

    return {"policy": str(export_run(cfg.command))}


Command = (
    Annotated[RenderConfig, tyro.conf.subcommand("render", description=RenderConfig.__doc__)]
    | Annotated[ScoreConfig, tyro.conf.subcommand("score", description=ScoreConfig.__doc__)]
    | Annotated[
        GenerateConfig, tyro.conf.subcommand("generate", description=GenerateConfig.__doc__)
    ]
    | Annotated[TrainConfig, tyro.conf.subcommand("train", description=TrainConfig.__doc__)]
    | Annotated[EvalConfig, tyro.conf.subcommand("eval", description=EvalConfig.__doc__)]
    | Annotated[RecordConfig, tyro.conf.subcommand("record", description=RecordConfig.__doc__)]
    | Annotated[RolloutConfig, tyro.conf.subcommand("rollout", description=RolloutConfig.__doc__)]
    | Annotated[
        EmulatorConfig,
        tyro.conf.subcommand("emulate-xarm", description=EmulatorConfig.__doc__),
    ]
    | Annotated[
        DatasetCommand,
        tyro.conf.subcommand(
            "dataset", description="Datasets: push, pull, info, validate, migrate."
        ),
    ]
    | Annotated[PolicyCommand, tyro.conf.subcommand("policy", description="Policies: push, pull.")]
    | Annotated[RLCommand, tyro.conf.subcommand("rl", description=RLCommand.__doc__)]
    | Annotated[
        StudyCommand,
        tyro.conf.subcommand(
            "study",
            description="The human legibility study: create, serve, simulate, report, export, fit.",
        ),
    ]
)

_RUNNERS = {
    RenderConfig: _render,
    ScoreConfig: _score,
    GenerateConfig: _generate,
    TrainConfig: _train,
    EvalConfig: _eval,
    RecordConfig: _record,
    RolloutConfig: _rollout,
    EmulatorConfig: _emulate_xarm,
    DatasetPushConfig: _dataset_push,
    DatasetPullConfig: _dataset_pull,
    InfoConfig: _dataset_info,
    ValidateConfig: _dataset_validate,
    MigrateConfig: _dataset_migrate,
    PolicyPushConfig: _policy_push,
    PolicyPullConfig: _policy_pull,
    RLCommand: _rl,
    CreateConfig: _study_create,
    ServeConfig: _study_serve,
    SimulateConfig: _study_simulate,
    ReportConfig: _study_report,
    ExportConfig: _study_export,
    FitConfig: _study_fit,
}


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
            Command,  # type: ignore[arg-type]
            args=argv,
            prog="legible-il",
            description="Viewpoint-aware legible motion for the xArm6: simulate, record, score.",
        )
        try:
            result = _RUNNERS[type(cfg)](cfg)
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


if __name__ == "__main__":
    sys.exit(main())
