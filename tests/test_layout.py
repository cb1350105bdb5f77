"""The layouts a dataset's features are told apart by, and the path templates it may have."""

import pytest

from legible_il.datasets.layout import (
    LAYOUT_CURRENT,
    LAYOUT_LEROBOT_RECORD,
    LAYOUT_OLDER,
    LEROBOT_COLUMNS,
    dataset_layout,
    lerobot_record_state_names,
    template_faults,
)
from legible_il.datasets.schema import (
    ENVIRONMENT_STATE,
    ENVIRONMENT_STATE_PARTS,
    OBSERVER_IMAGE,
    dataset_features,
)

LEROBOT = {c: {"dtype": "int64"} for c in LEROBOT_COLUMNS}


def test_each_layout_is_told_apart_by_its_features():
    current = dataset_features(None)
    assert ENVIRONMENT_STATE in current and dataset_layout(current) == LAYOUT_CURRENT
    older = {k: v for k, v in current.items() if k != ENVIRONMENT_STATE}
    assert all(k in older for k in ENVIRONMENT_STATE_PARTS)
    assert dataset_layout(older) == LAYOUT_OLDER
    names = lerobot_record_state_names()
    recorded = {
        "observation.state": {"dtype": "float32", "shape": [len(names)], "names": names},
        "action": {"dtype": "float32", "shape": [6]},
        OBSERVER_IMAGE: {"dtype": "video"},
        **LEROBOT,
    }
    assert dataset_layout(recorded) == LAYOUT_LEROBOT_RECORD
    # One more feature, or the state in another order, is none of them.
    assert dataset_layout({**recorded, "observation.images.wrist": {"dtype": "video"}}) is None
    shuffled = {"dtype": "float32", "shape": [len(names)], "names": names[::-1]}
    assert dataset_layout({**recorded, "observation.state": shuffled}) is None


VIDEO = {"features": {OBSERVER_IMAGE: {"dtype": "video"}}}
DATA = "data/chunk-{chunk_index:03d}/file-{file_index:03d}.parquet"
VIDEOS = "videos/{video_key}/chunk-{chunk_index:03d}/file-{file_index:03d}.mp4"


@pytest.mark.parametrize(
    ("info", "problem"),
    [
        ({"data_path": DATA, "video_path": VIDEOS, **VIDEO}, None),
        ({"data_path": DATA}, None),  # no video feature: no video template needed
        ({"data_path": DATA, **VIDEO}, "video_path is None, not a path template"),
        ({"data_path": "/abs/{chunk_index}.parquet"}, "absolute path"),
        ({"data_path": "C:/data/{chunk_index}.parquet"}, "absolute path"),
        ({"data_path": "../{chunk_index}.parquet"}, "climbs out of the dataset"),
        ({"data_path": "data/{nope}.parquet"}, "not a LeRobot path template"),
    ],
)
def test_a_path_template_must_stay_inside_the_dataset(info, problem):
    found = template_faults(info)
    if problem is None:
        assert found == []
    else:
        assert len(found) == 1 and problem in found[0], found
