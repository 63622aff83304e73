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
    SteeredDemonstrator,
    behaviour_clone,
    deterministic_actor,
    goal_reach_rate,
    train_goal_ant,
)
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
    with pytest.raises(ValueError, match="demo_steps"):
        GoalAntRecipe(bc_steps=10).validate()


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
    assert sorted(p.name for p in (folder / "snapshots").iterdir()) == ["step-00000030.zip", "step-00000060.zip"]
    # resumed at 30: the env steps are those of one run, not of 30 steps trained twice
    assert progress.env_steps <= TINY.learning_starts + TINY.n_envs * (TINY.gradient_steps + 2)
    with pytest.raises(ValueError, match="other settings"):
        train_goal_ant(GoalAntRecipe(**{**TINY.__dict__, "gamma": 0.9}), tmp_path, verbose=False)


def test_behaviour_cloning_moves_the_actors_mean_to_the_demonstrated_action(tmp_path: Path) -> None:
    model, _ = train_goal_ant(GoalAntRecipe(**{**TINY.__dict__, "gradient_steps": 1}), tmp_path, verbose=False)
    buffer = model.replay_buffer
    assert buffer is not None
    demonstrated = np.linspace(-0.6, 0.6, 8, dtype=np.float32)
    buffer.actions[: buffer.size()] = demonstrated
    act = deterministic_actor(model)
    states = buffer.observations[:16, 0]

    def error() -> float:
        return float(np.mean([np.abs(act(s) - demonstrated).max() for s in states]))

    before = error()
    behaviour_clone(model, steps=600, std=0.2, batch_size=32)
    assert error() < 0.4 * before
    _, log_std, _ = model.actor.get_action_dist_params(torch.as_tensor(states))
    assert float(log_std.mean().detach()) == pytest.approx(math.log(0.2), abs=0.3)


def test_the_maze_follower_shows_the_policy_the_offset_to_the_next_waypoint() -> None:
    env = make_env("antmaze-medium-play")
    seen: list[np.ndarray] = []

    def policy(x: np.ndarray) -> np.ndarray:
        seen.append(x)
        return np.zeros(8, dtype=np.float32)

    follower = GoalAntFollower(env.unwrapped.maze, policy)
    obs, _ = env.reset(seed=3)
    action = follower(obs)
    assert action.shape == (8,) and seen[0].shape == (GOAL_ANT_OBS_DIM,)
    np.testing.assert_array_equal(seen[0][:27], obs["observation"])
    np.testing.assert_allclose(seen[0][27:], follower.route.waypoints[0] - obs["achieved_goal"])
    env.close()


@needs_trpo
def test_the_demonstrator_runs_each_env_toward_its_own_goal() -> None:
    from habi_zoo.datagen.ant_expert import AntExpert
    from habi_zoo.datagen.ant_steering import SteeringSettings

    goals = [np.array([0.0, 30.0]), np.array([30.0, 0.0])]
    envs = [GoalReachAnt(terminate_on_fall=False) for _ in goals]
    obs = np.stack(
        [env.reset(seed=i, options={"goal": g})[0] for i, (env, g) in enumerate(zip(envs, goals, strict=True))]
    )
    demonstrator = SteeredDemonstrator(AntExpert(EXPERTS), 2, SteeringSettings(heading_rate_deg=10.0))
    assert [abs(body_yaw(o[:27])) < 0.5 for o in obs] == [True, True]
    starts = [env.ant.data.qpos[:2].copy() for env in envs]
    for _ in range(150):
        actions = demonstrator(obs)
        obs = np.stack([env.step(a)[0] for env, a in zip(envs, actions, strict=True)])
    for env, start, goal in zip(envs, starts, goals, strict=True):
        d_x, d_y = env.ant.data.qpos[:2] - start
        bearing = math.degrees(math.atan2(goal[1] - start[1], goal[0] - start[0]))
        assert math.hypot(d_x, d_y) > 3.0
        assert abs((math.degrees(math.atan2(d_y, d_x)) - bearing + 180) % 360 - 180) < 20.0
        env.close()


def test_an_ant_that_does_nothing_reaches_no_goal_and_closes_no_distance() -> None:
    calls: list[int] = []
    score = goal_reach_rate(
        lambda obs: np.zeros(8, dtype=np.float32), episodes=3, seed=0, max_steps=30, new_episode=lambda: calls.append(1)
    )
    assert calls == [1, 1, 1]
    assert score["success"] == 0.0 and score["fell"] == 0.0 and math.isnan(score["mean_steps"])
    assert abs(score["mean_closed_m"]) < 0.2
