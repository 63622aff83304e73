"""D4RL's locomotion procedure at toy size: SAC stopped at a (low) target, its buffer, a TQC expert."""

from __future__ import annotations

import json
import os
from collections.abc import Iterator
from pathlib import Path

import gymnasium as gym
import minari
import numpy as np
import pytest

from habi_zoo.cli.datasets import main as datasets_main
from habi_zoo.data.minari_io import is_local
from habi_zoo.datagen.experts import EXPERTS_ENV_VAR
from habi_zoo.datagen.locomotion import (
    LocomotionRecipe,
    dataset_id_for,
    generate_locomotion,
    parse_dataset_name,
    work_root,
)
from habi_zoo.datagen.sac_medium import PROGRESS_FILE, SacDidNotReachTarget

# Stop at the first evaluation (step 400): the procedure, not the medium level, is under test.
TINY = LocomotionRecipe(
    sac_stop_window=1,
    sac_select_episodes=0,
    env="hopper",
    rollout_steps=1500,
    sac_max_steps=1200,
    sac_eval_every=400,
    sac_eval_episodes=2,
    sac_checkpoint_every=200,
    sac_learning_starts=100,
    stop_return=-1e9,
)


@pytest.fixture(scope="module")
def private_root(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Path]:
    """A datasets folder of this module's own, and a zoo-layout folder with a tiny TQC expert."""
    from sb3_contrib import TQC

    root = tmp_path_factory.mktemp("locomotion-datasets")
    experts = tmp_path_factory.mktemp("experts")
    expert = TQC("MlpPolicy", gym.make("Hopper-v5"), policy_kwargs={"net_arch": [16, 16]}, seed=0, device="cpu")
    folder = experts / "tqc" / "Hopper-v3_1"
    folder.mkdir(parents=True)
    expert.save(folder / "Hopper-v3.zip")
    with pytest.MonkeyPatch.context() as patch:
        patch.setenv("MINARI_DATASETS_PATH", str(root))
        patch.setenv(EXPERTS_ENV_VAR, str(experts))
        yield root


@pytest.fixture(scope="module")
def medium_expert(private_root: Path) -> str:
    """hopper-medium-expert, which generates medium (SAC + rollouts) and expert on the way; and
    medium-replay from the same stopped SAC run."""
    generate_locomotion("hopper-medium-replay", TINY, progress=False)
    return generate_locomotion("hopper-medium-expert", TINY, progress=False)


def test_dataset_names_parse() -> None:
    assert parse_dataset_name("hopper-medium-replay") == ("hopper", "medium-replay")
    assert parse_dataset_name("walker2d-expert") == ("walker2d", "expert")
    assert parse_dataset_name("maze2d-umaze") is None
    assert parse_dataset_name("hopper-random") is None


def test_medium_is_exactly_the_rollout_budget_with_d4rl_refs(medium_expert: str) -> None:
    dataset = minari.load_dataset(dataset_id_for("hopper", "medium"))
    assert dataset.total_steps == TINY.rollout_steps
    meta = dataset.storage.metadata
    assert (meta["ref_min_score"], meta["ref_max_score"]) == (-20.272305, 3234.3)
    assert meta["habi_zoo_task"] == "hopper-medium"
    recipe = meta["habi_zoo_recipe"]
    assert recipe["sac_stop_step"] == 400 and recipe["sac_recipe"]["seed"] == 0
    assert recipe["rollout_seed"] == TINY.rollout_seed and recipe["rollout_steps"] == TINY.rollout_steps
    episodes = list(dataset.iterate_episodes())
    last = episodes[-1]
    assert last.truncations[-1] or last.terminations[-1]
    for episode in episodes:  # one end per episode, at its last step
        ends = np.asarray(episode.terminations) | np.asarray(episode.truncations)
        assert ends[-1] and not ends[:-1].any()
        assert len(episode.observations) == len(episode.actions) + 1
    assert "Not D4RL's data" in meta["description"]


def test_medium_replay_is_the_sac_buffer_in_order(medium_expert: str) -> None:
    replay = minari.load_dataset(dataset_id_for("hopper", "medium-replay"))
    # The transition of the stopping step is not stored by SB3: the buffer ends one step before.
    assert replay.total_steps == 400 - 1
    env = gym.make("Hopper-v5")
    assert isinstance(env.action_space, gym.spaces.Box)
    low, high = env.action_space.low, env.action_space.high
    env.close()
    for episode in replay.iterate_episodes():
        assert np.all(episode.actions >= low) and np.all(episode.actions <= high)
        # Hopper's observation holds qpos[1:] and qvel: consecutive observations are continuous.
        jumps = np.abs(np.diff(episode.observations[:, :5], axis=0)).max()
        assert jumps < 1.0


def test_expert_records_its_source_and_medium_expert_is_both(medium_expert: str) -> None:
    expert = minari.load_dataset(dataset_id_for("hopper", "expert"))
    medium = minari.load_dataset(dataset_id_for("hopper", "medium"))
    combined = minari.load_dataset(medium_expert)
    assert expert.storage.metadata["habi_zoo_recipe"]["expert"] == "rl-trained-agents tqc/Hopper-v3_1"
    assert len(expert.storage.metadata["habi_zoo_recipe"]["expert_sha256"]) == 64
    assert combined.total_steps == medium.total_steps + expert.total_steps
    assert combined.total_episodes == medium.total_episodes + expert.total_episodes
    first_medium = next(medium.iterate_episodes())
    first_combined = next(combined.iterate_episodes())
    np.testing.assert_array_equal(first_medium.actions, first_combined.actions)
    assert combined.storage.metadata["habi_zoo_task"] == "hopper-medium-expert"


def test_an_existing_dataset_is_refused_before_any_training(medium_expert: str) -> None:
    with pytest.raises(FileExistsError, match="--overwrite"):
        generate_locomotion("hopper-medium", TINY, progress=False)


def test_an_interrupted_sac_run_resumes_from_its_checkpoint(private_root: Path) -> None:
    recipe = LocomotionRecipe(**{**TINY.__dict__, "sac_seed": 7, "rollout_steps": 300})

    def interrupt(step: int) -> None:
        if step == 300:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        generate_locomotion("hopper-medium", recipe, progress=False, overwrite=True, on_sac_step=interrupt)
    run = work_root() / "Hopper-v5-sac-seed7"
    assert json.loads((run / PROGRESS_FILE).read_text())["steps"] == 200  # the last checkpoint
    generate_locomotion("hopper-medium-replay", recipe, progress=False, overwrite=True)
    meta = minari.load_dataset(dataset_id_for("hopper", "medium-replay")).storage.metadata["habi_zoo_recipe"]
    assert meta["sac_recipe"]["seed"] == 7
    assert meta["sac_resume_cuts"] == [199]  # the buffer held steps 1..199 when the run resumed
    assert meta["sac_stop_step"] == 400
    replay = minari.load_dataset(dataset_id_for("hopper", "medium-replay"))
    # 199 before the cut, then steps 201..399 (step 200's transition was never stored: see above).
    assert replay.total_steps == 398
    # The episode running at the interruption ends (truncated) at the cut instead of joining the next one.
    lengths = np.cumsum([len(e.actions) for e in replay.iterate_episodes()])
    assert 199 in lengths


def test_a_target_never_reached_is_an_error_that_keeps_the_run(private_root: Path) -> None:
    recipe = LocomotionRecipe(**{**TINY.__dict__, "sac_seed": 8, "sac_max_steps": 400, "stop_return": 1e9})
    with pytest.raises(SacDidNotReachTarget, match="did not reach the stop return"):
        generate_locomotion(
            "walker2d-medium", LocomotionRecipe(**{**recipe.__dict__, "env": "walker2d"}), progress=False
        )
    assert not is_local(dataset_id_for("walker2d", "medium"))
    assert (work_root() / "Walker2d-v5-sac-seed8" / PROGRESS_FILE).is_file()


def test_cli_refuses_a_missing_experts_folder(private_root: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code = datasets_main(["generate", "halfcheetah-expert", "--steps", "10", "--experts-dir", os.fspath(private_root)])
    assert code == 2
    assert "TQC expert for halfcheetah not found: expected" in capsys.readouterr().err
    assert not is_local(dataset_id_for("halfcheetah", "expert"))


def test_new_stop_settings_continue_a_stopped_run_and_are_recorded(private_root: Path) -> None:
    once = LocomotionRecipe(**{**TINY.__dict__, "sac_seed": 9, "rollout_steps": 300})
    generate_locomotion("hopper-medium-replay", once, progress=False, overwrite=True)  # stops at step 400
    # Averaging two evaluations: the stopped run trains on to the next evaluation instead of restarting.
    twice = LocomotionRecipe(**{**once.__dict__, "sac_stop_window": 2})
    generate_locomotion("hopper-medium-replay", twice, progress=False, overwrite=True)
    replay = minari.load_dataset(dataset_id_for("hopper", "medium-replay"))
    meta = replay.storage.metadata["habi_zoo_recipe"]
    assert meta["sac_stop_step"] == 800 and meta["sac_recipe"]["stop_window"] == 2
    assert meta["sac_stop_rule_changes"] == [
        {
            "step": 400,
            "from": {"stop_return": -1e9, "stop_window": 1, "select_episodes": 0, "max_steps": 1200},
            "to": {"stop_return": -1e9, "stop_window": 2, "select_episodes": 0, "max_steps": 1200},
        }
    ]
    assert replay.total_steps == 399 + 399  # the episode running at step 400 is cut there
    # A rule that would have stopped before where the run already is cannot be honoured.
    with pytest.raises(ValueError, match="would have stopped it at step 400"):
        generate_locomotion("hopper-medium-replay", once, progress=False, overwrite=True)


def test_the_medium_policy_is_the_averaged_snapshot_nearest_the_target(private_root: Path) -> None:
    recipe = LocomotionRecipe(
        **{**TINY.__dict__, "sac_seed": 11, "sac_stop_window": 2, "sac_select_episodes": 3, "rollout_steps": 300}
    )
    generate_locomotion("hopper-medium-replay", recipe, progress=False, overwrite=True)
    meta = minari.load_dataset(dataset_id_for("hopper", "medium-replay")).storage.metadata["habi_zoo_recipe"]
    selection = meta["sac_selection"]
    assert [s["step"] for s in selection] == [400, 800]  # the snapshots of the two averaged evaluations
    nearest = min(selection, key=lambda s: abs(s["mean_return"] - recipe.stop_return))
    assert meta["sac_medium_step"] == nearest["step"] and meta["sac_stop_step"] == 800
    replay = minari.load_dataset(dataset_id_for("hopper", "medium-replay"))
    assert replay.total_steps == nearest["step"] - 1  # the buffer up to the chosen snapshot
    snapshots = sorted(p.name for p in (work_root() / "Hopper-v5-sac-seed11" / "snapshots").iterdir())
    assert snapshots == ["step-00000400.zip", "step-00000800.zip"]
