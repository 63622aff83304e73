import csv
import json
import math
import zipfile
from pathlib import Path

import numpy as np
import pytest
import torch
from stable_baselines3.common.callbacks import CheckpointCallback, EvalCallback
from stable_baselines3.common.evaluation import evaluate_policy
from stable_baselines3.common.logger import configure

from habi_zoo import DQL
from habi_zoo.diffusion.sampler import ddpm_sample
from habi_zoo.envs import make_env
from habi_zoo.registry import RegistryError
from habi_zoo.runs.folders import load_resumable, save_resumable
from tests.algos.dql.helpers import PEAK, TINY, at_goal_dataset, bandit_dataset, dict_dataset

ARTIFACTS = Path(__file__).parents[2] / "artifacts"


def test_dql_finds_the_reward_peak_that_behaviour_cloning_misses() -> None:
    data = bandit_dataset()
    assert abs(float(data.actions.mean())) < 0.05  # BC would reproduce this mean
    model = DQL(
        "MlpPolicy", data, seed=0, hidden_sizes=[64, 64], critic_hidden_sizes=[64, 64], batch_size=128, ema_start=200
    )
    model.learn(1500, log_interval=0)
    obs = np.random.default_rng(1).normal(size=(200, 1)).astype(np.float32)
    best_of_50, _ = model.predict(obs, deterministic=True)
    assert abs(float(best_of_50.mean()) - PEAK) < 0.15
    model.n_candidates = 1  # the actor alone, without critic selection, has moved to the peak too
    actor_only, _ = model.predict(obs)
    assert abs(float(actor_only.mean()) - PEAK) < 0.25


@pytest.fixture(scope="module")
def maze_model(umaze_small: str, tmp_path_factory: pytest.TempPathFactory) -> tuple[DQL, Path]:
    log_dir = tmp_path_factory.mktemp("dql-logs")
    model = DQL("MlpPolicy", "maze2d-umaze", seed=0, **TINY)
    model.set_logger(configure(str(log_dir), ["csv"]))
    model.learn(200, log_interval=50)
    return model, log_dir


def test_training_on_maze2d_logs_finite_losses(maze_model: tuple[DQL, Path]) -> None:
    model, log_dir = maze_model
    assert model.num_timesteps == 200 and model.dataset_id == "habi-zoo/pointmaze/umaze-v2"
    rows = list(csv.DictReader((log_dir / "progress.csv").open()))
    assert len(rows) == 4 and rows[-1]["time/gradient_steps"] == "200"
    for key in ("train/critic_loss", "train/actor_loss", "train/bc_loss", "train/q_loss"):
        assert all(np.isfinite(float(r[key])) for r in rows)
    assert all(torch.isfinite(p).all() for p in model.policy.parameters())


def test_save_load_gives_identical_deterministic_actions(maze_model: tuple[DQL, Path], tmp_path: Path) -> None:
    model, _ = maze_model
    model.save(tmp_path / "dql")
    loaded = DQL.load(tmp_path / "dql")
    assert loaded.obs_keys == ("observation", "desired_goal") and loaded.dataset_checksum == model.dataset_checksum
    assert loaded.dataset_ref_scores == model.dataset_ref_scores is not None  # scores work without the dataset
    obs = {"observation": model.dataset.observations[:8, :4], "desired_goal": model.dataset.observations[:8, 4:]}
    np.testing.assert_array_equal(loaded.predict(obs, deterministic=True)[0], model.predict(obs, deterministic=True)[0])
    with zipfile.ZipFile(tmp_path / "dql.zip") as zf:
        assert sorted(zf.namelist()) == ["config.json", "model.safetensors"]
        config = json.loads(zf.read("config.json"))
    assert config["hyperparameters"]["hidden_sizes"] == [16, 16] and config["sampler"]["n_candidates"] == 50
    env = make_env("maze2d-umaze", seed=0)
    mean_reward, _ = evaluate_policy(loaded, env, n_eval_episodes=2)
    env.close()
    assert np.isfinite(mean_reward)
    fewer = DQL.load(tmp_path / "dql", n_candidates=5)
    assert fewer.n_candidates == 5


def test_sb3_callbacks_and_progress_bar(umaze_small: str, tmp_path: Path) -> None:
    model = DQL("MlpPolicy", "maze2d-umaze", seed=1, **TINY)
    eval_env = make_env("maze2d-umaze")
    callbacks = [
        CheckpointCallback(save_freq=20, save_path=str(tmp_path), name_prefix="dql"),
        EvalCallback(eval_env, eval_freq=30, n_eval_episodes=1, log_path=str(tmp_path), warn=False),
    ]
    model.learn(40, callback=callbacks, log_interval=0, progress_bar=True)
    eval_env.close()
    saved = sorted(tmp_path.glob("dql_*_steps.zip"))
    assert [p.name for p in saved] == ["dql_20_steps.zip", "dql_40_steps.zip"]
    assert DQL.load(saved[0]).num_timesteps == 20
    assert (tmp_path / "evaluations.npz").is_file()


def test_same_seed_same_model() -> None:
    data = dict_dataset()
    a = DQL("MlpPolicy", data, seed=3, **TINY).learn(15, log_interval=0)
    b = DQL("MlpPolicy", data, seed=3, **TINY).learn(15, log_interval=0)
    for (name, pa), pb in zip(a.policy.state_dict().items(), b.policy.state_dict().values(), strict=True):
        assert torch.equal(pa, pb), name
    obs = {"observation": np.zeros(3), "desired_goal": np.zeros(2)}
    np.testing.assert_array_equal(a.predict(obs, deterministic=True)[0], a.predict(obs, deterministic=True)[0])


def test_predict_shapes_bounds_and_bad_input() -> None:
    model = DQL("MlpPolicy", dict_dataset(), seed=0, **TINY)
    single = {"observation": np.zeros(3), "desired_goal": np.ones(2)}
    action, state = model.predict(single)
    assert action.shape == (2,) and state is None
    actions, _ = model.predict({k: np.stack([v] * 4) for k, v in single.items()})
    assert actions.shape == (4, 2) and np.all(np.abs(actions) <= 2.0)
    for bad, message in [
        ({"observation": np.zeros(3)}, "missing key 'desired_goal'"),
        ({"observation": np.zeros(4), "desired_goal": np.zeros(2)}, "should have shape"),
        ({"observation": np.full(3, np.nan), "desired_goal": np.zeros(2)}, "NaN or inf"),
        (np.zeros(5), "expected a dict observation"),
    ]:
        with pytest.raises(ValueError, match=message):
            model.predict(bad)
    box = DQL("MlpPolicy", bandit_dataset(200), seed=0, **TINY)
    assert box.predict(np.zeros(1))[0].shape == (1,) and box.predict(np.zeros((3, 1)))[0].shape == (3, 1)
    with pytest.raises(ValueError, match=r"expected an observation of shape \(1,\)"):
        box.predict(np.zeros(2))


def test_decision_kernel_matches_the_reference_chain() -> None:
    model = DQL("MlpPolicy", dict_dataset(), seed=0, **TINY)
    model.learn(5, log_interval=0)
    obs = torch.randn(3, 5)
    n = 4
    noise = torch.randn(model.schedule.n_steps, 3 * n, 2)
    kernel = model._kernel
    with torch.inference_mode():
        fast = kernel._actions(model.policy.actor_ema, obs, n, noise)
        slow = ddpm_sample(model.policy.actor_ema, model.schedule, obs.repeat_interleave(n, 0), 2, noise=noise)
        torch.testing.assert_close(fast, slow, atol=1e-5, rtol=1e-5)
        values = kernel._values(model.policy.critic_target, obs, fast, n)
        torch.testing.assert_close(values, model.policy.critic_target.q_min(obs.repeat_interleave(n, 0), fast))


def test_mean_selection_decides_the_mean_of_the_candidates() -> None:
    model = DQL("MlpPolicy", dict_dataset(), seed=0, selection="mean", n_candidates=6, **TINY).learn(5, log_interval=0)
    flat = np.random.default_rng(0).normal(size=(4, 5)).astype(np.float32)
    obs = {"observation": flat[:, :3], "desired_goal": flat[:, 3:]}
    decided, _ = model.predict(obs, deterministic=True)
    with torch.inference_mode():  # the same candidates: deterministic decisions restart the model's fixed stream
        candidates, _ = model._candidates(model._teacher_batch(flat), 6, model._fixed_stream.restart(4))
    np.testing.assert_allclose(decided, model.unscale_action(candidates.mean(dim=1).numpy()), rtol=1e-5, atol=1e-5)
    model.selection = "argmax"
    assert not np.allclose(model.predict(obs, deterministic=True)[0], decided)


def test_choose_applies_the_models_own_selection_to_given_values() -> None:
    model = DQL("MlpPolicy", dict_dataset(), seed=0, n_candidates=4, **TINY)
    values = np.tile(np.array([[0.0, 3.0, 1.0, 2.0]], np.float32), (2000, 1))
    model.selection = "argmax"
    assert np.all(model.choose(values) == 1)
    model.selection = "softmax"  # temperature 1: index k drawn with probability e^v_k / sum_j e^v_j
    picked = np.bincount(model.choose(values), minlength=4) / len(values)
    np.testing.assert_allclose(picked, np.exp([0.0, 3.0, 1.0, 2.0]) / np.exp([0.0, 3.0, 1.0, 2.0]).sum(), atol=0.04)
    model.set_random_seed(5)
    first = model.choose(values)
    model.set_random_seed(5)
    np.testing.assert_array_equal(model.choose(values), first)  # drawn with the model's generator
    model.selection = "mean"
    with pytest.raises(ValueError, match="label_target=mean"):
        model.choose(values)


def test_choose_keeps_to_as_many_candidates_as_a_decision_samples() -> None:
    model = DQL("MlpPolicy", dict_dataset(), seed=0, n_candidates=2, selection="argmax", **TINY)
    values = np.tile(np.array([[1.0, 0.0, 5.0, 9.0]], np.float32), (50, 1))
    assert np.all(model.choose(values) == 0)  # the best of the first two, not of all four
    model.selection = "softmax"
    assert set(model.choose(values)) <= {0, 1}
    model.n_candidates = 1  # one sample: no choice for the critic to make
    assert np.all(model.choose(values) == 0)
    model.n_candidates = 8  # more than proposed: all of them
    model.selection = "argmax"
    assert np.all(model.choose(values) == 3)


def test_the_critic_runs_only_where_it_chooses(monkeypatch: pytest.MonkeyPatch) -> None:
    model = DQL("MlpPolicy", dict_dataset(), seed=0, n_candidates=6, **TINY)
    obs = {"observation": np.zeros((2, 3)), "desired_goal": np.ones((2, 2))}

    def no_critic(*args: object) -> torch.Tensor:
        raise AssertionError("the critic ran")

    monkeypatch.setattr(model._kernel, "_values", no_critic)
    for selection, n_candidates in [("mean", 6), ("softmax", 1), ("argmax", 1)]:
        model.selection, model.n_candidates = selection, n_candidates
        assert model.predict(obs, deterministic=True)[0].shape == (2, 2)
    model.selection, model.n_candidates = "argmax", 6
    with pytest.raises(AssertionError, match="the critic ran"):
        model.predict(obs, deterministic=True)


def test_lr_decay_anneals_actor_and_critic_and_resumes_exactly(tmp_path: Path) -> None:
    def model() -> DQL:
        return DQL("MlpPolicy", bandit_dataset(200), seed=0, lr_decay_steps=8, **TINY)

    straight = model().learn(6, log_interval=0)
    factor = 0.5 * (1 + math.cos(math.pi * 5 / 8))  # the rate of step 5, the last one taken
    assert straight.actor_optimizer.param_groups[0]["lr"] == pytest.approx(3e-4 * factor)
    assert straight.critic_optimizer.param_groups[0]["lr"] == pytest.approx(3e-4 * factor)
    constant = DQL("MlpPolicy", bandit_dataset(200), seed=0, **TINY).learn(6, log_interval=0)
    assert constant.actor_optimizer.param_groups[0]["lr"] == 3e-4
    assert not torch.equal(constant.policy.actor.net[0].weight, straight.policy.actor.net[0].weight)

    resumed = load_resumable(
        DQL, save_resumable(model().learn(3, log_interval=0), tmp_path), bandit_dataset(200), "cpu"
    )
    resumed.learn(3, log_interval=0, reset_num_timesteps=False)
    for name, weight in straight.policy.state_dict().items():
        torch.testing.assert_close(resumed.policy.state_dict()[name], weight, rtol=0, atol=0, msg=name)
    with pytest.raises(ValueError, match="lr_decay_steps must be >= 1"):
        DQL("MlpPolicy", bandit_dataset(50), lr_decay_steps=0)


def test_propose_is_the_teacher_interface() -> None:
    model = DQL("MlpPolicy", dict_dataset(), seed=0, **TINY)
    actions, values = model.propose(np.zeros((6, 5), np.float32), 7)
    assert actions.shape == (6, 7, 2) and values.shape == (6, 7)
    assert np.all(np.abs(actions) <= 2.0)
    with pytest.raises(ValueError, match=r"shape \(B, 5\)"):
        model.propose(np.zeros((6, 4)), 7)


def test_action_values_score_given_actions_as_propose_scores_its_own() -> None:
    model = DQL("MlpPolicy", dict_dataset(), seed=0, **TINY)
    model.learn(3)  # critic and target critic apart from their initialization
    obs = np.random.default_rng(0).normal(size=(6, 5)).astype(np.float32)
    actions, values = model.propose(obs, 7)
    np.testing.assert_allclose(model.action_values(obs, actions), values, rtol=1e-5, atol=1e-5)
    reversed_order = model.action_values(obs, actions[:, ::-1])
    np.testing.assert_allclose(reversed_order, values[:, ::-1], rtol=1e-5, atol=1e-5)
    with pytest.raises(ValueError, match=r"shape \(6, n, 2\)"):
        model.action_values(obs, actions[..., :1])


@pytest.mark.parametrize(("reward_terminals", "fixed_point"), [(True, 2.0), (False, 2.0 / (1 - 0.5))])
def test_reward_terminals_stop_the_backup_at_rewarded_steps(reward_terminals: bool, fixed_point: float) -> None:
    """Shaped reward +2 at every step: Q is 2 when those steps end, 2 / (1 - gamma) when they bootstrap."""
    data = at_goal_dataset()
    shaping = {"reward_mode": "cql_antmaze", "reward_terminals": reward_terminals}
    model = DQL("MlpPolicy", data, seed=0, gamma=0.5, tau=0.2, **shaping, **TINY)
    model.learn(1200, log_interval=0)
    batch = data.transitions()
    values = model.action_values(batch.observations, batch.actions[:, None, :])
    assert abs(float(values.mean()) - fixed_point) < 0.3


def test_construction_errors(tmp_path: Path) -> None:
    with pytest.raises(ValueError, match=r"unknown DQL hyperparameter 'etta'. Did you mean: eta"):
        DQL("MlpPolicy", dict_dataset(), etta=1.0)
    with pytest.raises(ValueError, match="reward_mode must be one of"):
        DQL("MlpPolicy", dict_dataset(), reward_mode="sparse")
    with pytest.raises(ValueError, match="needs a dataset"):
        DQL("MlpPolicy", None)
    model = DQL("MlpPolicy", dict_dataset(), **TINY)
    model.save(tmp_path / "m.zip")
    loaded = DQL.load(tmp_path / "m.zip")
    with pytest.raises(RuntimeError, match="set_dataset"):
        loaded.learn(1)
    with pytest.raises(RegistryError, match="not a file, a registry name or a hub repo id"):
        DQL.load(tmp_path / "nothing.zip")


def test_golden_checkpoint_keeps_predicting_the_same_actions() -> None:
    expected = json.loads((ARTIFACTS / "dql_golden.json").read_text())
    model = DQL.load(ARTIFACTS / "dql_golden.zip")
    obs = {k: np.asarray(v) for k, v in expected["observations"].items()}
    actions, _ = model.predict(obs, deterministic=True)
    np.testing.assert_allclose(actions, np.asarray(expected["actions"]), atol=1e-5)


def test_tensorboard_and_stdout_logging(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    model = DQL("MlpPolicy", dict_dataset(), seed=0, tensorboard_log=str(tmp_path), verbose=1, **TINY)
    model.learn(10, log_interval=5, tb_log_name="tiny")
    assert list((tmp_path / "tiny_1").glob("events.out.tfevents.*"))
    out = capsys.readouterr().out
    assert "train/" in out and "critic_loss" in out


def test_the_antmaze_recipe_trains_on_an_antmaze_dataset_and_decides_on_antmaze_observations(
    antmaze_small: str, tmp_path: Path
) -> None:
    kwargs, _ = DQL.zoo_hyperparams("antmaze-medium-diverse", profile="paper")
    assert kwargs["max_q_backup"] and kwargs["reward_terminals"] and kwargs["reward_mode"] == "cql_antmaze"
    model = DQL("MlpPolicy", antmaze_small, seed=0, **{**kwargs, **TINY}).learn(20, log_interval=0)
    assert all(torch.isfinite(p).all() for p in model.policy.parameters())
    model.save(tmp_path / "dql-antmaze", inference_only=True)
    loaded = DQL.load(tmp_path / "dql-antmaze.zip")
    env = make_env("antmaze-medium-diverse")
    obs, _ = env.reset(seed=0)
    action, _ = loaded.predict(obs, deterministic=True)
    assert action.shape == (8,) and np.all(np.abs(action) <= 1.0)
    np.testing.assert_array_equal(action, model.predict(obs, deterministic=True)[0])
    env.close()
