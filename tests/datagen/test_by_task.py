import threading
from pathlib import Path

import pytest

from habi_zoo.data.minari_io import is_local
from habi_zoo.datagen import by_task
from habi_zoo.datagen.by_task import CannotGenerate, ensure_dataset, generation_lock, generator_family, kitchen_level
from habi_zoo.datagen.pointmaze import PointMazeRecipe, generate_pointmaze


def test_each_generable_name_has_its_generator_and_the_others_say_why_not() -> None:
    assert generator_family("hopper-medium-replay") == "locomotion"
    assert generator_family("walker2d-expert") == "locomotion"  # a dataset name, not a task
    assert generator_family("kitchen-mixed-scripted") == "kitchen"
    assert generator_family("maze2d-large") == "maze2d"
    with pytest.raises(CannotGenerate, match="human VR demonstrations"):
        generator_family("kitchen-partial")
    assert generator_family("antmaze-medium-play") == "antmaze"
    assert kitchen_level("kitchen-partial-scripted") == "partial"


def _tiny_umaze() -> str:
    return generate_pointmaze(
        "maze2d-umaze", PointMazeRecipe(steps=400, reset_every=400, ref_episodes=1), progress=False
    )


def test_a_missing_dataset_is_generated_once(empty_root: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    calls: list[str] = []

    def tiny(name: str, family: str, progress: bool) -> str:
        calls.append(name)
        return _tiny_umaze()

    monkeypatch.setattr(by_task, "_generate", tiny)
    dataset_id = ensure_dataset("maze2d-umaze", progress=False)
    assert dataset_id == "habi-zoo/pointmaze/umaze-v2" and is_local(dataset_id)
    assert ensure_dataset("maze2d-umaze") == dataset_id and calls == ["maze2d-umaze"]


def test_a_caller_waits_for_a_generation_in_progress_and_uses_its_dataset(
    empty_root: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    calls: list[str] = []
    monkeypatch.setattr(by_task, "_generate", lambda name, family, progress: calls.append(name) or _tiny_umaze())
    ids: list[str] = []
    waiter = threading.Thread(target=lambda: ids.append(ensure_dataset("maze2d-umaze", progress=False)))
    with generation_lock("maze2d-umaze"):  # another process is generating
        waiter.start()
        waiter.join(timeout=1.0)
        assert waiter.is_alive() and not ids
        _tiny_umaze()
    waiter.join(timeout=60)
    assert ids == ["habi-zoo/pointmaze/umaze-v2"] and calls == []


def test_a_task_that_cannot_be_generated_fails_with_the_reason(empty_root: Path) -> None:
    with pytest.raises(CannotGenerate, match="kitchen-complete"):
        ensure_dataset("kitchen-complete")
