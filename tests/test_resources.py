import yaml

from habi_zoo.resources import checkpoints_file, hyperparams_dir


def test_top_level_resources_are_found() -> None:
    assert hyperparams_dir().is_dir()
    registry = yaml.safe_load(checkpoints_file().read_text())
    assert registry["format_version"] == 1
