"""Per-task hyperparameters from ``hyperparams/<algo>.yml``.

Top-level keys are task names plus ``default``; each entry holds the paper's values and an
optional ``cpu:`` block of overrides that fit a 2-core CPU. Profile ``paper`` merges default then
task; profile ``cpu`` then applies default.cpu and task.cpu on top. Values are plain YAML (safe
loader, nothing is evaluated); an unknown key anywhere is an error.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import yaml

from habi_zoo.common.config import AlgoConfig
from habi_zoo.common.naming import did_you_mean
from habi_zoo.data.tasks import TASKS, get_task
from habi_zoo.resources import hyperparams_dir

ZOO_KEYS = {"n_timesteps": "gradient steps to train for", "teacher_algo": "the algorithm HI habitizes (dql or dv)"}
PROFILES = ("paper", "cpu")


def check_keys(entry: dict[str, Any], allowed: list[str], where: str, kind: str = "hyperparameter") -> None:
    """A ValueError naming ``where`` and the closest allowed names for the first key of ``entry``
    not in ``allowed`` (``kind``: what a key is, for the message)."""
    for key in entry:
        if key not in allowed:
            raise ValueError(f"{where}: unknown {kind} {key!r}.{did_you_mean(key, allowed)}")


def read_hyperparams_file(path: Path, config_class: type[AlgoConfig]) -> dict[str, dict[str, Any]]:
    """Parse and validate a whole file: task keys, hyperparameter keys, and cpu blocks."""
    data = yaml.safe_load(path.read_text()) or {}
    if not isinstance(data, dict) or "default" not in data:
        raise ValueError(f"{path}: expected a mapping with a 'default' entry")
    allowed = [*config_class.accepted_names(), *ZOO_KEYS]
    for task, entry in data.items():
        if task != "default":
            get_task(task)  # unknown task names are errors, with the closest names
        entry = entry or {}
        if not isinstance(entry, dict):
            raise ValueError(f"{path}: entry {task!r} must be a mapping")
        cpu = entry.get("cpu") or {}
        check_keys({k: v for k, v in entry.items() if k != "cpu"}, allowed, f"{path} [{task}]")
        check_keys(cpu, allowed, f"{path} [{task}.cpu]")
        data[task] = entry
    return data


def load_hyperparams(
    algo: str, task: str, config_class: type[AlgoConfig], profile: str = "cpu", directory: Path | None = None
) -> dict[str, Any]:
    """Resolved hyperparameters of ``algo`` for ``task`` (zoo keys such as n_timesteps included)."""
    if profile not in PROFILES:
        raise ValueError(f"profile must be one of {PROFILES}, got {profile!r}")
    get_task(task)
    path = (directory or hyperparams_dir()) / f"{algo}.yml"
    data = read_hyperparams_file(path, config_class)
    default, specific = data["default"], data.get(task, {})
    merged = {k: v for k, v in default.items() if k != "cpu"}
    merged.update({k: v for k, v in specific.items() if k != "cpu"})
    if profile == "cpu":
        merged.update(default.get("cpu") or {})
        merged.update(specific.get("cpu") or {})
    return merged


def split_zoo_keys(hyperparams: dict[str, Any]) -> tuple[dict[str, Any], dict[str, Any]]:
    """(algorithm kwargs, zoo settings such as n_timesteps)."""
    algo = {k: v for k, v in hyperparams.items() if k not in ZOO_KEYS}
    zoo = {k: v for k, v in hyperparams.items() if k in ZOO_KEYS}
    return algo, zoo


def tasks_missing(algo: str, config_class: type[AlgoConfig], directory: Path | None = None) -> list[str]:
    """Tasks of the task table without an entry in ``<algo>.yml``."""
    data = read_hyperparams_file((directory or hyperparams_dir()) / f"{algo}.yml", config_class)
    return [t for t in TASKS if t not in data]


def parse_value(text: str) -> Any:
    """An override's value: JSON (numbers, lists, true/false/null), else the plain string."""
    try:
        return json.loads(text)
    except json.JSONDecodeError:
        return text


def parse_overrides(items: Sequence[str]) -> dict[str, Any]:
    """``["lr=3e-4", "hidden_size=64"]`` -> ``{"lr": 0.0003, "hidden_size": 64}`` (``--hp``, ``--sampler``)."""
    out = {}
    for item in items:
        key, sep, value = item.partition("=")
        if not sep or not key:
            raise ValueError(f"expected key=value, got {item!r}")
        out[key] = parse_value(value)
    return out
