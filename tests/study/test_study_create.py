"""``study create``: the clips are the eval's clips, rendered plain (no labels, objects alike), with
object boxes that match the rendered pixels; the folder is self-contained; bad input is refused."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import av
import mujoco
import numpy as np
import pytest

from legible_il.errors import UserError
from legible_il.legibility.clip import clip_of
from legible_il.legibility.results import read_runs
from legible_il.study.clips import study_scene
from legible_il.study.config import CreateConfig
from legible_il.study.create import create_study
from legible_il.study.folder import STUDY_FILE, Study, load_study
from legible_il.task.scene import SceneConfig
from legible_il.task.simulation import Simulation, SimulationConfig
from legible_il.task.viewpoint import Viewpoint


def decoded(path: Path) -> list[np.ndarray]:
    container = av.open(str(path))
    try:
        stream = container.streams.video[0]
        assert stream.codec_context.name == "h264"
        return [f.to_ndarray(format="rgb24") for f in container.decode(stream)]
    finally:
        container.close()


def test_clips_are_the_eval_clips_and_the_automatic_observer_answers_them(study, eval_demo):
    runs = read_runs(eval_demo / "runs.jsonl")
    meta = json.loads((eval_demo / "eval.json").read_text())
    assert len(study.trials) == 8 and len(study.practice) == 1
    assert {c.condition for c in study.trials} == {c.key for c in study.conditions}
    assert len(study.conditions) == 4  # told top/side x watched top/side
    for clip in study.clips:
        run = runs[clip.run]
        expected = clip_of(run["ee_path"], run["goal"], run["dt"])
        assert clip.frames == expected.n_samples
        assert clip.t_video == pytest.approx(expected.t_video)
        assert np.allclose(clip.path, expected.take(run["ee_path"]), atol=1e-6)
        assert len(decoded(study.video(clip))) == clip.frames
        # The eval scored this very clip from this viewpoint with the same observer.
        scored = run["scores"][clip.watched]
        assert clip.automatic["score"] == pytest.approx(scored["observer_score"])
        assert clip.automatic["t_pause"] == pytest.approx(scored["t_pause"])
        assert clip.automatic["observer"] == meta["observer"]
        assert clip.told == run["query"]
    # The practice clip is not a trial clip's episode view.
    trial_views = {(c.run, c.watched) for c in study.trials}
    assert all((c.run, c.watched) not in trial_views for c in study.practice)


def test_at_the_shared_pace_each_clip_is_the_one_the_pace_fair_score_watches(eval_demo, tmp_path):
    """The default: every clip re-timed along its own path to the demonstrator's pace, so a
    source that rushes is shown (and scored by people) at the pace everyone is shown."""
    from legible_il.legibility.pace import DEFAULT_PACE, retime

    out = tmp_path / "shared"
    create_study(CreateConfig(eval=(eval_demo,), output=out, width=96, height=64, progress=False))
    shared = load_study(out)
    runs = read_runs(eval_demo / "runs.jsonl")
    for clip in shared.clips:
        run = runs[clip.run]
        path = retime(run["ee_path"], run["goal"], run["dt"])
        assert clip.dt == pytest.approx(DEFAULT_PACE.dt) and clip.frames == len(path)
        assert np.allclose(clip.path, path, atol=1e-6)
        assert len(decoded(shared.video(clip))) == clip.frames
        # What people are shown is what the pace-fair score's observer watched.
        scored = run["scores"][clip.watched]
        assert clip.automatic["score"] == pytest.approx(scored["pace_fair_score"], abs=1e-6)


def test_frames_are_plain_renders_and_the_objects_look_alike(study, eval_demo):
    runs = read_runs(eval_demo / "runs.jsonl")
    sim = Simulation.build(SimulationConfig(scene=study_scene()))
    try:
        for clip in study.trials[:2]:
            run = runs[clip.run]
            view = Viewpoint.parse(clip.watched)
            q = clip_of(run["ee_path"], run["goal"], run["dt"]).take(run["qpos"])
            frames = decoded(study.video(clip))
            for k in (0, clip.frames // 2):
                sim.set_objects(clip.goal, clip.distractor)
                sim.data.qpos[:6] = q[k]
                mujoco.mj_forward(sim.model, sim.data)
                plain = sim.render(view, clip.width, clip.height).astype(float)
                # The video frame is that render, up to the codec: nothing drawn on it.
                assert np.abs(frames[k].astype(float) - plain).mean() < 4.0
                # Swapping the goal and the distractor changes no pixel: they look alike.
                sim.set_objects(clip.distractor, clip.goal)
                swapped = sim.render(view, clip.width, clip.height).astype(float)
                assert np.array_equal(plain, swapped)
    finally:
        sim.close()


def test_object_boxes_match_the_rendered_objects(study):
    """Each box holds its object's pixels: a render minus the same render without objects."""
    sim = Simulation.build(SimulationConfig(scene=study_scene()))
    far = np.array([5.0, 5.0, -3.0])  # out of every view
    try:
        for clip in [*study.trials[:2], *[c for c in study.trials if c.watched == "side"][:1]]:
            view = Viewpoint.parse(clip.watched)
            sim.reset()
            for name, where in (("goal", clip.goal), ("distractor", clip.distractor)):
                shown = (where, far) if name == "goal" else (far, where)
                sim.set_objects(*shown)
                with_it = sim.render(view, clip.width, clip.height).astype(int)
                sim.set_objects(far, far)
                without = sim.render(view, clip.width, clip.height).astype(int)
                ys, xs = np.nonzero(np.abs(with_it - without).sum(axis=2) > 30)
                assert len(xs) > 5, f"{name} not visible in clip {clip.id}"
                x0, y0, x1, y1 = clip.boxes[name]
                # Every object pixel lies in the box (1 px for rasterisation) ...
                assert xs.min() >= x0 - 1 and xs.max() + 1 <= x1 + 1
                assert ys.min() >= y0 - 1 and ys.max() + 1 <= y1 + 1
                # ... and the box is no larger than the object (1.5 px each way).
                assert xs.min() <= x0 + 1.5 and xs.max() + 1 >= x1 - 1.5
                assert ys.min() <= y0 + 1.5 and ys.max() + 1 >= y1 - 1.5
    finally:
        sim.close()


def test_letters_hide_which_object_is_the_goal(study):
    firsts = [c.letters["A"] for c in study.clips]
    assert set(firsts) == {"goal", "distractor"}  # drawn per clip, not always the goal
    for clip in study.clips:
        assert clip.id in clip.file and clip.condition not in clip.file


def test_the_folder_is_self_contained(study, tmp_path):
    moved = tmp_path / "elsewhere" / "copied"
    shutil.copytree(study.root, moved)
    again = load_study(moved)
    assert [c.id for c in again.clips] == [c.id for c in study.clips]
    assert all(
        again.video(c).is_file() and again.video(c).is_relative_to(moved) for c in again.clips
    )


def test_a_different_object_colour_is_refused():
    with pytest.raises(ValueError, match="alike"):
        study_scene(SceneConfig(goal_rgba=(0.1, 0.8, 0.1, 1.0)))


def test_bad_input_is_refused(eval_demo, study, tmp_path):
    def create(**kw) -> None:
        args = {"eval": (eval_demo,), "output": tmp_path / "new", "progress": False, **kw}
        create_study(CreateConfig(**args))

    old = tmp_path / "old_eval"
    old.mkdir()
    shutil.copy(eval_demo / "eval.json", old / "eval.json")
    with pytest.raises(UserError, match="re-run legible-il eval"):
        create(eval=(old,))
    (old / "runs.jsonl").write_text("")
    with pytest.raises(UserError, match="no episodes"):
        create(eval=(old,))
    with pytest.raises(UserError, match=r"no eval\.json"):
        create(eval=(tmp_path,))
    with pytest.raises(UserError, match="exists already"):
        create(output=study.root)
    with pytest.raises(UserError, match="fewer than --clips-per-condition 4"):
        create(clips_per_condition=4)
    with pytest.raises(UserError, match="even number"):
        create(width=161)
    assert not (tmp_path / "new").exists() and not (tmp_path / "new.partial").exists()


def test_not_a_study_and_missing_clips_are_refused(study: Study, tmp_path):
    with pytest.raises(UserError, match="not a study folder"):
        load_study(tmp_path)
    with pytest.raises(UserError, match="no such folder"):
        load_study(tmp_path / "nothing")
    study.video(study.trials[3]).unlink()
    with pytest.raises(UserError, match="1 clip video"):
        load_study(study.root)
    (study.root / STUDY_FILE).write_text('{"format": "something else"}')
    with pytest.raises(UserError, match="not a legible-il study"):
        load_study(study.root)


def test_create_reports_what_clicking_the_farther_object_would_score(study_template: Path):
    """The eval behind these clips drew the earlier scenes, whose goal is always the farther
    object: a participant who clicked it at once would score about 0.9."""
    summary = json.loads((study_template.parent / "summary.json").read_text())
    cues = summary["cues"]
    assert cues["goal_farther"] == 1.0
    assert 0.8 < cues["farther_object_score"] < 1.0
