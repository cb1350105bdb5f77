"""The video files' checks: a file's frames against its episodes' rows, and each episode's
span in its file."""

import json
import shutil

import pyarrow as pa
import pyarrow.parquet as pq

from legible_il.datasets.layout import template_faults
from legible_il.datasets.schema import OBSERVER_IMAGE
from legible_il.datasets.video_checks import check_videos, video_frames


def _parts(root):
    info = json.loads((root / "meta" / "info.json").read_text())
    files = sorted((root / "meta" / "episodes").rglob("*.parquet"))
    episodes = pa.concat_tables([pq.read_table(f) for f in files])
    index, length = episodes["episode_index"].to_pylist(), episodes["length"].to_pylist()
    lengths = dict(zip(index, length, strict=True))
    return info, episodes, lengths


def test_a_sound_video_has_a_frame_per_row_and_spans_that_follow(demos_video):
    info, episodes, lengths = _parts(demos_video)
    assert not template_faults(info)
    videos = sorted((demos_video / "videos").rglob("*.mp4"))
    assert sum(video_frames(v) for v in videos) == sum(lengths.values())
    faults = []
    check_videos(demos_video, info, episodes, OBSERVER_IMAGE, info["fps"], lengths, faults)
    assert faults == []


def test_a_span_that_does_not_follow_and_a_row_count_that_disagrees_are_named(
    demos_video, tmp_path
):
    root = tmp_path / "ds"
    shutil.copytree(demos_video, root)
    info, episodes, lengths = _parts(root)
    col = f"videos/{OBSERVER_IMAGE}/from_timestamp"
    shifted = episodes[col].to_pylist()
    shifted[1] += 0.5
    episodes = episodes.set_column(episodes.column_names.index(col), col, [shifted])
    faults = []
    longer = {**lengths, 0: lengths[0] + 5}
    check_videos(root, info, episodes, OBSERVER_IMAGE, info["fps"], longer, faults)
    kinds = {(f.kind, f.where) for f in faults}
    assert ("video-timestamps", "episode 1") in kinds, faults
    assert ("video-timestamps", "episode 0") in kinds, faults  # 5 rows more than its span
    assert any(f.kind == "video-frames" for f in faults), faults
