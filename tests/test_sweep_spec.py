"""The sweep spec (legible_il.sweep.spec): a YAML file read strictly into typed trials, and
every fault one line naming the file and the field. (Running a sweep: test_rl_sweep.py.)"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest
import yaml
from helpers.sweep import TINY_BASE, TINY_EVAL, write_spec

from legible_il.errors import UserError
from legible_il.rl.config import RLTrainConfig
from legible_il.sweep.spec import EvalSpec, load_spec, setting_names


def _refused(path: Path, raw: Any) -> str:
    """load_spec's one-line message for ``raw`` written to ``path`` (a str: as it is)."""
    path.write_text(raw if isinstance(raw, str) else yaml.safe_dump(raw, sort_keys=False))
    with pytest.raises(UserError) as err:
        load_spec(path)
    message = str(err.value)
    assert message.startswith(f"spec {path}: ") and "\n" not in message
    return message


def test_grid_crossed_with_variants_and_seeds(tmp_path):
    from legible_il.sweep.spec import load_spec

    path = write_spec(
        tmp_path / "spec.yaml",
        grid={"success_bonus": [10, 30.0], "n-envs": [1, 2]},
        variants=[{"name": "a", "reach3d": 2}, {"name": "b", "precision": 1}],
        seeds=[0, 3],
    )
    spec = load_spec(path)
    trials = spec.trials(tmp_path / "t")
    assert len(trials) == 2 * 4 * 2
    names = [t.name for t in trials]
    assert names[:3] == [
        "a,success_bonus=10,n_envs=1__seed0",
        "a,success_bonus=10,n_envs=1__seed3",
        "a,success_bonus=10,n_envs=2__seed0",
    ]
    assert len(set(names)) == len(names)
    t = next(t for t in trials if t.name == "b,success_bonus=30,n_envs=2__seed3")
    assert t.config.seed == 3 and t.config.n_envs == 2 and t.config.steps == 240
    assert t.config.reward_terms().precision == 1 and t.config.reward_terms().success_bonus == 30
    assert t.config.output == tmp_path / "t" / t.name
    # The varied settings as each trial trains with them (b keeps the base's reach3d 1).
    assert spec.varied() == ("reach3d", "success_bonus", "n_envs", "precision")
    assert t.settings == {"reach3d": 1.0, "precision": 1.0, "success_bonus": 30.0, "n_envs": 2}


def test_example_spec_is_valid():
    from pathlib import Path

    from legible_il.sweep.spec import load_spec

    root = Path(__file__).resolve().parents[1]
    spec = load_spec(root / "examples" / "sweeps" / "reward_variants.yaml")
    trials = spec.trials(Path("out"))
    assert len(trials) == 22 and {t.config.steps for t in trials} == {200_000}
    best = next(t for t in trials if t.name == "potential10_bonus30__seed0")
    # The legible preset (the default until the observer preset) is this variant's terms.
    legible = RLTrainConfig(output=Path("x"), reward="legible").reward_terms()
    assert best.config.reward_terms() == legible
    assert best.config.updates_per_step == 1.0


def test_a_plain_spec_reads_into_its_trials_and_evaluation(tmp_path: Path) -> None:
    spec = load_spec(write_spec(tmp_path / "spec.yaml", seeds=[1, 2]))
    assert spec.path == tmp_path / "spec.yaml"
    assert [label for label, _ in spec.variants] == ["bonus10", "bonus30"]
    assert spec.seeds == (1, 2) and spec.varied() == ("success_bonus",)
    assert spec.eval == EvalSpec(episodes=2, cross_view=True, max_seconds=1.0)
    trials = spec.trials(tmp_path / "trials")
    assert [t.name for t in trials] == [
        "bonus10__seed1",
        "bonus10__seed2",
        "bonus30__seed1",
        "bonus30__seed2",
    ]
    t = trials[3]
    assert (t.variant, t.seed, t.settings) == ("bonus30", 2, {"success_bonus": 30.0})
    assert t.config.hidden == (16, 16) and t.config.device == "cpu" and not t.config.progress


def test_seeds_and_eval_have_defaults(tmp_path: Path) -> None:
    path = tmp_path / "spec.yaml"
    path.write_text(yaml.safe_dump({"base": TINY_BASE, "variants": [{"name": "only"}]}))
    spec = load_spec(path)
    assert spec.seeds == (0,) and spec.eval == EvalSpec()
    assert [t.name for t in spec.trials(tmp_path)] == ["only__seed0"]


def test_the_settings_are_rl_trains_less_what_the_sweep_owns_plus_the_shaping_terms() -> None:
    names = setting_names()
    assert names == sorted(names)
    assert {"steps", "n_envs", "reward", "reach3d", "success_bonus", "precision"} <= set(names)
    assert not {"output", "seed", "resume", "progress", "shaping"} & set(names)


def test_identity_tells_two_sweeps_apart_but_not_two_readings_of_one(tmp_path: Path) -> None:
    one = load_spec(write_spec(tmp_path / "a.yaml")).identity()
    assert load_spec(write_spec(tmp_path / "b.yaml")).identity() == one  # path and output aside
    assert set(one["trials"]) == {"bonus10__seed0", "bonus30__seed0"}
    assert "output" not in one["trials"]["bonus10__seed0"]
    assert load_spec(write_spec(tmp_path / "c.yaml", seeds=[0, 1])).identity() != one
    other_eval = write_spec(tmp_path / "d.yaml", eval={**TINY_EVAL, "episodes": 3})
    assert load_spec(other_eval).identity()["trials"] == one["trials"]
    assert load_spec(other_eval).identity() != one


@pytest.mark.parametrize(
    ("raw", "message"),
    [
        ("base: [unclosed", "not valid YAML ("),
        ("- just\n- a list\n", "expected a mapping with keys base, grid, variants, seeds, eval"),
        ({"variants": [{"name": "a"}], "sweeps": 2}, "the spec: unknown key 'sweeps'; valid keys"),
        ({"base": TINY_BASE}, "give a grid: or variants: (what the sweep varies)"),
        ({"base": [1], "variants": [{"name": "a"}]}, "base: expected a mapping of setting: value"),
        (
            {"base": {"output": "/tmp/x"}, "variants": [{"name": "a"}]},
            "base: unknown setting 'output' (the sweep sets it); valid settings: action_cost,",
        ),
        (
            {"variants": [{"name": "a", "rech3d": 1}]},
            "variants[0] (a): unknown setting 'rech3d'; valid settings:",
        ),
        ({"variants": [{"reach3d": 1}]}, "variants[0]: give a mapping with a name: key"),
        ({"variants": ["a"]}, "variants[0]: give a mapping with a name: key"),
        (
            {"variants": [{"name": "a/b"}]},
            "variants[0].name 'a/b': use letters, digits and . _ = , + -",
        ),
        (
            {"variants": [{"name": "a"}, {"name": "a", "reach3d": 2}]},
            "two variants are named 'a'; give each its own name",
        ),
        ({"grid": {"reach3d": 2}}, "grid.reach3d: give a non-empty list of values"),
        ({"grid": {"reach3d": ["lots"]}}, "'lots': Input should be a valid number"),
        ({"grid": []}, "grid is empty"),
        ({"variants": [{"name": "a"}], "seeds": 0}, "seeds: give a non-empty list of integers"),
        ({"variants": [{"name": "a"}], "seeds": [0, True]}, "seeds: give a non-empty list"),
        ({"variants": [{"name": "a"}], "seeds": [1, 2, 1]}, "seeds: [1, 2, 1] repeats a seed"),
        ({"variants": [{"name": "a"}], "eval": [2]}, "eval: expected a mapping, e.g."),
        (
            {"variants": [{"name": "a"}], "eval": {"episodes": 0}},
            "eval.episodes 0: it must be >= 1",
        ),
        (
            {"variants": [{"name": "a"}], "eval": {"cross_view": "yes"}},
            "eval.cross_view: 'yes': Input should be a valid boolean",
        ),
        (
            {"variants": [{"name": "a", "steps": "240"}]},
            "variants[0] (a).steps: '240': Input should be a valid integer",
        ),
        (
            {"variants": [{"name": "big", "batch_size": 0}]},
            "variant big: --batch-size 0: it must be >= 1",
        ),
    ],
)
def test_a_bad_spec_is_one_line_naming_the_file_and_the_field(
    tmp_path: Path, raw: Any, message: str
) -> None:
    assert message in _refused(tmp_path / "spec.yaml", raw)


def test_a_bad_grid_value_names_its_setting_once(tmp_path: Path) -> None:
    message = _refused(tmp_path / "spec.yaml", {"grid": {"reach3d": ["lots"]}})
    assert "grid.reach3d: 'lots'" in message


def test_a_spec_that_cannot_be_read_says_why(tmp_path: Path) -> None:
    path = tmp_path / "missing.yaml"
    with pytest.raises(UserError, match=rf"spec {path}: cannot read it \(No such file"):
        load_spec(path)


def test_settings_are_named_with_dashes_or_underscores(tmp_path: Path) -> None:
    path = write_spec(tmp_path / "spec.yaml", variants=[{"name": "a", "success-bonus": 5}])
    spec = load_spec(path)
    assert spec.variants == (("a", {"success_bonus": 5.0}),)
    assert spec.trials(tmp_path)[0].config.reward_terms().success_bonus == 5.0
