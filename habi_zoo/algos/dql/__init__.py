from habi_zoo.algos.dql.config import DQLConfig
from habi_zoo.algos.dql.dql import DQL

__all__ = ["DQL", "DQLConfig"]
