"""``legible-il rl sweep``: every trial of a spec as a Ray task (one CPU each), at most
``max_concurrent`` in flight, on a local Ray started for the sweep or on an existing cluster.

The sweep folder's ``sweep.json`` records what the sweep is (its expanded trials and
evaluation): a rerun of the same spec resumes, skipping the trials with a done.json (an
unfinished one resumes from its newest checkpoint); a different spec is refused.
"""

from __future__ import annotations

import json
import os
import socket
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

from legible_il.errors import UserError
from legible_il.rl.config import RLSweepConfig
from legible_il.sweep.spec import SweepSpec, Trial, load_spec
from legible_il.sweep.summary import write_summary
from legible_il.sweep.trial import read_done, run_trial, write_done

__all__ = ["sweep"]

STATE = "sweep.json"


def sweep(cfg: RLSweepConfig) -> Path:
    """Run (or resume) the sweep of ``cfg.spec`` in ``cfg.output``; return that folder,
    which then holds summary.md, summary.json and curves.png."""
    if cfg.max_concurrent is not None and cfg.max_concurrent < 1:
        raise UserError(f"--max-concurrent {cfg.max_concurrent}: it must be >= 1")
    spec = load_spec(cfg.spec)
    out = cfg.output.resolve()  # workers run elsewhere: their paths must not depend on cwd
    identity = spec.identity()
    _check_output(out, cfg.spec, identity)
    trials = spec.trials(out / "trials")
    records = {t.name: read_done(t.config.output) for t in trials}
    todo = [t for t in trials if records[t.name] is None]
    failed: dict[str, str] = {}
    if todo:
        with _ray(cfg.address, cfg.max_concurrent) as ray:
            _write_state(out, cfg.spec, identity)
            failed = _run(ray, spec, todo, records, cfg, len(trials) - len(todo))
    else:
        _write_state(out, cfg.spec, identity)
    done = [r for t in trials if (r := records[t.name]) is not None]
    write_summary(out, spec, done)
    if failed:
        named = "; ".join(f"{k}: {v}" for k, v in failed.items())
        raise UserError(
            f"{len(failed)} of {len(trials)} trials failed ({named}); the others are in "
            f"{out / 'summary.md'}; fix the cause and run the same command again"
        )
    return out


def _run(
    ray: Any,
    spec: SweepSpec,
    todo: list[Trial],
    records: dict[str, dict[str, Any] | None],
    cfg: RLSweepConfig,
    already: int,
) -> dict[str, str]:
    from tqdm import tqdm

    task = ray.remote(run_trial).options(num_cpus=1)
    limit = cfg.max_concurrent or len(todo)
    pending = list(todo)
    flying: dict[Any, Trial] = {}
    failed: dict[str, str] = {}
    bar = tqdm(
        total=len(todo) + already,
        initial=already,
        desc="trials",
        unit="trial",
        disable=not cfg.progress,
    )
    with bar:
        while pending or flying:
            while pending and len(flying) < limit:
                t = pending.pop(0)
                meta = {
                    "trial": t.name,
                    "variant": t.variant,
                    "seed": t.seed,
                    "settings": t.settings,
                }
                flying[task.remote(t.config, spec.eval, meta)] = t
            # A timeout, so that Ctrl-C reaches Python between waits (it would not inside one).
            ready, _ = ray.wait(list(flying), num_returns=1, timeout=1.0)
            if not ready:
                continue
            t = flying.pop(ready[0])
            try:
                record = ray.get(ready[0])
            except Exception as err:  # the trial's own error, kept short for the summary line
                cause = getattr(err, "cause", None) or err
                failed[t.name] = " ".join(f"{type(cause).__name__}: {cause}".split())[:300]
                bar.write(f"trial {t.name} failed: {failed[t.name]}")
                continue
            # Without shared storage the worker's done.json is on its node: keep one here too.
            if read_done(t.config.output) != record:
                write_done(t.config.output, record)
            records[t.name] = record
            bar.update(1)
            bar.set_postfix_str(t.name)
    return failed


def _check_output(out: Path, spec_path: Path, identity: dict[str, Any]) -> None:
    if out.exists() and not out.is_dir():
        raise UserError(f"--output {out} is a file; give a folder for the sweep")
    if not out.is_dir() or not any(out.iterdir()):
        return
    state = out / STATE
    if not state.is_file():
        held = ", ".join(sorted(p.name for p in out.iterdir())[:4])
        raise UserError(
            f"--output {out} holds files that are not a sweep's ({held}); choose a new folder"
        )
    try:
        saved = json.loads(state.read_text())
    except (OSError, ValueError) as err:
        raise UserError(
            f"--output {out}: cannot read {state} ({err}); choose a new folder"
        ) from None
    if saved.get("identity") != identity:
        raise UserError(
            f"--output {out} holds another sweep (made from {saved.get('spec_file')}, "
            f"{len(saved.get('identity', {}).get('trials', {}))} trials), not that of {spec_path}; "
            "choose a new folder, or rerun that sweep's spec to resume it"
        )


def _write_state(out: Path, spec_path: Path, identity: dict[str, Any]) -> None:
    out.mkdir(parents=True, exist_ok=True)
    state = {"spec_file": str(spec_path), "identity": identity}
    tmp = out / f".{STATE}.tmp"
    tmp.write_text(json.dumps(state, indent=2))
    os.replace(tmp, out / STATE)


@contextmanager
def _ray(address: str | None, max_concurrent: int | None) -> Iterator[Any]:
    """Ray, connected: a local instance started here (and shut down after) when ``address``
    is None, else the cluster at ``address``."""
    import logging

    # Ray would otherwise see `uv run` and have each worker build its own environment from
    # the working directory (slow, and offline it fails): workers use this interpreter's.
    os.environ.setdefault("RAY_ENABLE_UV_RUN_RUNTIME_ENV", "0")
    try:
        import ray
        from ray._private import ray_constants
    except ImportError:
        raise UserError(
            "rl sweep runs on Ray, which is not installed: `uv sync --extra cluster` "
            "(or `pip install 'legible-il[cluster]'`)"
        ) from None
    # Ray reads that variable once, when it is first imported: if something imported it
    # before this sweep, workers would still be given a `uv run` environment to build,
    # and under `uv run pytest` they hung there. Ray has no public switch for it.
    ray_constants.RAY_ENABLE_UV_RUN_RUNTIME_ENV = False
    if address is None:
        ray.init(
            # "local": a new instance even when a cluster runs on this machine (without it
            # Ray joins that one, and refuses num_cpus there).
            address="local",
            num_cpus=max_concurrent or os.cpu_count() or 1,
            include_dashboard=False,
            log_to_driver=False,
            logging_level=logging.WARNING,
            object_store_memory=200 * 1024 * 1024,  # trials pass tiny records, not tensors
        )
    else:
        _reachable(address)
        try:
            ray.init(address=address, log_to_driver=False, logging_level=logging.WARNING)
        except Exception as err:  # Ray raises ConnectionError, RuntimeError, ...
            raise UserError(
                f"--address {address}: cannot connect to a Ray cluster there "
                f"({' '.join(str(err).split())[:200]})"
            ) from None
    try:
        yield ray
    finally:
        ray.shutdown()


def _reachable(address: str) -> None:
    """Fail in seconds, not after Ray's minute of retries, when nothing listens there."""
    target = address
    if address == "auto":
        from ray._private.services import canonicalize_bootstrap_address

        try:
            found = canonicalize_bootstrap_address(address)
        except ConnectionError:
            found = None
        if found is None:
            raise UserError(
                "--address auto: no Ray cluster is running on this machine; start one with "
                "`ray start --head`, give its HOST:PORT, or leave --address out for a local Ray"
            )
        target = found
    host, _, port = target.removeprefix("ray://").rpartition(":")
    if not host or not port.isdigit():
        raise UserError(f"--address {address}: give auto, HOST:PORT or ray://HOST:PORT")
    try:
        socket.create_connection((host.strip("[]"), int(port)), timeout=5).close()
    except OSError as err:
        raise UserError(
            f"--address {address}: nothing answers at {host}:{port} ({err.strerror or err}); "
            "start the head node there with `ray start --head`, or leave --address out for a "
            "local Ray"
        ) from None
