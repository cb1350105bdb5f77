"""Typed configuration of ``legible-il rl train``: the reward variant and the SAC settings.

The reward is a preset (``--reward``) whose shaping terms each flag may override:
``curriculum`` (the default) is ``observer`` with Eq. 1's distractor term ramped in once the
arm reaches, which every seed tried meets the success bar with; ``observer`` reaches the goal
and is read by the observer earlier along the path than the demonstrations (four seeds of
five); ``legible`` reaches the goal as legibly as they are (see docs/results/rl.md);
``paper`` is Eq. 1 exactly as the paper writes it, which never reaches the goal.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import Annotated, Any, Literal

import tyro

from legible_il.task.viewregion import ViewRegion
from legible_il.task.views import ViewsConfig

__all__ = [
    "REWARD_PRESETS",
    "RLExportConfig",
    "RLSweepConfig",
    "RLTrainConfig",
    "RewardPreset",
    "ShapingConfig",
    "ShapingFlags",
]


@dataclass(frozen=True)
class ShapingConfig:
    """Terms added to the paper's Eq. 1 (all zero: Eq. 1 exactly as the paper writes it).

    Eq. 1 measures the goal distance in the viewpoint's 2D projection, so hovering anywhere on
    the observer's line of sight through the goal already earns the best reward: nothing pays
    the arm to close the depth (side view) or height (top view) gap that 3D success needs.
    """

    reach3d: float = 0.0
    """Weight of the 3D distance to the goal, per metre (a penalty)."""
    success_bonus: float = 0.0
    """Reward on the step that reaches the goal (3 cm in 3D), which ends the episode."""
    precision: float = 0.0
    """Weight of the penalty 1 - exp(-d3 / 2 cm), d3 the 3D goal distance: a pull over the
    last centimetres, where the linear reach term is weak. A penalty, not a reward, so that
    hovering near the goal never pays more than reaching it (which ends the episode)."""
    action_cost: float = 0.0
    """Weight of the mean squared normalised torque (smoothness), per step."""
    potential: bool = False
    """Add the reach3d and precision terms as potential differences, gamma * P(s') - P(s)
    with P = -(reach3d * d3 + precision * (1 - exp(-d3 / 2 cm))) and P = 0 once the goal is
    reached (Ng, Harada and Russell, 1999): they then guide the arm to the goal without
    paying it to hurry, and the best policy is that of Eq. 1 plus the success bonus."""
    speed_cost: float = 0.0
    """Weight of the penalty on end-effector speed above ``speed_limit``, per m/s over."""
    speed_limit: float = 0.5
    """End-effector speed (m/s) above which ``speed_cost`` applies. Torques in the simulation
    know no speed limit; the real xArm6 moves its flange at 1 m/s at most, and an arm that
    arrives in a third of a second shows an observer nothing to read."""
    belief: float = 0.0
    """Weight of the observer's belief in the goal along the way: on each step that brings
    the flange closer to the goal (in 3D) than it has been, the new share of the way times the
    automatic observer's posterior for the goal, in the episode's viewpoint, from the start
    and the flange's place now (the posterior every legibility score reads). At most the
    weight in an episode, however it is paced: it pays for being read early along the path,
    not for hurrying, and going back and forth earns nothing."""
    distractor: float = 1.0
    """Weight of Eq. 1's distractor term (its a2: -1 a step inside the 2D region around the
    distractor), as a multiple of the paper's: 1 keeps Eq. 1 as written. With the distractor
    on the way to a farther goal, the region is a wall a policy learns to stop in front of."""
    distractor_ramp: int = 0
    """Environment steps over which the distractor term grows from 0 to ``distractor``,
    starting once validation first reaches the success bar (0: the term at its weight from
    the start). A curriculum: the arm first learns to reach every goal, then to keep off the
    distractor's region, which from the start walls off a farther goal for some seeds. The
    replay buffer's rewards are re-weighted as the term grows, so every stored transition is
    valued at the weight of the moment; the run stops at the bar, and exports its best
    policy, only once the term is at its full weight."""
    sure: float = 0.0
    """Reward on the step at which the automatic observer, watching from the episode's
    viewpoint, first becomes sure (its posterior at its threshold): if of the goal, the
    weight times the share of the path still ahead, estimated as the straight distance
    left over the way moved so far plus it; if of the distractor, nothing then or later (its
    guess is wrong). What the pace-fair score reads, in lengths: it pays for being read early
    along the path, not for hurrying."""


RewardPreset = Literal["curriculum", "observer", "legible", "paper"]

REWARD_PRESETS: dict[str, ShapingConfig] = {
    "legible": ShapingConfig(reach3d=10.0, success_bonus=30.0, precision=5.0, potential=True),
    "paper": ShapingConfig(),
    "observer": ShapingConfig(
        reach3d=10.0, success_bonus=30.0, precision=5.0, potential=True, sure=30.0
    ),
    "curriculum": ShapingConfig(
        reach3d=10.0,
        success_bonus=30.0,
        precision=5.0,
        potential=True,
        sure=30.0,
        distractor_ramp=20_000,
    ),
}
"""The shaping of each ``--reward`` preset. ``legible``: Eq. 1 plus potential-based 3D reach
(10 per m) and precision (5) terms and a success bonus of 30, which reaches the goal
(docs/results/rl.md); ``observer``: ``legible`` plus the ``sure`` term (30), which pays for
the observer being sure of the goal early along the path, what the pace-fair score reads;
``curriculum``: ``observer`` with the distractor term at 0 until validation first reaches the
bar, then ramped to its weight over 20K steps (from the start, the term walls off a farther
goal for some seeds); ``paper``: nothing added."""

_W = tyro.conf.arg(metavar="FLOAT")


@dataclass(frozen=True)
class ShapingFlags:
    """Overrides of the reward preset's shaping terms (each unset: the preset's value)."""

    reach3d: Annotated[float | None, _W] = None
    """Weight of the 3D distance to the goal, per metre (a penalty)."""
    success_bonus: Annotated[float | None, _W] = None
    """Reward on the step that reaches the goal (3 cm in 3D), which ends the episode."""
    precision: Annotated[float | None, _W] = None
    """Weight of the penalty 1 - exp(-d3 / 2 cm) on the 3D goal distance d3."""
    action_cost: Annotated[float | None, _W] = None
    """Weight of the mean squared normalised torque (smoothness), per step."""
    potential: Annotated[bool | None, tyro.conf.arg(metavar="True|False")] = None
    """Add reach3d and precision as potential differences (guide without paying to hurry)."""
    speed_cost: Annotated[float | None, _W] = None
    """Weight of the penalty on end-effector speed above speed_limit, per m/s over."""
    speed_limit: Annotated[float | None, _W] = None
    """End-effector speed, m/s, above which speed_cost applies."""
    belief: Annotated[float | None, _W] = None
    """Weight of the observer's belief in the goal over the share of the way covered."""
    distractor: Annotated[float | None, _W] = None
    """Weight of Eq. 1's distractor term, a multiple of the paper's (1: as written)."""
    distractor_ramp: Annotated[int | None, tyro.conf.arg(metavar="STEPS")] = None
    """Steps over which the distractor term grows to its weight, once validation first
    reaches the bar (0: at its weight from the start)."""
    sure: Annotated[float | None, _W] = None
    """Reward when the observer is first sure of the goal, times the share of the path ahead."""

    def over(self, preset: ShapingConfig) -> ShapingConfig:
        """``preset`` with every flag that is set replacing its term."""
        changes = {k: v for k, v in asdict(self).items() if v is not None}
        return replace(preset, **changes)


@dataclass(frozen=True)
class RLTrainConfig:
    """Train SAC on joint torques with the viewpoint-aware legibility reward."""

    output: Path
    """Run folder: checkpoints/, progress.csv, episodes.csv, TensorBoard events,
    learning_curve.png and the exported policy/ (safetensors + config.json)."""
    steps: int = 200_000
    """Environment steps in total (summed over the vectorised environments), at most: the
    run stops earlier when it reaches --stop-at."""
    views: tyro.conf.OmitArgPrefixes[ViewsConfig] = field(default_factory=ViewsConfig)
    """The viewpoints drawn per episode (no observer sets), and where random ones come from."""
    seed: int = 0
    """Seed of the networks, the exploration and the scenes."""
    n_envs: int = 4
    """Environments stepped together (in this process: stepping is cheap next to SAC updates)."""
    device: Literal["auto", "cpu", "cuda"] = "auto"
    """Where the networks train; auto takes a GPU when there is one."""
    torque_scale: float = 1.0
    """Torque of action 1.0 as a fraction of the xArm6's effort limits (the environment's
    scale, 50 N m at the shoulder, when 1.0)."""
    reward: RewardPreset = "curriculum"
    """Reward preset: 'curriculum' (the default: 'observer', with Eq. 1's distractor term
    ramped in once the arm reaches), 'observer' (Eq. 1, the shaping that reaches the goal and
    a reward for the observer being sure of the goal early along the path), 'legible' (Eq. 1
    and the shaping that reaches the goal) or 'paper' (Eq. 1 exactly as the paper writes
    it); the flags below override its terms."""
    shaping: tyro.conf.OmitArgPrefixes[ShapingFlags] = field(default_factory=ShapingFlags)
    """Overrides of the preset's shaping terms."""
    algo: Literal["sac", "sac-jax", "crossq"] = "sac-jax"
    """The algorithm: 'sac-jax' (SAC in sbx, its updates jit-compiled by JAX: 3.2 times the
    speed of SB3's here), 'sac' (Stable-Baselines3's SAC, torch) or 'crossq' (sbx's CrossQ:
    no target networks, batch renormalisation). Every one exports the same legible_sac
    policy."""
    offsets: bool = True
    """Append the goal's and the distractor's offsets from the end effector (decimetres) to
    what the networks see, so that the last centimetres are differences they are given, not
    ones they must learn to compute; the exported policy computes them the same way."""
    viewpoint_input: bool = True
    """Tell the networks the episode's viewpoint (its encoding in the observation). With
    --no-viewpoint-input they see a constant there, while the reward still watches from the
    episode's viewpoint: a viewpoint-blind control, whose motion cannot depend on the view,
    to measure how much of a policy's adaptation the viewpoint input makes."""
    hidden: tuple[int, ...] = (128, 128)
    """Hidden widths of the actor and of each critic."""
    batch_size: int = 128
    """Transitions per gradient step."""
    updates_per_step: float = 1.0
    """Gradient steps per environment step (SAC's usual 1.0; 0.25 is four times cheaper but
    did not meet the bar). On 2 cores the updates, not the physics, bound a run
    (benchmarks/bench_rl.py)."""
    learning_starts: int = 5000
    """Environment steps of uniform random actions before learning."""
    buffer_size: int = 200_000
    """Replay buffer capacity, transitions."""
    lr: float = 3e-4
    """Adam learning rate of actor, critics and temperature."""
    gamma: float = 0.99
    """Discount factor."""
    episode_seconds: float = 6.0
    """Time limit of a training episode, s (30 Hz control)."""
    validate_every: int = 10_000
    """Environment steps between validations of the deterministic policy (0: none). Each
    runs --validate-episodes fixed scenes per training viewpoint (none of them training or
    eval scenes), logs validation.csv, and exports the best policy so far (by its worst
    view) to policy/, so that a later collapse does not cost it."""
    validate_episodes: int = 20
    """Scenes per named training viewpoint in each validation."""
    validate_region_views: int = 100
    """Scenes validating 'random': one from each of this many views spread evenly over the
    region (outside its held-out views). A region needs more than a named view: with 20
    random views a run passed its bar and then reached 84% of a held-out grid."""
    stop_at: float | None = 1.0
    """Stop training once every view's validation success reaches this rate (0 to 1; needs
    --validate-every; --stop-at None trains all --steps): the wall time to the success bar."""
    checkpoint_every: int = 20_000
    """Environment steps between checkpoints (the model and its replay buffer)."""
    log_every: int = 5000
    """Environment steps between log rows (progress.csv, TensorBoard, a log line)."""
    torch_threads: int = 1
    """CPU threads of torch, and of JAX for the sbx algorithms (small networks gain nothing
    from more on a shared machine)."""
    resume: bool = True
    """Continue from the newest checkpoint in the output folder, if there is one."""
    progress: bool = True
    """Show a progress bar with the success rate and the mean episode reward."""

    def region(self) -> ViewRegion:
        """The region 'random' views come from, with the held-out grid views taken out."""
        return self.views.region()

    def settings(self) -> dict[str, Any]:
        """Every setting by its flag's name, as plain values (train_config.json's layout)."""
        out = {k: v for k, v in asdict(self).items() if k != "views"}
        return {**out, **self.views.flat()}

    def reward_terms(self) -> ShapingConfig:
        """The shaping the run trains with: the preset, overridden by the flags set."""
        return self.shaping.over(REWARD_PRESETS[self.reward])


@dataclass(frozen=True)
class RLExportConfig:
    """Export the actor of a run's newest checkpoint (or of --checkpoint) as a policy folder."""

    run: Path
    """Run folder of legible-il rl train."""
    checkpoint: Path | None = None
    """A checkpoint zip; default: the newest in RUN/checkpoints. SB3 checkpoints are pickles:
    loading one EXECUTES CODE FROM THE FILE, so one outside RUN is refused unless
    --trust-checkpoint."""
    trust_checkpoint: bool = False
    """Load a --checkpoint from outside the run folder (only one you made yourself: loading
    it runs whatever code it holds)."""
    output: Path | None = None
    """Policy folder to write; default: RUN/policy."""
    overwrite: bool = False
    """Replace a policy already in the output folder (e.g. the one rl train exported)."""


@dataclass(frozen=True)
class RLSweepConfig:
    """Run a sweep of rl train + eval trials (variants x seeds from a YAML spec) on Ray."""

    spec: tyro.conf.Positional[Path]
    """The sweep spec, YAML: base:, grid: and/or variants:, seeds:, eval: (docs/sweeps.md)."""
    output: Path
    """Sweep folder: sweep.json, trials/<variant>__seed<k>/ (run folders), summary.md,
    summary.json, curves.png. Run the same command again to resume."""
    address: str | None = None
    """Ray cluster to run on: 'auto' (the one started on this machine with `ray start`),
    HOST:PORT or ray://HOST:PORT; default: a local Ray started for the sweep."""
    max_concurrent: int | None = None
    """Trials in flight at most; default: as many as the CPUs allow (one CPU a trial)."""
    progress: bool = True
    """Show a progress bar of the trials done."""
