"""Finding Ray and connecting to it: a local instance by default, a cluster with an address."""

from __future__ import annotations

import os
from types import ModuleType
from typing import Any

INSTALL_HINT = 'pip install "habi-zoo[ray]"  (or: pip install "ray>=2.40")'


class RayNotInstalledError(ImportError):
    """Ray is needed for this command and is not installed."""


def require_ray() -> ModuleType:
    """The ``ray`` module, or a RayNotInstalledError that says how to install it."""
    try:  # Ray is the optional extra habi-zoo[ray]
        import ray
    except ImportError as exc:
        raise RayNotInstalledError(f"this command runs on Ray, which is not installed; {INSTALL_HINT}") from exc
    return ray


def connect(address: str | None = None, num_cpus: int | None = None) -> Any:
    """Attach to Ray: the cluster at ``address`` ("auto", "ray://host:10001", "host:6379"), else a
    local Ray started in this process with ``num_cpus`` (default: all cores). Reuses a live session.

    Local workers inherit this process's environment (MINARI_DATASETS_PATH, HABI_ZOO_CACHE), so
    they read the same datasets and label cache.
    """
    ray = require_ray()
    if ray.is_initialized():
        return ray
    env_vars = {
        key: value
        for key, value in os.environ.items()
        if key.startswith(("HABI_ZOO_", "MINARI_", "HF_")) or key in ("MUJOCO_GL", "OMP_NUM_THREADS")
    }
    runtime_env = {"env_vars": env_vars} if env_vars else None
    if address:
        ray.init(address=address, runtime_env=runtime_env, log_to_driver=False)
    else:
        ray.init(
            num_cpus=num_cpus or os.cpu_count() or 1,
            include_dashboard=False,
            log_to_driver=False,
            runtime_env=runtime_env,
        )
    return ray


def job_resources(cpus: float, gpus: float | None) -> dict[str, float]:
    """Ray resource options of one job; ``gpus=None`` asks for one GPU when the cluster has any."""
    ray = require_ray()
    if gpus is None:
        gpus = 1.0 if ray.cluster_resources().get("GPU", 0) > 0 else 0.0
    return {"num_cpus": cpus, "num_gpus": gpus}
