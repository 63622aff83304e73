"""OfflineAlgorithm's constructor contract shared by DQL, DV and HI."""

from __future__ import annotations

import pytest
from torch import nn

from habi_zoo.algos import ALGORITHM_NAMES, algorithm_class, algorithm_key


@pytest.mark.parametrize("algo", ALGORITHM_NAMES)
def test_a_policy_other_than_mlppolicy_is_refused_not_ignored(algo: str) -> None:
    cls = algorithm_class(algo)
    for wrong in ("CnnPolicy", nn.Linear):
        with pytest.raises(ValueError, match="MlpPolicy"):
            cls(wrong, None)


def test_algorithm_names_resolve_in_either_case_and_unknown_ones_list_the_known() -> None:
    assert algorithm_key("HI") == algorithm_key("hi") == "hi"
    assert algorithm_class("DQL").algorithm_name == "DQL"
    with pytest.raises(ValueError, match="dql, dv, hi"):
        algorithm_key("ppo")
