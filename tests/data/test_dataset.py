import shutil
from pathlib import Path

import h5py
import minari
import numpy as np
import pytest

from habi_zoo.data.dataset import OfflineDataset, load_dataset
from habi_zoo.data.flat_cache import dataset_cache_dir
from habi_zoo.data.minari_io import (
    DatasetCorruptError,
    DatasetNotFoundError,
    dataset_checksum,
    dataset_dir,
    resolve_dataset_id,
)
from habi_zoo.data.tasks import UnknownTaskError
from tests.conftest import SMALL_STEPS


def test_task_resolves_to_the_regenerated_dataset(umaze_small: str) -> None:
    assert umaze_small == "habi-zoo/pointmaze/umaze-v2"
    assert resolve_dataset_id("maze2d-umaze") == umaze_small


def test_official_dataset_wins_when_present(umaze_small: str, datasets_root: Path) -> None:
    # Precedence only: a copy of the regenerated files sits under the official id in this
    # test's private datasets folder, and is removed again at once.
    official = dataset_dir("D4RL/pointmaze/umaze-v2")
    shutil.copytree(dataset_dir(umaze_small), official)
    try:
        assert resolve_dataset_id("maze2d-umaze") == "D4RL/pointmaze/umaze-v2"
    finally:
        shutil.rmtree(datasets_root / "D4RL")


def test_loaded_transitions_match_the_minari_episodes(umaze_small: str) -> None:
    data = load_dataset("maze2d-umaze")
    raw = minari.load_dataset(umaze_small)
    assert data.n_transitions == SMALL_STEPS == raw.total_steps
    assert data.n_episodes == raw.total_episodes
    assert data.obs_keys == ("observation", "desired_goal")
    assert data.obs_dim == 6 and data.act_dim == 2
    ep = next(iter(raw.iterate_episodes([3])))
    start = int(data.episode_state_starts[3])
    flat = np.concatenate([ep.observations["observation"], ep.observations["desired_goal"]], axis=1)
    np.testing.assert_allclose(data.observations[start : start + len(flat)], flat, rtol=1e-6)
    batch = data.transitions(np.arange(int(data.episode_lengths[:3].sum()), int(data.episode_lengths[:4].sum())))
    np.testing.assert_allclose(batch.actions, ep.actions, rtol=1e-6)
    np.testing.assert_allclose(batch.next_observations, flat[1:], rtol=1e-6)


def test_episodes_end_at_reached_goals(umaze_small: str) -> None:
    data = load_dataset(umaze_small)
    ends = np.cumsum(data.episode_lengths) - 1
    # Every episode but the ones cut by the 200k-step resets ends with the goal reward.
    assert data.timeouts[ends].all() and not data.terminals.any()
    assert data.rewards[ends[:-1]].mean() == 1.0
    assert data.timeouts.sum() == data.n_episodes


def test_explicit_key_order_is_respected(umaze_small: str) -> None:
    data = load_dataset(umaze_small, obs_keys=["desired_goal", "observation"])
    default = load_dataset(umaze_small)
    np.testing.assert_array_equal(data.observations[:, :2], default.observations[:, 4:])
    with pytest.raises(ValueError, match="observation key 'velocity' is not in the dataset"):
        load_dataset(umaze_small, obs_keys=["velocity"])


def test_normalizer_and_reference_scores_come_with_the_data(umaze_small: str) -> None:
    data = load_dataset(umaze_small)
    normalized = data.obs_normalizer.normalize(data.observations)
    np.testing.assert_allclose(normalized.mean(axis=0), 0.0, atol=1e-3)
    np.testing.assert_allclose(normalized.std(axis=0), 1.0, atol=1e-2)
    lo, hi = data.ref_scores or (None, None)
    assert lo is not None and hi is not None and lo < hi


def test_checksum_is_stable_and_content_addressed(umaze_small: str) -> None:
    first = dataset_checksum(umaze_small)
    assert first == dataset_checksum(umaze_small) == load_dataset(umaze_small).checksum
    assert len(first) == 64


def test_unknown_task_and_missing_dataset_errors(empty_root: Path) -> None:
    with pytest.raises(UnknownTaskError, match="Did you mean: kitchen-partial"):
        load_dataset("kitchen-partal")
    with pytest.raises(DatasetNotFoundError) as info:
        load_dataset("maze2d-large")
    message = str(info.value)
    assert "minari download D4RL/pointmaze/large-v2" in message
    assert "habi-zoo datasets generate maze2d-large" in message
    with pytest.raises(DatasetNotFoundError, match=r"none possible here .*human VR demonstrations"):
        load_dataset("kitchen-mixed")
    with pytest.raises(DatasetNotFoundError, match="minari download someone/thing-v0"):
        load_dataset("someone/thing-v0")


def test_failed_download_falls_back_with_both_commands(empty_root: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    def offline(dataset_id: str) -> None:
        raise ConnectionError("network is unreachable")

    monkeypatch.setattr(minari, "download_dataset", offline)
    with pytest.raises(DatasetNotFoundError) as info:
        load_dataset("maze2d-medium", download=True)
    assert "network is unreachable" in str(info.value)
    assert "habi-zoo datasets generate maze2d-medium" in str(info.value)


def test_corrupt_dataset_file_is_a_clear_error(umaze_small: str, datasets_root: Path, empty_root: Path) -> None:
    target = empty_root / umaze_small
    shutil.copytree(datasets_root / umaze_small, target)
    data_file = target / "data" / "main_data.hdf5"
    data_file.write_bytes(data_file.read_bytes()[:4096])  # a truncated download or disk error
    with pytest.raises(DatasetCorruptError, match=r"cannot be read.*minari delete"):
        load_dataset("maze2d-umaze")


def _assert_same_arrays(a: OfflineDataset, b: OfflineDataset) -> None:
    for name in ("observations", "actions", "rewards", "terminals", "timeouts", "obs_index", "episode_state_starts"):
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name), err_msg=name)
    assert a.checksum == b.checksum and a.obs_keys == b.obs_keys


def test_a_second_load_reads_the_cached_arrays_not_the_episodes(
    umaze_small: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setenv("HABI_ZOO_CACHE", str(tmp_path))
    first = load_dataset("maze2d-umaze")
    assert len(list(dataset_cache_dir().glob("*.npz"))) == 1

    def unread(self: object, *args: object, **kwargs: object) -> None:
        raise AssertionError("the episodes were read again")

    monkeypatch.setattr(minari.MinariDataset, "iterate_episodes", unread)
    _assert_same_arrays(load_dataset("maze2d-umaze"), first)
    with pytest.raises(AssertionError, match="read again"):
        load_dataset("maze2d-umaze", cache=False)
    # other observation keys are another entry, read from the episodes
    with pytest.raises(AssertionError, match="read again"):
        load_dataset("maze2d-umaze", obs_keys=["observation"])


def test_a_damaged_cache_file_is_rebuilt_from_the_episodes(
    umaze_small: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setenv("HABI_ZOO_CACHE", str(tmp_path))
    fresh = load_dataset("maze2d-umaze")
    (cached,) = dataset_cache_dir().glob("*.npz")
    cached.write_bytes(cached.read_bytes()[: cached.stat().st_size // 2])  # a kill or a full disk mid-write
    _assert_same_arrays(load_dataset("maze2d-umaze"), fresh)
    with np.load(cached, allow_pickle=False) as npz:
        assert len(npz["actions"]) == fresh.n_transitions


def test_cache_entries_follow_the_data_files_not_the_dataset_name(
    umaze_small: str, datasets_root: Path, empty_root: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setenv("HABI_ZOO_CACHE", str(tmp_path / "cache"))
    target = empty_root / umaze_small
    shutil.copytree(datasets_root / umaze_small, target)
    before = load_dataset("maze2d-umaze")
    data_file = target / "data" / "main_data.hdf5"
    with h5py.File(data_file, "r+") as f:  # the dataset regenerated: same id, other rewards
        f["episode_0/rewards"][0] += 1.0
    after = load_dataset("maze2d-umaze")
    assert after.checksum != before.checksum
    assert after.rewards[0] == before.rewards[0] + 1.0
    assert len(list(dataset_cache_dir().glob("*.npz"))) == 2
