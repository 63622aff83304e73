import math

import numpy as np
import pytest

from habi_zoo.datagen.ant_state import body_yaw, rotate_frame, upright, wrap_angle


def _state(yaw: float, tilt: float = 0.0) -> np.ndarray:
    """A 27-d ant state whose torso has ``yaw`` then ``tilt`` about x, with distinct velocities."""
    state = np.arange(27, dtype=np.float64) / 10.0
    q_yaw = np.array([math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2)])
    c, s = math.cos(tilt / 2), math.sin(tilt / 2)
    w, x, y, z = q_yaw
    state[1:5] = (w * c - x * s, w * s + x * c, y * c + z * s, z * c - y * s)
    return state


def test_rotating_the_frame_turns_yaw_and_world_velocity_only() -> None:
    state = _state(yaw=0.3, tilt=0.2)
    turned = rotate_frame(state, 1.0)
    assert body_yaw(turned) == pytest.approx(0.3 - 1.0)
    assert upright(turned) == pytest.approx(upright(state))
    assert np.linalg.norm(turned[1:5]) == pytest.approx(1.0)
    c, s = math.cos(-1.0), math.sin(-1.0)
    np.testing.assert_allclose(turned[13:15], [c * state[13] - s * state[14], s * state[13] + c * state[14]])
    untouched = np.r_[0, 5:13, 15:27]
    np.testing.assert_array_equal(turned[untouched], state[untouched])
    np.testing.assert_allclose(rotate_frame(turned, -1.0), state, atol=1e-12)


def test_an_upside_down_torso_is_not_upright() -> None:
    assert upright(_state(0.0)) == pytest.approx(1.0)
    assert upright(_state(0.0, tilt=math.pi)) == pytest.approx(-1.0)


def test_angles_wrap_into_the_half_open_circle() -> None:
    assert wrap_angle(3 * math.pi / 2) == pytest.approx(-math.pi / 2)
    assert wrap_angle(-math.pi / 4) == pytest.approx(-math.pi / 4)
