from habi_zoo.algos.hi.config import HIConfig
from habi_zoo.algos.hi.hi import HI
from habi_zoo.algos.hi.labeling import Labels, Teacher

__all__ = ["HI", "HIConfig", "Labels", "Teacher"]
