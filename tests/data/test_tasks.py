import pytest

from habi_zoo.data.tasks import TASKS, UnknownTaskError, get_task, task_for_dataset_id

PAPER_TASKS = [
    *(f"maze2d-{m}" for m in ("umaze", "medium", "large")),
    *(
        f"{e}-{lvl}"
        for e in ("hopper", "halfcheetah", "walker2d")
        for lvl in ("medium", "medium-replay", "medium-expert")
    ),
    *(f"kitchen-{lvl}" for lvl in ("complete", "partial", "mixed")),
    *(f"antmaze-{s}-{k}" for s in ("medium", "large") for k in ("play", "diverse")),
]
SCRIPTED_KITCHEN_TASKS = [f"kitchen-{lvl}-scripted" for lvl in ("complete", "partial", "mixed")]


def test_every_paper_task_is_known_and_the_scripted_kitchen_tasks_besides() -> None:
    assert sorted(TASKS) == sorted(PAPER_TASKS + SCRIPTED_KITCHEN_TASKS)


def test_scripted_kitchen_tasks_share_d4rl_envs_but_not_its_data() -> None:
    for level in ("complete", "partial", "mixed"):
        scripted, d4rl = get_task(f"kitchen-{level}-scripted"), get_task(f"kitchen-{level}")
        assert scripted.official_id is None
        assert scripted.regenerated_id == f"habi-zoo/kitchen/{level}-scripted-v0"
        assert dict(scripted.eval_env_kwargs) == dict(d4rl.eval_env_kwargs)
        assert "not comparable" in scripted.data_status


@pytest.mark.parametrize("name", PAPER_TASKS + SCRIPTED_KITCHEN_TASKS)
def test_task_entry_is_complete(name: str) -> None:
    task = TASKS[name]
    assert task.official_id or task.regenerated_id or task.data_status
    assert task.eval_env_kwargs["max_episode_steps"] == task.horizon
    assert task.reference_scores.source
    assert task.data_status


@pytest.mark.parametrize("family", ["maze2d", "antmaze"])
def test_goal_conditioned_tasks_observe_the_goal(family: str) -> None:
    # Minari's maze data change the goal within the dataset: a policy must see desired_goal.
    for task in (t for t in TASKS.values() if t.family == family):
        assert task.obs_keys == ("observation", "desired_goal")


def test_maze2d_matches_minari_recipe() -> None:
    task = get_task("maze2d-medium")
    assert task.official_id == "D4RL/pointmaze/medium-v2"
    assert task.regenerated_id == "habi-zoo/pointmaze/medium-v2"
    assert task.eval_env_kwargs["reset_target"] is False
    assert task.eval_env_kwargs["maze_map"][6][6] == "g"
    assert (task.reference_scores.published_min, task.reference_scores.published_max) == (17.66, 361.05)
    assert task.horizon == 600


def test_antmaze_evaluates_from_one_start_to_one_goal_on_data_of_our_own() -> None:
    task = get_task("antmaze-large-diverse")
    assert task.regenerated_id == "habi-zoo/antmaze/large-diverse-v0" and "not D4RL's" in task.data_status
    maze = task.eval_env_kwargs["maze_map"]
    assert (maze[1][1], maze[7][9]) == ("r", "g") and "maze_map" not in task.data_env_kwargs
    assert get_task("antmaze-medium-play").eval_env_kwargs["maze_map"][6][6] == "g"
    assert task.data_env_kwargs["continuing_task"] is True and task.data_env_kwargs["reset_target"] is False


def test_regenerable_status() -> None:
    assert not get_task("kitchen-partial").regenerable
    assert get_task("hopper-medium-replay").regenerated_id == "habi-zoo/hopper/medium-replay-v0"


def test_unknown_task_lists_the_closest_names() -> None:
    with pytest.raises(UnknownTaskError) as info:
        get_task("maze2d-umze")
    message = str(info.value)
    assert "Unknown task 'maze2d-umze'" in message
    assert "Did you mean: maze2d-umaze" in message


def test_task_for_dataset_id() -> None:
    assert task_for_dataset_id("D4RL/kitchen/mixed-v2") is TASKS["kitchen-mixed"]
    assert task_for_dataset_id("habi-zoo/pointmaze/large-v2") is TASKS["maze2d-large"]
    assert task_for_dataset_id("someone/else-v0") is None
