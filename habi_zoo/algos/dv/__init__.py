from habi_zoo.algos.dv.config import DVConfig
from habi_zoo.algos.dv.dv import DV

__all__ = ["DV", "DVConfig"]
