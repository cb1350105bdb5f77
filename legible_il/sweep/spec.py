"""The sweep spec: a YAML file of base settings, a grid and/or named variants, seeds and the
evaluation, read strictly into typed trials (each an :class:`RLTrainConfig`).

```yaml
base: {steps: 200000, reward: paper}          # rl train settings shared by every trial
grid: {success_bonus: [10, 30]}               # every combination of these values ...
variants:                                     # ... crossed with each of these
  - {name: shaped, reach3d: 1}
  - {name: precision, reach3d: 1, precision: 1}
seeds: [0, 1]
eval: {episodes: 30, cross_view: true}
```

A setting is a field of ``rl train`` as its flag names it, with underscores or dashes
(``n_envs`` or ``n-envs``; the shaping terms ``reach3d``, ``success_bonus``, ... directly).
Anything else is refused with the list of valid names: a typo must not run an experiment
that silently ignores it.
"""

from __future__ import annotations

import itertools
import json
import re
from dataclasses import asdict, dataclass, field, fields, replace
from pathlib import Path
from typing import Any, get_type_hints

from legible_il.errors import UserError
from legible_il.rl.config import RLTrainConfig, ShapingFlags
from legible_il.rl.train import check_config
from legible_il.task.viewpoint import Viewpoint, ViewpointError
from legible_il.task.views import ViewsConfig

__all__ = ["EvalSpec", "SweepSpec", "Trial", "load_spec", "setting_names"]

_SWEEP_OWNED = ("output", "seed", "resume", "progress", "shaping", "views")
"""RLTrainConfig fields the sweep sets itself (seeds come from ``seeds:``), or builds from
settings named as their flags are (the shaping terms, the views)."""
_VIEW_SETTINGS: dict[str, Any] = {
    "viewpoints": tuple[str, ...],
    "view_region": str,
    "hold_out_grid": tuple[float, float] | None,
    "hold_out_radius": float,
}
"""The views' settings, as a spec writes them (parsed into a ViewsConfig by ``_config``)."""
_TOP = ("base", "grid", "variants", "seeds", "eval")
_NAME = re.compile(r"^[A-Za-z0-9][A-Za-z0-9._=,+-]*$")


@dataclass(frozen=True)
class EvalSpec:
    """The evaluation run on each finished policy (``legible-il eval`` settings)."""

    episodes: int = 30
    """Episodes per query viewpoint, on held-out scenes."""
    cross_view: bool = True
    """Also score every motion from every other viewpoint (the cross-view drop needs it)."""
    viewpoints: tuple[str, ...] = ("top", "side")
    """Viewpoints evaluated."""
    seed: int = 2024
    """Seed of the held-out scenes."""
    max_seconds: float = 8.0
    """Time limit of a rollout, s."""


@dataclass(frozen=True)
class Trial:
    """One (variant, seed): a run folder trained with ``config`` and then evaluated."""

    name: str
    """Folder name under DIR/trials: ``<variant>__seed<k>``."""
    variant: str
    seed: int
    settings: dict[str, Any]
    """The value of each setting the sweep varies, as this trial trains with it."""
    config: RLTrainConfig


@dataclass(frozen=True)
class SweepSpec:
    """A parsed, checked spec."""

    path: Path
    """The YAML file it was read from (for error messages)."""
    base: dict[str, Any]
    variants: tuple[tuple[str, dict[str, Any]], ...]
    """(label, overrides) of every variant: each grid point crossed with each named one."""
    seeds: tuple[int, ...]
    eval: EvalSpec = field(default_factory=EvalSpec)

    def varied(self) -> tuple[str, ...]:
        """The settings some variant overrides, in the order first named."""
        return tuple(dict.fromkeys(k for _, o in self.variants for k in o))

    def trials(self, root: Path) -> list[Trial]:
        """Every (variant, seed), its run folder under ``root``."""
        out = []
        for label, overrides in self.variants:
            for seed in self.seeds:
                name = f"{label}__seed{seed}"
                cfg = _config(root / name, seed, {**self.base, **overrides})
                terms, flat = cfg.reward_terms(), cfg.settings()
                settings = {
                    k: _plain(getattr(terms, k) if hasattr(terms, k) else flat[k])
                    for k in self.varied()
                }
                out.append(Trial(name, label, seed, settings, cfg))
        return out

    def identity(self) -> dict[str, Any]:
        """What makes two sweeps the same (the expanded trials and the evaluation): a
        folder holding one is resumed only by the same."""
        trials = self.trials(Path("."))
        return {
            "trials": {
                t.name: {k: _plain(v) for k, v in t.config.settings().items() if k != "output"}
                for t in trials
            },
            "eval": _plain(asdict(self.eval)),
        }


def setting_names() -> list[str]:
    """The settings a spec may name: rl train's, less those the sweep owns, plus the
    shaping terms."""
    top = [f.name for f in fields(RLTrainConfig) if f.name not in _SWEEP_OWNED]
    return sorted([*top, *(f.name for f in fields(ShapingFlags)), *_VIEW_SETTINGS])


def load_spec(path: Path) -> SweepSpec:
    """Read and check ``path``; every fault is one :class:`UserError` naming the file."""
    import yaml

    try:
        raw = yaml.safe_load(path.read_text())
    except OSError as err:
        raise UserError(f"spec {path}: cannot read it ({err.strerror})") from None
    except yaml.YAMLError as err:
        raise UserError(f"spec {path}: not valid YAML ({_one_line(err)})") from None
    if not isinstance(raw, dict):
        raise UserError(f"spec {path}: expected a mapping with keys {', '.join(_TOP)}")
    _known(path, "the spec", raw, _TOP)
    base = _settings(path, "base", raw.get("base") or {})
    variants = _variants(path, raw)
    seeds = raw.get("seeds", [0])
    if not isinstance(seeds, list) or not seeds or not all(_is_int(s) for s in seeds):
        raise UserError(f"spec {path}: seeds: give a non-empty list of integers, e.g. [0, 1]")
    if len(set(seeds)) != len(seeds):
        raise UserError(f"spec {path}: seeds: {seeds} repeats a seed")
    spec = SweepSpec(path, base, variants, tuple(seeds), _eval(path, raw.get("eval") or {}))
    _check_trials(spec)
    return spec


def _variants(path: Path, raw: dict[str, Any]) -> tuple[tuple[str, dict[str, Any]], ...]:
    if "grid" not in raw and "variants" not in raw:
        raise UserError(f"spec {path}: give a grid: or variants: (what the sweep varies)")
    points: list[tuple[str, dict[str, Any]]] = [("", {})]
    if "grid" in raw:
        grid = raw["grid"]
        if not isinstance(grid, dict) or not grid:
            raise UserError(
                f"spec {path}: grid is empty; give setting: [values], e.g. grid: "
                "{success_bonus: [10, 30]}"
            )
        for k, values in grid.items():
            if not isinstance(values, list) or not values:
                raise UserError(f"spec {path}: grid.{k}: give a non-empty list of values")
        checked = {k: [_setting(path, "grid", k, v)[1] for v in vs] for k, vs in grid.items()}
        keys = [_canonical(k) for k in grid]
        points = [
            (
                ",".join(f"{k}={_label(v)}" for k, v in zip(keys, combo, strict=True)),
                dict(zip(keys, combo, strict=True)),
            )
            for combo in itertools.product(*checked.values())
        ]
    named: list[tuple[str, dict[str, Any]]] = [("", {})]
    if "variants" in raw:
        listed = raw["variants"]
        if not isinstance(listed, list) or not listed:
            raise UserError(
                f"spec {path}: variants is empty; give a list of {{name: ..., setting: value}}"
            )
        named = []
        for i, v in enumerate(listed):
            if not isinstance(v, dict) or not isinstance(v.get("name"), str):
                raise UserError(f"spec {path}: variants[{i}]: give a mapping with a name: key")
            name = v["name"]
            if not _NAME.match(name):
                raise UserError(
                    f"spec {path}: variants[{i}].name {name!r}: use letters, digits and . _ = , + -"
                )
            rest = {k: x for k, x in v.items() if k != "name"}
            named.append((name, _settings(path, f"variants[{i}] ({name})", rest)))
    out = []
    for (vn, vo), (gn, go) in itertools.product(named, points):
        out.append((",".join(p for p in (vn, gn) if p), {**vo, **go}))
    labels = [label for label, _ in out]
    dup = next((x for x in labels if labels.count(x) > 1), None)
    if dup is not None:
        raise UserError(f"spec {path}: two variants are named {dup!r}; give each its own name")
    return tuple(out)


def _settings(path: Path, where: str, raw: Any) -> dict[str, Any]:
    if not isinstance(raw, dict):
        raise UserError(f"spec {path}: {where}: expected a mapping of setting: value")
    return dict(_setting(path, where, k, v) for k, v in raw.items())


def _setting(path: Path, where: str, key: Any, value: Any) -> tuple[str, Any]:
    from pydantic import TypeAdapter, ValidationError

    name = _canonical(key)
    hints = _hints()
    if name not in hints:
        owned = " (the sweep sets it: give seeds: instead)" if name == "seed" else ""
        if name in ("output", "resume", "progress"):
            owned = " (the sweep sets it)"
        raise UserError(
            f"spec {path}: {where}: unknown setting {key!r}{owned}; valid settings: "
            f"{', '.join(setting_names())}"
        )
    try:
        return name, TypeAdapter(hints[name]).validate_python(value, strict=_is_number(hints[name]))
    except ValidationError as err:
        msg = err.errors()[0]["msg"]
        raise UserError(f"spec {path}: {where}.{key}: {value!r}: {msg}") from None


def _eval(path: Path, raw: Any) -> EvalSpec:
    from pydantic import TypeAdapter, ValidationError

    if not isinstance(raw, dict):
        raise UserError(f"spec {path}: eval: expected a mapping, e.g. {{episodes: 30}}")
    hints = get_type_hints(EvalSpec)
    _known(path, "eval", raw, tuple(hints))
    values = {}
    for k, v in raw.items():
        try:
            values[k] = TypeAdapter(hints[k]).validate_python(v, strict=_is_number(hints[k]))
        except ValidationError as err:
            msg = err.errors()[0]["msg"]
            raise UserError(f"spec {path}: eval.{k}: {v!r}: {msg}") from None
    spec = EvalSpec(**values)
    if spec.episodes < 1:
        raise UserError(f"spec {path}: eval.episodes {spec.episodes}: it must be >= 1")
    for view in spec.viewpoints:  # refused here, not after every trial has trained
        try:
            Viewpoint.parse(view)
        except ViewpointError as err:
            raise UserError(f"spec {path}: eval.viewpoints: {err}") from None
    return spec


def _check_trials(spec: SweepSpec) -> None:
    """Each trial's settings as ``rl train`` checks them, before any trial starts."""
    for t in spec.trials(Path("trials")):
        try:
            check_config(replace(t.config, output=Path("/nonexistent-sweep-check")))
        except UserError as err:
            raise UserError(f"spec {spec.path}: variant {t.variant}: {err}") from None


def _config(output: Path, seed: int, settings: dict[str, Any]) -> RLTrainConfig:
    shaping_names = {f.name for f in fields(ShapingFlags)}
    shaping = {k: v for k, v in settings.items() if k in shaping_names}
    views = {k: v for k, v in settings.items() if k in _VIEW_SETTINGS}
    top = {k: v for k, v in settings.items() if k not in shaping_names and k not in views}
    base = RLTrainConfig(output=output, seed=seed, progress=False)
    try:
        parsed = ViewsConfig.parse(**{**base.views.flat(), **views})
    except ViewpointError as err:
        raise UserError(f"{', '.join(views)}: {err}") from None
    return replace(base, **top, shaping=ShapingFlags(**shaping), views=parsed)


def _hints() -> dict[str, Any]:
    top = get_type_hints(RLTrainConfig)
    out = {k: v for k, v in top.items() if k not in _SWEEP_OWNED}
    out.update(get_type_hints(ShapingFlags))
    out.update(_VIEW_SETTINGS)
    return out


def _known(path: Path, where: str, raw: dict[str, Any], valid: tuple[str, ...]) -> None:
    unknown = [k for k in raw if k not in valid]
    if unknown:
        raise UserError(
            f"spec {path}: {where}: unknown key {unknown[0]!r}; valid keys: {', '.join(valid)}"
        )


def _canonical(key: Any) -> str:
    return str(key).replace("-", "_")


def _is_int(v: Any) -> bool:
    return isinstance(v, int) and not isinstance(v, bool)


def _is_number(tp: Any) -> bool:
    """Strict for plain numbers and booleans (so 'true' is no int, '10' no float); lax for
    tuples and literals, which YAML gives as lists and strings."""
    return tp in (int, float, bool, int | None, float | None, bool | None)


def _label(v: Any) -> str:
    if isinstance(v, float):
        return f"{v:g}"
    if isinstance(v, tuple | list):
        return "-".join(_label(x) for x in v)
    return str(v)


def _plain(v: Any) -> Any:
    return json.loads(json.dumps(v, default=str))


def _one_line(err: Exception) -> str:
    return " ".join(str(err).split())
