"""legible-il rl sweep --address on a real two-node Ray cluster (both nodes on this machine,
sharing its disk as a cluster shares storage): the trials spread over the nodes, and each
node's results reach the sweep's summary; and a sweep without --address starts a Ray of its
own even while that cluster runs (checked on the Ray that sweep connects to, not by a whole
sweep: a trial there would only train again what the cluster's trials did)."""

import json

from test_rl_sweep import write_spec

from legible_il.rl.config import RLSweepConfig
from legible_il.sweep.runner import _ray, sweep


def test_a_sweep_on_a_cluster_runs_its_trials_on_both_nodes(tmp_path):
    from ray.cluster_utils import Cluster

    # One CPU a node and one a trial: the two trials can only run side by side on two nodes.
    cluster = Cluster(
        initialize_head=True,
        head_node_args={"num_cpus": 1, "include_dashboard": False},
    )
    try:
        cluster.add_node(num_cpus=1)
        cluster.wait_for_nodes()
        out = sweep(
            RLSweepConfig(
                spec=write_spec(tmp_path / "spec.yaml"),
                output=tmp_path / "out",
                address=cluster.address,
                progress=False,
            )
        )
        # Without --address: left to itself, ray.init() would join the running cluster (and
        # refuse num_cpus there).
        with _ray(None, 1) as ray:
            alone = ray.get_runtime_context().get_node_id()
            assert ray.cluster_resources()["CPU"] == 1
        assert alone not in {n.node_id for n in cluster.list_all_nodes()}
    finally:
        cluster.shutdown()
    trials = sorted((out / "trials").iterdir())
    records = [json.loads((t / "done.json").read_text()) for t in trials]
    assert [r["variant"] for r in records] == ["bonus10", "bonus30"]
    assert len({r["where"]["ray_node"] for r in records}) == 2
    summary = json.loads((out / "summary.json").read_text())
    assert {row["variant"] for row in summary["trials"]} == {"bonus10", "bonus30"}
