"""Cartesian end-effector controller for the Franka arm of gymnasium-robotics' FrankaKitchen-v1.

The env's action is a joint velocity in [-1, 1]^9: it is scaled by ``act_rng`` (2) to rad/s (m/s
for the fingers), integrated over ``dt`` (0.08 s) from the last observed joint positions and
clipped to ``franka_config.xml``'s ``pos_bound``; the result is the target of stiff, heavily
damped position servos without gravity compensation. :class:`CartesianController` turns "move
the ``end_effector`` site toward this pose, fingers at this opening" into such an action:

- damped-least-squares IK on the site's position and (weighted) orientation;
- a joint that would cross its effective limit (the model's range intersected with
  ``pos_bound``, e.g. joint 6 in [0, 2.11]) is dropped from the solve;
- a null-space pull toward a rest posture;
- a lag gain, since the servos achieve only about half the commanded step per env step;
- gravity feed-forward ``qfrc_bias / kp``, so that a zero motion holds the arm still.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Any

import mujoco
import numpy as np

ARM_DOF = 7
ACTION_DIM = 9
FINGER_OPEN = 0.04
EE_SITE = "end_effector"
REST_MARGIN = 0.15  # radians between the rest posture and the joint limits


def rotation_error(target: np.ndarray, current: np.ndarray) -> np.ndarray:
    """World-frame rotation vector (3,) that turns rotation matrix ``current`` (3, 3) into ``target`` (3, 3)."""
    quat = np.empty(4)
    mujoco.mju_mat2Quat(quat, (target @ current.T).ravel())
    if quat[0] < 0.0:
        quat = -quat
    sin_half = float(np.linalg.norm(quat[1:]))
    if sin_half < 1e-12:
        return np.zeros(3)
    return 2.0 * np.arctan2(sin_half, quat[0]) * quat[1:] / sin_half


def rotation_about(axis: np.ndarray, angle: float) -> np.ndarray:
    """Rotation matrix (3, 3) of ``angle`` radians about the unit ``axis`` (3,)."""
    quat = np.empty(4)
    mujoco.mju_axisAngle2Quat(quat, np.asarray(axis, dtype=float), angle)
    mat = np.empty(9)
    mujoco.mju_quat2Mat(mat, quat)
    return mat.reshape(3, 3)


def clip_norm(vector: np.ndarray, max_norm: float) -> np.ndarray:
    """``vector`` scaled down so that its Euclidean norm is at most ``max_norm``."""
    norm = float(np.linalg.norm(vector))
    return vector if norm <= max_norm else vector * (max_norm / norm)


@dataclass(frozen=True)
class ControllerGains:
    """Tuning of :class:`CartesianController` (all per env step)."""

    lag_gain: float = 1.6  # commanded / desired joint step: the damped servos lag behind
    damping: float = 0.03  # DLS damping λ, in metres of task error
    rot_weight: float = 0.3  # metres of task error per radian of orientation error
    null_gain: float = 0.08  # fraction of the rest-posture error pulled in per step
    max_null_step: float = 0.02  # radians per step, at most, of that pull
    limit_margin: float = 0.02  # radians kept clear of each effective joint limit

    def to_dict(self) -> dict[str, float]:
        """The gains as a JSON-able dict."""
        return asdict(self)


class CartesianController:
    """Maps an end-effector pose target to a FrankaKitchen action (9,).

    Reads the true joint state from the env's ``MjData`` (privileged: the env's observation is
    noisy) into a private ``MjData`` for the kinematics, so the env's data is never modified.
    """

    def __init__(
        self,
        model: mujoco.MjModel,
        pos_bound: np.ndarray,
        dt: float,
        act_scale: np.ndarray,
        rest_qpos: np.ndarray,
        gains: ControllerGains | None = None,
    ) -> None:
        """``pos_bound`` (>=9, 2): the env's position bounds; ``act_scale`` (9,): rad/s per action unit."""
        pos_bound = np.asarray(pos_bound, dtype=float)
        act_scale = np.asarray(act_scale, dtype=float)
        rest_qpos = np.asarray(rest_qpos, dtype=float)
        if pos_bound.ndim != 2 or pos_bound.shape[0] < ACTION_DIM or pos_bound.shape[1] != 2:
            raise ValueError(f"pos_bound must have shape (>= {ACTION_DIM}, 2), got {pos_bound.shape}")
        if act_scale.shape != (ACTION_DIM,):
            raise ValueError(f"act_scale must have shape ({ACTION_DIM},), got {act_scale.shape}")
        if rest_qpos.shape != (ARM_DOF,):
            raise ValueError(f"rest_qpos must have shape ({ARM_DOF},), got {rest_qpos.shape}")
        if dt <= 0.0:
            raise ValueError(f"dt must be positive, got {dt}")
        joints = model.actuator_trnid[:ACTION_DIM, 0]
        if model.nu < ACTION_DIM or not np.array_equal(joints, np.arange(ACTION_DIM)):
            raise ValueError(
                f"expected actuators 0..{ACTION_DIM - 1} to drive joints 0..{ACTION_DIM - 1}, got {joints}"
            )
        self.model = model
        self.data = mujoco.MjData(model)
        self._scratch = mujoco.MjData(model)
        self.dt = float(dt)
        self.act_scale = act_scale
        self.gains = gains or ControllerGains()
        self.site_id = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, EE_SITE)
        if self.site_id < 0:
            raise ValueError(f"the model has no site named {EE_SITE!r}")
        ranges = model.jnt_range[:ARM_DOF]
        self.lower = np.maximum(ranges[:, 0], pos_bound[:ARM_DOF, 0])
        self.upper = np.minimum(ranges[:, 1], pos_bound[:ARM_DOF, 1])
        self.kp = model.actuator_gainprm[:ARM_DOF, 0].copy()
        # The env's initial joint 2 lies past its limit; a rest posture there would pin it.
        self.rest_qpos = np.clip(rest_qpos, self.lower + REST_MARGIN, self.upper - REST_MARGIN)
        self._jacp = np.zeros((3, model.nv))
        self._jacr = np.zeros((3, model.nv))

    @classmethod
    def from_env(cls, env: Any, gains: ControllerGains | None = None) -> CartesianController:
        """Controller for a (wrapped) FrankaKitchen env; its rest posture is the env's initial arm posture."""
        kitchen = env.unwrapped
        robot = kitchen.robot_env
        return cls(
            kitchen.model,
            robot.robot_pos_bound,
            robot.dt,
            robot.act_rng[:ACTION_DIM],
            np.asarray(robot.init_qpos[:ARM_DOF], dtype=float),
            gains,
        )

    def settle(
        self, qpos: np.ndarray, poses: list[tuple[np.ndarray, np.ndarray]], iters: int = 40
    ) -> tuple[float, np.ndarray]:
        """Kinematic look-ahead: IK from ``qpos`` (>=9,) through site poses ``[(pos (3,), rot (3, 3)), ...]``.

        Runs ``iters`` IK steps toward each pose in turn and returns the residual error at the last
        one (metres, orientation counted by its weight) and, per arm joint, the smallest distance
        (rad) to its effective limit at the end of any leg (7,). Used to choose between equivalent
        grasp orientations and to detect postures the IK cannot leave; :meth:`sync`'s state is
        untouched.
        """
        scratch = self._scratch
        scratch.qpos[:] = self.data.qpos
        scratch.qpos[: len(qpos)] = qpos
        saved, self.data = self.data, scratch
        margin, error = np.full(ARM_DOF, np.inf), 0.0
        try:
            for target_pos, target_rot in poses:
                for _ in range(iters):
                    mujoco.mj_kinematics(self.model, scratch)
                    mujoco.mj_comPos(self.model, scratch)
                    pos, rot = self.ee_pose()
                    pos_err = clip_norm(target_pos - pos, 0.05)
                    rot_err = clip_norm(rotation_error(target_rot, rot), 0.2)
                    scratch.qpos[:ARM_DOF] += self.joint_step(pos_err, rot_err, self.gains.rot_weight, self.rest_qpos)
                mujoco.mj_kinematics(self.model, scratch)
                pos, rot = self.ee_pose()
                q = scratch.qpos[:ARM_DOF]
                margin = np.minimum(margin, np.minimum(q - self.lower, self.upper - q))
                error = float(
                    np.linalg.norm(target_pos - pos)
                    + self.gains.rot_weight * np.linalg.norm(rotation_error(target_rot, rot))
                )
        finally:
            self.data = saved
        return error, margin

    def sync(self, data: mujoco.MjData) -> None:
        """Copy the env's state into the private data and update kinematics and bias forces."""
        self.data.qpos[:] = data.qpos
        self.data.qvel[:] = data.qvel
        mujoco.mj_forward(self.model, self.data)

    @property
    def qpos(self) -> np.ndarray:
        """Arm and finger joint positions (9,) of the last :meth:`sync`."""
        return self.data.qpos[:ACTION_DIM]

    def ee_pose(self) -> tuple[np.ndarray, np.ndarray]:
        """Position (3,) and rotation matrix (3, 3) of the end-effector site at the last :meth:`sync`."""
        return (
            self.data.site_xpos[self.site_id].copy(),
            self.data.site_xmat[self.site_id].reshape(3, 3).copy(),
        )

    def joint_step(
        self,
        pos_error: np.ndarray,
        rot_error: np.ndarray,
        rot_weight: float,
        rest_qpos: np.ndarray,
        null_step: float | None = None,
    ) -> np.ndarray:
        """Arm joint step (7,) that moves the site by ``pos_error`` (3,) and turns it by ``rot_error`` (3,).

        The null-space pull toward ``rest_qpos`` (7,) is capped at ``null_step`` rad per joint
        (default: the gains' ``max_null_step``).
        """
        gains = self.gains
        mujoco.mj_jacSite(self.model, self.data, self._jacp, self._jacr, self.site_id)
        jac = np.vstack((self._jacp[:, :ARM_DOF], rot_weight * self._jacr[:, :ARM_DOF]))
        err = np.concatenate((pos_error, rot_weight * rot_error))
        q = self.data.qpos[:ARM_DOF]
        # Capped so that a far-away rest posture never dominates (and, scaled, slows) the task motion.
        cap = gains.max_null_step if null_step is None else null_step
        pull = np.clip(gains.null_gain * (rest_qpos - q), -cap, cap)
        lower, upper = self.lower + gains.limit_margin, self.upper - gains.limit_margin
        # A joint whose step would cross its limit is saturated there (or held, if already past
        # it: the env's initial joint 2 is) and the others are re-solved for the rest of the task.
        saturated = np.zeros(ARM_DOF, dtype=bool)
        step = np.zeros(ARM_DOF)
        for _ in range(ARM_DOF):
            free = ~saturated
            if not free.any():
                break
            jac_f = jac[:, free]
            gram = jac_f @ jac_f.T + gains.damping**2 * np.eye(6)
            inv_jac = jac_f.T @ np.linalg.inv(gram)
            null = np.eye(int(free.sum())) - inv_jac @ jac_f
            residual = err - jac[:, saturated] @ step[saturated]
            step[free] = inv_jac @ residual + null @ pull[free]
            nxt = q + step
            over = free & (((nxt < lower) & (step < 0.0)) | ((nxt > upper) & (step > 0.0)))
            if not over.any():
                break
            room = np.where(step < 0.0, np.minimum(lower - q, 0.0), np.maximum(upper - q, 0.0))
            step[over] = room[over]
            saturated |= over
        return step

    def joint_action(
        self, data: mujoco.MjData, target_qpos: np.ndarray, finger: float, max_joint_step: float
    ) -> np.ndarray:
        """Env action (9,) moving the arm in joint space toward ``target_qpos`` (7,), at most ``max_joint_step`` rad."""
        self.sync(data)
        q = self.data.qpos[:ARM_DOF]
        goal = np.clip(
            np.asarray(target_qpos, dtype=float),
            self.lower + self.gains.limit_margin,
            self.upper - self.gains.limit_margin,
        )
        step = goal - q
        peak = float(np.max(np.abs(step)))
        if peak > max_joint_step:
            step = step * (max_joint_step / peak)
        return self._to_action(self.gains.lag_gain * step, finger)

    def action(
        self,
        data: mujoco.MjData,
        target_pos: np.ndarray,
        target_rot: np.ndarray,
        finger: float,
        max_step: float,
        max_rot_step: float = 0.15,
        rot_weight: float | None = None,
        rest_qpos: np.ndarray | None = None,
        null_step: float | None = None,
    ) -> np.ndarray:
        """Env action (9,) in [-1, 1] toward site pose (``target_pos`` (3,), ``target_rot`` (3, 3)).

        ``finger``: target opening of each finger in metres (0 closed, 0.04 open);
        ``max_step`` / ``max_rot_step``: the largest site motion per env step in metres / radians;
        ``rot_weight``, ``rest_qpos`` (7,), ``null_step``: overrides of the gains and rest posture.
        """
        self.sync(data)
        pos, rot = self.ee_pose()
        pos_error = clip_norm(np.asarray(target_pos, dtype=float) - pos, max_step)
        rot_error = clip_norm(rotation_error(np.asarray(target_rot, dtype=float), rot), max_rot_step)
        weight = self.gains.rot_weight if rot_weight is None else rot_weight
        rest = self.rest_qpos if rest_qpos is None else np.asarray(rest_qpos, dtype=float)
        motion = self.gains.lag_gain * self.joint_step(pos_error, rot_error, weight, rest, null_step)
        return self._to_action(motion, finger)

    def _to_action(self, motion: np.ndarray, finger: float) -> np.ndarray:
        """Action (9,) for the arm joint step ``motion`` (7,) (lag gain applied) with gravity hold, and the fingers."""
        hold = self.data.qfrc_bias[:ARM_DOF] / self.kp
        unit = self.act_scale[:ARM_DOF] * self.dt
        arm = (motion + hold) / unit
        peak = float(np.max(np.abs(arm)))
        if peak > 1.0:
            # Scale the motion, not each joint, so the site keeps its direction; keep the hold.
            hold_a, motion_a = hold / unit, motion / unit
            moving = motion_a != 0.0
            room = (np.sign(motion_a[moving]) - hold_a[moving]) / motion_a[moving]
            arm = hold_a + motion_a * float(np.clip(np.min(room, initial=1.0), 0.0, 1.0))
        fingers = (finger - self.data.qpos[ARM_DOF:ACTION_DIM]) / (self.act_scale[ARM_DOF:] * self.dt)
        # Fully closed / open are commanded at full scale: the env clips the finger target to
        # [0, 0.04], so the grip force (kp * opening) does not then depend on the action noise.
        if finger <= 0.0:
            fingers[:] = -1.0
        elif finger >= FINGER_OPEN:
            fingers[:] = 1.0
        return np.clip(np.concatenate((arm, fingers)), -1.0, 1.0)
