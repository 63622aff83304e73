"""Reward conventions and returns-to-go of DV's critic targets."""

from __future__ import annotations

import numpy as np

TERMINAL_PENALTY = -100.0


def shaped_rewards(rewards: np.ndarray, terminals: np.ndarray, mode: str) -> np.ndarray:
    """goal_steps: r - 1 (-1 per step until the goal step, whose reward 1 becomes 0);
    discounted: r unchanged; terminal_penalty: r, with -100 at terminal transitions."""
    rewards = rewards.astype(np.float32)
    if mode == "goal_steps":
        return rewards - 1.0
    if mode == "terminal_penalty":
        return np.where(terminals, np.float32(TERMINAL_PENALTY), rewards)
    if mode == "discounted":
        return rewards
    raise ValueError(f"unknown return mode {mode!r}")


def returns_to_go(rewards: np.ndarray, episode_lengths: np.ndarray, gamma: float) -> np.ndarray:
    """sum_{k >= t} gamma^(k - t) r_k to the end of each episode, for every transition t: (N,)."""
    out = np.empty(len(rewards), dtype=np.float64)
    end = 0
    for length in episode_lengths:
        start, end = end, end + int(length)
        running = 0.0
        for i in range(end - 1, start - 1, -1):
            running = float(rewards[i]) + gamma * running
            out[i] = running
    return out.astype(np.float32)
