"""Writes the golden DQL checkpoint and its expected actions (the files are committed).

python tests/artifacts/make_dql_golden.py                  # train and save a new checkpoint
python tests/artifacts/make_dql_golden.py --actions-only   # re-record the committed one's actions
"""

from habi_zoo import DQL
from tests.algos.dql.helpers import TINY, dict_dataset
from tests.artifacts.golden import write_golden


def train() -> DQL:
    model = DQL("MlpPolicy", dict_dataset(), seed=7, **TINY)
    return model.learn(50, log_interval=0)


if __name__ == "__main__":
    write_golden("dql", DQL, train, rng_seed=1, rows=4)
