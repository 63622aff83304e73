import math

import gymnasium as gym
import numpy as np
import pytest

from habi_zoo.datagen.ant_steering import (
    AntWaypointController,
    SteeredAnt,
    SteeringSettings,
    body_yaw,
    rotate_frame,
    run_to_goal,
    upright,
)
from habi_zoo.datagen.experts import default_experts_dir
from habi_zoo.envs.make_env import make_env


def _state(yaw: float, tilt: float = 0.0) -> np.ndarray:
    """A 27-d ant state whose torso has ``yaw`` then ``tilt`` about x, with distinct velocities."""
    state = np.arange(27, dtype=np.float64) / 10.0
    q_yaw = np.array([math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2)])
    c, s = math.cos(tilt / 2), math.sin(tilt / 2)
    w, x, y, z = q_yaw
    state[1:5] = (w * c - x * s, w * s + x * c, y * c + z * s, z * c - y * s)
    return state


def test_rotating_the_frame_turns_yaw_and_world_velocity_only() -> None:
    state = _state(yaw=0.3, tilt=0.2)
    turned = rotate_frame(state, 1.0)
    assert body_yaw(turned) == pytest.approx(0.3 - 1.0)
    assert upright(turned) == pytest.approx(upright(state))
    assert np.linalg.norm(turned[1:5]) == pytest.approx(1.0)
    c, s = math.cos(-1.0), math.sin(-1.0)
    np.testing.assert_allclose(turned[13:15], [c * state[13] - s * state[14], s * state[13] + c * state[14]])
    untouched = np.r_[0, 5:13, 15:27]
    np.testing.assert_array_equal(turned[untouched], state[untouched])
    np.testing.assert_allclose(rotate_frame(turned, -1.0), state, atol=1e-12)


def test_an_upside_down_torso_is_not_upright() -> None:
    assert upright(_state(0.0)) == pytest.approx(1.0)
    assert upright(_state(0.0, tilt=math.pi)) == pytest.approx(-1.0)


def test_the_frame_heading_turns_at_most_the_rate_toward_the_bearing() -> None:
    seen: list[float] = []

    def expert(state: np.ndarray) -> np.ndarray:
        seen.append(body_yaw(state))
        return np.ones(8, dtype=np.float32)

    steer = SteeredAnt(expert, SteeringSettings(heading_rate_deg=10.0, action_scale=1.0, turn_action_scale=0.5))
    actions = [steer(_state(0.0), math.radians(45.0)) for _ in range(6)]
    assert math.degrees(steer.heading) == pytest.approx(45.0)
    np.testing.assert_allclose(np.degrees(seen), [-10, -20, -30, -40, -45, -45], atol=1e-9)
    assert actions[0][0] < actions[-1][0] == pytest.approx(1.0)  # slower while far off the bearing


def test_settings_are_checked() -> None:
    with pytest.raises(ValueError, match="action_scale"):
        SteeringSettings(action_scale=1.5).validate()
    with pytest.raises(ValueError, match="heading_rate_deg"):
        SteeringSettings(heading_rate_deg=0.0).validate()


def _idle(state: np.ndarray) -> np.ndarray:
    return np.zeros(8, np.float32)


def test_the_plan_is_a_chain_of_neighbouring_free_cells_ending_at_the_goal() -> None:
    env = make_env("antmaze-medium-play")
    maze = env.unwrapped.maze
    controller = AntWaypointController(
        maze, lambda s: np.zeros(8, np.float32), SteeringSettings(), np.random.default_rng(0)
    )
    obs, _ = env.reset(seed=3)
    controller.reset(obs)
    cells = [tuple(int(v) for v in maze.cell_xy_to_rowcol(w)) for w in controller._waypoints]
    start = tuple(int(v) for v in maze.cell_xy_to_rowcol(obs["achieved_goal"]))
    for a, b in zip([start, *cells[:-1]], cells, strict=True):
        assert abs(a[0] - b[0]) + abs(a[1] - b[1]) == 1 and maze.maze_map[b[0]][b[1]] == 0
    np.testing.assert_array_equal(controller._waypoints[-1], obs["desired_goal"])
    env.close()


def test_a_stalled_ant_is_shaken_loose_and_the_run_is_reported() -> None:
    env = make_env("antmaze-medium-play")
    settings = SteeringSettings(stall_window=5, recovery_steps=3)
    controller = AntWaypointController(
        env.unwrapped.maze, lambda s: np.zeros(8, np.float32), settings, np.random.default_rng(0)
    )
    run = run_to_goal(env, controller, seed=0, max_steps=60)
    assert run.success_step is None and run.recoveries >= 3
    assert run.final_distance > 0.45
    env.close()


experts = default_experts_dir()
needs_trpo = pytest.mark.skipif(
    experts is None or not (experts / "trpo" / "Ant-v3_1").is_dir(),
    reason="the published TRPO Ant-v3 agent (rl-trained-agents) is not on this machine",
)


@needs_trpo
@pytest.mark.parametrize("target_deg", [90.0, -90.0])
def test_the_published_runner_runs_toward_the_heading_it_is_steered_to(target_deg: float) -> None:
    from habi_zoo.datagen.ant_expert import AntExpert

    steer = SteeredAnt(AntExpert(experts), SteeringSettings(action_scale=1.0, turn_action_scale=1.0))
    env = gym.make("Ant-v4")
    obs, _ = env.reset(seed=0)
    for step in range(200):
        obs, *_ = env.step(steer(obs[:27], math.radians(target_deg)))
        if step == 79:
            start = env.unwrapped.data.qpos[:2].copy()
    d_x, d_y = env.unwrapped.data.qpos[:2] - start
    assert math.hypot(d_x, d_y) > 5.0
    assert abs((math.degrees(math.atan2(d_y, d_x)) - target_deg + 180) % 360 - 180) < 20.0
    env.close()
