"""Writes the golden DV checkpoint and its expected actions (the files are committed).

    python tests/artifacts/make_dv_golden.py                  # train and save a new checkpoint
    python tests/artifacts/make_dv_golden.py --actions-only   # re-record the committed one's actions

float32 inference: bfloat16 GEMMs may round differently on CPUs without AMX.
"""

from habi_zoo import DV
from tests.algos.dql.helpers import dict_dataset
from tests.algos.dv.test_dv import TINY_DV
from tests.artifacts.golden import write_golden


def train() -> DV:
    model = DV("MlpPolicy", dict_dataset(), seed=7, **TINY_DV)
    return model.learn(30, log_interval=0)


if __name__ == "__main__":
    write_golden("dv", DV, train, rng_seed=2, rows=3)
