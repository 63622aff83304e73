import json
from pathlib import Path

import numpy as np
import pytest
import torch
from stable_baselines3.common.evaluation import evaluate_policy

from habi_zoo import DV
from habi_zoo.algos.dv.returns import returns_to_go, shaped_rewards
from habi_zoo.data.dataset import OfflineDataset, load_dataset
from habi_zoo.envs import make_env
from tests.algos.dql.helpers import bandit_dataset, dict_dataset

ARTIFACTS = Path(__file__).parents[2] / "artifacts"
TINY_DV = {
    "horizon": 4,
    "stride": 2,
    "d_model": 32,
    "n_heads": 2,
    "batch_size": 16,
    "invdyn_hidden_sizes": [16, 16],
    "n_candidates": 4,
    "sampling_steps": 4,
    "ema_start": 10,
    "bf16_inference": False,
    "time_dim": 32,
    "invdyn_time_dim": 16,
}
MAZE_DV = {
    "horizon": 8,
    "stride": 10,
    "d_model": 64,
    "n_heads": 4,
    "batch_size": 64,
    "ema_start": 200,
    "ema_decay": 0.99,
    "invdyn_hidden_sizes": [64, 64],
    "n_candidates": 16,
    "sampling_steps": 10,
}


def _as_dict(flat: np.ndarray) -> dict[str, np.ndarray]:
    return {"observation": flat[..., :4], "desired_goal": flat[..., 4:]}


@pytest.fixture(scope="module")
def maze_dv(umaze_small: str) -> tuple[DV, DV, OfflineDataset]:
    data = load_dataset("maze2d-umaze")
    untrained = DV("MlpPolicy", data, seed=0, **MAZE_DV)
    trained = DV("MlpPolicy", data, seed=0, **MAZE_DV).learn(2000, log_interval=0)
    return trained, untrained, data


def test_plans_start_at_the_current_state(maze_dv: tuple[DV, DV, OfflineDataset]) -> None:
    model, _, data = maze_dv
    state = data.observations[5]
    plans = model.plan(_as_dict(state))
    assert plans.shape == (16, 8, 6)
    np.testing.assert_allclose(plans[:, 0], np.broadcast_to(state, (16, 6)), atol=1e-4)
    assert model.plan(_as_dict(data.observations[:3]), n_candidates=5).shape == (3, 5, 8, 6)


def test_the_best_plan_is_the_critics_first_of_the_sampled_ones(maze_dv: tuple[DV, DV, OfflineDataset]) -> None:
    model, _, data = maze_dv
    obs = data.observations[:3].astype(np.float32)
    model.set_random_seed(7)
    plans, values = model.best_plans(obs, 5)
    assert plans.shape == (3, 8, 6) and values.shape == (3,)
    np.testing.assert_allclose(plans[:, 0], obs, atol=1e-4)
    model.set_random_seed(7)
    _, all_values = model.propose(obs, 5)  # the same plans: the same stream, in the same order
    np.testing.assert_allclose(values, all_values.max(axis=1), rtol=1e-5, atol=1e-5)


def test_critic_ranks_goal_reaching_windows_higher(maze_dv: tuple[DV, DV, OfflineDataset]) -> None:
    model, _, data = maze_dv
    windows = data.windows(8, 10, pad=True)
    episode_end = np.repeat(data.episode_state_starts + data.episode_lengths, data.episode_lengths)
    remaining = episode_end - data.obs_index  # env steps to the goal
    rng = np.random.default_rng(0)
    near = rng.choice(np.where(remaining <= 20)[0], 200)
    far = rng.choice(np.where(remaining >= 90)[0], 200)
    with torch.inference_mode():

        def value(rows: np.ndarray) -> float:
            states = data.obs_normalizer.normalize(data.window_states(windows, rows))
            return float(model.policy.critic(torch.from_numpy(states)).mean())

        assert value(near) > value(far) + 0.5


def test_trained_plans_head_for_the_goal(maze_dv: tuple[DV, DV, OfflineDataset]) -> None:
    trained, untrained, data = maze_dv
    rows = np.random.default_rng(0).choice(data.n_transitions, 64, replace=False)
    obs = data.observations[data.obs_index[rows]]

    def end_distance(model: DV) -> float:
        plans = model.plan(_as_dict(obs))
        return float(np.linalg.norm(plans[:, :, -1, :2] - obs[:, None, 4:6], axis=-1).mean())

    start = float(np.linalg.norm(obs[:, :2] - obs[:, 4:6], axis=-1).mean())
    assert end_distance(trained) < start < end_distance(untrained)


def test_save_load_same_actions_and_evaluate(maze_dv: tuple[DV, DV, OfflineDataset], tmp_path: Path) -> None:
    model, _, data = maze_dv
    model.save(tmp_path / "dv")
    loaded = DV.load(tmp_path / "dv.zip", n_candidates=8)
    assert loaded.n_candidates == 8
    model.n_candidates = 8
    obs = _as_dict(data.observations[:4])
    np.testing.assert_array_equal(loaded.predict(obs, deterministic=True)[0], model.predict(obs, deterministic=True)[0])
    env = make_env("maze2d-umaze", seed=0)
    mean_reward, _ = evaluate_policy(loaded, env, n_eval_episodes=1)
    env.close()
    assert np.isfinite(mean_reward)
    model.n_candidates = 16


def test_propose_gives_an_action_and_value_per_plan() -> None:
    model = DV("MlpPolicy", dict_dataset(), seed=0, **TINY_DV)
    actions, values = model.propose(np.zeros((3, 5), np.float32), 6)
    assert actions.shape == (3, 6, 2) and values.shape == (3, 6)
    assert np.all(np.abs(actions) <= 2.0)
    with pytest.raises(ValueError, match=r"shape \(B, 5\)"):
        model.propose(np.zeros((3, 6)), 2)


def test_state_value_mode_trains_on_complete_windows() -> None:
    data = dict_dataset(n_episodes=10, length=12)
    model = DV(
        "MlpPolicy",
        data,
        seed=0,
        **{
            **TINY_DV,
            "value_mode": "state_value",
            "return_mode": "terminal_penalty",
            "gamma": 0.997,
            "pad_windows": False,
            "rebase_xy": False,
        },
    )
    model.learn(20, log_interval=0)
    assert all(torch.isfinite(p).all() for p in model.policy.parameters())
    action, _ = model.predict({"observation": np.zeros(3), "desired_goal": np.zeros(2)})
    assert action.shape == (2,)
    with pytest.raises(ValueError, match=r"no episode .* is long enough"):
        DV("MlpPolicy", bandit_dataset(50), horizon=4, stride=2, pad_windows=False, d_model=32, n_heads=2).learn(1)


def test_reward_conventions() -> None:
    rewards = np.array([0.0, 0.0, 1.0, 0.0, 1.0], np.float32)
    terminals = np.array([0, 0, 0, 1, 0], bool)
    goal = shaped_rewards(rewards, terminals, "goal_steps")
    np.testing.assert_array_equal(goal, [-1, -1, 0, -1, 0])
    # two episodes (3 and 2 steps), gamma 1: minus the steps before the goal step
    np.testing.assert_array_equal(returns_to_go(goal, np.array([3, 2]), 1.0), [-2, -1, 0, -1, 0])
    np.testing.assert_array_equal(shaped_rewards(rewards, terminals, "terminal_penalty"), [0, 0, 1, -100, 1])
    np.testing.assert_allclose(returns_to_go(rewards, np.array([5]), 0.5), [0.3125, 0.625, 1.25, 0.5, 1.0])


def test_golden_dv_checkpoint_keeps_predicting_the_same_actions() -> None:
    expected = json.loads((ARTIFACTS / "dv_golden.json").read_text())
    model = DV.load(ARTIFACTS / "dv_golden.zip")
    actions, _ = model.predict({k: np.asarray(v) for k, v in expected["observations"].items()}, deterministic=True)
    np.testing.assert_allclose(actions, np.asarray(expected["actions"]), atol=1e-5)
