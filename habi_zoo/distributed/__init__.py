"""Ray-backed sweeps, evaluations and labeling: the same commands on a laptop (a local Ray started
in-process) and on a cluster (``--address``). Ray is the optional extra ``habi-zoo[ray]``."""

from habi_zoo.common.ray_runtime import RayNotInstalledError, connect, require_ray

__all__ = ["RayNotInstalledError", "connect", "require_ray"]
