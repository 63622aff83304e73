"""The package as a user meets it: quiet imports, ``python -m habi_zoo``, and moved import paths."""

from __future__ import annotations

import importlib
import subprocess
import sys
import warnings

import pytest

from habi_zoo.moved import MOVED, new_name


def test_importing_the_package_and_its_env_layers_prints_nothing() -> None:
    code = "import habi_zoo, habi_zoo.envs, habi_zoo.datagen.kitchen, habi_zoo.cli.main"
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stderr
    assert result.stdout == "" and result.stderr == ""


def test_python_dash_m_runs_the_cli() -> None:
    from habi_zoo import __version__

    result = subprocess.run(
        [sys.executable, "-m", "habi_zoo", "--version"], capture_output=True, text=True, timeout=300
    )
    assert result.returncode == 0 and result.stdout.strip() == __version__
    unknown = subprocess.run([sys.executable, "-m", "habi_zoo", "trian"], capture_output=True, text=True, timeout=300)
    assert unknown.returncode == 2 and "choose from" in unknown.stderr


@pytest.mark.parametrize("old", [*MOVED, "habi_zoo.data.generate.pointmaze"])
def test_a_moved_path_is_the_new_module_itself_with_a_deprecation_warning(old: str) -> None:
    target = new_name(old)
    assert target is not None
    new = importlib.import_module(target)
    sys.modules.pop(old, None)
    with pytest.warns(DeprecationWarning, match=f"{old} moved to {target}"):
        aliased = importlib.import_module(old)
    assert aliased is new
    assert new.__spec__ is not None and new.__spec__.name == target  # the alias did not rename it


def test_old_and_new_paths_give_one_class() -> None:
    from habi_zoo.algos.base import OfflineAlgorithm

    sys.modules.pop("habi_zoo.common.base_class", None)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)
        from habi_zoo.common.base_class import OfflineAlgorithm as old_class
    assert old_class is OfflineAlgorithm
    assert new_name("habi_zoo.common.noise") is None  # paths that did not move are left alone
