"""habi-zoo: diffusion teachers (DQL, DV) and their habitized fast policies (HI)."""

__version__ = "0.1.0"
