"""The study folder: ``study.json`` and the clips it names, self-contained so it can be copied to
another machine and served there.

``study.json`` holds the participant texts (consent, instructions, completion URL: edit them
freely), the conditions in their counterbalancing order, and per clip: its source and
condition, the scene, which on-screen letter is the goal, where both objects appear in the
video (pixel boxes), the clip's motion and ``t_video``, and the automatic observer's answer on
exactly that clip. Pure Python and NumPy.
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass, field
from functools import cached_property
from pathlib import Path
from typing import Any

import numpy as np

from legible_il.errors import UserError

__all__ = [
    "FORMAT",
    "STUDY_FILE",
    "ClipInfo",
    "Condition",
    "Study",
    "load_study",
]

STUDY_FILE = "study.json"
FORMAT = "legible-il-study/1"
OBJECTS = ("goal", "distractor")
"""What an on-screen object is; participants see only letters (``A``, ``B``)."""

DEFAULT_CONSENT = (
    "This study is about how people read a robot arm's motion. You will watch short videos "
    "of a robot reaching for one of two identical objects and say which one it is reaching "
    "for. It takes about five minutes. Your answers are stored under a random id, with no "
    "name or address; you may stop at any time by closing the page. By pressing 'I agree' "
    "you consent to take part and to the anonymous use of your answers in research."
)
DEFAULT_INSTRUCTIONS = (
    "Each video shows a robot arm reaching for one of two identical objects. Press Play to "
    "start it. As soon as you are confident which object the robot is reaching for, press "
    "the big Pause button (or the space bar): the earlier you are right, the better. Then "
    "click that object on the frozen picture. If the video ends before you are sure, say "
    "'not sure'. Each video plays once: there is no replay and no going back."
)
PRACTICE_NOTE = " The first video is a practice round and does not count."


@dataclass(frozen=True)
class Condition:
    """One condition: motion from ``source``, produced for ``told``, watched from ``watched``."""

    key: str
    source: str
    told: str
    watched: str

    @property
    def label(self) -> str:
        view = (
            self.told if self.told == self.watched else f"told {self.told}, watched {self.watched}"
        )
        return f"{self.source}: {view}"


@dataclass(frozen=True)
class ClipInfo:
    """One clip of the study (see the module docstring)."""

    id: str
    """Random hex id: names the video, reveals nothing of the condition."""
    file: str
    """The video, relative to the study folder."""
    practice: bool
    condition: str
    """Key of its :class:`Condition`."""
    source: str
    told: str
    watched: str
    eval: str
    """The eval folder's name it was taken from."""
    run: int
    """Index of its episode in that folder's runs.jsonl."""
    origin: str
    dt: float
    """Seconds between frames (the video plays at 1 / dt frames a second)."""
    frames: int
    t_video: float
    """(frames - 1) * dt: Eq. 3's t_video, as in every command (legible_il.legibility.clip)."""
    arrived: bool
    width: int
    height: int
    goal: list[float]
    distractor: list[float]
    letters: dict[str, str]
    """On-screen letter -> ``goal`` or ``distractor`` (random per clip)."""
    boxes: dict[str, list[float]]
    """``goal`` / ``distractor`` -> pixel box [x0, y0, x1, y1] in the video (x right, y down)."""
    path: list[list[float]] = field(repr=False)
    """The clip's flange path (frames, 3), m."""
    automatic: dict[str, Any] = field(default_factory=dict)
    """The automatic observer on exactly this clip: score, t_pause, guess, observer."""

    @property
    def duration(self) -> float:
        """How long the video plays: ``frames * dt`` (its last frame shows for one dt)."""
        return self.frames * self.dt

    def letter_of(self, obj: str) -> str:
        return next(k for k, v in self.letters.items() if v == obj)

    @property
    def path_array(self) -> np.ndarray:
        return np.asarray(self.path, dtype=np.float64)

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


@dataclass(frozen=True)
class Study:
    """A loaded ``study.json`` and the folder it is in."""

    root: Path
    id: str
    title: str
    consent: str
    instructions: str
    completion_url: str | None
    seed: int
    conditions: list[Condition]
    clips: list[ClipInfo]
    scene: dict[str, Any]
    sources: list[dict[str, Any]]
    raw: dict[str, Any] = field(repr=False)

    @property
    def practice(self) -> list[ClipInfo]:
        return [c for c in self.clips if c.practice]

    @property
    def trials(self) -> list[ClipInfo]:
        return [c for c in self.clips if not c.practice]

    def clip(self, clip_id: str) -> ClipInfo | None:
        return self._by_id.get(clip_id)

    def condition(self, key: str) -> Condition:
        return next(c for c in self.conditions if c.key == key)

    @cached_property
    def _by_id(self) -> dict[str, ClipInfo]:
        return {c.id: c for c in self.clips}

    def video(self, clip: ClipInfo) -> Path:
        return self.root / clip.file


def _need(data: dict[str, Any], key: str, kind: type | tuple[type, ...], where: str) -> Any:
    if key not in data:
        raise UserError(
            f"{where}: field {key!r} is missing; re-make it with legible-il study create"
        )
    value = data[key]
    # bool is an int in Python: true/false is no count, size or time.
    if not isinstance(value, kind) or (isinstance(value, bool) and kind is not bool):
        raise UserError(f"{where}: field {key!r} is {value!r}, not of the expected type")
    return value


def _clip(data: Any, where: str) -> ClipInfo:
    if not isinstance(data, dict):
        raise UserError(f"{where}: is {type(data).__name__}, not an object")
    number = (int, float)
    clip = ClipInfo(
        id=_need(data, "id", str, where),
        file=_need(data, "file", str, where),
        practice=_need(data, "practice", bool, where),
        condition=_need(data, "condition", str, where),
        source=_need(data, "source", str, where),
        told=_need(data, "told", str, where),
        watched=_need(data, "watched", str, where),
        eval=_need(data, "eval", str, where),
        run=_need(data, "run", int, where),
        origin=_need(data, "origin", str, where),
        dt=float(_need(data, "dt", number, where)),
        frames=_need(data, "frames", int, where),
        t_video=float(_need(data, "t_video", number, where)),
        arrived=_need(data, "arrived", bool, where),
        width=_need(data, "width", int, where),
        height=_need(data, "height", int, where),
        goal=_need(data, "goal", list, where),
        distractor=_need(data, "distractor", list, where),
        letters=_need(data, "letters", dict, where),
        boxes=_need(data, "boxes", dict, where),
        path=_need(data, "path", list, where),
        automatic=_need(data, "automatic", dict, where),
    )
    if not clip.dt > 0 or clip.frames < 2:
        raise UserError(f"{where}: dt {clip.dt} and frames {clip.frames} make no clip")
    if sorted(clip.letters.values()) != sorted(OBJECTS) or set(clip.boxes) != set(OBJECTS):
        raise UserError(f"{where}: letters and boxes must name the goal and the distractor")
    if len(clip.path) != clip.frames:
        raise UserError(f"{where}: path has {len(clip.path)} samples for {clip.frames} frames")
    if Path(clip.file).is_absolute() or ".." in Path(clip.file).parts:
        raise UserError(f"{where}: file {clip.file!r} must be a path inside the study folder")
    return clip


def load_study(root: Path | str, *, check_videos: bool = True) -> Study:
    """The study in folder ``root``.

    Raises:
        UserError: for a folder that is not a study (no or a broken study.json), a field
            missing or wrong, or (with ``check_videos``) a clip whose video is missing.
    """
    root = Path(root)
    path = root / STUDY_FILE
    if not root.is_dir():
        raise UserError(f"{root}: no such folder; make a study with legible-il study create")
    if not path.is_file():
        raise UserError(
            f"{root} is not a study folder (no {STUDY_FILE}); make one with legible-il study "
            "create --eval DIR --output STUDY"
        )
    try:
        data = json.loads(path.read_text())
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as err:
        raise UserError(f"{path}: cannot read it as JSON ({err})") from None
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise UserError(
            f"{path}: not a legible-il study (its 'format' is "
            f"{data.get('format') if isinstance(data, dict) else None!r}, not {FORMAT!r})"
        )
    where = str(path)
    conditions = []
    for i, c in enumerate(_need(data, "conditions", list, where)):
        w = f"{where} conditions[{i}]"
        if not isinstance(c, dict):
            raise UserError(f"{w}: not an object")
        conditions.append(
            Condition(
                key=_need(c, "key", str, w),
                source=_need(c, "source", str, w),
                told=_need(c, "told", str, w),
                watched=_need(c, "watched", str, w),
            )
        )
    clips = [
        _clip(c, f"{where} clips[{i}]") for i, c in enumerate(_need(data, "clips", list, where))
    ]
    keys = {c.key for c in conditions}
    for i, c in enumerate(clips):
        if c.condition not in keys:
            raise UserError(f"{where} clips[{i}]: condition {c.condition!r} is not in conditions")
    if len({c.id for c in clips}) != len(clips):
        raise UserError(f"{where}: two clips share an id")
    if not any(not c.practice for c in clips):
        raise UserError(f"{where}: no trial clips")
    completion = data.get("completion_url")
    if completion is not None and not (
        isinstance(completion, str) and completion.startswith(("https://", "http://"))
    ):
        raise UserError(f"{where}: completion_url {completion!r} must be an http(s) URL or null")
    seed = data.get("seed", 0)
    if not isinstance(seed, int) or isinstance(seed, bool):
        raise UserError(f"{where}: seed {seed!r} must be an integer")
    for name, kind in (("scene", dict), ("sources", list)):
        if data.get(name) is not None and not isinstance(data[name], kind):
            raise UserError(
                f"{where}: {name} must be a JSON {kind.__name__.replace('dict', 'object')}"
            )
    study = Study(
        root=root,
        id=_need(data, "id", str, where),
        title=str(data.get("title") or "Which object is the robot reaching for?"),
        consent=str(data.get("consent") or DEFAULT_CONSENT),
        instructions=str(data.get("instructions") or DEFAULT_INSTRUCTIONS),
        completion_url=completion,
        seed=seed,
        conditions=conditions,
        clips=clips,
        scene=dict(data.get("scene") or {}),
        sources=list(data.get("sources") or []),
        raw=data,
    )
    if check_videos:
        missing = [c.file for c in clips if not (root / c.file).is_file()]
        if missing:
            raise UserError(
                f"{root}: {len(missing)} clip video(s) missing ({', '.join(missing[:3])}"
                f"{', ...' if len(missing) > 3 else ''}); copy the whole study folder, or "
                "make it again with legible-il study create"
            )
    return study
