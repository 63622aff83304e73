"""Shared fixtures: private Minari datasets and habi-zoo cache folders, and small datasets made during the run."""

from __future__ import annotations

import os
from collections.abc import Iterator
from pathlib import Path

import pytest
import torch

os.environ.setdefault("MUJOCO_GL", "egl")
torch.set_num_threads(1)  # tiny networks: one thread is fastest, and tests may run beside other jobs

SMALL_STEPS = 20_000  # the cap for test datasets
SMALL_REF_EPISODES = 20


def _session_folder(variable: str, root: Path) -> Iterator[Path]:
    """Point the environment variable at ``root`` for the test session, then restore it."""
    previous = os.environ.get(variable)
    os.environ[variable] = str(root)
    yield root
    if previous is None:
        os.environ.pop(variable, None)
    else:
        os.environ[variable] = previous


@pytest.fixture(scope="session", autouse=True)
def cache_root(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Path]:
    """A fresh HABI_ZOO_CACHE (labels, flat datasets) for the whole test session, not the user's."""
    yield from _session_folder("HABI_ZOO_CACHE", tmp_path_factory.mktemp("habi-zoo-cache"))


@pytest.fixture(scope="session")
def datasets_root(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Path]:
    """A fresh MINARI_DATASETS_PATH for the whole test session."""
    yield from _session_folder("MINARI_DATASETS_PATH", tmp_path_factory.mktemp("minari-datasets"))


@pytest.fixture(scope="session")
def umaze_small(datasets_root: Path) -> str:
    """habi-zoo/pointmaze/umaze-v2 regenerated with 20k steps of the recipe."""
    from habi_zoo.datagen.pointmaze import PointMazeRecipe, generate_pointmaze

    return generate_pointmaze(
        "maze2d-umaze", PointMazeRecipe(steps=SMALL_STEPS, ref_episodes=SMALL_REF_EPISODES), progress=False
    )


@pytest.fixture(scope="session")
def medium_small(datasets_root: Path) -> str:
    """habi-zoo/pointmaze/medium-v2 regenerated with 20k steps of the recipe."""
    from habi_zoo.datagen.pointmaze import PointMazeRecipe, generate_pointmaze

    return generate_pointmaze(
        "maze2d-medium", PointMazeRecipe(steps=SMALL_STEPS, ref_episodes=SMALL_REF_EPISODES), progress=False
    )


@pytest.fixture(scope="session")
def goal_ant_file(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A goal-ant file of ten gradient steps of plain SAC with tiny nets (no runner needed)."""
    from habi_zoo.datagen.goal_ant import GoalAntRecipe, bundle_goal_ant, train_goal_ant

    folder = tmp_path_factory.mktemp("goal-ant")
    recipe = GoalAntRecipe(
        gradient_steps=10, n_envs=2, net_arch=(16, 16), learning_starts=32, buffer_size=500, eval_every=10
    )
    model, progress = train_goal_ant(recipe, folder, verbose=False)
    return bundle_goal_ant(model, progress, folder / "goal-ant.zip")


@pytest.fixture(scope="session")
def antmaze_small(datasets_root: Path, goal_ant_file: Path) -> str:
    """habi-zoo/antmaze/medium-diverse-v0 with 600 steps of the recipe, driven by ``goal_ant_file``."""
    from habi_zoo.datagen.antmaze import AntMazeRecipe, generate_antmaze

    recipe = AntMazeRecipe(steps=600, episode_steps=200, chunk_steps=600, ref_episodes=1)
    return generate_antmaze("antmaze-medium-diverse", recipe, goal_ant=goal_ant_file, progress=False)


@pytest.fixture()
def empty_root(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """A datasets folder of this test alone, with nothing in it."""
    root = tmp_path / "datasets"
    root.mkdir()
    monkeypatch.setenv("MINARI_DATASETS_PATH", str(root))
    return root
