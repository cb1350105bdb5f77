"""Training callbacks: the episode log, progress rows, a progress bar and checkpoints.

The CSV files are appended (a resumed run continues them); the SB3 logger feeds TensorBoard.
"""

from __future__ import annotations

import csv
import os
import sys
import time
from collections import deque
from pathlib import Path
from typing import Any, TextIO

import numpy as np
from stable_baselines3.common.callbacks import BaseCallback

from legible_il.durable import fsync_dir, fsync_file
from legible_il.rl.checkpoints import checkpoint_path

__all__ = ["EPISODE_FIELDS", "PROGRESS_FIELDS", "TrainingLog", "append_csv"]

EPISODE_FIELDS = ("step", "viewpoint", "reward", "length", "success")
PROGRESS_FIELDS = (
    "step",
    "wall_s",
    "steps_per_s",
    "episodes",
    "success_rate",
    "mean_reward",
    "mean_length",
)


def append_csv(path: Path, fields: tuple[str, ...]) -> tuple[TextIO, Any]:
    """A CSV opened for appending and its writer, the header written if the file is new."""
    new = not path.is_file() or path.stat().st_size == 0
    handle = path.open("a", newline="")
    writer = csv.DictWriter(handle, fields)
    if new:
        writer.writeheader()
    return handle, writer


class TrainingLog(BaseCallback):
    """Per-episode rows, a progress row every ``log_every`` steps, checkpoints.

    Success rate and mean reward are over the last ``window`` finished episodes.
    """

    def __init__(
        self,
        output: Path,
        total_steps: int,
        log_every: int,
        checkpoint_every: int,
        progress: bool,
        window: int = 100,
    ) -> None:
        super().__init__()
        self.output = output
        self.total_steps = total_steps
        self.log_every = log_every
        self.checkpoint_every = checkpoint_every
        self.progress = progress
        self.recent: deque[tuple[float, int, bool]] = deque(maxlen=window)
        self.episodes = 0
        self._bar: Any = None

    def _on_training_start(self) -> None:
        self._t0 = time.perf_counter()
        self._start_step = self.num_timesteps
        self._next_log = (self.num_timesteps // self.log_every + 1) * self.log_every
        self._next_ckpt = (self.num_timesteps // self.checkpoint_every + 1) * self.checkpoint_every
        self._ep_file, self._ep_writer = append_csv(self.output / "episodes.csv", EPISODE_FIELDS)
        self._pr_file, self._pr_writer = append_csv(self.output / "progress.csv", PROGRESS_FIELDS)
        if self.progress:
            from tqdm import tqdm

            self._bar = tqdm(
                total=self.total_steps, initial=self.num_timesteps, unit="step", desc="SAC"
            )

    def _stats(self) -> dict[str, float]:
        if not self.recent:
            return {"success_rate": float("nan"), "mean_reward": float("nan"), "mean_length": 0}
        r, n, s = zip(*self.recent, strict=True)
        return {
            "success_rate": float(np.mean(s)),
            "mean_reward": float(np.mean(r)),
            "mean_length": float(np.mean(n)),
        }

    def _on_step(self) -> bool:
        for info in self.locals.get("infos", []):
            ep = info.get("episode")
            if ep is None:
                continue
            ok = bool(info.get("is_success", False))
            self.episodes += 1
            self.recent.append((float(ep["r"]), int(ep["l"]), ok))
            self._ep_writer.writerow(
                {
                    "step": self.num_timesteps,
                    "viewpoint": info.get("viewpoint", ""),
                    "reward": round(float(ep["r"]), 4),
                    "length": int(ep["l"]),
                    "success": int(ok),
                }
            )
        if self._bar is not None:
            self._bar.n = self.num_timesteps
            if self.n_calls % 50 == 0:
                st = self._stats()
                self._bar.set_postfix(
                    success=f"{st['success_rate']:.2f}", reward=f"{st['mean_reward']:.1f}"
                )
        if self.num_timesteps >= self._next_log:
            self._next_log += self.log_every
            self._log_row()
        if self.num_timesteps >= self._next_ckpt:
            self._next_ckpt += self.checkpoint_every
            self.save_checkpoint()
        return True

    def _log_row(self) -> None:
        wall = time.perf_counter() - self._t0
        st = self._stats()
        row = {
            "step": self.num_timesteps,
            "wall_s": round(wall, 2),
            "steps_per_s": round((self.num_timesteps - self._start_step) / max(wall, 1e-9), 2),
            "episodes": self.episodes,
            **{k: round(v, 4) for k, v in st.items()},
        }
        self._pr_writer.writerow(row)
        self._pr_file.flush()
        self._ep_file.flush()
        for key in ("success_rate", "mean_reward", "mean_length"):
            self.logger.record(f"rollout/{key}", st[key])
        self.logger.dump(self.num_timesteps)
        if not self.progress:  # a line per log row instead of a bar (nohup runs)
            print(
                f"step {row['step']} success {row['success_rate']:.3f} "
                f"reward {row['mean_reward']:.2f} {row['steps_per_s']:.1f} steps/s",
                file=sys.stderr,
                flush=True,
            )

    def save_checkpoint(self) -> Path:
        """The model and its replay buffer (SB3's zip and pickle files, for resuming here only)."""
        folder = self.output / "checkpoints"
        folder.mkdir(exist_ok=True)
        path = checkpoint_path(folder, self.num_timesteps)
        buffer = path.with_suffix(".buffer.pkl")
        # Written under names resume does not read, made durable, then renamed, the zip
        # last: a kill or power cut mid-save leaves the previous checkpoint the newest
        # (a half-written replay buffer beside a new zip would be taken and fail to load).
        for stale in folder.glob(".partial-*"):
            stale.unlink()
        part_zip = folder / f".partial-{path.name}"
        part_buffer = folder / f".partial-{buffer.name}"
        self.model.save(part_zip)
        self.model.save_replay_buffer(part_buffer)  # type: ignore[attr-defined]
        for part in (part_zip, part_buffer):
            fsync_file(part)
        os.replace(part_buffer, buffer)
        os.replace(part_zip, path)
        fsync_dir(folder)
        for handle in (self._ep_file, self._pr_file):
            if not handle.closed:
                handle.flush()
        # Only the newest two: a replay buffer is tens of MB.
        for old in sorted(folder.glob("sac_*.zip"))[:-2]:
            old.unlink()
            old.with_suffix(".buffer.pkl").unlink(missing_ok=True)
        return path

    def _on_training_end(self) -> None:
        if self._bar is not None:
            self._bar.close()
        self._ep_file.close()
        self._pr_file.close()
