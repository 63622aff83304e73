"""habi-zoo: diffusion teachers (DQL, DV) and their habitized fast policies (HI)."""

__version__ = "0.1.0"

from habi_zoo.algos.dql import DQL
from habi_zoo.algos.dv import DV
from habi_zoo.algos.hi import HI

__all__ = ["DQL", "DV", "HI", "__version__"]
