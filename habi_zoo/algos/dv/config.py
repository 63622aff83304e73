"""DV's hyperparameters (Diffusion Veteran, as used by the Habi paper); defaults are maze2d's."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import ClassVar

from habi_zoo.common.config import AlgoConfig, SamplerSettings

VALUE_MODES = ("horizon_critic", "state_value")
RETURN_MODES = ("goal_steps", "discounted", "terminal_penalty")


@dataclass
class DVConfig(AlgoConfig):
    algorithm: ClassVar[str] = "DV"
    legacy_precision_keys: ClassVar[tuple[str, ...]] = ("bf16_training",)

    horizon: int = 32
    """H: state tokens per plan."""
    stride: int = 15
    """Env steps between consecutive plan tokens."""
    d_model: int = 256
    depth: int = 2
    n_heads: int = 4
    time_dim: int = 128
    learning_rate: float = 2e-4
    """Planner AdamW learning rate."""
    weight_decay: float = 1e-5
    batch_size: int = 128
    ema_decay: float = 0.9999
    """Planner EMA, every step (the sampler uses the EMA weights)."""
    ema_start: int = 1000
    """Before this step the EMA copies are plain copies."""
    sampling_steps: int = 20
    """DDIM steps per plan."""
    temperature: float = 1.0
    """Scale of the planner's initial noise."""
    n_candidates: int = 50
    """Plans sampled per decision; the value picks one (Monte-Carlo sample selection)."""
    pad_windows: bool = True
    """Windows past an episode's end repeat its last state (False: only complete windows)."""
    value_mode: str = "horizon_critic"
    """horizon_critic: a transformer scores the plan (maze, kitchen, antmaze);
    state_value: the sum of V over plan tokens 1..H-1 (locomotion)."""
    critic_learning_rate: float = 3e-4
    critic_depth: int = 2
    return_mode: str = "goal_steps"
    """goal_steps: reward - 1 per step (maze, antmaze); discounted: raw rewards (kitchen);
    terminal_penalty: -100 at terminals (locomotion)."""
    gamma: float = 1.0
    """Discount of the returns-to-go the critic regresses (and of V's TD target)."""
    value_tau: float = 0.005
    """Target rate of the state-value network (state_value mode)."""
    invdyn_hidden_sizes: list[int] = field(default_factory=lambda: [256, 256, 256])
    invdyn_time_dim: int = 64
    invdyn_steps: int = 10
    invdyn_schedule: str = "cosine"
    invdyn_learning_rate: float = 3e-4
    invdyn_weight_decay: float = 0.01
    invdyn_ema_decay: float = 0.995
    invdyn_temperature: float = 0.5
    """Scale of the inverse dynamics' initial noise."""
    rebase_xy: bool = True
    """Give the inverse dynamics the plan's next xy (first two state dims) relative to the current xy."""
    normalize_obs: bool = True
    bf16_inference: bool = True
    """Sample plans with a bfloat16 copy of the EMA planner where the device multiplies bfloat16
    natively (AMX CPUs, recent GPUs); float32 elsewhere, where bfloat16 is emulated and slower."""

    def validate(self) -> None:
        super().validate()
        if self.value_mode not in VALUE_MODES:
            raise ValueError(f"value_mode must be one of {VALUE_MODES}, got {self.value_mode!r}")
        if self.return_mode not in RETURN_MODES:
            raise ValueError(f"return_mode must be one of {RETURN_MODES}, got {self.return_mode!r}")
        for name in ("horizon", "stride", "sampling_steps", "n_candidates", "invdyn_steps", "batch_size"):
            if getattr(self, name) < 1:
                raise ValueError(f"{name} must be >= 1, got {getattr(self, name)}")
        if self.horizon < 2:
            raise ValueError(
                f"horizon must be >= 2 (the current state and at least one future token), got {self.horizon}"
            )
        if self.d_model % self.n_heads:
            raise ValueError(f"d_model {self.d_model} must be divisible by n_heads {self.n_heads}")


@dataclass(frozen=True)
class DVSampler(SamplerSettings):
    """How a DV model plans (its config's fields of the same names are a new model's defaults)."""

    algorithm: ClassVar[str] = "DV"

    n_candidates: int
    sampling_steps: int
