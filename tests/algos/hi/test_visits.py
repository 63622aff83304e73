"""HI's rounds of labels on the states the habit visits (visit_rounds)."""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import pytest
import torch
from stable_baselines3.common.logger import configure

from habi_zoo import DQL, HI
from habi_zoo.algos.hi.labeling import Labels
from habi_zoo.algos.hi.visits import Visits, visited_states
from habi_zoo.envs import make_env
from habi_zoo.runs.folders import load_resumable, save_resumable
from tests.algos.hi.test_hi import TINY_HI
from tests.test_analysis import TINY_DQL

VISITING = {**TINY_HI, "max_states": 64, "visit_rounds": 2, "visit_every": 4, "visit_episodes": 1}


@pytest.fixture(scope="module")
def umaze_teacher(umaze_small: str) -> DQL:
    return DQL("MlpPolicy", "maze2d-umaze", seed=0, **TINY_DQL).learn(10, log_interval=0)


def test_visited_states_replay_their_seeds_and_leave_the_models_generator_alone(umaze_teacher: DQL) -> None:
    env = make_env("maze2d-umaze")
    generator_state = umaze_teacher._generator.get_state()
    first = visited_states(umaze_teacher, env, [3, 4], max_steps=20)
    again = visited_states(umaze_teacher, env, [3, 4], max_steps=20)
    other = visited_states(umaze_teacher, env, [5, 6], max_steps=20)
    assert first.shape == (40, umaze_teacher.obs_dim) and first.dtype == np.float32
    np.testing.assert_array_equal(first, again)
    assert not np.array_equal(first, other)
    reset, _ = env.reset(seed=3)
    np.testing.assert_array_equal(first[0], umaze_teacher.adapter.to_batch(reset)[0][0])  # the state decided in
    assert torch.equal(umaze_teacher._generator.get_state(), generator_state)


def _labels(n: int, rng: np.random.Generator) -> Labels:
    actions = rng.uniform(-1, 1, size=(n, 4, 2)).astype(np.float32)
    values = rng.normal(size=(n, 4)).astype(np.float32)
    return Labels(np.arange(n), actions[:, 0], values[:, 0], actions, values)


def test_visits_extend_round_by_round_and_survive_the_training_state_format() -> None:
    rng = np.random.default_rng(0)
    visits = Visits.empty(obs_dim=3, act_dim=2, stored=4)
    for rounds, n in enumerate((5, 7), start=1):
        labels = _labels(n, rng)
        visits = visits.extended(rng.normal(size=(n, 3)).astype(np.float32), labels)
        assert visits.rounds == rounds
    assert len(visits) == 12
    np.testing.assert_array_equal(visits.labels.state_index, np.arange(12))  # rows of the merged states
    back = Visits.from_tensors(visits.to_tensors())
    assert back.rounds == 2
    np.testing.assert_array_equal(back.states, visits.states)
    np.testing.assert_array_equal(back.labels.actions, visits.labels.actions)


def test_visit_rounds_add_the_habits_own_states_at_their_steps(umaze_teacher: DQL, tmp_path: Path) -> None:
    habit = HI("MlpPolicy", "maze2d-umaze", teacher=umaze_teacher, seed=0, label_cache=None, **VISITING)
    habit.learn(4, log_interval=0)
    assert habit.visits is None  # round 1 plays before step 5, not after step 4
    habit.set_logger(configure(str(tmp_path), ["csv"]))
    habit.learn(6, log_interval=1, reset_num_timesteps=False)
    logged = [float(row["train/visited_states"]) for row in csv.DictReader((tmp_path / "progress.csv").open())]
    assert logged == [300.0] * 4 + [600.0] * 2  # steps 5-8, then 9-10
    assert habit.visits is not None and habit.visits.rounds == 2  # at steps 4 and 8; visit_rounds caps it
    assert len(habit.visits) == 2 * 300  # one 300-step umaze episode per round
    assert habit._training_data()["obs"].shape[0] == 64 + 600
    dataset_states = {row.tobytes() for row in habit.dataset.observations.astype(np.float32)}
    assert sum(row.tobytes() not in dataset_states for row in habit.visits.states) > 500  # states of its own
    best = umaze_teacher.propose  # the labels are the teacher's best of its candidates
    umaze_teacher.set_random_seed(1_000_000)  # round 1, chunk 0
    actions, values = best(habit.visits.states[:256], VISITING["label_candidates"])
    np.testing.assert_allclose(
        habit.visits.labels.best_actions[:256], actions[np.arange(256), values.argmax(axis=1)], atol=1e-6
    )


def test_a_resumed_habit_keeps_its_visits_and_trains_as_if_never_stopped(umaze_teacher: DQL, tmp_path: Path) -> None:
    straight = HI("MlpPolicy", "maze2d-umaze", teacher=umaze_teacher, seed=0, label_cache=None, **VISITING)
    straight.learn(10, log_interval=0)

    first = HI("MlpPolicy", "maze2d-umaze", teacher=umaze_teacher, seed=0, label_cache=None, **VISITING)
    first.learn(6, log_interval=0)
    checkpoint = save_resumable(first, tmp_path)
    resumed = load_resumable(HI, checkpoint, "maze2d-umaze", "cpu")
    assert isinstance(resumed, HI) and resumed.visits is not None and resumed.visits.rounds == 1
    resumed.set_teacher(umaze_teacher)
    resumed.label_cache = None
    resumed.learn(4, log_interval=0, reset_num_timesteps=False)

    assert straight.visits is not None and resumed.visits.rounds == straight.visits.rounds == 2
    np.testing.assert_array_equal(resumed.visits.states, straight.visits.states)
    for name, weight in straight.policy.state_dict().items():
        torch.testing.assert_close(resumed.policy.state_dict()[name], weight, rtol=0, atol=0, msg=name)


def test_a_resumed_habit_given_more_rounds_trains_as_if_it_had_them_from_the_start(
    umaze_teacher: DQL, tmp_path: Path
) -> None:
    straight = HI("MlpPolicy", "maze2d-umaze", teacher=umaze_teacher, seed=0, label_cache=None, **VISITING)
    straight.learn(10, log_interval=0)

    fewer = HI(
        "MlpPolicy", "maze2d-umaze", teacher=umaze_teacher, seed=0, label_cache=None, **{**VISITING, "visit_rounds": 1}
    )
    fewer.learn(6, log_interval=0)  # round 1 played before step 5
    resumed = load_resumable(HI, save_resumable(fewer, tmp_path), "maze2d-umaze", "cpu")
    resumed.set_teacher(umaze_teacher)
    resumed.label_cache = None
    resumed.resume_with({"visit_rounds": 2})
    resumed.learn(4, log_interval=0, reset_num_timesteps=False)
    assert resumed.visits is not None and resumed.visits.rounds == 2
    for name, weight in straight.policy.state_dict().items():
        torch.testing.assert_close(resumed.policy.state_dict()[name], weight, rtol=0, atol=0, msg=name)


def test_a_resumed_habit_refuses_rounds_its_past_disagrees_with_and_other_hyperparameters(
    umaze_teacher: DQL,
) -> None:
    habit = HI(
        "MlpPolicy", "maze2d-umaze", teacher=umaze_teacher, seed=0, label_cache=None, **{**VISITING, "visit_rounds": 1}
    )
    habit.learn(10, log_interval=0)  # played round 1; a 2-round run would have played round 2 before step 9
    with pytest.raises(ValueError, match="would have played 2 rounds by now, this one played 1"):
        habit.resume_with({"visit_rounds": 2})
    with pytest.raises(ValueError, match="would have played 0 rounds"):
        habit.resume_with({"visit_rounds": 0})
    with pytest.raises(ValueError, match=r"cannot change latent_dim \(settable on resume: visit_rounds\)"):
        habit.resume_with({"latent_dim": 8})
    with pytest.raises(ValueError, match="visit_rounds must be >= 0"):
        habit.resume_with({"visit_rounds": -1})
    assert habit.config.visit_rounds == 1  # nothing refused was applied
    habit.resume_with({"visit_rounds": 1})


def test_visit_rounds_need_a_task_to_play_in(umaze_teacher: DQL) -> None:
    habit = HI("MlpPolicy", "maze2d-umaze", teacher=umaze_teacher, seed=0, label_cache=None, **VISITING)
    habit.task_name = None
    with pytest.raises(RuntimeError, match="dataset's task"):
        habit.learn(5, log_interval=0)
    with pytest.raises(ValueError, match="visit_rounds must be >= 0"):
        HI("MlpPolicy", "maze2d-umaze", teacher=umaze_teacher, **{**VISITING, "visit_rounds": -1})
