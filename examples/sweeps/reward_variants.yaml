# The reward variants of docs/results/rl.md as one sweep: each row's flags, two seeds, and the
# evaluation the table reports (held-out scenes, cross-view). 22 trials of 200K steps: on the
# 2 cores here about two at a time, 20-30 min each; spread it over a cluster (docs/sweeps.md).
#
#   uv run legible-il rl sweep examples/sweeps/reward_variants.yaml --output outputs/sweeps/rewards
base:
  steps: 200000
  reward: paper            # the variants predate the presets: Eq. 1 plus the terms named
  updates_per_step: 0.25
  # ... and issue 19's recipe: they were SB3's SAC on the raw observation, all 200K steps.
  # Without these four lines each trial runs today's defaults (sac-jax, the goal's offsets,
  # stopped at the validation bar: minutes a trial, docs/results/rl.md).
  algo: sac
  offsets: false
  validate_every: 0
  stop_at: null
variants:
  - {name: paper}
  - {name: shaped, reach3d: 1, success_bonus: 10}
  - {name: reach5, reach3d: 5, success_bonus: 10}
  - {name: smooth, reach3d: 1, success_bonus: 10, action_cost: 0.1}
  - {name: scaled, reach3d: 1, success_bonus: 10, torque_scale: 0.2}
  - {name: precision, reach3d: 1, success_bonus: 10, precision: 1}
  - {name: precision_utd05, reach3d: 1, success_bonus: 10, precision: 1, updates_per_step: 0.5}
  - {name: speed10, reach3d: 1, success_bonus: 10, precision: 1, updates_per_step: 0.5,
     speed_cost: 0.3, speed_limit: 1}
  - {name: potential10, potential: true, reach3d: 10, precision: 5, success_bonus: 10,
     updates_per_step: 0.5}
  - {name: potential10_utd1, potential: true, reach3d: 10, precision: 5, success_bonus: 10,
     updates_per_step: 1.0}
  # the `legible` preset (`--reward legible`)
  - {name: potential10_bonus30, potential: true, reach3d: 10, precision: 5, success_bonus: 30,
     updates_per_step: 1.0}
seeds: [0, 1]
eval:
  episodes: 30
  cross_view: true
