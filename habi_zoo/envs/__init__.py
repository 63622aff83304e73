"""Environments: evaluation envs built from the task table or a dataset's eval env spec."""

from habi_zoo.envs.make_env import make_env

__all__ = ["make_env"]
