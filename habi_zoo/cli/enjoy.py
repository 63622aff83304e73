"""``habi-zoo enjoy NAME``: watch a model act, in a window or as an mp4/gif written headless (EGL)."""

from __future__ import annotations

import argparse
import os
import sys
from collections.abc import Sequence
from pathlib import Path

import imageio.v3 as iio
import numpy as np

from habi_zoo.algos import load_model
from habi_zoo.common.checkpoint import CheckpointError
from habi_zoo.common.noise import NoiseStreams
from habi_zoo.envs import make_env
from habi_zoo.registry import RegistryError

VIDEO_SUFFIXES = (".mp4", ".gif")


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="habi-zoo enjoy", description="Run a model in its task's environment.")
    parser.add_argument("name", help="checkpoint path, registry name or hub repo id")
    parser.add_argument("--episodes", type=int, default=1)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--video", type=Path, help="write the episodes to FILE.mp4 or FILE.gif")
    parser.add_argument("--fps", type=int, default=30)
    parser.add_argument("--max-steps", type=int, help="stop each episode after this many steps")
    parser.add_argument("--no-render", action="store_true", help="no window even where a display exists")
    parser.add_argument(
        "--stochastic",
        action="store_true",
        help="sample with the model's own generator, reseeded with each episode's seed (default: each "
        "episode's own noise stream, seeded with the episode's seed, as habi-zoo eval plays it)",
    )
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.video is not None and args.video.suffix.lower() not in VIDEO_SUFFIXES:
        parser.error(f"--video must end in {' or '.join(VIDEO_SUFFIXES)}, got {args.video.name!r}")
    if args.episodes < 1:
        parser.error("--episodes must be >= 1")

    try:
        model = load_model(args.name)
    except (RegistryError, CheckpointError, ValueError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    if model.task_name is None:
        print(f"error: {args.name}: the checkpoint records no task", file=sys.stderr)
        return 2
    if args.video is not None:
        render_mode: str | None = "rgb_array"
        os.environ.setdefault("MUJOCO_GL", "egl")
    elif not args.no_render and os.environ.get("DISPLAY"):
        render_mode = "human"
    else:
        render_mode = None
        if not args.no_render:
            print("no display: running without a window (use --video FILE.mp4 to record headless)")
    env = make_env(model.task_name, render_mode=render_mode)
    frames: list[np.ndarray] = []
    try:
        for episode in range(args.episodes):
            obs, _ = env.reset(seed=args.seed + episode)
            # the episode's own noise, as habi-zoo eval plays it (--stochastic: the model's generator)
            noise = None if args.stochastic else NoiseStreams.for_episodes([args.seed + episode])
            if args.stochastic:
                model.set_random_seed(args.seed + episode)
            total, steps, done = 0.0, 0, False
            while not done:
                action, _ = model.predict(obs, deterministic=not args.stochastic, noise=noise)
                obs, reward, terminated, truncated, info = env.step(action)
                total += float(reward)
                steps += 1
                done = terminated or truncated or (args.max_steps is not None and steps >= args.max_steps)
                if render_mode == "rgb_array":
                    frames.append(np.asarray(env.render()))
            done_tasks = info.get("episode_task_completions")  # kitchen: the sub-tasks done, in order
            tasks = f"; sub-tasks done: {', '.join(done_tasks) or 'none'}" if done_tasks is not None else ""
            print(f"episode {episode}: return {total:.2f} over {steps} steps{tasks}")
    finally:
        env.close()
    if args.video is not None:
        args.video.parent.mkdir(parents=True, exist_ok=True)
        if args.video.suffix.lower() == ".gif":
            iio.imwrite(args.video, np.stack(frames), duration=1000 / args.fps, loop=0)
        else:
            iio.imwrite(args.video, np.stack(frames), fps=args.fps)  # ffmpeg from imageio-ffmpeg
        print(f"wrote {len(frames)} frames to {args.video}")
    return 0
