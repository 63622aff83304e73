"""Issue 26's go/no-go probe: can the published Ant-v3 TRPO runner, steered by rotating its frame,
follow a maze planner's waypoints through gymnasium-robotics' AntMazes?

Three measurements, printed as markdown for docs/datasets.md:

1. heading: in open space (Ant-v4), the frame turns from 0 to a target heading at the default
   rate; the direction the ant then runs (its displacement over steps 100-300);
2. turns: running at full speed along +x, the bearing jumps by 90 degrees; how far the ant
   overshoots along +x and how far it gets along +y in the next 100 steps;
3. mazes: the waypoint controller over ``--pairs`` random (start, goal) pairs (reset seeds
   0..pairs-1) of AntMaze_Medium-v4 and AntMaze_Large-v4, 1,000 steps each.

    python -m benchmarks.antmaze_steering --pairs 50 --out /tmp/antmaze_steering.json
"""

from __future__ import annotations

import argparse
import json
import math
from dataclasses import asdict, replace
from pathlib import Path

import gymnasium as gym
import numpy as np

from habi_zoo.datagen.ant_expert import AntExpert
from habi_zoo.datagen.ant_route import random_pairs_env, run_to_goal
from habi_zoo.datagen.ant_steering import AntWaypointController, SteeredAnt, SteeringSettings
from habi_zoo.datagen.experts import default_experts_dir

HEADINGS_DEG = (-135, -90, -45, 45, 90, 135, 180)
TURN_RATES_DEG = (5.0, 10.0, 20.0)
TURN_SCALES = (0.6, 0.8, 1.0)
MAZES = ("antmaze-medium-play", "antmaze-large-play")


def heading_errors(expert: AntExpert, seeds: int) -> dict[int, list[float]]:
    """Per target heading, the run direction minus the target (degrees), one per seed."""
    env = gym.make("Ant-v4")
    errors: dict[int, list[float]] = {}
    for target in HEADINGS_DEG:
        for seed in range(seeds):
            obs, _ = env.reset(seed=seed)
            steer = SteeredAnt(expert, replace(SteeringSettings(), action_scale=1.0, turn_action_scale=1.0))
            for step in range(300):
                obs, *_ = env.step(steer(obs[:27], math.radians(target)))
                if step == 99:
                    start = env.unwrapped.data.qpos[:2].copy()
            d_x, d_y = env.unwrapped.data.qpos[:2] - start
            error = math.degrees(math.atan2(d_y, d_x)) - target
            errors.setdefault(target, []).append((error + 180.0) % 360.0 - 180.0)
    env.close()
    return errors


def turn_overshoots(expert: AntExpert, seeds: int) -> list[dict[str, float]]:
    """Overshoot along the old direction and progress along the new one, per rate and scale."""
    env = gym.make("Ant-v4")
    rows = []
    for scale in TURN_SCALES:
        for rate in TURN_RATES_DEG:
            overshoot, progress = [], []
            for seed in range(seeds):
                obs, _ = env.reset(seed=seed)
                settings = SteeringSettings(heading_rate_deg=rate, action_scale=scale, turn_action_scale=scale)
                steer = SteeredAnt(expert, settings)
                for _ in range(100):
                    obs, *_ = env.step(steer(obs[:27], 0.0))
                start, furthest = env.unwrapped.data.qpos[:2].copy(), 0.0
                for _ in range(100):
                    obs, *_ = env.step(steer(obs[:27], math.pi / 2))
                    furthest = max(furthest, float(env.unwrapped.data.qpos[0] - start[0]))
                overshoot.append(furthest)
                progress.append(float(env.unwrapped.data.qpos[1] - start[1]))
            rows.append(
                {
                    "action_scale": scale,
                    "rate_deg": rate,
                    "overshoot_m": float(np.mean(overshoot)),
                    "progress_m": float(np.mean(progress)),
                }
            )
    env.close()
    return rows


def maze_runs(expert: AntExpert, task: str, pairs: int, settings: SteeringSettings) -> dict[str, object]:
    env = random_pairs_env(task)
    controller = AntWaypointController(env.unwrapped.maze, expert, settings, np.random.default_rng(0))
    runs = [run_to_goal(env, controller, seed) for seed in range(pairs)]
    env.close()
    steps = [r.success_step for r in runs if r.success_step is not None]
    return {
        "task": task,
        "env": env.spec.id if env.spec else task,
        "pairs": pairs,
        "success": len(steps) / pairs,
        "median_steps": float(np.median(steps)) if steps else None,
        "fell": sum(r.fell for r in runs),
        "recoveries": sum(r.recoveries for r in runs),
        "median_final_distance": float(np.median([r.final_distance for r in runs])),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--pairs", type=int, default=50)
    parser.add_argument("--seeds", type=int, default=5, help="seeds of the open-space measurements")
    parser.add_argument("--out", type=Path, default=None, help="also write the numbers as JSON")
    args = parser.parse_args()
    expert = AntExpert(default_experts_dir())
    settings = SteeringSettings()
    results: dict[str, object] = {"settings": asdict(settings)}

    errors = heading_errors(expert, args.seeds)
    results["heading_errors_deg"] = errors
    print(f"| target heading | run direction - target, mean (worst) over {args.seeds} seeds |\n|---|---|")
    for target, errs in errors.items():
        worst = max(errs, key=abs)
        print(f"| {target} | {np.mean(errs):+.1f} ({worst:+.1f}) |")

    turns = turn_overshoots(expert, args.seeds)
    results["turns"] = turns
    print("\n| action scale | heading rate (deg/step) | overshoot along +x (m) | progress along +y in 100 steps (m) |")
    print("|---|---|---|---|")
    for row in turns:
        print(f"| {row['action_scale']} | {row['rate_deg']:g} | {row['overshoot_m']:.1f} | {row['progress_m']:.1f} |")

    mazes = [maze_runs(expert, task, args.pairs, settings) for task in MAZES]
    results["mazes"] = mazes
    print("\n| env | pairs | success in 1,000 steps | median steps | fell | recoveries | median distance left (m) |")
    print("|---|---|---|---|---|---|---|")
    for m in mazes:
        median = "-" if m["median_steps"] is None else f"{m['median_steps']:.0f}"
        print(
            f"| {m['env']} | {m['pairs']} | {100 * float(m['success']):.0f}% | {median} | {m['fell']} | "
            f"{m['recoveries']} | {m['median_final_distance']:.1f} |"
        )
    if args.out:
        args.out.write_text(json.dumps(results, indent=2))


if __name__ == "__main__":
    main()
