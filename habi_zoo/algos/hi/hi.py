"""HI: Habitual Inference, the Habi paper's fast student of a slow DQL or DV teacher.

Stage 1 labels dataset states with the teacher (N=50 candidates, their values, the best a*).
Stage 2 trains a prior p(z|s), a posterior q(z|s,a*) and a decoder on
MSE(decoder(z_q), a*) + beta KL(q || p) with an adaptive beta, and a latent critic Q(z, a) on the
teacher's values. A decision samples N latents from the prior, decodes them and keeps the action
the critic likes best. Optionally (``visit_rounds``, not in the paper) the teacher also labels the
states the habit visits in its task, round by round, as DAgger does.
"""

from __future__ import annotations

import math
import os
from pathlib import Path
from typing import Any, ClassVar

import numpy as np
import torch
import torch.nn.functional as F
from torch import nn

from habi_zoo.algos import TEACHER_ALGORITHMS, load_model
from habi_zoo.algos.base import OfflineAlgorithm, SamplerSetting
from habi_zoo.algos.hi.config import HIConfig, HISampler
from habi_zoo.algos.hi.decider import HabitDecider, Scaling
from habi_zoo.algos.hi.inference import HabitKernel
from habi_zoo.algos.hi.labeling import (
    LabelingJob,
    Labels,
    Teacher,
    cache_key,
    default_cache_dir,
    label_states,
    select_states,
    teacher_fingerprint,
)
from habi_zoo.algos.hi.onnx_kernel import OnnxHabit
from habi_zoo.algos.hi.policies import HIPolicy
from habi_zoo.algos.hi.sharded_labeling import label_on_ray
from habi_zoo.algos.hi.visits import Visits, visited_states
from habi_zoo.common.noise import NoiseSource, NoiseStreams
from habi_zoo.common.optim import adam, anneal_learning_rates
from habi_zoo.envs.make_env import make_env


def load_teacher(teacher: Any, device: torch.device | str = "auto") -> Any:
    """A teacher object as given, or the DQL/DV checkpoint at a path or registry name."""
    if isinstance(teacher, Teacher):
        return teacher
    if isinstance(teacher, str | os.PathLike):
        return load_model(teacher, algorithms_allowed=TEACHER_ALGORITHMS, device=device)
    raise TypeError(
        f"teacher must implement propose(obs_batch, n) or be a checkpoint path, got {type(teacher).__name__}"
    )


class HI(OfflineAlgorithm):
    """Habitual Inference. Hyperparameters: :class:`~habi_zoo.algos.hi.config.HIConfig`.

    :param teacher: an object with ``propose(obs_batch, n)`` (a DQL or DV model), or a checkpoint path
    :param teacher_name: the teacher's registry name, recorded in the checkpoint
    :param label_cache: folder of the label cache (default ``~/.cache/habi-zoo/labels``); None disables it
    """

    algorithm_name: ClassVar[str] = "HI"
    config_class = HIConfig
    sampler_class = HISampler
    sampler: HISampler
    n_candidates = SamplerSetting[int]()
    batch_precision = SamplerSetting[str]()
    """Precision of batches of BFLOAT16_MIN_BATCH observations or more (:class:`HISampler`);
    smaller batches always decide in float32."""
    learns_from_teacher: ClassVar[bool] = True
    policy_aliases: ClassVar[dict[str, type[nn.Module]]] = {"MlpPolicy": HIPolicy}
    config: HIConfig
    policy: HIPolicy

    def __init__(
        self,
        policy: Any,
        dataset: Any,
        *,
        teacher: Any = None,
        teacher_name: str | None = None,
        label_cache: str | os.PathLike[str] | bool | None = True,
        **kwargs: Any,
    ) -> None:
        self.teacher: Any = None
        self.teacher_source: str | None = None
        if teacher is not None:
            self.set_teacher(teacher)
        self.labels: Labels | None = None
        self.visits: Visits | None = None
        """Labels of states the habit visited (``visit_rounds``), kept in the training state."""
        self.label_cache = default_cache_dir() if label_cache is True else (Path(label_cache) if label_cache else None)
        super().__init__(policy, dataset, **kwargs)
        if teacher_name is None and isinstance(teacher, str | os.PathLike):
            teacher_name = Path(teacher).stem  # a registry name, or a checkpoint file named after one
        self.teacher_name = teacher_name
        self.teacher_rule: dict[str, Any] | None = None
        """How the teacher chose the labels' best actions (set by :meth:`label`, saved in the checkpoint)."""
        if (
            self.teacher is not None
            and hasattr(self.teacher, "obs_dim")
            and self.dataset is not None
            and self.teacher.obs_dim != self.obs_dim
        ):
            raise ValueError(f"the teacher sees {self.teacher.obs_dim}-d observations, the dataset has {self.obs_dim}")

    def set_teacher(self, teacher: Any) -> None:
        """Attach a teacher (an object with ``propose``, or a DQL/DV checkpoint path or registry name),
        e.g. to a habit loaded from a checkpoint before it trains on."""
        self.teacher = load_teacher(teacher)
        self.teacher_source = str(teacher) if isinstance(teacher, str | os.PathLike) else None

    def _build(self) -> None:
        cfg = self.config
        self.policy = HIPolicy(
            self.obs_dim,
            self.act_dim,
            cfg.latent_dim,
            cfg.hidden_size,
            cfg.sigma_min,
            cfg.beta_init,
            cfg.decoder_layers,
        ).to(self.device)
        nets = self.policy
        self.optimizer = adam(
            [*nets.prior.parameters(), *nets.posterior.parameters(), *nets.decoder.parameters()], lr=cfg.learning_rate
        )
        self.critic_optimizer = adam(nets.critic.parameters(), lr=cfg.critic_learning_rate)
        self.beta_optimizer = adam([nets.log_beta], lr=cfg.beta_learning_rate)
        self.decider = HabitDecider(
            self.policy, self._generator, self.obs_dim, cfg.latent_dim, self._scaling(), self._to_action_units
        )
        self.decider.watch([self.optimizer, self.critic_optimizer, self.beta_optimizer])
        self._train: dict[str, torch.Tensor] | None = None

    # ---- stage 1 ----------------------------------------------------------------------------

    def labeling_job(self) -> LabelingJob:
        """What stage 1 labels: the dataset's states, the chosen rows, settings and cache folder."""
        cfg, data = self.config, self._require_dataset()
        if self.teacher is None:
            raise RuntimeError("HI needs a teacher to label its dataset: HI(policy, dataset, teacher=...)")
        transition_states = data.obs_index  # the states actions are taken in
        chosen = select_states(len(transition_states), cfg.max_states, cfg.label_seed)
        settings: dict[str, Any] = {
            "n": cfg.label_candidates,
            "stored": cfg.label_stored,
            "max_states": cfg.max_states,
            "seed": cfg.label_seed,
        }
        if self._label_choice() != "best":  # the caches of argmax labels keep their keys
            settings["choice"] = self._label_choice()
        key = cache_key(teacher_fingerprint(self.teacher), data.checksum, settings)
        return LabelingJob(
            data.observations,
            transition_states[chosen],
            cfg.label_candidates,
            cfg.label_stored,
            cfg.label_batch_size,
            self.label_cache / key if self.label_cache is not None and key is not None else None,
            cfg.label_seed,
            self._label_choice(),
        )

    def _label_choice(self) -> str:
        """Which teacher candidate is a state's a* (labeling's ``choice``)."""
        return "rule" if self.config.label_target == "rule" else "best"

    def label(self, progress: bool = True, workers: int | None = None, address: str | None = None) -> Labels:
        """Label the dataset's states with the teacher (cached and resumable); returns the labels.

        With ``workers`` or ``address`` the missing chunks are first labeled by Ray workers, each
        loading the teacher from its checkpoint, into the same cache the single process uses.
        """
        job = self.labeling_job()
        if workers is not None or address is not None:
            if self.teacher_source is None:
                raise ValueError("labeling on Ray needs the teacher as a checkpoint path or registry name")
            label_on_ray(job, self.teacher_source, workers, address)
        folder = job.folder
        settings = getattr(self.teacher, "_sampler_settings", None)
        self.teacher_rule = {
            "teacher_sampler": settings() if callable(settings) else None,
            "candidates": job.n_candidates,
            "best": "argmax of the teacher's values" if job.choice == "best" else "the teacher's own rule (choose)",
        }
        self.labels = label_states(
            self.teacher,
            job.states,
            job.state_index,
            job.n_candidates,
            job.n_stored,
            job.batch_size,
            folder.parent if folder is not None else None,
            folder.name if folder is not None else None,
            progress,
            seed=job.seed,
            choice=job.choice,
        )
        self._train = None
        return self.labels

    # ---- stage 2 ----------------------------------------------------------------------------

    def learn(
        self,
        total_timesteps: int,
        callback: Any = None,
        log_interval: int = 1000,
        tb_log_name: str | None = None,
        reset_num_timesteps: bool = True,
        progress_bar: bool = False,
    ) -> HI:
        """Label the dataset with the teacher if not done yet (stage 1), then train (stage 2)."""
        if self.labels is None:
            self.label(progress=progress_bar or self.verbose > 0)
        return super().learn(total_timesteps, callback, log_interval, tb_log_name, reset_num_timesteps, progress_bar)

    def _training_data(self) -> dict[str, torch.Tensor]:
        if self._train is None:
            labels = self.labels if self.labels is not None else self.label(progress=self.verbose > 0)
            data = self._require_dataset()

            def tensor(x: np.ndarray) -> torch.Tensor:
                return torch.as_tensor(np.ascontiguousarray(x), dtype=torch.float32, device=self.device)

            states, best = data.observations[labels.state_index], labels.best_actions
            candidates, values = labels.actions, labels.values
            if self.visits is not None and len(self.visits):
                visited = self.visits.labels
                states = np.concatenate([states, self.visits.states[visited.state_index]])
                best = np.concatenate([best, visited.best_actions])
                candidates = np.concatenate([candidates, visited.actions])
                values = np.concatenate([values, visited.values])
            if self.config.label_target == "mean":
                best = candidates.mean(axis=1)
            mean, std = float(values.mean()), max(float(values.std()), 1e-6)
            self._train = {
                "obs": tensor(self.obs_normalizer.normalize(states)),
                "best": tensor(self.scale_action(best)),
                "candidates": tensor(self.scale_action(candidates)),
                "values": tensor((values - mean) / std),  # the critic only ranks; standardize its targets
            }
        return self._train

    def visit_due(self) -> bool:
        """Whether a round of visited-state labels is due before the next gradient step."""
        cfg = self.config
        if cfg.visit_rounds == 0 or self.num_timesteps == 0 or self.num_timesteps % cfg.visit_every:
            return False
        done = self.visits.rounds if self.visits is not None else 0
        return done < min(cfg.visit_rounds, self.num_timesteps // cfg.visit_every)

    def visit(self) -> Visits:
        """One round: play ``visit_episodes`` episodes of the habit in its task's env, label every
        state it decided in with the teacher (``label_candidates`` each), add them to the training set.

        Round r's episodes reset with seeds ``label_seed + 10_000 r + i`` and decide with
        per-episode noise, so a round is reproducible and leaves the training generator alone.
        """
        cfg = self.config
        if self.teacher is None:
            raise RuntimeError("visit_rounds need the teacher: HI(policy, dataset, teacher=...)")
        if self.task_name is None:
            raise RuntimeError("visit_rounds need the dataset's task, to play the habit in its env")
        visits = self.visits or Visits.empty(self.obs_dim, self.act_dim, cfg.label_stored)
        number = visits.rounds + 1
        seeds = [cfg.label_seed + 10_000 * number + i for i in range(cfg.visit_episodes)]
        env = make_env(self.task_name)
        try:
            states = visited_states(self, env, seeds)
        finally:
            env.close()
        labels = label_states(
            self.teacher,
            states,
            np.arange(len(states)),
            cfg.label_candidates,
            cfg.label_stored,
            cfg.label_batch_size,
            None,
            None,
            progress=False,
            seed=cfg.label_seed + 1_000_000 * number,
            choice=self._label_choice(),
        )
        self.visits = visits.extended(states, labels)
        self._train = None
        return self.visits

    def resume_with(self, changes: dict[str, Any]) -> None:
        """As the base; a new ``visit_rounds`` must agree with the rounds played so far, so that the
        run goes on exactly as one given it from the start (round r plays before step r * visit_every + 1)."""
        config = self.config.resumed_with(changes)
        played = self.visits.rounds if self.visits is not None else 0
        slots = (self.num_timesteps - 1) // config.visit_every if self.num_timesteps else 0
        if min(config.visit_rounds, slots) != played:
            raise ValueError(
                f"visit_rounds={config.visit_rounds} cannot apply from step {self.num_timesteps}: a run given it "
                f"from the start would have played {min(config.visit_rounds, slots)} rounds by now, this one played "
                f"{played}. Start a new run with it: its first steps replay this one's"
            )
        self.config = config

    def train_step(self) -> dict[str, float]:
        if self.visit_due():
            self.visit()
        cfg, nets, data = self.config, self.policy, self._training_data()
        g = self._generator
        idx = torch.randint(0, data["obs"].shape[0], (cfg.batch_size,), device=self.device, generator=g)
        obs, best = data["obs"][idx], data["best"][idx]

        with self._autocast():
            prior_mu, prior_sigma = (x.float() for x in nets.prior(obs))
            post_mu, post_sigma = (x.float() for x in nets.posterior(torch.cat([obs, best], dim=-1)))
            z = post_mu + post_sigma * torch.randn(post_mu.shape, device=self.device, generator=g)
            recon = F.mse_loss(nets.decoder(z).float(), best)
        kl = (
            (
                torch.log(prior_sigma / post_sigma)
                + (post_sigma**2 + (post_mu - prior_mu) ** 2) / (2 * prior_sigma**2)
                - 0.5
            )
            .sum(dim=-1)
            .mean()
        )
        beta = torch.tensor(cfg.fixed_beta) if cfg.fixed_beta is not None else nets.log_beta.exp().detach()
        loss = recon + beta * kl
        if cfg.lr_decay_steps is not None:
            self._anneal_learning_rates()
        self.optimizer.zero_grad(set_to_none=True)
        loss.backward()
        self.optimizer.step()

        if cfg.fixed_beta is None:  # log beta grows while KL > target, shrinks while KL < target
            beta_loss = -nets.log_beta * (math.log10(max(kl.item(), 1e-12)) - math.log10(cfg.kl_target))
            self.beta_optimizer.zero_grad(set_to_none=True)
            beta_loss.backward()
            self.beta_optimizer.step()
        metrics = {"recon": recon.item(), "kl": kl.item(), "beta": float(beta)}
        if cfg.visit_rounds:
            metrics["visited_states"] = float(len(self.visits) if self.visits is not None else 0)

        if cfg.use_critic:
            k = data["candidates"].shape[1]
            pick = torch.randint(0, k, (cfg.batch_size,), device=self.device, generator=g)
            action, target = data["candidates"][idx, pick], data["values"][idx, pick]
            with torch.no_grad(), self._autocast():
                mu, sigma = (x.float() for x in nets.posterior(torch.cat([obs, action], dim=-1)))
                z_c = mu + sigma * torch.randn(mu.shape, device=self.device, generator=g)
            with self._autocast():
                critic_loss = F.mse_loss(nets.critic(z_c, action).float(), target)
            self.critic_optimizer.zero_grad(set_to_none=True)
            critic_loss.backward()
            self.critic_optimizer.step()
            metrics["critic"] = critic_loss.item()
        return metrics

    def _anneal_learning_rates(self) -> None:
        """The habit's and its critic's learning rates for step ``num_timesteps`` (``lr_decay_steps``)."""
        cfg = self.config
        rates = [(self.optimizer, cfg.learning_rate), (self.critic_optimizer, cfg.critic_learning_rate)]
        anneal_learning_rates(rates, self.num_timesteps, cfg.lr_decay_steps)

    # ---- inference --------------------------------------------------------------------------

    def set_random_seed(self, seed: int | None = None) -> None:
        super().set_random_seed(seed)
        if seed is not None and hasattr(self, "decider"):
            self.decider.drop_noise_block()

    def kernel(self) -> HabitKernel:
        """The PyTorch decision kernel in ``batch_precision``, rebuilt when the weights changed."""
        return self.decider.kernel(self.batch_precision)

    def onnx_habit(self) -> OnnxHabit:
        """The float32 ONNX Runtime kernel, re-exported when the weights or ``use_critic`` changed."""
        return self.decider.onnx(self.config.use_critic)

    def _scaling(self) -> Scaling:
        return (self.obs_normalizer.mean, self.obs_normalizer.std, self._act_low, self._act_high)

    def set_dataset(self, dataset: Any) -> None:
        super().set_dataset(dataset)
        if hasattr(self, "decider"):  # a later dataset: its normalizer goes into the graph
            self.decider.set_scaling(self._scaling())

    def _predict_normalized(self, obs: torch.Tensor, noise: NoiseSource) -> torch.Tensor:
        latents = noise.randn(self.n_candidates, self.config.latent_dim)
        return self.kernel().decide_torch(obs.cpu(), latents, self.config.use_critic)

    def _decide(self, batch: np.ndarray, deterministic: bool, noise: NoiseStreams | None) -> np.ndarray:
        """As :meth:`OfflineAlgorithm._decide`, through the :class:`HabitDecider`: float32 in ONNX
        Runtime, large batches in bfloat16 PyTorch with ``batch_precision="bfloat16"``; without
        streams or ``deterministic``, small batches slice the model generator's pre-drawn noise."""
        rows = batch.shape[0]
        source = None if noise is None and not deterministic else self._noise_source(rows, deterministic, noise)
        latents = self.decider.latents(rows, self.n_candidates, source)
        return self.decider.decide(batch, latents, self.config.use_critic, self.batch_precision)

    def warm_up(self, max_batch: int = 1) -> None:
        """Export the ONNX graphs of batches of 1 to ``max_batch`` observations (and build the
        bfloat16 kernel if chosen) now, not on the first decisions."""
        self.decider.warm_up(max_batch, self.n_candidates, self.config.use_critic, self.batch_precision)

    def sample_actions(self, obs_batch: np.ndarray, n: int) -> tuple[np.ndarray, np.ndarray]:
        """The habit's action distribution, shaped like a teacher's ``propose``: flat observations
        (B, obs_dim) -> n decoded prior samples per state (B, n, act_dim) in action units and their
        latent-critic values (B, n). These are the candidates ``predict`` chooses among."""
        normalized = self._teacher_batch(obs_batch).cpu()
        noise = torch.randn((normalized.shape[0], n, self.config.latent_dim), generator=self._generator)
        with torch.inference_mode():
            z, scaled = self.policy.habitual_actions(normalized, noise)
            values = self.policy.critic(z, scaled) if self.config.use_critic else torch.zeros(z.shape[:2])
        return self.unscale_action(scaled.numpy()), values.numpy()

    def _training_tensors(self) -> dict[str, torch.Tensor]:
        return self.visits.to_tensors() if self.visits is not None else {}

    def _restore_training_tensors(self, tensors: dict[str, torch.Tensor]) -> None:
        self.visits = Visits.from_tensors(tensors) if tensors else None
        self._train = None

    def _extra_checkpoint_fields(self) -> dict[str, Any]:
        return {"teacher_rule": self.teacher_rule}

    def _restore_extra_fields(self, extra: dict[str, Any]) -> None:
        self.teacher_rule = extra.get("teacher_rule")
