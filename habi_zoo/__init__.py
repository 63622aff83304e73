"""habi-zoo: diffusion teachers (DQL, DV) and their habitized fast policies (HI)."""

import farama_notifications

# gymnasium-robotics prints a notice about its Adroit envs' rewards to stderr when first imported;
# habi-zoo uses none of them, so the notice is dropped here, before any submodule imports it.
farama_notifications.notifications.pop("gymnasium_robotics", None)

from habi_zoo import moved  # noqa: E402
from habi_zoo.algos.dql import DQL  # noqa: E402
from habi_zoo.algos.dv import DV  # noqa: E402
from habi_zoo.algos.hi import HI  # noqa: E402
from habi_zoo.version import __version__  # noqa: E402

moved.install()

__all__ = ["DQL", "DV", "HI", "__version__"]
