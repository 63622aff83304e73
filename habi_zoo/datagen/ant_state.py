"""The 27-d ant state of gymnasium's Ant and AntMaze (``qpos[2:]`` then ``qvel``): the torso's pose,
and the state seen from a frame turned about the vertical."""

from __future__ import annotations

import math

import numpy as np

ANT_STATE_DIM = 27
"""``qpos[2:]`` (z, quaternion, 8 joints) and ``qvel`` (14): what AntMaze calls ``observation``."""
_QUAT = slice(1, 5)
"""(w, x, y, z) of the torso in the 27-d ant state (``qpos[3:7]``)."""
LINEAR_VELOCITY_XY = slice(13, 15)
"""The root's world-frame x and y velocity (``qvel[0:2]``)."""
UPRIGHT_MIN = 0.0
"""The torso counts as fallen when its z axis points below the horizon."""


def wrap_angle(angle: float) -> float:
    """``angle`` in (-pi, pi]."""
    return math.atan2(math.sin(angle), math.cos(angle))


def rotate_frame(state: np.ndarray, heading: float) -> np.ndarray:
    """The (27,) ant state seen from a frame turned by ``heading`` about z (radians)."""
    out = np.array(state, dtype=np.float64, copy=True)
    half = -heading / 2.0
    rw, rz = math.cos(half), math.sin(half)
    w, x, y, z = out[_QUAT]
    # (rw, 0, 0, rz) * (w, x, y, z): a rotation about the world z axis applied on the left.
    out[_QUAT] = (rw * w - rz * z, rw * x - rz * y, rw * y + rz * x, rw * z + rz * w)
    c, s = math.cos(-heading), math.sin(-heading)
    vx, vy = out[LINEAR_VELOCITY_XY]
    out[LINEAR_VELOCITY_XY] = (c * vx - s * vy, s * vx + c * vy)
    return out


def body_yaw(state: np.ndarray) -> float:
    """The torso's yaw (radians) from the quaternion of a (27,) ant state."""
    w, x, y, z = state[_QUAT]
    return math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))


def upright(state: np.ndarray) -> float:
    """The world-z component of the torso's z axis: 1 standing, below 0 on its back."""
    _, x, y, _ = state[_QUAT]
    return float(1.0 - 2.0 * (x * x + y * y))
