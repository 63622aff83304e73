"""HI's hyperparameters (Habitual Inference, the Habi paper's student); defaults are the paper's."""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

from habi_zoo.common.config import AlgoConfig, SamplerSettings

BATCH_PRECISIONS = ("float32", "bfloat16")
LABEL_TARGETS = ("best", "rule", "mean")


@dataclass
class HIConfig(AlgoConfig):
    algorithm: ClassVar[str] = "HI"
    resume_settable: ClassVar[tuple[str, ...]] = ("visit_rounds",)
    continue_settable: ClassVar[tuple[str, ...]] = ("lr_decay_steps",)

    latent_dim: int = 256
    hidden_size: int = 256
    """Width of prior, posterior, decoder and critic layers."""
    decoder_layers: int = 1
    """Hidden layers of the decoder z -> action: 1 as in the Habi release, 2 as the paper's table
    lists for encoders and decoder alike."""
    learning_rate: float = 3e-4
    lr_decay_steps: int | None = None
    """Cosine-anneal the habit's and its critic's learning rates to 0 over this many gradient steps
    (the Habi release anneals over its 1M steps); None keeps them constant."""
    batch_size: int = 256
    sigma_min: float = 0.01
    """sigma = softplus(raw) + sigma_min."""
    kl_target: float = 1.0
    """Target of the adaptive beta: log beta follows -log beta * (log10 KL - log10 kl_target)."""
    beta_init: float = 1e-6
    beta_learning_rate: float = 3e-4
    fixed_beta: float | None = None
    """Ablation: a constant KL weight instead of the adaptive one."""
    use_critic: bool = True
    """Train the latent critic Q(z, a); without it inference keeps the first prior sample."""
    critic_learning_rate: float = 3e-4
    n_candidates: int = 5
    """Prior samples per decision; the critic keeps the best (1 = HI without critic)."""
    label_candidates: int = 50
    """Teacher candidates per labeled state; the best is the habit's target a*."""
    label_stored: int = 20
    """Candidates (with their values) kept per state to train the critic."""
    label_target: str = "best"
    """What the habit imitates: "best", the teacher's highest-valued candidate a* (the paper);
    "rule", the candidate the teacher's own decision rule keeps (DQL's softmax draw: for a teacher
    whose critic's argmax picks its mistakes); or "mean", the mean of the ``label_stored``
    candidates: for a teacher that decides better by averaging its samples than by their values
    (DQL's ``selection: mean``)."""
    label_batch_size: int = 256
    max_states: int | None = None
    """Label a random subset of this many dataset states (recorded), for slow teachers."""
    label_seed: int = 0
    visit_rounds: int = 0
    """Rounds of labels on the states the habit itself visits in its task (DAgger; not in the
    Habi paper): 0 trains on dataset states only, as the paper does."""
    visit_every: int = 5000
    """Gradient steps between rounds: round r plays at step r * visit_every."""
    visit_episodes: int = 10
    """Episodes the habit plays per round; the teacher labels every state it decided in."""
    normalize_obs: bool = True

    def validate(self) -> None:
        super().validate()
        for name in (
            "latent_dim",
            "hidden_size",
            "decoder_layers",
            "batch_size",
            "n_candidates",
            "label_candidates",
            "label_stored",
            "label_batch_size",
            "visit_every",
            "visit_episodes",
        ):
            if getattr(self, name) < 1:
                raise ValueError(f"{name} must be >= 1, got {getattr(self, name)}")
        if self.label_target not in LABEL_TARGETS:
            raise ValueError(f"label_target must be one of {', '.join(LABEL_TARGETS)}, got {self.label_target!r}")
        if self.label_stored > self.label_candidates:
            raise ValueError(
                f"label_stored ({self.label_stored}) cannot exceed label_candidates ({self.label_candidates})"
            )
        if self.max_states is not None and self.max_states < 1:
            raise ValueError(f"max_states must be >= 1 or None, got {self.max_states}")
        if self.lr_decay_steps is not None and self.lr_decay_steps < 1:
            raise ValueError(f"lr_decay_steps must be >= 1 or None, got {self.lr_decay_steps}")
        if self.visit_rounds < 0:
            raise ValueError(f"visit_rounds must be >= 0, got {self.visit_rounds}")
        if self.fixed_beta is not None and self.fixed_beta < 0:
            raise ValueError(f"fixed_beta must be >= 0, got {self.fixed_beta}")


@dataclass(frozen=True)
class HISampler(SamplerSettings):
    """How an HI model decides. ``batch_precision``: the precision of large batches, "float32"
    (ONNX Runtime, decides as the PyTorch model does) or "bfloat16" (a PyTorch kernel, faster for
    large batches on CPUs with AMX; near-tied candidates may be chosen differently)."""

    algorithm: ClassVar[str] = "HI"
    choices: ClassVar[dict[str, tuple[str, ...]]] = {"batch_precision": BATCH_PRECISIONS}

    n_candidates: int
    batch_precision: str = "float32"
