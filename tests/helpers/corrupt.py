"""Corrupting a recorded dataset on purpose, for the tests that refuse it."""


def put_nan(root, column: str, episode: int, frame: int, value: float = float("nan")) -> None:
    """Write ``value`` into one frame of ``column`` of the dataset at ``root``, in place (the
    recorder writes one data file per episode)."""
    import numpy as np
    import pyarrow as pa
    import pyarrow.parquet as pq

    path = root / "data" / "chunk-000" / f"file-{episode:03d}.parquet"
    table = pq.read_table(path)
    values = np.stack(table.column(column).to_numpy(zero_copy_only=False)).astype(np.float32)
    values[frame, 0] = value
    array = pa.array(list(values), type=table.schema.field(column).type)
    pq.write_table(table.set_column(table.schema.get_field_index(column), column, array), path)
