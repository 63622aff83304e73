from typing import Any

import numpy as np
import pytest

from habi_zoo.datagen.ant_route import MazeRoute, random_pairs_env
from habi_zoo.envs.make_env import make_env


@pytest.mark.parametrize("planner", ["dfs", "shortest"])
def test_the_plan_is_a_chain_of_neighbouring_free_cells_ending_at_the_goal(planner: str) -> None:
    env = random_pairs_env("antmaze-medium-play")
    maze = env.unwrapped.maze
    route = MazeRoute(maze, switch_radius=0.45, planner=planner)
    obs, _ = env.reset(seed=3)
    route.plan(obs["achieved_goal"], obs["desired_goal"])
    cells = [tuple(int(v) for v in maze.cell_xy_to_rowcol(w)) for w in route.waypoints]
    start = tuple(int(v) for v in maze.cell_xy_to_rowcol(obs["achieved_goal"]))
    for a, b in zip([start, *cells[:-1]], cells, strict=True):
        assert abs(a[0] - b[0]) + abs(a[1] - b[1]) == 1 and maze.maze_map[b[0]][b[1]] == 0
    np.testing.assert_array_equal(route.waypoints[-1], obs["desired_goal"])
    assert route.is_for(obs["desired_goal"]) and not route.is_for(obs["desired_goal"] + 1.0)
    env.close()


def test_waypoints_are_dropped_once_passed_and_the_goal_is_kept() -> None:
    env = random_pairs_env("antmaze-medium-play")
    route = MazeRoute(env.unwrapped.maze, switch_radius=0.45)
    obs, _ = env.reset(seed=3)
    route.plan(obs["achieved_goal"], obs["desired_goal"])
    first, count = route.waypoints[0].copy(), len(route.waypoints)
    assert count > 1
    np.testing.assert_array_equal(route.waypoint(first + 0.3), route.waypoints[0])
    assert len(route.waypoints) == count - 1 and not np.array_equal(route.waypoints[0], first)
    np.testing.assert_array_equal(route.waypoint(obs["desired_goal"]), route.waypoints[0])  # in order only
    while len(route.waypoints) > 1:
        route.waypoint(route.waypoints[0])
    np.testing.assert_array_equal(route.waypoint(obs["desired_goal"]), obs["desired_goal"])
    assert len(route.waypoints) == 1
    env.close()


def test_a_route_needs_a_plan_and_a_positive_radius() -> None:
    env = random_pairs_env("antmaze-medium-play")
    with pytest.raises(ValueError, match="switch_radius"):
        MazeRoute(env.unwrapped.maze, switch_radius=0.0)
    with pytest.raises(RuntimeError, match="plan a route"):
        MazeRoute(env.unwrapped.maze, switch_radius=0.45).waypoint(np.zeros(2))
    env.close()


def test_shortest_routes_through_the_large_maze_are_never_longer_and_often_shorter() -> None:
    env = random_pairs_env("antmaze-large-play")
    depth_first, shortest = (MazeRoute(env.unwrapped.maze, 0.45, planner) for planner in ("dfs", "shortest"))
    lengths = []
    for seed in range(10):
        obs, _ = env.reset(seed=seed)
        for route in (depth_first, shortest):
            route.plan(obs["achieved_goal"], obs["desired_goal"])
        lengths.append((len(depth_first.waypoints), len(shortest.waypoints)))
    assert all(fewest <= dfs for dfs, fewest in lengths) and any(fewest < dfs for dfs, fewest in lengths)
    with pytest.raises(ValueError, match="planner must be one of"):
        MazeRoute(env.unwrapped.maze, 0.45, "astar")
    env.close()


def test_the_pairs_env_draws_new_pairs_where_the_eval_env_keeps_one() -> None:
    def goal_cells(env: Any) -> set[tuple[int, int]]:
        maze, cells = env.unwrapped.maze, set()
        for seed in range(6):
            obs, _ = env.reset(seed=seed)
            cells.add(tuple(int(v) for v in maze.cell_xy_to_rowcol(obs["desired_goal"])))
        env.close()
        return cells

    assert len(goal_cells(random_pairs_env("antmaze-medium-play"))) > 1
    assert goal_cells(make_env("antmaze-medium-play")) == {(6, 6)}
