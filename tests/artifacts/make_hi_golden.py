"""Writes the golden HI checkpoint and its expected actions (the files are committed).

python tests/artifacts/make_hi_golden.py                  # train and save a new checkpoint
python tests/artifacts/make_hi_golden.py --actions-only   # re-record the committed one's actions
"""

from habi_zoo import DQL, HI
from tests.algos.dql.helpers import TINY, dict_dataset
from tests.algos.hi.test_hi import TINY_HI
from tests.artifacts.golden import write_golden


def train() -> HI:
    data = dict_dataset()
    teacher = DQL("MlpPolicy", data, seed=3, **TINY).learn(20, log_interval=0)
    model = HI("MlpPolicy", data, teacher=teacher, teacher_name="dql-golden", seed=7, label_cache=None, **TINY_HI)
    return model.learn(40, log_interval=0)


if __name__ == "__main__":
    write_golden("hi", HI, train, rng_seed=3, rows=4)
