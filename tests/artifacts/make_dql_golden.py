"""Writes the golden DQL checkpoint and its expected actions (run once; the files are committed).

python tests/artifacts/make_dql_golden.py
"""

import json
from pathlib import Path

import numpy as np
import torch

from habi_zoo import DQL
from tests.algos.dql.helpers import TINY, dict_dataset

HERE = Path(__file__).parent


def main() -> None:
    torch.set_num_threads(1)
    data = dict_dataset()
    model = DQL("MlpPolicy", data, seed=7, **TINY)
    model.learn(50, log_interval=0)
    model.save(HERE / "dql_golden.zip")
    rng = np.random.default_rng(1)
    observations = {"observation": rng.normal(size=(4, 3)).tolist(), "desired_goal": rng.normal(size=(4, 2)).tolist()}
    actions, _ = model.predict({k: np.asarray(v) for k, v in observations.items()}, deterministic=True)
    (HERE / "dql_golden.json").write_text(
        json.dumps({"observations": observations, "actions": actions.tolist()}, indent=1)
    )


if __name__ == "__main__":
    main()
