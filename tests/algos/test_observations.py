import numpy as np
import pytest
from gymnasium import spaces

from habi_zoo.algos.observations import ObservationAdapter

BOX = spaces.Box(-np.inf, np.inf, (3,))
DICT = spaces.Dict(
    {
        "achieved_goal": spaces.Box(-1, 1, (2,)),
        "desired_goal": spaces.Box(-1, 1, (2,)),
        "observation": spaces.Box(-1, 1, (4,)),
    }
)


def test_box_single_and_batch() -> None:
    adapter = ObservationAdapter(BOX, None)
    batch, single = adapter.to_batch(np.arange(3.0))
    assert single and batch.shape == (1, 3) and batch.dtype == np.float32
    batch, single = adapter.to_batch(np.zeros((5, 3)))
    assert not single and batch.shape == (5, 3)


def test_dict_flattens_in_key_order() -> None:
    adapter = ObservationAdapter(DICT, ("observation", "desired_goal"))
    obs = {"observation": np.arange(4.0), "desired_goal": np.array([8.0, 9.0]), "achieved_goal": np.zeros(2)}
    batch, single = adapter.to_batch(obs)
    assert single and batch.tolist() == [[0, 1, 2, 3, 8, 9]]
    batch, single = adapter.to_batch({k: np.stack([v, v]) for k, v in obs.items()})
    assert not single and batch.shape == (2, 6)


@pytest.mark.parametrize(
    "values",
    [
        {"observation": np.arange(4.0), "desired_goal": np.array([8.0, 9.0])},  # float64, the envs' dtype
        {"observation": np.arange(4), "desired_goal": np.array([8, 9])},  # integers
        {"observation": [0.0, 1.0, 2.0, 3.0], "desired_goal": (8.0, 9.0)},  # plain sequences
    ],
)
def test_single_dict_observation_of_any_numeric_type_flattens_to_float32(values: dict[str, object]) -> None:
    adapter = ObservationAdapter(DICT, ("observation", "desired_goal"))
    batch, single = adapter.to_batch(values)
    assert single and batch.dtype == np.float32
    assert batch.tolist() == [[0, 1, 2, 3, 8, 9]]
    values["observation"] = np.array([0.0, 1.0, np.nan, 3.0])
    with pytest.raises(ValueError, match="NaN or inf"):
        adapter.to_batch(values)


@pytest.mark.parametrize(
    ("space", "keys", "obs", "message"),
    [
        (BOX, None, np.zeros(4), r"expected an observation of shape \(3,\) or a batch \(n, 3\), got shape \(4,\)"),
        (BOX, None, np.array([0.0, np.nan, 0.0]), "NaN or inf"),
        (BOX, None, np.array([[0.0, np.inf, 0.0]]), "NaN or inf"),
        (BOX, None, {"observation": np.zeros(3)}, "got a dict"),
        (BOX, None, (np.zeros(3), {}), r"\(obs, info\) tuple"),
        (DICT, ("observation", "desired_goal"), {"observation": np.zeros(4)}, "missing key 'desired_goal'"),
        (
            DICT,
            ("observation",),
            {"observation": np.zeros(5)},
            r"observation\['observation'\] should have shape \(4,\)",
        ),
        (
            DICT,
            ("observation", "desired_goal"),
            {"observation": np.zeros((2, 4)), "desired_goal": np.zeros((3, 2))},
            "batch size different",
        ),
        (DICT, ("observation",), np.zeros(4), "expected a dict observation"),
    ],
)
def test_bad_observations_raise_value_error(space, keys, obs, message) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(ValueError, match=message):
        ObservationAdapter(space, keys).to_batch(obs)
