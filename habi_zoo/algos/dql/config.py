"""DQL's hyperparameters (Wang et al. 2023, Diffusion-QL); defaults are the paper's locomotion values."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import ClassVar

from habi_zoo.common.config import AlgoConfig, SamplerSettings

REWARD_MODES = ("none", "cql_antmaze", "minus_one", "standardize")
SELECTIONS = ("softmax", "argmax", "mean")
INFERENCE_ACTORS = ("ema", "online")


@dataclass
class DQLConfig(AlgoConfig):
    algorithm: ClassVar[str] = "DQL"
    legacy_precision_keys: ClassVar[tuple[str, ...]] = ("bf16",)
    continue_settable: ClassVar[tuple[str, ...]] = ("lr_decay_steps",)

    learning_rate: float = 3e-4
    """Actor learning rate (Adam)."""
    critic_learning_rate: float = 3e-4
    lr_decay_steps: int | None = None
    """Cosine-anneal the actor's and critic's learning rates to 0 over this many gradient steps,
    counted from the model's first step (CleanDiffuser's DQL anneals over its 2M); None keeps them
    constant, as the official code does in effect (its scheduler barely moves)."""
    eta: float = 1.0
    """Weight of the Q term in the actor loss: L = L_bc + eta * (-Q / |Q|.detach())."""
    gamma: float = 0.99
    tau: float = 0.005
    """Polyak rate of the target critic, every step."""
    n_diffusion_steps: int = 5
    beta_schedule: str = "vp"
    hidden_sizes: list[int] = field(default_factory=lambda: [256, 256, 256])
    """Noise network (Mish MLP over [noisy action, time embedding, state])."""
    critic_hidden_sizes: list[int] = field(default_factory=lambda: [256, 256, 256])
    time_embedding_dim: int = 16
    batch_size: int = 256
    grad_norm: float = 9.0
    """Max gradient norm of actor and critic; 0 disables clipping."""
    max_q_backup: bool = False
    """Target = min over heads of the max over ``n_backup_samples`` next actions."""
    n_backup_samples: int = 10
    ema_decay: float = 0.995
    ema_start: int = 1000
    """Before this step the EMA actor is a copy of the actor."""
    ema_every: int = 5
    reward_mode: str = "none"
    """none | cql_antmaze ((r - 0.5) * 4) | minus_one (r - 1) | standardize ((r - mean) / std)."""
    reward_terminals: bool = False
    """Transitions with a positive reward do not bootstrap, as if terminal: D4RL's antmaze data mark
    every step at the goal terminal, on which the paper's max-Q backup was tuned; Minari's antmaze
    recipe continues there (its terminations are all False), which leaves the Q ceiling at
    r_max / (1 - gamma) for the backup's overestimate to climb to."""
    normalize_obs: bool = True
    """Gaussian observation normalization (CleanDiffuser's choice; the original DQL uses raw states)."""
    n_candidates: int = 50
    """Actions sampled per decision; ``selection`` keeps one, or their mean."""
    selection: str = "softmax"
    """softmax: draw one by softmax(Q / temperature), from the call's noise (the published rule); argmax: the
    best; mean: the candidates' mean, the actor's mean action estimated from its samples (not in the paper)."""
    temperature: float = 1.0
    inference_actor: str = "ema"
    """ema | online: which actor samples at inference (the published code: online); the critic's targets
    always use the EMA actor."""

    def validate(self) -> None:
        super().validate()
        if self.reward_mode not in REWARD_MODES:
            raise ValueError(f"reward_mode must be one of {REWARD_MODES}, got {self.reward_mode!r}")
        if self.selection not in SELECTIONS:
            raise ValueError(f"selection must be one of {SELECTIONS}, got {self.selection!r}")
        if self.inference_actor not in INFERENCE_ACTORS:
            raise ValueError(f"inference_actor must be one of {INFERENCE_ACTORS}, got {self.inference_actor!r}")
        for name in ("n_diffusion_steps", "batch_size", "n_candidates", "n_backup_samples", "ema_every"):
            if getattr(self, name) < 1:
                raise ValueError(f"{name} must be >= 1, got {getattr(self, name)}")
        if self.temperature <= 0:
            raise ValueError(f"temperature must be > 0, got {self.temperature}")
        if self.lr_decay_steps is not None and self.lr_decay_steps < 1:
            raise ValueError(f"lr_decay_steps must be >= 1 or None, got {self.lr_decay_steps}")


@dataclass(frozen=True)
class DQLSampler(SamplerSettings):
    """How a DQL model decides (its config's fields of the same names are a new model's defaults)."""

    algorithm: ClassVar[str] = "DQL"
    choices: ClassVar[dict[str, tuple[str, ...]]] = {"selection": SELECTIONS, "inference_actor": INFERENCE_ACTORS}

    n_candidates: int
    selection: str
    temperature: float
    inference_actor: str
