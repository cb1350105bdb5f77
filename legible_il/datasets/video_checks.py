"""``dataset validate``'s checks of the video files: every file an episode names is there and
decodes, holds as many frames as its episodes have data rows, and each episode's span in it
follows the one before and is as long as its rows (LeRobot seeks by these times). PyAV only."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from legible_il.datasets.fault import Fault
from legible_il.datasets.layout import template_faults

__all__ = ["check_videos", "video_frames"]


def video_frames(path: Path) -> int:
    """Frames in a video file: the container's count, or a decode when it has none."""
    import av

    container = av.open(str(path))
    try:
        stream = container.streams.video[0]
        if stream.frames:
            return int(stream.frames)
        return sum(1 for _ in container.decode(stream))
    finally:
        container.close()


def check_videos(
    root: Path,
    info: dict[str, Any],
    episodes: Any,
    key: str,
    fps: float,
    lengths: dict[int, int],
    faults: list[Fault],
) -> None:
    names = ("chunk_index", "file_index", "to_timestamp", "from_timestamp")
    cols = [f"videos/{key}/{c}" for c in names]
    if any(c not in episodes.column_names for c in cols):
        faults.append(Fault("video-missing", "meta/episodes", f"no video columns for {key}"))
        return
    template = info.get(
        "video_path", "videos/{video_key}/chunk-{chunk_index:03d}/file-{file_index:03d}.mp4"
    )
    if template_faults(info):
        return  # named once, under "paths"; nothing outside the dataset is opened
    rows = episodes.select(["episode_index", *cols]).to_pylist()
    by_file: dict[str, list[tuple[int, float]]] = {}
    spans: dict[str, list[tuple[int, float, float]]] = {}
    for r in rows:
        rel = template.format(video_key=key, chunk_index=r[cols[0]], file_index=r[cols[1]])
        by_file.setdefault(rel, []).append((r["episode_index"], float(r[cols[2]])))
        spans.setdefault(rel, []).append((r["episode_index"], float(r[cols[3]]), float(r[cols[2]])))
    for rel, eps in sorted(spans.items()):
        # The episodes of one file follow each other: the first from 0 s, each from where
        # the one before ends, each as long as its rows (LeRobot seeks by these times).
        end = 0.0
        for e, start, stop in sorted(eps, key=lambda x: x[1]):
            if abs(start - end) > 0.5 / fps:
                faults.append(
                    Fault(
                        "video-timestamps",
                        f"episode {e}",
                        f"{key} from_timestamp is {start:.3f} s in {rel}; it should be "
                        f"{end:.3f} s (where the episode before ends)",
                    )
                )
            if e in lengths and abs((stop - start) * fps - lengths[e]) > 1:
                faults.append(
                    Fault(
                        "video-timestamps",
                        f"episode {e}",
                        f"{key} spans {stop - start:.3f} s in {rel}, its {lengths[e]} rows "
                        f"take {lengths[e] / fps:.3f} s",
                    )
                )
            end = stop
    for rel, eps in sorted(by_file.items()):
        path = root / rel
        if not path.is_file():
            which = ", ".join(str(e) for e, _ in eps)
            faults.append(Fault("video-missing", rel, f"missing (episode {which})"))
            continue
        try:
            frames = video_frames(path)
        except Exception as err:  # PyAV raises many kinds for a damaged file
            faults.append(Fault("video-unreadable", rel, f"cannot be decoded ({err})"))
            continue
        expected = sum(lengths.get(e, 0) for e, _ in eps)
        if frames != expected:
            which = ", ".join(f"{e} ({lengths.get(e, '?')} rows)" for e, _ in eps)
            faults.append(
                Fault(
                    "video-frames",
                    rel,
                    f"{frames} frames, but its episode(s) {which} have {expected} data rows",
                )
            )
            continue
        end = max(t for _, t in eps)
        if abs(end * fps - frames) > 1:
            faults.append(
                Fault(
                    "video-frames",
                    rel,
                    f"{frames} frames at {fps:g} fps, the metadata ends at {end:.3f} s",
                )
            )
