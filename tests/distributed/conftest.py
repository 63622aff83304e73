"""A local Ray with 2 CPUs for the whole session, started after the test datasets exist."""

from __future__ import annotations

import os
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

pytest.importorskip("ray")


@pytest.fixture(scope="session")
def local_ray(umaze_small: str, medium_small: str, tmp_path_factory: pytest.TempPathFactory) -> Iterator[Any]:
    from habi_zoo.distributed import connect

    os.environ["HABI_ZOO_CACHE"] = str(tmp_path_factory.mktemp("habi-zoo-cache"))
    ray = connect(num_cpus=2)
    yield ray
    ray.shutdown()
    os.environ.pop("HABI_ZOO_CACHE", None)


@pytest.fixture()
def workdir(tmp_path: Path) -> Path:
    return tmp_path
