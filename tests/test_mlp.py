import torch

from legible_il.policies.mlp import INPUT_KEYS, LegibleMLPConfig, LegibleMLPPolicy


def _batch(n: int = 4, seed: int = 0) -> dict[str, torch.Tensor]:
    g = torch.Generator().manual_seed(seed)
    sizes = {
        "observation.state": 12,
        "observation.ee_pos": 3,
        "observation.goal": 3,
        "observation.distractor": 3,
        "observation.viewpoint": 3,
        "action": 6,
    }
    return {k: torch.randn(n, d, generator=g) for k, d in sizes.items()}


def _policy() -> LegibleMLPPolicy:
    torch.manual_seed(0)
    policy = LegibleMLPPolicy(LegibleMLPConfig(hidden=(32, 32), device="cpu"))
    size = policy.config.input_size
    policy.set_normalization(
        torch.zeros(size), torch.full((size,), 2.0), torch.zeros(6), torch.full((6,), 0.1)
    )
    return policy.eval()


def test_save_and_load_give_identical_actions(tmp_path):
    policy = _policy()
    batch = _batch()
    policy.save_pretrained(tmp_path / "p")
    assert (tmp_path / "p" / "model.safetensors").is_file()
    assert (tmp_path / "p" / "config.json").is_file()
    assert not list((tmp_path / "p").glob("*.bin")) and not list((tmp_path / "p").glob("*.pt"))
    loaded = LegibleMLPPolicy.from_pretrained(tmp_path / "p").eval()
    torch.testing.assert_close(loaded.select_action(batch), policy.select_action(batch))
    torch.testing.assert_close(loaded.input_std, policy.input_std)  # statistics travel along


def test_viewpoint_input_changes_the_action():
    policy = _policy()
    batch = _batch()
    top = {**batch, "observation.viewpoint": torch.tensor([[0.0, 0.0, 1.0]]).repeat(4, 1)}
    side = {**batch, "observation.viewpoint": torch.tensor([[0.0, -1.0, 0.0]]).repeat(4, 1)}
    assert not torch.allclose(policy.select_action(top), policy.select_action(side))


def test_action_is_a_step_from_the_current_joints():
    policy = _policy()
    batch = _batch()
    with torch.no_grad():
        for p in policy.net.parameters():
            p.zero_()
    # A zero network predicts the mean step (zero here): the targets are the joints.
    torch.testing.assert_close(policy.select_action(batch), batch["observation.state"][:, :6])
    loss, info = policy.forward(batch)
    assert loss.item() > 0 and info is not None and info["loss"] == loss.item()
    assert policy.config.type == "legible_mlp"
    assert all(k in policy.config.input_features for k in INPUT_KEYS)  # type: ignore[operator]
