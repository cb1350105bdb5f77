"""One trial of a sweep, as a Ray worker runs it: train (resuming), evaluate, then write
``done.json`` last, so a trial with a done.json is finished and a rerun skips it."""

from __future__ import annotations

import csv
import json
import os
import time
from pathlib import Path
from typing import Any

from legible_il.durable import fsync_dir
from legible_il.eval.config import EvalConfig
from legible_il.legibility.results import cross_view_drops
from legible_il.rl.train import train
from legible_il.task.viewpoint import Viewpoint

__all__ = ["DONE", "read_done", "run_trial", "write_done"]

DONE = "done.json"


def run_trial(
    config: Any, eval_spec: Any, meta: dict[str, Any], progress: bool = False
) -> dict[str, Any]:
    """Train ``config`` (an RLTrainConfig) in its run folder, evaluate its policy into
    RUN/eval, write RUN/done.json; return what done.json holds.

    ``meta``: the trial's name, variant, seed and varied settings, copied into the record."""
    from dataclasses import replace

    # lazy: torch, MuJoCo; only a Ray worker runs a trial, the sweep's driver imports this
    from legible_il.eval.evaluate import evaluate

    t0 = time.perf_counter()
    trained = train(replace(config, progress=progress))
    run: Path = config.output
    # overwrite: an evaluation cut short by an interruption is redone whole.
    result = evaluate(
        EvalConfig(
            output=run / "eval",
            policy=str(run / "policy"),
            viewpoints=tuple(Viewpoint.parse(v) for v in eval_spec.viewpoints),
            episodes=eval_spec.episodes,
            cross_view=eval_spec.cross_view,
            seed=eval_spec.seed,
            max_seconds=eval_spec.max_seconds,
            overwrite=True,
            progress=progress,
        )
    )
    matched = {
        c["query_viewpoint"]: c
        for c in result["conditions"]
        if c["query_viewpoint"] == c["observer_viewpoint"]
    }
    record = {
        **meta,
        "run": str(run),
        "training": {
            "steps": trained["steps"],
            "resumed_from": trained["resumed_from"],
            "wall_s": trained["wall_s"],
            "success": trained["final_success_rate"],
        },
        "eval": {
            "episodes": eval_spec.episodes,
            "success": {v: c["success_rate"] for v, c in matched.items()},
            "pace_fair_score_arrived": {
                v: c["pace_fair_score_arrived"]["mean"] for v, c in matched.items()
            },
            "observer_score_arrived": {
                v: c["observer_score_arrived"]["mean"] for v, c in matched.items()
            },
            "cross_view_drop": {
                f"{d['query']}->{d['observer']}": d["drop"] for d in cross_view_drops(result)
            },
            "seconds": result["seconds"],
        },
        "wall_s": round(time.perf_counter() - t0, 1),
        "curve": _curve(run / "episodes.csv"),
        "where": _where(),
    }
    write_done(run, record)
    return record


def _where() -> dict[str, Any]:
    """The machine, and the Ray node, that ran the trial (which node of a cluster did what)."""
    import socket
    import sys

    node = None
    ray = sys.modules.get("ray")  # imported by the worker running this task, if any
    if ray is not None and ray.is_initialized():
        node = ray.get_runtime_context().get_node_id()
    return {"host": socket.gethostname(), "ray_node": node, "pid": os.getpid()}


def _curve(episodes_csv: Path) -> dict[str, list[int]]:
    """Each training episode's end step and success, every viewpoint pooled (for curves.png)."""
    steps: list[int] = []
    success: list[int] = []
    if episodes_csv.is_file():
        with episodes_csv.open(newline="") as f:
            for row in csv.DictReader(f):
                steps.append(int(row["step"]))
                success.append(int(row["success"]))
    return {"step": steps, "success": success}


def write_done(run: Path, record: dict[str, Any]) -> None:
    """RUN/done.json, atomically (a temporary file renamed over it, both fsynced): a kill
    leaves either no done.json or a whole one."""
    run.mkdir(parents=True, exist_ok=True)
    tmp = run / f".{DONE}.{os.getpid()}.tmp"
    with tmp.open("w") as f:
        json.dump(record, f, indent=2)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, run / DONE)
    fsync_dir(run)


def read_done(run: Path) -> dict[str, Any] | None:
    """The record of a finished trial, or None if it has not finished."""
    path = run / DONE
    if not path.is_file():
        return None
    try:
        return json.loads(path.read_text())
    except (OSError, ValueError):
        return None  # unreadable: the trial runs again, and rewrites it
