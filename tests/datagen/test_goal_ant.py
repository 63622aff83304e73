import json
import math
from pathlib import Path

import numpy as np
import pytest
import torch

from habi_zoo.datagen.ant_state import body_yaw
from habi_zoo.datagen.goal_ant import (
    GOAL_ANT_OBS_DIM,
    PROGRESS_FILE,
    GoalAntFollower,
    GoalAntRecipe,
    GoalReachAnt,
    RunnerGoalPolicy,
    RunnerResidual,
    SacGoalPolicy,
    bundle_goal_ant,
    bundle_goal_ant_run,
    goal_reach_rate,
    load_goal_policy,
    recipe_of,
    train_goal_ant,
)
from habi_zoo.datagen.goal_ant_file import read_goal_ant_file
from habi_zoo.envs.make_env import make_env
from tests.datagen.experts import EXPERTS, needs_trpo

TINY = GoalAntRecipe(
    gradient_steps=60,
    n_envs=2,
    net_arch=(16, 16),
    learning_starts=64,
    buffer_size=2_000,
    eval_every=30,
    eval_episodes=1,
    max_episode_steps=50,
)


def test_the_reward_is_the_velocity_toward_the_goal_plus_the_ants_own_terms() -> None:
    env = GoalReachAnt(goal_radius=5.0)
    obs, _ = env.reset(seed=0, options={"goal": np.array([3.0, 4.0])})
    assert obs.shape == (GOAL_ANT_OBS_DIM,) and obs.dtype == np.float32
    xy = env.ant.data.qpos[:2].copy()
    np.testing.assert_allclose(obs[27:], np.array([3.0, 4.0]) - xy, atol=1e-6)
    obs, reward, terminated, truncated, info = env.step(np.full(8, 0.5, dtype=np.float32))
    offset = np.array([3.0, 4.0]) - env.ant.data.qpos[:2]
    toward = np.dot([info["x_velocity"], info["y_velocity"]], offset) / np.linalg.norm(offset)
    assert reward == pytest.approx(10.0 * toward + info["reward_ctrl"] + info["reward_survive"])
    assert not (terminated or truncated or info["success"])
    env.close()


def test_a_reached_goal_is_replaced_in_a_continuing_task_and_ends_a_single_goal_one() -> None:
    for continuing in (True, False):
        env = GoalReachAnt(goal_threshold=0.5, continuing_task=continuing)
        env.reset(seed=1)
        env.goal = reached = env.ant.data.qpos[:2].copy()  # the ant stands on its goal
        obs, _, terminated, _, info = env.step(np.zeros(8, dtype=np.float32))
        assert info["success"]
        assert terminated is not continuing
        assert np.array_equal(env.goal, reached) is not continuing
        np.testing.assert_allclose(obs[27:], env.goal - env.ant.data.qpos[:2], atol=1e-6)
        env.close()


def test_an_ant_on_its_back_ends_the_episode_unless_told_otherwise() -> None:
    for terminate in (True, False):
        env = GoalReachAnt(terminate_on_fall=terminate)
        env.reset(seed=0, options={"goal": np.array([5.0, 0.0])})
        qpos, qvel = env.ant.data.qpos.copy(), env.ant.data.qvel.copy()
        qpos[3:7] = (0.0, 1.0, 0.0, 0.0)  # turned over about x
        env.ant.set_state(qpos, qvel)
        _, _, terminated, _, info = env.step(np.zeros(8, dtype=np.float32))
        assert info["fell"] and terminated is terminate
        env.close()


def test_recipes_are_checked() -> None:
    with pytest.raises(ValueError, match="n_envs"):
        GoalAntRecipe(n_envs=0).validate()
    with pytest.raises(ValueError, match="residual_scale"):
        GoalAntRecipe(residual_scale=-0.1).validate()
    with pytest.raises(ValueError, match="needs the runner"):
        GoalAntRecipe(residual_scale=0.5).make_env()
    with pytest.raises(ValueError, match="does not know"):
        recipe_of({**TINY.__dict__, "demo_steps": True})
    assert recipe_of({k: v for k, v in TINY.__dict__.items() if k != "residual_scale"}) == TINY


def test_a_run_killed_mid_way_resumes_from_its_folder_and_trains_nothing_twice(tmp_path: Path) -> None:
    class Killed(Exception):
        pass

    def kill_after_first_checkpoint(gradient_steps: int) -> None:
        if gradient_steps > TINY.eval_every + 5:
            raise Killed

    torch.manual_seed(0)
    with pytest.raises(Killed):
        train_goal_ant(TINY, tmp_path, verbose=False, on_step=kill_after_first_checkpoint)
    folder = tmp_path / TINY.run_name()
    saved = json.loads((folder / PROGRESS_FILE).read_text())
    assert saved["gradient_steps"] == TINY.eval_every
    model, progress = train_goal_ant(TINY, tmp_path, verbose=False)
    assert model._n_updates == TINY.gradient_steps == progress.gradient_steps
    assert [e["gradient_steps"] for e in progress.evaluations] == [30, 60]
    assert 0 < progress.evaluations[0]["train_seconds"] < progress.evaluations[1]["train_seconds"]
    assert sorted(p.name for p in (folder / "snapshots").iterdir()) == ["step-00000030.zip", "step-00000060.zip"]
    # resumed at 30: the env steps are those of one run, not of 30 steps trained twice
    assert progress.env_steps <= TINY.learning_starts + TINY.n_envs * (TINY.gradient_steps + 2)
    with pytest.raises(ValueError, match="other settings"):
        train_goal_ant(GoalAntRecipe(**{**TINY.__dict__, "gamma": 0.9}), tmp_path, verbose=False)


def test_a_run_without_its_folder_goes_on_from_its_bundled_file(tmp_path: Path) -> None:
    half = GoalAntRecipe(**{**TINY.__dict__, "gradient_steps": TINY.eval_every})
    trained, trained_progress = train_goal_ant(half, tmp_path / "first", verbose=False)
    bundled = bundle_goal_ant_run(tmp_path / "first" / TINY.run_name(), tmp_path / "goal-ant.zip")
    record, tensors = read_goal_ant_file(bundled)
    assert record["gradient_steps"] == TINY.eval_every and record["evaluations"] == trained_progress.evaluations
    assert not any(".critic_target." in name for name in tensors) and "log_ent_coef" in tensors

    # at the bundled cap nothing trains: the model holds the file's weights and a refilled buffer
    model, progress = train_goal_ant(half, tmp_path / "second", verbose=False, bundled=bundled)
    for name in trained.policy.state_dict():
        # the target critics, left out of the file, start again as copies of the critics
        expected = trained.policy.state_dict()[name.replace("critic_target.", "critic.")]
        torch.testing.assert_close(model.policy.state_dict()[name], expected, rtol=0, atol=0)
    torch.testing.assert_close(model.log_ent_coef, trained.log_ent_coef, rtol=0, atol=0)
    assert model.replay_buffer.size() * TINY.n_envs == TINY.learning_starts
    assert progress.bundle_starts == [TINY.eval_every]
    assert progress.env_steps == trained_progress.env_steps + TINY.learning_starts

    # with a higher cap it trains on from there, its curve continued
    model, progress = train_goal_ant(TINY, tmp_path / "third", verbose=False, bundled=bundled)
    assert model._n_updates == TINY.gradient_steps
    assert [e["gradient_steps"] for e in progress.evaluations] == [30, 60]
    assert progress.evaluations[0] == trained_progress.evaluations[0]
    with pytest.raises(ValueError, match="other settings"):
        train_goal_ant(GoalAntRecipe(**{**TINY.__dict__, "tau": 0.5}), tmp_path / "fourth", bundled=bundled)


def test_a_bundled_file_acts_as_the_model_it_was_written_from(tmp_path: Path) -> None:
    model, progress = train_goal_ant(TINY, tmp_path, verbose=False)
    bundled = bundle_goal_ant(model, progress, tmp_path / "goal-ant.zip")
    obs, _ = GoalReachAnt().reset(seed=3)
    np.testing.assert_array_equal(load_goal_policy(bundled)(obs), SacGoalPolicy(model)(obs))
    with pytest.raises(FileNotFoundError, match="holds no goal-ant run"):
        bundle_goal_ant_run(tmp_path / "elsewhere", tmp_path / "other.zip")


def _turning_runner(state: np.ndarray) -> np.ndarray:
    """A stand-in runner whose action depends on the frame it is shown (the torso's quaternion)."""
    return np.clip(np.r_[state[1:5], -state[1:5]], -1.0, 1.0).astype(np.float32)


def test_a_residual_env_plays_the_runner_plus_the_scaled_correction() -> None:
    plain = GoalReachAnt()
    residual = RunnerResidual(GoalReachAnt(), _turning_runner, scale=0.5)
    runner = RunnerGoalPolicy(_turning_runner)
    goal = {"goal": np.array([0.0, 4.0])}
    obs, _ = residual.reset(seed=0, options=goal)
    same, _ = plain.reset(seed=0, options=goal)
    runner.reset(obs)
    np.testing.assert_array_equal(obs, same)
    correction = np.linspace(-1.0, 1.0, 8, dtype=np.float32)
    for _ in range(5):
        played = np.clip(runner.base(same) + 0.5 * correction, -1.0, 1.0).astype(np.float32)
        obs, reward, *_ = residual.step(correction)
        same, expected, *_ = plain.step(played)
        np.testing.assert_allclose(obs, same, atol=1e-6)
        assert reward == pytest.approx(expected)
    plain.close()
    residual.close()


def test_a_runner_with_a_residual_adds_its_scaled_action_and_resets_both() -> None:
    resets: list[np.ndarray] = []

    class Constant:
        def reset(self, obs: np.ndarray) -> None:
            resets.append(obs)

        def __call__(self, obs: np.ndarray) -> np.ndarray:
            return np.full(8, 0.4, dtype=np.float32)

    bare, corrected = RunnerGoalPolicy(_turning_runner), RunnerGoalPolicy(_turning_runner, Constant(), scale=0.5)
    obs, _ = GoalReachAnt().reset(seed=0, options={"goal": np.array([3.0, 3.0])})
    bare.reset(obs)
    corrected.reset(obs)
    assert len(resets) == 1
    np.testing.assert_allclose(corrected(obs), np.clip(bare(obs) + 0.2, -1.0, 1.0), atol=1e-6)


def test_a_snapshot_loads_as_its_runs_policy(tmp_path: Path) -> None:
    train_goal_ant(TINY, tmp_path, verbose=False)
    snapshot = tmp_path / TINY.run_name() / "snapshots" / "step-00000060.zip"
    policy = load_goal_policy(snapshot)
    assert isinstance(policy, SacGoalPolicy)
    obs, _ = GoalReachAnt().reset(seed=0)
    policy.reset(obs)
    action = policy(obs)
    assert action.shape == (8,) and np.all(np.abs(action) <= 1.0)
    model = policy.policy
    for state in np.random.default_rng(0).normal(size=(10, GOAL_ANT_OBS_DIM)).astype(np.float32):
        # predict's rescaling to the action box moves the last bits only
        np.testing.assert_allclose(policy(state), model.predict(state, deterministic=True)[0], rtol=0, atol=1e-6)


def test_the_maze_follower_shows_the_policy_the_offset_to_the_next_waypoint() -> None:
    env = make_env("antmaze-medium-play")
    seen: list[np.ndarray] = []
    resets: list[np.ndarray] = []

    class Recorder:
        def reset(self, x: np.ndarray) -> None:
            resets.append(x)

        def __call__(self, x: np.ndarray) -> np.ndarray:
            seen.append(x)
            return np.zeros(8, dtype=np.float32)

    follower = GoalAntFollower(env.unwrapped.maze, Recorder())
    obs, _ = env.reset(seed=3)
    action = follower(obs)
    assert action.shape == (8,) and seen[0].shape == (GOAL_ANT_OBS_DIM,)
    assert len(resets) == 1
    np.testing.assert_array_equal(seen[0][:27], obs["observation"])
    np.testing.assert_allclose(seen[0][27:], follower.route.waypoints[0] - obs["achieved_goal"])
    env.close()


@needs_trpo
@pytest.mark.parametrize("goal", [(0.0, 30.0), (30.0, 0.0)])
def test_the_steered_runner_runs_toward_its_goal(goal: tuple[float, float]) -> None:
    from habi_zoo.datagen.ant_expert import AntExpert
    from habi_zoo.datagen.ant_steering import SteeringSettings

    env = GoalReachAnt(terminate_on_fall=False)
    obs, _ = env.reset(seed=0, options={"goal": np.array(goal)})
    runner = RunnerGoalPolicy(AntExpert(EXPERTS), settings=SteeringSettings(heading_rate_deg=10.0))
    runner.reset(obs)
    assert abs(body_yaw(obs[:27]) - runner.steer.heading) < 1e-9
    start = env.ant.data.qpos[:2].copy()
    for _ in range(150):
        obs, *_ = env.step(runner(obs))
    d_x, d_y = env.ant.data.qpos[:2] - start
    bearing = math.degrees(math.atan2(goal[1] - start[1], goal[0] - start[0]))
    assert math.hypot(d_x, d_y) > 3.0
    assert abs((math.degrees(math.atan2(d_y, d_x)) - bearing + 180) % 360 - 180) < 20.0
    env.close()


def test_an_ant_that_does_nothing_reaches_no_goal_and_closes_no_distance() -> None:
    calls: list[int] = []

    class Idle:
        def reset(self, obs: np.ndarray) -> None:
            calls.append(1)

        def __call__(self, obs: np.ndarray) -> np.ndarray:
            return np.zeros(8, dtype=np.float32)

    score = goal_reach_rate(Idle(), episodes=3, seed=0, max_steps=30)
    assert calls == [1, 1, 1]
    assert score["success"] == 0.0 and score["fell"] == 0.0 and score["mean_steps"] is None
    assert abs(score["mean_closed_m"]) < 0.2
    with pytest.raises(ValueError, match="episodes must be a positive integer"):
        goal_reach_rate(Idle(), episodes=0, seed=0)
