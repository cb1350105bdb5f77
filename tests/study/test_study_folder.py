"""The study folder (legible_il.study.folder): study.json read strictly, each fault a
UserError naming the file and the field, from hand-written study.json files (no eval, no
videos rendered; test_study_create.py loads the studies it makes)."""

from __future__ import annotations

import copy
import json
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from legible_il.errors import UserError
from legible_il.study.folder import (
    DEFAULT_CONSENT,
    FORMAT,
    STUDY_FILE,
    Condition,
    load_study,
)


def _clip(clip_id: str, condition: str = "c0", practice: bool = False) -> dict[str, Any]:
    return {
        "id": clip_id,
        "file": f"clips/{clip_id}.mp4",
        "practice": practice,
        "condition": condition,
        "source": "demonstrator",
        "told": "top",
        "watched": "side",
        "eval": "demo",
        "run": 2,
        "origin": "eval",
        "dt": 0.1,
        "frames": 3,
        "t_video": 0.2,
        "arrived": True,
        "width": 160,
        "height": 120,
        "goal": [0.4, 0.1, 0.05],
        "distractor": [0.4, -0.1, 0.05],
        "letters": {"A": "distractor", "B": "goal"},
        "boxes": {"goal": [1, 2, 3, 4], "distractor": [5, 6, 7, 8]},
        "path": [[0.2, 0.0, 0.15], [0.3, 0.05, 0.1], [0.4, 0.1, 0.06]],
        "automatic": {"score": 0.8, "guess": "goal"},
    }


def _data() -> dict[str, Any]:
    return {
        "format": FORMAT,
        "id": "s1",
        "seed": 3,
        "conditions": [
            {"key": "c0", "source": "demonstrator", "told": "top", "watched": "side"},
            {"key": "c1", "source": "demonstrator", "told": "top", "watched": "top"},
        ],
        "clips": [_clip("p0", "c1", practice=True), _clip("a1"), _clip("b2", "c1")],
        "scene": {"table": 1},
        "sources": [{"name": "demonstrator"}],
    }


def _write(root: Path, data: dict[str, Any], videos: bool = True) -> Path:
    root.mkdir(parents=True, exist_ok=True)
    (root / STUDY_FILE).write_text(json.dumps(data))
    if videos:
        (root / "clips").mkdir(exist_ok=True)
        for clip in data["clips"]:
            (root / clip["file"]).write_bytes(b"")
    return root


def _refused(tmp_path: Path, data: Any, check_videos: bool = False) -> str:
    root = tmp_path / "study"
    root.mkdir(exist_ok=True)
    (root / STUDY_FILE).write_text(data if isinstance(data, str) else json.dumps(data))
    with pytest.raises(UserError) as err:
        load_study(root, check_videos=check_videos)
    return str(err.value)


def test_a_study_loads_with_its_clips_conditions_and_defaults(tmp_path: Path) -> None:
    study = load_study(_write(tmp_path / "study", _data()))
    assert study.id == "s1" and study.seed == 3 and study.root == tmp_path / "study"
    assert study.consent == DEFAULT_CONSENT and study.completion_url is None
    assert study.title == "Which object is the robot reaching for?"
    assert [c.id for c in study.practice] == ["p0"]
    assert [c.id for c in study.trials] == ["a1", "b2"]
    clip = study.clip("a1")
    assert clip is not None and study.clip("nope") is None
    assert study.video(clip) == tmp_path / "study" / "clips" / "a1.mp4"
    assert clip.duration == pytest.approx(0.3)  # the last frame shows for one dt too
    assert clip.letter_of("goal") == "B" and clip.letter_of("distractor") == "A"
    assert clip.path_array.shape == (3, 3) and clip.path_array.dtype == np.float64
    assert clip.to_dict()["automatic"] == {"score": 0.8, "guess": "goal"}
    assert study.condition("c0") == Condition("c0", "demonstrator", "top", "side")
    assert study.scene == {"table": 1} and study.sources == [{"name": "demonstrator"}]


def test_a_condition_is_labelled_by_what_it_was_told_and_watched_from() -> None:
    assert Condition("c0", "bc", "top", "side").label == "bc: told top, watched side"
    assert Condition("c1", "bc", "top", "top").label == "bc: top"


def test_the_participant_texts_and_completion_url_are_taken_as_edited(tmp_path: Path) -> None:
    data = {**_data(), "title": "T", "consent": "C", "instructions": "I"}
    data["completion_url"] = "https://app.prolific.com/submissions/complete?cc=X"
    study = load_study(_write(tmp_path / "study", data))
    assert (study.title, study.consent, study.instructions) == ("T", "C", "I")
    assert study.completion_url == data["completion_url"]


def test_integers_are_numbers_for_dt_and_t_video(tmp_path: Path) -> None:
    data = _data()
    data["clips"][1].update(dt=1, t_video=2)
    study = load_study(_write(tmp_path / "study", data))
    clip = study.clip("a1")
    assert clip is not None and isinstance(clip.dt, float) and clip.t_video == 2.0


def test_a_missing_video_is_refused_unless_videos_are_not_checked(tmp_path: Path) -> None:
    root = _write(tmp_path / "study", _data(), videos=False)
    with pytest.raises(UserError, match=r"3 clip video\(s\) missing \(clips/p0.mp4, clips/a1"):
        load_study(root)
    assert len(load_study(root, check_videos=False).clips) == 3


def test_not_a_folder_no_study_json_or_unreadable_json_are_refused(tmp_path: Path) -> None:
    with pytest.raises(UserError, match="no such folder; make a study"):
        load_study(tmp_path / "nothing")
    with pytest.raises(UserError, match=r"is not a study folder \(no study.json\)"):
        load_study(tmp_path)
    assert "cannot read it as JSON" in _refused(tmp_path, "{broken")
    (tmp_path / "study" / STUDY_FILE).write_bytes(b"\xff\xfe")
    with pytest.raises(UserError, match="cannot read it as JSON"):
        load_study(tmp_path / "study")
    assert "its 'format' is None" in _refused(tmp_path, [1, 2])
    assert "its 'format' is 'legible-il-study/0'" in _refused(
        tmp_path, {**_data(), "format": "legible-il-study/0"}
    )


def _broken(change) -> dict[str, Any]:
    data = copy.deepcopy(_data())
    change(data)
    return data


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (lambda d: d.pop("conditions"), "field 'conditions' is missing; re-make it"),
        (lambda d: d.update(conditions={}), "field 'conditions' is {}, not of the expected"),
        (lambda d: d["conditions"].append(3), "conditions[2]: not an object"),
        (lambda d: d["conditions"][0].pop("told"), "conditions[0]: field 'told' is missing"),
        (lambda d: d["clips"].append("x"), "clips[3]: is str, not an object"),
        (lambda d: d["clips"][1].pop("path"), "clips[1]: field 'path' is missing"),
        (lambda d: d["clips"][1].update(run=True), "clips[1]: field 'run' is True, not of"),
        (lambda d: d["clips"][1].update(dt=True), "clips[1]: field 'dt' is True, not of"),
        (lambda d: d["clips"][1].update(frames=3.0), "clips[1]: field 'frames' is 3.0, not"),
        (lambda d: d["clips"][1].update(practice=1), "clips[1]: field 'practice' is 1, not"),
        (lambda d: d["clips"][1].update(dt=0), "clips[1]: dt 0.0 and frames 3 make no clip"),
        (lambda d: d["clips"][1].update(frames=1, path=[[0, 0, 0]]), "frames 1 make no clip"),
        (
            lambda d: d["clips"][1].update(letters={"A": "goal", "B": "goal"}),
            "clips[1]: letters and boxes must name the goal and the distractor",
        ),
        (
            lambda d: d["clips"][1].update(boxes={"goal": [0, 0, 1, 1]}),
            "letters and boxes must name the goal and the distractor",
        ),
        (
            lambda d: d["clips"][1].update(path=[[0, 0, 0]]),
            "clips[1]: path has 1 samples for 3 frames",
        ),
        (
            lambda d: d["clips"][1].update(file="/etc/passwd"),
            "clips[1]: file '/etc/passwd' must be a path inside the study folder",
        ),
        (
            lambda d: d["clips"][1].update(file="clips/../../x.mp4"),
            "must be a path inside the study folder",
        ),
        (
            lambda d: d["clips"][1].update(condition="c9"),
            "clips[1]: condition 'c9' is not in conditions",
        ),
        (lambda d: d["clips"][2].update(id="a1"), "two clips share an id"),
        (lambda d: d.update(clips=d["clips"][:1]), "no trial clips"),
        (
            lambda d: d.update(completion_url="ftp://x"),
            "completion_url 'ftp://x' must be an http(s) URL or null",
        ),
        (lambda d: d.update(completion_url=5), "completion_url 5 must be an http(s) URL"),
        (lambda d: d.pop("id"), "field 'id' is missing"),
    ],
)
def test_a_broken_study_json_is_one_error_naming_the_file_and_field(
    tmp_path: Path, change, message: str
) -> None:
    text = _refused(tmp_path, _broken(change))
    assert message in text and str(tmp_path / "study" / STUDY_FILE) in text


@pytest.mark.parametrize("seed", ["three", None, [3]])
def test_a_seed_that_is_no_integer_is_a_user_error(tmp_path: Path, seed: Any) -> None:
    assert "seed" in _refused(tmp_path, {**_data(), "seed": seed})


@pytest.mark.parametrize(("name", "value"), [("scene", [1]), ("sources", {"a": 1})])
def test_scene_and_sources_of_the_wrong_kind_are_user_errors(
    tmp_path: Path, name: str, value: Any
) -> None:
    assert name in _refused(tmp_path, {**_data(), name: value})
