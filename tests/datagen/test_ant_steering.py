import math

import gymnasium as gym
import numpy as np
import pytest

from habi_zoo.datagen.ant_route import run_to_goal
from habi_zoo.datagen.ant_state import body_yaw
from habi_zoo.datagen.ant_steering import AntWaypointController, SteeredAnt, SteeringSettings
from habi_zoo.envs.make_env import make_env
from tests.datagen.experts import EXPERTS, needs_trpo

STANDING = np.r_[0.55, 1.0, np.zeros(25)]
"""A 27-d ant state with the torso level and facing +x."""


def test_the_frame_heading_turns_at_most_the_rate_toward_the_bearing() -> None:
    seen: list[float] = []

    def expert(state: np.ndarray) -> np.ndarray:
        seen.append(body_yaw(state))
        return np.ones(8, dtype=np.float32)

    steer = SteeredAnt(expert, SteeringSettings(heading_rate_deg=10.0, action_scale=1.0, turn_action_scale=0.5))
    actions = [steer(STANDING, math.radians(45.0)) for _ in range(6)]
    assert math.degrees(steer.heading) == pytest.approx(45.0)
    np.testing.assert_allclose(np.degrees(seen), [-10, -20, -30, -40, -45, -45], atol=1e-9)
    assert actions[0][0] < actions[-1][0] == pytest.approx(1.0)  # slower while far off the bearing


def test_settings_are_checked() -> None:
    with pytest.raises(ValueError, match="action_scale"):
        SteeringSettings(action_scale=1.5).validate()
    with pytest.raises(ValueError, match="heading_rate_deg"):
        SteeringSettings(heading_rate_deg=0.0).validate()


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


@needs_trpo
@pytest.mark.parametrize("target_deg", [90.0, -90.0])
def test_the_published_runner_runs_toward_the_heading_it_is_steered_to(target_deg: float) -> None:
    from habi_zoo.datagen.ant_expert import AntExpert

    steer = SteeredAnt(AntExpert(EXPERTS), SteeringSettings(action_scale=1.0, turn_action_scale=1.0))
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
