from __future__ import annotations

import json
from collections.abc import Iterator
from typing import Any

import gymnasium as gym
import gymnasium_robotics
import numpy as np
import pytest

from habi_zoo.datagen.kitchen_controller import CartesianController, rotation_error
from habi_zoo.datagen.kitchen_demonstrator import (
    TASKS,
    DemoSettings,
    KitchenDemonstrator,
    criterion_met,
    make_kitchen_env,
    run_episode,
)
from habi_zoo.datagen.kitchen_scripts import ScriptVariety, check_tasks, gripper_frame

gym.register_envs(gymnasium_robotics)

SEQUENCE = ["microwave", "kettle", "light switch", "slide cabinet"]


@pytest.fixture
def kitchen() -> Iterator[gym.Env]:
    env = gym.make("FrankaKitchen-v1", tasks_to_complete=["microwave"], max_episode_steps=100)
    yield env
    env.close()


@pytest.mark.parametrize("task", TASKS)
def test_each_task_script_completes(task: str) -> None:
    env = gym.make("FrankaKitchen-v1", tasks_to_complete=[task], max_episode_steps=200)
    try:
        result = run_episode(env, [task], np.random.default_rng(7), 200, seed=7)
        kitchen: Any = env.unwrapped
        assert task in kitchen.episode_task_completions
    finally:
        env.close()
    assert result.success
    assert result.completion_steps[task] == result.steps  # the env terminates when its only task is done


def test_four_task_sequence_completes_within_450_steps() -> None:
    env = gym.make("FrankaKitchen-v1", tasks_to_complete=SEQUENCE, max_episode_steps=450)
    try:
        result = run_episode(env, SEQUENCE, np.random.default_rng(3), 450, DemoSettings(noise_std=0.1), seed=3)
        kitchen: Any = env.unwrapped
        assert sorted(kitchen.episode_task_completions) == sorted(SEQUENCE)
    finally:
        env.close()
    assert result.success and result.steps <= 450
    steps = [result.completion_steps[t] or 0 for t in SEQUENCE]
    assert steps == sorted(steps)  # done in the order asked


def test_tasks_the_env_does_not_track_use_its_criterion(kitchen: gym.Env) -> None:
    result = run_episode(kitchen, ["light switch"], 2, 100, seed=2)  # the env only tracks the microwave
    unwrapped: Any = kitchen.unwrapped
    assert result.success
    assert criterion_met(unwrapped, "light switch") and not criterion_met(unwrapped, "microwave")


def test_same_seed_gives_the_same_actions() -> None:
    env = make_kitchen_env(["light switch"], max_episode_steps=60)
    try:
        first, second, other = (
            run_episode(env, ["light switch"], np.random.default_rng(seed), 60, seed=11, record_actions=True)
            for seed in (5, 5, 6)
        )
    finally:
        env.close()
    assert first.actions is not None and second.actions is not None and other.actions is not None
    assert first.actions.shape == (first.steps, 9)
    np.testing.assert_array_equal(first.actions, second.actions)
    assert np.all(np.abs(first.actions) <= 1.0)
    assert not np.array_equal(first.actions[:20], other.actions[:20])


def test_noise_is_gaussian_with_the_requested_std(kitchen: gym.Env) -> None:
    kitchen.reset(seed=0)
    diffs = []
    for seed in range(60):
        # Same seed, same state: both draw the same script; only the noisy one then draws noise.
        quiet = KitchenDemonstrator(["light switch"], seed, DemoSettings(noise_std=0.0))
        noisy = KitchenDemonstrator(["light switch"], seed, DemoSettings(noise_std=0.05))
        quiet.reset(kitchen)
        noisy.reset(kitchen)
        clean = quiet(None, kitchen)
        diffs.append((noisy(None, kitchen) - clean)[np.abs(clean) < 0.8])
    diff = np.concatenate(diffs)
    assert diff.size > 200
    assert abs(diff.mean()) < 0.01
    assert 0.04 < diff.std() < 0.06


def test_unknown_tasks_are_refused_with_the_known_names() -> None:
    with pytest.raises(ValueError, match="known tasks") as info:
        KitchenDemonstrator(["microwav"], 0)
    assert all(task in str(info.value) for task in TASKS)
    with pytest.raises(ValueError, match="known tasks"):
        check_tasks("kettle")
    with pytest.raises(ValueError, match="once"):
        check_tasks(["kettle", "kettle"])
    with pytest.raises(ValueError, match="at least one"):
        KitchenDemonstrator([], 0)


def test_bad_settings_are_refused(kitchen: gym.Env) -> None:
    with pytest.raises(ValueError, match="noise_std"):
        DemoSettings(noise_std=-0.1)
    with pytest.raises(ValueError, match="speed"):
        ScriptVariety(speed=(1.2, 0.8))
    with pytest.raises(TypeError, match="Generator"):
        KitchenDemonstrator(["kettle"], 0.5)  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="max_steps"):
        run_episode(kitchen, ["kettle"], 0, 0)


def test_description_is_json_metadata() -> None:
    demo = KitchenDemonstrator(SEQUENCE, 12, DemoSettings(noise_std=0.2))
    meta = json.loads(json.dumps(demo.describe()))
    assert meta["tasks"] == SEQUENCE
    assert meta["seed"] == 12
    assert meta["noise_std"] == 0.2
    assert meta["privileged_state"] is True
    assert meta["variety"]["speed"] == list(ScriptVariety().speed)


def test_controller_holds_still_and_reaches_a_pose(kitchen: gym.Env) -> None:
    kitchen.reset(seed=0)
    unwrapped: Any = kitchen.unwrapped
    data = unwrapped.data
    controller = CartesianController.from_env(kitchen)
    controller.sync(data)
    start, rot = controller.ee_pose()
    for _ in range(25):  # no site motion asked for: the gravity feed-forward alone holds the arm up
        kitchen.step(controller.action(data, start, rot, 0.04, max_step=0.0, max_rot_step=0.0))
    controller.sync(data)
    assert np.linalg.norm(controller.ee_pose()[0] - start) < 0.01
    goal_pos, goal_rot = (
        start + np.array([0.05, 0.25, 0.05]),
        gripper_frame(np.array([0.0, 1.0, 0.0]), np.array([1.0, 0.0, 0.0])),
    )
    for _ in range(30):
        action = controller.action(data, goal_pos, goal_rot, 0.0, 0.03)
        assert action.shape == (9,) and np.all(np.abs(action) <= 1.0)
        kitchen.step(action)
    controller.sync(data)
    pos, rot = controller.ee_pose()
    assert np.linalg.norm(pos - goal_pos) < 0.01
    assert np.linalg.norm(rotation_error(goal_rot, rot)) < 0.05
    assert np.all(controller.qpos[5] >= controller.lower[5])  # the env's tighter joint-6 bound
