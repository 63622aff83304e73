"""Waypoint scripts for the seven FrankaKitchen-v1 sub-tasks, plus transit between them.

A script is a list of :class:`Waypoint` phases (approach -> contact or grasp -> motion ->
release -> retreat) built from the true simulator state when the task starts (privileged
information: object poses, joint angles). Motion phases that turn a door, knob or lever are
closed loop on the measured joint: the site target is a pose fixed on the moving body, kept a
small step ahead of the body's *current* pose (:class:`BodyTarget`), so a lagging door never
makes the hand run away from its handle. Every script starts with a transit from wherever the
hand is, so tasks can be done in any order.

Variety a learner must cope with is drawn from a ``numpy.random.Generator``: approach offsets,
grasp points along handles, final object positions, speeds and pauses (:class:`ScriptVariety`).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, field
from typing import Any

import mujoco
import numpy as np
from gymnasium_robotics.envs.franka_kitchen.kitchen_env import OBS_ELEMENT_GOALS

from habi_zoo.datagen.kitchen_controller import FINGER_OPEN, CartesianController, rotation_about, rotation_error

TASKS: tuple[str, ...] = (
    "microwave",
    "kettle",
    "light switch",
    "slide cabinet",
    "hinge cabinet",
    "bottom burner",
    "top burner",
)
FINGER_CLOSED = 0.0
_X, _Y, _Z = np.eye(3)
_HALF_TURN = np.diag([-1.0, -1.0, 1.0])  # half a turn about the site's own z (approach) axis


def check_tasks(tasks: Sequence[str]) -> list[str]:
    """``tasks`` as a list, refusing unknown names and repeats with a ValueError naming the known tasks."""
    if isinstance(tasks, str):
        raise ValueError(
            f"tasks must be a sequence of task names, got the string {tasks!r}; known tasks: {list(TASKS)}"
        )
    tasks = list(tasks)
    unknown = [t for t in tasks if t not in TASKS]
    if unknown:
        raise ValueError(f"unknown kitchen task(s) {unknown}; known tasks: {list(TASKS)}")
    if len(set(tasks)) != len(tasks):
        raise ValueError(f"each task may appear once, got {tasks}")
    return tasks


def gripper_frame(approach: np.ndarray, fingers: np.ndarray) -> np.ndarray:
    """Site rotation (3, 3) whose z axis points along ``approach`` (3,) and y axis (finger travel) along ``fingers``.

    ``fingers`` is made orthogonal to ``approach``; the env's initial posture is close to
    ``gripper_frame(+y, +x)``: pointing at the kitchen with the fingers opening sideways.
    """
    z = np.asarray(approach, dtype=float)
    z = z / np.linalg.norm(z)
    y = np.asarray(fingers, dtype=float)
    y = y - (y @ z) * z
    y = y / np.linalg.norm(y)
    return np.column_stack((np.cross(y, z), y, z))


@dataclass(frozen=True)
class Pose:
    """A site pose: position (3,) and rotation matrix (3, 3)."""

    pos: np.ndarray
    rot: np.ndarray

    def shifted(self, offset: np.ndarray) -> Pose:
        """The same orientation, position moved by ``offset`` (3,)."""
        return Pose(self.pos + np.asarray(offset, dtype=float), self.rot)


class Scene:
    """Read-only access to the true simulator state of a FrankaKitchen env (privileged information)."""

    def __init__(self, model: mujoco.MjModel, data: mujoco.MjData, controller: CartesianController) -> None:
        self.model = model
        self.data = data
        self.controller = controller
        self._ee = self._id(mujoco.mjtObj.mjOBJ_SITE, "end_effector")

    def _id(self, kind: mujoco.mjtObj, name: str) -> int:
        index = mujoco.mj_name2id(self.model, kind, name)
        if index < 0:
            raise ValueError(f"the kitchen model has no {kind.name} named {name!r}")
        return int(index)

    def site(self, name: str) -> np.ndarray:
        """World position (3,) of a site."""
        return self.data.site_xpos[self._id(mujoco.mjtObj.mjOBJ_SITE, name)].copy()

    def body(self, name: str) -> Pose:
        """World pose of a body."""
        index = self._id(mujoco.mjtObj.mjOBJ_BODY, name)
        return Pose(self.data.xpos[index].copy(), self.data.xmat[index].reshape(3, 3).copy())

    def joint(self, name: str) -> float:
        """Position of a one-dof joint."""
        return float(self.data.qpos[self.model.jnt_qposadr[self._id(mujoco.mjtObj.mjOBJ_JOINT, name)]])

    def joint_axis(self, name: str) -> tuple[np.ndarray, np.ndarray]:
        """World anchor (3,) and unit axis (3,) of a joint."""
        index = self._id(mujoco.mjtObj.mjOBJ_JOINT, name)
        return self.data.xanchor[index].copy(), self.data.xaxis[index].copy()

    def is_slide(self, joint: str) -> bool:
        """Whether ``joint`` is a slide (else a hinge)."""
        return bool(self.model.jnt_type[self._id(mujoco.mjtObj.mjOBJ_JOINT, joint)] == mujoco.mjtJoint.mjJNT_SLIDE)

    def ee(self) -> Pose:
        """World pose of the ``end_effector`` site."""
        return Pose(self.data.site_xpos[self._ee].copy(), self.data.site_xmat[self._ee].reshape(3, 3).copy())

    def ee_velocity(self) -> np.ndarray:
        """World linear velocity (3,) of the ``end_effector`` site, m/s."""
        jacp = np.zeros((3, self.model.nv))
        mujoco.mj_jacSite(self.model, self.data, jacp, None, self._ee)
        return jacp[:, :7] @ self.data.qvel[:7]

    @property
    def fingers(self) -> np.ndarray:
        """Finger joint positions (2,), 0 closed to 0.04 open."""
        return self.data.qpos[7:9].copy()

    def grip(self, pose: Pose, then: Sequence[np.ndarray] = (), prefer: float = 0.02) -> Pose:
        """``pose`` or ``pose`` turned half a turn about its approach axis, whichever the arm reaches better.

        The two-finger grip is symmetric under that turn, but joint 7 (about the approach axis)
        spans only about ±2.9 rad and joint 6 is bounded at 2.11, so one of the two is often out of
        reach. Decided by a kinematic look-ahead from the current posture to ``pose`` and on
        through world rotations ``then`` (3, 3) applied to it (e.g. a knob turn); ``prefer`` (m)
        biases toward ``pose`` itself.
        """
        flipped = Pose(pose.pos, pose.rot @ _HALF_TURN)
        q = self.data.qpos[:9]
        costs = []
        for candidate in (pose, flipped):
            legs = [(candidate.pos, candidate.rot)] + [(candidate.pos, turn @ candidate.rot) for turn in then]
            error, margin = self.controller.settle(q, legs)
            # Joint 7 turns the hand about its approach axis: a turn that ends near its limits is
            # pinned there by noise and lag, though the kinematic look-ahead gets through.
            costs.append(error + (max(0.0, 0.3 - float(margin[6])) if then else 0.0))
        return pose if costs[0] <= costs[1] + prefer else flipped


Target = Callable[[Scene], Pose]
Predicate = Callable[[Scene], bool]


@dataclass
class Waypoint:
    """One phase of a script: drive the site toward ``target`` with the fingers at ``finger``.

    The phase ends when ``done`` holds (default: within ``tol`` metres and ``rot_tol`` radians of
    the target) after at least ``min_steps`` steps, or after ``timeout`` steps. ``skip`` (checked
    when the phase would start) skips it; ``abort`` ends the whole script early (for a retry);
    ``start`` is called once when the phase begins. ``speed`` / ``rot_speed``: the largest site
    motion per step in metres / radians.
    """

    name: str
    target: Target
    finger: float
    speed: float
    tol: float = 0.01
    rot_tol: float = 0.1
    timeout: int = 40
    min_steps: int = 0
    done: Predicate | None = None
    abort: Predicate | None = None
    skip: Predicate | None = None
    start: Callable[[Scene], None] | None = None
    rot_speed: float = 0.15
    joints: np.ndarray | None = None  # a joint-space move (7,) instead of a site target
    must_reach: bool = False  # a timeout aborts the script (a retry) instead of moving on

    def reached(self, scene: Scene) -> bool:
        """Whether the phase's end condition holds."""
        if self.done is not None:
            return self.done(scene)
        if self.joints is not None:
            return bool(np.max(np.abs(scene.data.qpos[:7] - self.joints)) < self.rot_tol)
        target, ee = self.target(scene), scene.ee()
        return bool(
            np.linalg.norm(target.pos - ee.pos) < self.tol
            and np.linalg.norm(rotation_error(target.rot, ee.rot)) < self.rot_tol
        )


def fixed(pose: Pose) -> Target:
    """A target that does not depend on the scene."""
    return lambda _scene: pose


class BodyTarget:
    """A site pose fixed in a body's frame, optionally led ahead along the body's joint (closed loop).

    The relative pose is either planned (:meth:`plan`, from a world pose) or recorded from the
    site when a phase starts (:meth:`record`). Each step the target is that pose on the body's
    *current* pose, advanced by ``lead`` along ``joint`` (radians for a hinge, metres for a slide)
    in the direction of ``sign``. With ``turn=False`` the orientation stays the world rotation of
    the relative pose at planning/recording time (pushing rather than holding).
    """

    def __init__(
        self, body: str, joint: str | None = None, lead: float = 0.0, sign: float = 1.0, turn: bool = True
    ) -> None:
        self.body, self.joint, self.lead, self.sign, self.turn = body, joint, lead, sign, turn
        self._rel_pos = np.zeros(3)
        self._rel_rot = np.eye(3)
        self._world_rot = np.eye(3)

    def plan(self, scene: Scene, pose: Pose) -> BodyTarget:
        """Fix the world ``pose`` to the body as it is now; returns self."""
        body = scene.body(self.body)
        self._rel_pos = body.rot.T @ (pose.pos - body.pos)
        self._rel_rot = body.rot.T @ pose.rot
        self._world_rot = pose.rot
        return self

    def record(self, scene: Scene) -> None:
        """Fix the site's current pose to the body."""
        self.plan(scene, scene.ee())

    def with_lead(self, lead: float) -> BodyTarget:
        """A copy sharing this relative pose, led by ``lead`` (its recording stays independent)."""
        other = BodyTarget(self.body, self.joint, lead, self.sign, self.turn)
        other._rel_pos, other._rel_rot, other._world_rot = self._rel_pos, self._rel_rot, self._world_rot
        return other

    def __call__(self, scene: Scene) -> Pose:
        body = scene.body(self.body)
        pos, rot = body.pos + body.rot @ self._rel_pos, body.rot @ self._rel_rot
        if self.joint is not None and self.lead != 0.0:
            anchor, axis = scene.joint_axis(self.joint)
            if scene.is_slide(self.joint):
                pos = pos + self.sign * self.lead * axis
            else:
                turn = rotation_about(axis, self.sign * self.lead)
                pos, rot = anchor + turn @ (pos - anchor), turn @ rot
        return Pose(pos, rot if self.turn else self._world_rot)

    def offset(self, scene: Scene) -> np.ndarray:
        """Where the fixed point now is in the site frame (3,): (x, along the fingers, along the approach)."""
        body, ee = scene.body(self.body), scene.ee()
        return ee.rot.T @ (body.pos + body.rot @ self._rel_pos - ee.pos)


@dataclass(frozen=True)
class ScriptVariety:
    """The randomized knobs of the scripts (distributions a learner must cope with).

    ``speed``: range of the per-script factor on all step sizes; ``offset``: scale of the
    approach-point jitter (1 = a few centimetres); ``pause_prob`` / ``pause_steps``: chance of a
    random pause at each phase boundary and its length range (steps).
    """

    speed: tuple[float, float] = (0.85, 1.2)
    offset: float = 1.0
    pause_prob: float = 0.05
    pause_steps: tuple[int, int] = (2, 6)

    def __post_init__(self) -> None:
        if not 0.0 < self.speed[0] <= self.speed[1]:
            raise ValueError(f"speed must be a range (low, high) with 0 < low <= high, got {self.speed}")
        if self.offset < 0.0:
            raise ValueError(f"offset must be >= 0, got {self.offset}")
        if not 0.0 <= self.pause_prob <= 1.0:
            raise ValueError(f"pause_prob must be in [0, 1], got {self.pause_prob}")
        if not 0 <= self.pause_steps[0] <= self.pause_steps[1]:
            raise ValueError(f"pause_steps must be a range (low, high) with 0 <= low <= high, got {self.pause_steps}")

    def to_dict(self) -> dict[str, Any]:
        """The knobs as a JSON-able dict."""
        return {k: list(v) if isinstance(v, tuple) else v for k, v in asdict(self).items()}


@dataclass
class _Style:
    """Random draws shared by one script: its speed factor, and the generator for the rest."""

    rng: np.random.Generator
    variety: ScriptVariety
    speed: float = field(init=False)

    def __post_init__(self) -> None:
        self.speed = float(self.rng.uniform(*self.variety.speed))

    def jitter(self, scale: float) -> np.ndarray:
        """Uniform jitter (3,) in [-scale, scale] times the offset knob."""
        return self.rng.uniform(-1.0, 1.0, 3) * scale * self.variety.offset

    def uniform(self, low: float, high: float) -> float:
        """A draw in [low, high] whose spread scales with the offset knob (the middle at offset 0)."""
        mid, half = 0.5 * (low + high), 0.5 * (high - low) * min(self.variety.offset, 1.0)
        return float(self.rng.uniform(mid - half, mid + half))

    def step(self, base: float) -> float:
        """A step size: ``base`` metres per env step times the script's speed factor."""
        return base * self.speed


def _closed_on(width: float) -> Predicate:
    """Whether the fingers have closed on an object ``width`` metres wide (or on nothing)."""

    def closed(scene: Scene) -> bool:
        fingers = scene.fingers
        # The finger pads sit about 3 mm inside their joint positions.
        return bool(np.all(fingers < 0.004) or fingers.sum() < width + 0.01)

    return closed


def _fingers_open(scene: Scene) -> bool:
    return bool(scene.fingers.min() > 0.03)


def _hold_here() -> Target:
    """A target that holds the site where it was when first asked."""
    holder: dict[str, Pose] = {}

    def target(scene: Scene) -> Pose:
        if "pose" not in holder:
            holder["pose"] = scene.ee()
        return holder["pose"]

    return target


def _retreat(style: _Style, back: float, finger: float = FINGER_OPEN) -> list[Waypoint]:
    """Pull the hand back along its approach axis by ``back`` metres (from where it is when the phase starts)."""
    holder: dict[str, Pose] = {}

    def start(scene: Scene) -> None:
        ee = scene.ee()
        holder["pose"] = ee.shifted(-ee.rot[:, 2] * back)

    return [
        Waypoint(
            "retreat",
            lambda _s: holder["pose"],
            finger,
            style.step(0.035),
            tol=0.015,
            rot_tol=1.0,
            timeout=10,
            start=start,
        )
    ]


# ---------------------------------------------------------------------------------------------
# Transit: from wherever the hand is to the pre-contact pose of the next task.


def transit(scene: Scene, goal: Pose, finger: float, style: _Style) -> list[Waypoint]:
    """Waypoints from the current site pose to ``goal`` through the free space in front of the robot.

    If a kinematic look-ahead says the IK cannot get there from the current posture (another IK
    branch, joints pinned at limits), the arm first goes home in joint space. Otherwise the hand
    backs off toward the robot when it is deep in the kitchen (y > 0.52; y > 0.25 to pass an
    open hinge door), then moves to a stage point 12 cm in front of ``goal`` (turning on the
    way), then to ``goal``, which it must reach (else the script is retried).
    """
    ee = scene.ee()
    fast = style.step(0.045)
    points = []
    stage = Pose(goal.pos - 0.12 * goal.rot[:, 2] + style.jitter(0.015), goal.rot)
    if scene.controller.settle(scene.data.qpos[:9], [(stage.pos, stage.rot)], iters=60)[0] > 0.03:
        # The arm is in a posture from which the IK would not get there (another branch, or
        # joints at their limits): go back toward the rest posture in joint space first.
        home = scene.controller.rest_qpos + style.rng.uniform(-0.05, 0.05, 7)
        lift = Pose(ee.pos + np.array([0.0, -0.06, 0.04]), ee.rot)
        points.append(Waypoint("lift off", fixed(lift), finger, fast, tol=0.03, rot_tol=1.0, timeout=4))
        points.append(Waypoint("home", fixed(lift), finger, style.step(0.1), rot_tol=0.15, timeout=30, joints=home))
    else:
        # Deep in the kitchen (fingertips near the knobs' panel or a cabinet): come out first.
        # An open hinge door's handle sticks out to y = 0.36: pass in front of it.
        high = ee.pos[2] > 2.3 or stage.pos[2] > 2.3
        around_door = scene.joint("right_hinge_cabinet") > 0.5 and high and abs(ee.pos[0] - stage.pos[0]) > 0.08
        depth = 0.25 if around_door else 0.52
        if ee.pos[1] > depth:
            back = Pose(np.array([ee.pos[0], depth - 0.05, ee.pos[2]]) + style.jitter(0.015), ee.rot)
            points.append(Waypoint("back off", fixed(back), finger, fast, tol=0.03, rot_tol=1.0, timeout=12))
        if around_door and stage.pos[2] > 2.3:
            cross = Pose(np.array([stage.pos[0], min(depth - 0.05, stage.pos[1]), stage.pos[2]]), goal.rot)
            points.append(
                Waypoint("cross", fixed(cross), finger, fast, tol=0.03, rot_tol=0.3, timeout=40, must_reach=True)
            )
    points.append(Waypoint("stage", fixed(stage), finger, fast, tol=0.03, rot_tol=0.15, timeout=30, rot_speed=0.2))
    points.append(
        Waypoint(
            "pre-contact", fixed(goal), finger, style.step(0.035), tol=0.015, rot_tol=0.1, timeout=25, must_reach=True
        )
    )
    return points


# ---------------------------------------------------------------------------------------------
# Per-task scripts. Each returns (pre-contact pose, finger opening there, task waypoints).

ScriptParts = tuple[Pose, float, list[Waypoint]]
FORWARD = gripper_frame(_Y, _X)


def _grasp_cycles(
    anchor: BodyTarget,
    width: float,
    lead: float,
    goal_reached: Predicate,
    cycles: int,
    slip: float,
    speed: float,
) -> list[Waypoint]:
    """Close on a handle and drag it along its joint; re-grasp up to ``cycles`` times as the grip creeps.

    MuJoCo's soft contacts let a friction grip creep under a steady pull, so each pull phase ends
    when the handle has crept ``slip`` metres along the approach axis; the hand then loosens,
    re-seats at the planned grasp (on the handle's current pose) and pulls again.
    """
    points: list[Waypoint] = []
    for cycle in range(cycles):
        # The recorded grip, not the planned one: the pull keeps the grip it actually has.
        held = BodyTarget(anchor.body, anchor.joint, lead, anchor.sign, anchor.turn)

        def pulled(scene: Scene, held: BodyTarget = held) -> bool:
            # Done, or the handle crept along the pads (or left them): re-grasp.
            crept = abs(held.offset(scene)[2]) > slip or np.all(scene.fingers < 0.003)
            return bool(goal_reached(scene) or crept)

        skip = None if cycle == 0 else goal_reached
        if cycle > 0:
            points.append(
                Waypoint(
                    "loosen",
                    anchor,
                    0.03,
                    0.0,
                    min_steps=2,
                    timeout=3,
                    done=lambda s: bool(s.fingers.min() > 0.026),
                    skip=skip,
                )
            )
            points.append(Waypoint("re-seat", anchor, 0.03, 0.015, tol=0.006, rot_tol=0.1, timeout=6, skip=skip))
        points.append(
            Waypoint("grasp", anchor, FINGER_CLOSED, 0.01, min_steps=3, timeout=8, done=_closed_on(width), skip=skip)
        )
        points.append(
            Waypoint(
                "pull",
                held,
                FINGER_CLOSED,
                speed,
                timeout=30,
                start=held.record,
                done=pulled,
                skip=skip,
            )
        )
    return points


def _microwave(scene: Scene, style: _Style) -> ScriptParts:
    """Grasp the handle bar near the fingertips and pull the door open along its arc, closed loop.

    The hand keeps its world orientation while the door swings (turning with the door would
    take the wrist out of reach near -0.45 rad); the growing angle between hand and door then
    presses the bar into the inner finger. The grip still creeps under the pull (MuJoCo's soft
    contacts), so the pull re-grasps when the bar has slid toward the fingertips.
    """
    door = scene.body("microdoorroot")
    handle = scene.site("microhandle_site") + _Z * style.uniform(-0.06, 0.06)
    inward = door.rot @ _Y
    pitch = style.uniform(0.0, 0.2)
    approach = np.cos(pitch) * inward - np.sin(pitch) * _Z
    grasp = scene.grip(Pose(handle - approach * style.uniform(0.01, 0.018), gripper_frame(approach, door.rot @ _X)))
    pre = grasp.shifted(-approach * style.uniform(0.08, 0.12) + style.jitter(0.012) * np.array([1.0, 1.0, 0.5]))
    goal = style.uniform(-0.65, -0.52)
    anchor = BodyTarget("microdoorroot", "microwave", sign=-1.0, turn=False).plan(scene, grasp)

    def opened(s: Scene) -> bool:
        return s.joint("microwave") < goal

    waypoints = [Waypoint("reach handle", anchor, FINGER_OPEN, style.step(0.025), tol=0.008, timeout=25)]
    waypoints += _grasp_cycles(anchor, 0.04, 0.3, opened, cycles=3, slip=0.022, speed=style.step(0.04))
    waypoints.append(Waypoint("release", _hold_here(), FINGER_OPEN, 0.0, min_steps=2, timeout=5, done=_fingers_open))
    waypoints += _retreat(style, back=0.08)
    return pre, FINGER_OPEN, waypoints


def _kettle(scene: Scene, style: _Style) -> ScriptParts:
    """Roll the wrist so the fingers open vertically, take the handle bar, lift, carry, lower, let go."""
    kettle = scene.body("kettle")
    bar = scene.site("kettle_site") + kettle.rot @ _X * style.uniform(-0.03, 0.03)
    rot = gripper_frame(_Y, _Z)
    grasp = scene.grip(Pose(bar + _Y * style.uniform(-0.005, 0.005), rot))
    pre = grasp.shifted(-_Y * style.uniform(0.09, 0.12) + style.jitter(0.01) * np.array([1.0, 0.0, 0.5]))
    lift = style.uniform(0.05, 0.08)
    place = OBS_ELEMENT_GOALS["kettle"][:3] + np.array([style.uniform(-0.02, 0.02), -style.uniform(0.02, 0.05), 0.0])
    above = Pose(place + (bar - kettle.pos) + _Z * lift, grasp.rot)
    down = above.shifted(-_Z * (lift - 0.005))
    waypoints = [
        # The open fingers clear the bar by only about 5 mm above and below: line up before going in.
        Waypoint("line up", fixed(pre), FINGER_OPEN, 0.015, timeout=8, done=_level_with(pre.pos[2])),
        Waypoint("reach bar", fixed(grasp), FINGER_OPEN, style.step(0.025), tol=0.008, timeout=20),
        Waypoint("grasp", fixed(grasp), FINGER_CLOSED, 0.01, min_steps=3, timeout=8, done=_closed_on(0.064)),
        Waypoint(
            "lift",
            fixed(grasp.shifted(_Z * lift)),
            FINGER_CLOSED,
            style.step(0.02),
            tol=0.015,
            timeout=10,
            abort=_dropped,
        ),
        Waypoint("carry", fixed(above), FINGER_CLOSED, style.step(0.035), tol=0.02, timeout=30, abort=_dropped),
        Waypoint("lower", fixed(down), FINGER_CLOSED, style.step(0.015), timeout=12, done=_kettle_down),
        # The kettle hangs on the lower finger (its weight beats the grip's centring), so centre
        # the open fingers on the bar before pulling out, or the retreat drags the kettle along.
        Waypoint("let go", _centred_on_bar, FINGER_OPEN, 0.01, tol=0.004, rot_tol=0.1, min_steps=2, timeout=6),
    ]
    waypoints += _retreat(style, back=0.1)
    return pre, FINGER_OPEN, waypoints


def _level_with(height: float) -> Predicate:
    """Whether the site is within 5 mm of ``height`` and not moving vertically (the action noise allowing)."""

    def level(scene: Scene) -> bool:
        return bool(abs(scene.ee().pos[2] - height) < 0.005 and abs(scene.ee_velocity()[2]) < 0.06)

    return level


def _dropped(scene: Scene) -> bool:
    """Whether the kettle's handle bar has left the hand (then the script is retried)."""
    kettle = scene.body("kettle")
    off = scene.ee().pos - scene.site("kettle_site")
    off_axis = off - (off @ kettle.rot[:, 0]) * kettle.rot[:, 0]  # the bar runs along the kettle's x axis
    return bool(np.linalg.norm(off_axis) > 0.035 or abs(off @ kettle.rot[:, 0]) > 0.08)


def _kettle_down(scene: Scene) -> bool:
    """Whether the kettle rests on the hob (its free joint's z at the burners' height)."""
    return scene.body("kettle").pos[2] < 1.624


def _centred_on_bar(scene: Scene) -> Pose:
    """The site where it is, moved vertically onto the kettle's handle bar."""
    ee = scene.ee()
    return Pose(np.array([ee.pos[0], ee.pos[1], scene.site("kettle_site")[2]]), ee.rot)


def _light_switch(scene: Scene, style: _Style) -> ScriptParts:
    """Push the lever's tip sideways (-x) with the closed fingers, following its arc."""
    tip = scene.site("light_site")
    contact = Pose(tip + np.array([0.045, -style.uniform(0.025, 0.035), style.uniform(-0.01, 0.01)]), FORWARD)
    contact = scene.grip(contact)
    pre = contact.shifted(np.array([0.02, -style.uniform(0.08, 0.11), 0.0]) + style.jitter(0.01))
    goal = style.uniform(-0.65, -0.5)
    push = BodyTarget("lightswitchroot", "light_switch", lead=0.35, sign=-1.0, turn=False).plan(scene, contact)
    waypoints = [
        Waypoint("reach lever", push.with_lead(0.0), FINGER_CLOSED, style.step(0.025), tol=0.01, timeout=15),
        Waypoint(
            "push", push, FINGER_CLOSED, style.step(0.025), timeout=25, done=lambda s: s.joint("light_switch") < goal
        ),
    ]
    waypoints += _retreat(style, back=0.1)
    return pre, FINGER_CLOSED, waypoints


def _slide_cabinet(scene: Scene, style: _Style) -> ScriptParts:
    """Straddle the handle with open fingers and push it along the slide (+x).

    With the hinge cabinet's right door open, its handle stands in front of this one; the hand
    then comes in yawed toward -x, which keeps the wide part of the hand clear of it.
    """
    handle = scene.site("slide_site") + _Z * style.uniform(-0.06, 0.06)
    door_open = scene.joint("right_hinge_cabinet") > 0.5
    yaw = style.uniform(0.4, 0.48) if door_open else style.uniform(0.0, 0.15)
    approach, across = rotation_about(_Z, yaw) @ _Y, rotation_about(_Z, yaw) @ _X
    contact = scene.grip(Pose(handle + approach * style.uniform(-0.005, 0.01), gripper_frame(approach, across)))
    pre = contact.shifted(-approach * style.uniform(0.08, 0.11) + style.jitter(0.012) * np.array([1.0, 0.0, 1.0]))
    goal = style.uniform(0.24, 0.34)
    push = BodyTarget("slidelink", "slide_cabinet", lead=0.08, turn=False).plan(scene, contact)
    waypoints = [
        Waypoint("reach handle", push.with_lead(0.0), FINGER_OPEN, style.step(0.025), tol=0.01, timeout=15),
        Waypoint(
            "push", push, FINGER_OPEN, style.step(0.035), timeout=25, done=lambda s: s.joint("slide_cabinet") > goal
        ),
    ]
    waypoints += _retreat(style, back=0.1)
    return pre, FINGER_OPEN, waypoints


def _hinge_cabinet(scene: Scene, style: _Style) -> ScriptParts:
    """Grasp the right door's handle and pull it open along its arc (closed loop on the door angle)."""
    door = scene.body("hingerightdoor")
    handle = scene.site("hinge_site2") + _Z * style.uniform(-0.06, 0.06)
    inward = door.rot @ _Y
    grasp = scene.grip(Pose(handle - inward * style.uniform(0.01, 0.018), gripper_frame(inward, door.rot @ _X)))
    pre = grasp.shifted(-inward * style.uniform(0.08, 0.11) + style.jitter(0.012) * np.array([1.0, 1.0, 0.5]))
    # Registered from 1.15 rad; opened further, the door's handle would block the slide cabinet's.
    goal = style.uniform(1.2, 1.28)
    anchor = BodyTarget("hingerightdoor", "right_hinge_cabinet", sign=1.0, turn=False).plan(scene, grasp)

    def opened(s: Scene) -> bool:
        return s.joint("right_hinge_cabinet") > goal

    waypoints = [Waypoint("reach handle", anchor, FINGER_OPEN, style.step(0.025), tol=0.008, timeout=25)]
    waypoints += _grasp_cycles(anchor, 0.044, 0.4, opened, cycles=5, slip=0.022, speed=style.step(0.04))
    waypoints.append(Waypoint("release", _hold_here(), FINGER_OPEN, 0.0, min_steps=2, timeout=5, done=_fingers_open))
    waypoints += _retreat(style, back=0.11)
    return pre, FINGER_OPEN, waypoints


def _burner(knob: str, joint: str) -> Callable[[Scene, _Style], ScriptParts]:
    """Script for a burner: grip the knob's bar with the fingers across it and turn the wrist about +y."""

    def script(scene: Scene, style: _Style) -> ScriptParts:
        body = scene.body(knob)
        # The knob's bar protrudes 2.2-5.8 cm in front of its body; grip it without touching the disc.
        centre = body.pos - _Y * style.uniform(0.064, 0.07) + _Z * style.uniform(-0.015, 0.015)
        goal = -style.uniform(0.95, 1.15)
        grasp = scene.grip(Pose(centre, FORWARD), then=[rotation_about(_Y, -goal)])
        pre = grasp.shifted(-_Y * style.uniform(0.08, 0.11) + style.jitter(0.01) * np.array([1.0, 0.0, 1.0]))
        turn = BodyTarget(knob, joint, lead=0.45, sign=-1.0).plan(scene, grasp)
        waypoints = [
            Waypoint("reach knob", turn.with_lead(0.0), FINGER_OPEN, style.step(0.02), tol=0.007, timeout=15),
            Waypoint("grasp", turn.with_lead(0.0), FINGER_CLOSED, 0.01, min_steps=3, timeout=8, done=_closed_on(0.028)),
            Waypoint(
                "turn",
                turn,
                FINGER_CLOSED,
                0.01,
                rot_tol=0.05,
                timeout=25,
                done=lambda s: s.joint(joint) < goal,
                rot_speed=0.2,
            ),
            Waypoint("let go", _hold_here(), FINGER_OPEN, 0.0, min_steps=2, timeout=5, done=_fingers_open),
        ]
        waypoints += _retreat(style, back=0.08)
        return pre, FINGER_OPEN, waypoints

    return script


TASK_SCRIPTS: dict[str, Callable[[Scene, _Style], ScriptParts]] = {
    "microwave": _microwave,
    "kettle": _kettle,
    "light switch": _light_switch,
    "slide cabinet": _slide_cabinet,
    "hinge cabinet": _hinge_cabinet,
    "bottom burner": _burner("knob 2", "knob_Joint_2"),
    "top burner": _burner("knob 4", "knob_Joint_4"),
}


def build_script(task: str, scene: Scene, rng: np.random.Generator, variety: ScriptVariety) -> list[Waypoint]:
    """Transit plus the task's waypoints, drawn from ``rng`` for the current scene."""
    check_tasks([task])
    style = _Style(rng, variety)
    pre, finger, waypoints = TASK_SCRIPTS[task](scene, style)
    return transit(scene, pre, finger, style) + waypoints
