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


@pytest.fixture()
def empty_root(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """A datasets folder of this test alone, with nothing in it."""
    root = tmp_path / "datasets"
    root.mkdir()
    monkeypatch.setenv("MINARI_DATASETS_PATH", str(root))
    return root
