from pathlib import Path
from typing import Any

import numpy as np
import pytest

from habi_zoo import DQL, DV, HI
from habi_zoo.distributed.evaluation import distributed_evaluate, episode_blocks
from habi_zoo.evaluation import evaluate
from tests.algos.dql.helpers import TINY
from tests.algos.dv.test_dv import TINY_DV

TINY_HI = {"latent_dim": 16, "hidden_size": 32, "batch_size": 64, "label_candidates": 8, "label_stored": 4}


def test_episode_blocks_cover_every_episode_once() -> None:
    assert episode_blocks(5, 2) == [(0, 3), (3, 2)]
    assert episode_blocks(2, 4) == [(0, 1), (1, 1)]
    with pytest.raises(ValueError, match="episodes"):
        episode_blocks(0, 2)


def test_distributed_evaluation_equals_the_single_process(local_ray: Any, tmp_path: Path) -> None:
    model = DQL("MlpPolicy", "maze2d-umaze", seed=0, **TINY, n_candidates=8).learn(30, log_interval=0)
    path = tmp_path / "dql-maze2d-umaze.zip"
    model.save(path)
    single = evaluate(DQL.load(path), "maze2d-umaze", episodes=5, n_envs=3, seed=5)
    split = distributed_evaluate(str(path), "maze2d-umaze", episodes=5, seed=5, n_envs=2, n_shards=2)
    assert split.returns == single.returns and split.decisions == single.decisions
    assert split.action_digests == single.action_digests  # the very same actions, episode by episode
    assert single.action_digests is not None and len(set(single.action_digests)) == 5  # the order is checked too


def test_sharded_labeling_fills_the_same_cache_with_the_same_labels(local_ray: Any, tmp_path: Path) -> None:
    teacher = DV("MlpPolicy", "maze2d-umaze", seed=0, **TINY_DV).learn(20, log_interval=0)
    teacher.save(tmp_path / "dv-maze2d-umaze")
    source = str(tmp_path / "dv-maze2d-umaze.zip")
    settings = {**TINY_HI, "max_states": 60, "label_batch_size": 16}
    sharded = HI("MlpPolicy", "maze2d-umaze", teacher=source, label_cache=tmp_path / "a", **settings)
    labels = sharded.label(progress=False, workers=2)
    chunks = sorted((tmp_path / "a").rglob("chunk_*.safetensors"))
    assert len(chunks) == 4 and sharded.labeling_job().missing_chunks() == []

    single = HI("MlpPolicy", "maze2d-umaze", teacher=source, label_cache=tmp_path / "b", **settings)
    expected = single.label(progress=False)
    np.testing.assert_array_equal(labels.state_index, expected.state_index)
    np.testing.assert_allclose(labels.best_actions, expected.best_actions, rtol=0, atol=1e-6)
    np.testing.assert_allclose(labels.values, expected.values, rtol=0, atol=1e-6)


def test_sharded_labeling_needs_a_teacher_checkpoint(local_ray: Any) -> None:
    teacher = DQL("MlpPolicy", "maze2d-umaze", seed=0, **TINY)
    habit = HI("MlpPolicy", "maze2d-umaze", teacher=teacher, label_cache=None, **TINY_HI)
    with pytest.raises(ValueError, match="checkpoint path or registry name"):
        habit.label(progress=False, workers=2)


def test_eval_command_with_ray_writes_the_same_episodes(local_ray: Any, tmp_path: Path) -> None:
    import json

    from habi_zoo.cli import evaluate as eval_cli

    model = DQL("MlpPolicy", "maze2d-umaze", seed=2, **TINY, n_candidates=4).learn(20, log_interval=0)
    model.save(tmp_path / "dql-maze2d-umaze.zip")
    name = str(tmp_path / "dql-maze2d-umaze.zip")
    assert eval_cli.main([name, "--episodes", "3", "--no-progress", "--json", str(tmp_path / "one.json")]) == 0
    assert eval_cli.main([name, "--episodes", "3", "--ray", "--json", str(tmp_path / "ray.json")]) == 0
    one, split = (json.loads((tmp_path / f).read_text())[0] for f in ("one.json", "ray.json"))
    assert split["returns"] == one["returns"] and split["action_digests"] == one["action_digests"]
    rule = {"n_candidates": 4, "selection": "softmax", "temperature": 1.0, "inference_actor": "ema"}
    assert split["sampler"] == one["sampler"] == rule
