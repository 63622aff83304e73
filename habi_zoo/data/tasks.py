"""The task table: every task of the Habi paper's tables and how habi-zoo gets its data.

A task is the paper's name for a (dataset, evaluation environment) pair, e.g. ``maze2d-umaze``.
Each entry records the official Minari dataset id, the id of the dataset habi-zoo makes for it
where it can (``data_status`` says how), the evaluation environment (id, kwargs, horizon), the
observation keys a policy sees, and where the reference scores for normalization come from.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any

from habi_zoo.common.naming import did_you_mean

# Single-goal maps of Minari's pointmaze eval envs ("g" marks the one goal cell).
_G = "g"
POINTMAZE_EVAL_MAPS: dict[str, list[list[int | str]]] = {
    "umaze": [
        [1, 1, 1, 1, 1],
        [1, _G, 0, 0, 1],
        [1, 1, 1, 0, 1],
        [1, 0, 0, 0, 1],
        [1, 1, 1, 1, 1],
    ],
    "medium": [
        [1, 1, 1, 1, 1, 1, 1, 1],
        [1, 0, 0, 1, 1, 0, 0, 1],
        [1, 0, 0, 1, 0, 0, 0, 1],
        [1, 1, 0, 0, 0, 1, 1, 1],
        [1, 0, 0, 1, 0, 0, 0, 1],
        [1, 0, 1, 0, 0, 1, 0, 1],
        [1, 0, 0, 0, 1, 0, _G, 1],
        [1, 1, 1, 1, 1, 1, 1, 1],
    ],
    "large": [
        [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1],
        [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 1],
        [1, 0, 1, 1, 0, 1, 0, 1, 0, 1, 0, 1],
        [1, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 1],
        [1, 0, 1, 1, 1, 1, 0, 1, 1, 1, 0, 1],
        [1, 0, 0, 1, 0, 1, 0, 0, 0, 0, 0, 1],
        [1, 1, 0, 1, 0, 1, 0, 1, 0, 1, 1, 1],
        [1, 0, 0, 1, 0, 0, 0, 1, 0, _G, 0, 1],
        [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1],
    ],
}


@dataclass(frozen=True)
class ReferenceScores:
    """Where a task's normalization scores come from, and the published values if any."""

    source: str
    """Plain-language origin of ref_min/ref_max."""
    published_min: float | None = None
    published_max: float | None = None


PAPER_METRICS = ("return", "steps_after_first_arrival")


@dataclass(frozen=True)
class PaperScoring:
    """How the Habi paper (and the DV and Habi code it builds on) score a task's episodes, so that
    a score computed their way can stand beside ours. It is the paper's *metric* on our episodes
    and data: not a D4RL result."""

    metric: str
    """``return``: the summed reward, clipped to ``clip``; ``steps_after_first_arrival``: the
    steps from the first rewarded step to the episode's end (maze2d in the DV and Habi code)."""
    ref_min: float
    ref_max: float
    source: str
    clip: tuple[float, float] | None = None

    def __post_init__(self) -> None:
        if self.metric not in PAPER_METRICS:
            raise ValueError(f"metric must be one of {PAPER_METRICS}, got {self.metric!r}")


@dataclass(frozen=True)
class Task:
    """One task of the paper's tables."""

    name: str
    family: str
    """One of ``maze2d``, ``locomotion``, ``kitchen``, ``antmaze``."""
    official_id: str | None
    """Minari id of the D4RL-equivalent dataset, or None when Minari publishes none."""
    regenerated_id: str | None
    """Id of the dataset habi-zoo makes for the task (``data_status`` says how it differs from the
    official one), or None when that is impossible here."""
    eval_env_id: str
    eval_env_kwargs: MappingProxyType[str, Any]
    horizon: int
    """Episode length of the evaluation env (max_episode_steps)."""
    obs_keys: tuple[str, ...] | None
    """Keys of a Dict observation, in the order they are flattened; None for Box observations."""
    reference_scores: ReferenceScores
    data_env_kwargs: MappingProxyType[str, Any] = field(default_factory=lambda: MappingProxyType({}))
    """Kwargs of the env the data was collected in (used by the sample-dataset collector)."""
    data_status: str = ""
    """What can be had here: regenerated, or why not."""
    paper_scoring: PaperScoring | None = None

    @property
    def regenerable(self) -> bool:
        return self.regenerated_id is not None

    def generate_command(self) -> str:
        return f"habi-zoo datasets generate {self.name}"

    def download_command(self) -> str | None:
        return f"minari download {self.official_id}" if self.official_id else None


def _frozen(kwargs: dict[str, Any]) -> MappingProxyType[str, Any]:
    return MappingProxyType(dict(kwargs))


def _maze2d_tasks() -> list[Task]:
    # Minari's published reference scores for D4RL/pointmaze/*-v2 (100 episodes each).
    published = {"umaze": (13.49, 218.70), "medium": (17.66, 361.05), "large": (3.55, 462.26)}
    # D4RL maze2d-v1's reference scores (d4rl/infos.py), which the paper normalizes with.
    d4rl_v1 = {"umaze": (23.85, 161.86), "medium": (13.13, 277.39), "large": (6.7, 273.99)}
    horizons = {"umaze": 300, "medium": 600, "large": 800}
    env_ids = {"umaze": "PointMaze_UMaze-v3", "medium": "PointMaze_Medium-v3", "large": "PointMaze_Large-v3"}
    tasks = []
    for maze, (ref_min, ref_max) in published.items():
        tasks.append(
            Task(
                name=f"maze2d-{maze}",
                family="maze2d",
                official_id=f"D4RL/pointmaze/{maze}-v2",
                regenerated_id=f"habi-zoo/pointmaze/{maze}-v2",
                eval_env_id=env_ids[maze],
                eval_env_kwargs=_frozen(
                    {
                        "maze_map": POINTMAZE_EVAL_MAPS[maze],
                        "continuing_task": True,
                        "reset_target": False,
                        "max_episode_steps": horizons[maze],
                    }
                ),
                horizon=horizons[maze],
                obs_keys=("observation", "desired_goal"),
                reference_scores=ReferenceScores(
                    "dataset metadata: random policy (min) and the noiseless waypoint controller (max), "
                    "100 episodes each in the eval env",
                    ref_min,
                    ref_max,
                ),
                data_env_kwargs=_frozen(
                    {"continuing_task": True, "reset_target": True, "max_episode_steps": 1_000_000}
                ),
                data_status="regenerated here with Minari's recipe (DFS waypoint controller, 1M steps)",
                paper_scoring=PaperScoring(
                    "steps_after_first_arrival",
                    *d4rl_v1[maze],
                    f"steps after the first arrival, on D4RL maze2d-{maze}-v1's references",
                ),
            )
        )
    return tasks


# D4RL's reference scores (d4rl/infos.py) for the v2 locomotion datasets.
_D4RL_LOCOMOTION_REFS = {
    "hopper": (-20.272305, 3234.3),
    "halfcheetah": (-280.178953, 12135.0),
    "walker2d": (1.629008, 4592.3),
}
_LOCOMOTION_ENVS = {"hopper": "Hopper-v5", "halfcheetah": "HalfCheetah-v5", "walker2d": "Walker2d-v5"}


def _locomotion_tasks() -> list[Task]:
    tasks = []
    for env, (ref_min, ref_max) in _D4RL_LOCOMOTION_REFS.items():
        for level in ("medium", "medium-replay", "medium-expert"):
            tasks.append(
                Task(
                    name=f"{env}-{level}",
                    family="locomotion",
                    # Minari's mujoco/<env>/medium-v0 comes from a different, stronger policy than
                    # D4RL's, and Minari has no medium-replay or medium-expert: no official twin.
                    official_id=None,
                    regenerated_id=f"habi-zoo/{env}/{level}-v0",
                    eval_env_id=_LOCOMOTION_ENVS[env],
                    eval_env_kwargs=_frozen({"max_episode_steps": 1000}),
                    horizon=1000,
                    obs_keys=None,
                    reference_scores=ReferenceScores(
                        "D4RL's reference scores (d4rl/infos.py), stored in the regenerated dataset",
                        ref_min,
                        ref_max,
                    ),
                    data_status="regenerated here by D4RL's procedure on the -v5 env (SAC stopped at the "
                    "medium level, its replay buffer, medium + TQC expert rollouts)",
                    paper_scoring=PaperScoring("return", ref_min, ref_max, "D4RL's references (d4rl/infos.py)"),
                )
            )
    return tasks


_KITCHEN_TASKS = {
    "complete": (["microwave", "kettle", "light switch", "slide cabinet"], 280),
    "partial": (["microwave", "kettle", "light switch", "slide cabinet"], 450),
    "mixed": (["microwave", "kettle", "bottom burner", "light switch"], 450),
}


def _kitchen_task(level: str, subtasks: list[str], horizon: int, scripted: bool) -> Task:
    """D4RL's kitchen task, or (``scripted``) the project's own twin: same env, targets and horizon,
    data from habi-zoo's scripted demonstrator instead of D4RL's human demonstrations."""
    if scripted:
        name, official_id = f"kitchen-{level}-scripted", None
        regenerated_id: str | None = f"habi-zoo/kitchen/{level}-scripted-v0"
        refs = "0 and the number of target sub-tasks (4), as D4RL's kitchen"
        status = (
            "generated here by habi-zoo's scripted demonstrator (not D4RL's human demonstrations; "
            f"scores are not comparable with kitchen-{level})"
        )
    else:
        name, official_id = f"kitchen-{level}", f"D4RL/kitchen/{level}-v2"
        regenerated_id = None
        refs = "D4RL: 0 and the number of target sub-tasks (4)"
        status = "not possible offline: D4RL's kitchen data are human VR demonstrations"
    return Task(
        name=name,
        family="kitchen",
        official_id=official_id,
        regenerated_id=regenerated_id,
        eval_env_id="FrankaKitchen-v1",
        # D4RL's evaluation: a sub-task pays once when completed, so returns lie in [0, 4].
        eval_env_kwargs=_frozen({"tasks_to_complete": subtasks, "max_episode_steps": horizon}),
        horizon=horizon,
        obs_keys=("observation",),
        reference_scores=ReferenceScores(refs, 0.0, 4.0),
        data_env_kwargs=_frozen(
            {
                "tasks_to_complete": subtasks,
                "remove_task_when_completed": False,
                "terminate_on_tasks_completed": False,
                "max_episode_steps": horizon,
            }
        ),
        data_status=status,
        paper_scoring=PaperScoring("return", 0.0, 4.0, "sub-tasks done x 25", clip=(0.0, 4.0)),
    )


def _kitchen_tasks(scripted: bool) -> list[Task]:
    return [_kitchen_task(level, subtasks, horizon, scripted) for level, (subtasks, horizon) in _KITCHEN_TASKS.items()]


_ANTMAZE_ENVS = {
    "medium-play": "AntMaze_Medium-v4",
    "medium-diverse": "AntMaze_Medium_Diverse_GR-v4",
    "large-play": "AntMaze_Large-v4",
    "large-diverse": "AntMaze_Large_Diverse_GR-v4",
}


_R = "r"


def _with_reset_cell(maze_map: list[list[int | str]], cell: tuple[int, int]) -> list[list[int | str]]:
    rows = [list(row) for row in maze_map]
    rows[cell[0]][cell[1]] = _R
    return rows


ANTMAZE_EVAL_MAPS: dict[str, list[list[int | str]]] = {
    size: _with_reset_cell(POINTMAZE_EVAL_MAPS[size], (1, 1)) for size in ("medium", "large")
}
"""Minari's antmaze eval maps: the pointmaze layouts with the start ("r") at (1, 1) and one goal ("g")."""


def _antmaze_tasks() -> list[Task]:
    tasks = []
    for level, env_id in _ANTMAZE_ENVS.items():
        data_kwargs = {"continuing_task": True, "reset_target": False, "max_episode_steps": 1000}
        eval_kwargs = {"maze_map": ANTMAZE_EVAL_MAPS[level.split("-")[0]], **data_kwargs}
        tasks.append(
            Task(
                name=f"antmaze-{level}",
                family="antmaze",
                official_id=f"D4RL/antmaze/{level}-v1",
                regenerated_id=f"habi-zoo/antmaze/{level}-v0",
                eval_env_id=env_id,
                eval_env_kwargs=_frozen(eval_kwargs),
                horizon=1000,
                obs_keys=("observation", "desired_goal"),
                reference_scores=ReferenceScores("D4RL: 0 and 1 (success)", 0.0, 1.0),
                data_env_kwargs=_frozen(data_kwargs),
                data_status=(
                    "generated here with Minari's antmaze recipe, driven by habi-zoo's own goal-reaching ant "
                    "(Farama's is not published): not D4RL's data, scores not comparable with D4RL's antmaze"
                ),
                paper_scoring=PaperScoring("return", 0.0, 1.0, "success x 100", clip=(0.0, 1.0)),
            )
        )
    return tasks


TASKS: MappingProxyType[str, Task] = MappingProxyType(
    {
        t.name: t
        for t in [
            *_maze2d_tasks(),
            *_locomotion_tasks(),
            *_kitchen_tasks(scripted=False),
            *_kitchen_tasks(scripted=True),
            *_antmaze_tasks(),
        ]
    }
)


class UnknownTaskError(KeyError):
    """Raised for a task name that is not in the task table."""

    def __str__(self) -> str:  # KeyError quotes its message; keep it readable.
        return str(self.args[0])


def get_task(name: str) -> Task:
    """Return the task called ``name``; an unknown name lists the closest known names."""
    try:
        return TASKS[name]
    except KeyError:
        hint = did_you_mean(name, TASKS, cutoff=0.4)
        raise UnknownTaskError(f"Unknown task {name!r}.{hint} Known tasks: {', '.join(TASKS)}.") from None


TASK_METADATA_KEY = "habi_zoo_task"
"""Metadata key naming the task of a dataset written by habi-zoo (regenerated or sample)."""


def task_for_dataset_id(dataset_id: str) -> Task | None:
    """The task whose official or regenerated dataset is ``dataset_id``, if any."""
    for task in TASKS.values():
        if dataset_id in (task.official_id, task.regenerated_id):
            return task
    return None
