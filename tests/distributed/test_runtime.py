import sys
from pathlib import Path

import pytest

from habi_zoo.cli import sweep as sweep_cli
from habi_zoo.distributed import RayNotInstalledError, require_ray


def test_without_ray_the_commands_say_how_to_install_it(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    monkeypatch.setitem(sys.modules, "ray", None)  # import ray now raises ImportError
    with pytest.raises(RayNotInstalledError, match=r"habi-zoo\[ray\]"):
        require_ray()
    code = sweep_cli.main(["--algo", "dql", "--env", "maze2d-umaze", "--seeds", "0", "-f", str(tmp_path)])
    assert code == 2
    assert "pip install" in capsys.readouterr().err
    assert not any(tmp_path.iterdir())  # nothing written


@pytest.mark.parametrize(
    ("text", "seeds"), [("0-4", [0, 1, 2, 3, 4]), ("0,2,7", [0, 2, 7]), ("3", [3]), ("0-1,5", [0, 1, 5])]
)
def test_seed_ranges(text: str, seeds: list[int]) -> None:
    from habi_zoo.distributed.sweep import parse_seeds

    assert parse_seeds(text) == seeds


@pytest.mark.parametrize("text", ["", "a-b", "1,1", "0-"])
def test_bad_seed_ranges_are_refused(text: str) -> None:
    from habi_zoo.distributed.sweep import parse_seeds

    with pytest.raises(ValueError, match="--seeds"):
        parse_seeds(text)
