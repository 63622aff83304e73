"""Diffusion-QL (Wang, Hunt & Zhou, ICLR 2023, https://arxiv.org/abs/2208.06193).

A diffusion policy (T=5 VP-DDPM over actions, conditioned on the state) trained with the
behaviour-cloning diffusion loss plus a Q-maximization term backpropagated through the whole
reverse chain, and twin Q critics with Polyak targets. At inference N candidate actions are
sampled and the critic picks one.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any, ClassVar

import numpy as np
import torch
import torch.nn.functional as F
from torch import nn

from habi_zoo.algos.base import OfflineAlgorithm, SamplerSetting
from habi_zoo.algos.dql.config import DQLConfig, DQLSampler
from habi_zoo.algos.dql.inference import DecisionKernel
from habi_zoo.algos.dql.policies import DQLPolicy
from habi_zoo.common.checkpoint import CheckpointError
from habi_zoo.common.ema import ema_update, frozen_weights, hard_update, polyak_update
from habi_zoo.common.noise import NoiseSource, SharedStream
from habi_zoo.common.optim import adam, anneal_learning_rates
from habi_zoo.diffusion.sampler import ddpm_sample, epsilon_loss
from habi_zoo.diffusion.schedules import DiscreteSchedule


class DQL(OfflineAlgorithm):
    """Diffusion-QL. Hyperparameters: :class:`~habi_zoo.algos.dql.config.DQLConfig`.

    Also a teacher for HI: :meth:`propose` returns N candidate actions per state with their values.
    """

    algorithm_name: ClassVar[str] = "DQL"
    config_class = DQLConfig
    sampler_class = DQLSampler
    sampler: DQLSampler
    n_candidates = SamplerSetting[int]()
    selection = SamplerSetting[str]()
    temperature = SamplerSetting[float]()
    inference_actor = SamplerSetting[str]()
    policy_aliases: ClassVar[dict[str, type[nn.Module]]] = {"MlpPolicy": DQLPolicy}
    config: DQLConfig
    policy: DQLPolicy

    def _build(self) -> None:
        cfg = self.config
        self.policy = DQLPolicy(
            self.obs_dim, self.act_dim, cfg.hidden_sizes, cfg.critic_hidden_sizes, cfg.time_embedding_dim
        ).to(self.device)
        self.schedule = DiscreteSchedule.named(cfg.beta_schedule, cfg.n_diffusion_steps).to(self.device)
        self.actor_optimizer = adam(self.policy.actor.parameters(), lr=cfg.learning_rate)
        self.critic_optimizer = adam(self.policy.critic.parameters(), lr=cfg.critic_learning_rate)
        self._train_tensors: dict[str, torch.Tensor] | None = None
        self._kernel = DecisionKernel(self.policy, self.schedule, self.act_dim)

    # ---- training ---------------------------------------------------------------------------

    def _tensors(self) -> dict[str, torch.Tensor]:
        """The dataset as normalized torch tensors, made once per dataset."""
        if self._train_tensors is None:
            data = self._require_dataset()
            batch = data.transitions()
            rewards = _shape_rewards(batch.rewards, self.config.reward_mode)

            def tensor(x: np.ndarray) -> torch.Tensor:
                return torch.as_tensor(np.ascontiguousarray(x), dtype=torch.float32, device=self.device)

            self._train_tensors = {
                "obs": tensor(self.obs_normalizer.normalize(batch.observations)),
                "actions": tensor(self.scale_action(batch.actions)),
                "rewards": tensor(rewards),
                "next_obs": tensor(self.obs_normalizer.normalize(batch.next_observations)),
                "not_done": tensor(1.0 - _ends(batch.terminals, batch.rewards, self.config.reward_terminals)),
            }
        return self._train_tensors

    def set_dataset(self, dataset: Any) -> None:
        super().set_dataset(dataset)
        self._train_tensors = None

    def _sample_actions(self, actor: nn.Module, obs: torch.Tensor) -> torch.Tensor:
        return ddpm_sample(actor, self.schedule, obs, self.act_dim, clip=1.0, generator=self._generator)

    def train_step(self) -> dict[str, float]:
        cfg, nets, data = self.config, self.policy, self._tensors()
        if cfg.lr_decay_steps is not None:
            rates = [(self.actor_optimizer, cfg.learning_rate), (self.critic_optimizer, cfg.critic_learning_rate)]
            anneal_learning_rates(rates, self.num_timesteps, cfg.lr_decay_steps)
        idx = torch.randint(0, data["obs"].shape[0], (cfg.batch_size,), device=self.device, generator=self._generator)
        obs, actions, rewards = data["obs"][idx], data["actions"][idx], data["rewards"][idx]
        next_obs, not_done = data["next_obs"][idx], data["not_done"][idx]

        # ---- critic: r + gamma * min(Q1', Q2')(s', a'), a' from the EMA actor
        with torch.no_grad(), self._autocast():
            if cfg.max_q_backup:
                k = cfg.n_backup_samples
                repeated = next_obs.repeat_interleave(k, dim=0)
                q1_next, q2_next = nets.critic_target(repeated, self._sample_actions(nets.actor_ema, repeated))
                target_q = torch.minimum(q1_next.view(-1, k).max(1).values, q2_next.view(-1, k).max(1).values)
            else:
                target_q = nets.critic_target.q_min(next_obs, self._sample_actions(nets.actor_ema, next_obs))
            target = rewards + not_done * cfg.gamma * target_q.float()
        with self._autocast():
            q1, q2 = nets.critic(obs, actions)
        critic_loss = F.mse_loss(q1.float(), target) + F.mse_loss(q2.float(), target)
        self.critic_optimizer.zero_grad(set_to_none=True)
        critic_loss.backward()
        self._clip(nets.critic)
        self.critic_optimizer.step()

        # ---- actor: diffusion BC loss + eta * normalized Q of actions from the full reverse chain.
        # The critic's weights are frozen meanwhile: the actor loss needs gradients through the
        # critic's input only, and the critic's own would be discarded at its next zero_grad.
        with frozen_weights(nets.critic):
            with self._autocast():
                bc_loss = epsilon_loss(nets.actor, self.schedule, actions, obs, generator=self._generator)
                new_actions = self._sample_actions(nets.actor, obs)
                q1_new, q2_new = nets.critic(obs, new_actions)
            q1_new, q2_new = q1_new.float(), q2_new.float()
            coin = torch.rand((), device=self.device, generator=self._generator) < 0.5
            q_loss = (
                -q1_new.mean() / q2_new.abs().mean().detach() if coin else -q2_new.mean() / q1_new.abs().mean().detach()
            )
            actor_loss = bc_loss.float() + cfg.eta * q_loss
            self.actor_optimizer.zero_grad(set_to_none=True)
            actor_loss.backward()
        self._clip(nets.actor)
        self.actor_optimizer.step()

        # ---- targets
        step = self.num_timesteps + 1
        if step % cfg.ema_every == 0:
            if step < cfg.ema_start:
                hard_update(nets.actor_ema, nets.actor)
            else:
                ema_update(nets.actor_ema, nets.actor, cfg.ema_decay)
        polyak_update(nets.critic_target, nets.critic, cfg.tau)
        return {
            "critic_loss": critic_loss.item(),
            "actor_loss": actor_loss.item(),
            "bc_loss": bc_loss.item(),
            "q_loss": q_loss.item(),
            "q_mean": q1.detach().float().mean().item(),
        }

    def _clip(self, module: nn.Module) -> None:
        if self.config.grad_norm > 0:
            nn.utils.clip_grad_norm_(module.parameters(), self.config.grad_norm)

    # ---- inference --------------------------------------------------------------------------

    def _inference_actor(self) -> nn.Module:
        return self.policy.actor_ema if self.inference_actor == "ema" else self.policy.actor

    def inference_parts(self) -> tuple[str, ...]:
        """The inference actor and the target critic, whose min-Q picks among the candidates."""
        return ("actor_ema" if self.inference_actor == "ema" else "actor", "critic_target")

    def _restore_omitted(self, omitted: Sequence[str]) -> None:
        """Each omitted network from its kept twin: actor and EMA actor, critic and target critic."""
        twins = {"actor": "actor_ema", "actor_ema": "actor", "critic": "critic_target", "critic_target": "critic"}
        for part in omitted:
            if part not in twins or twins[part] in omitted:
                raise CheckpointError(f"a DQL checkpoint cannot omit {part!r} and its twin: one is needed to act")
            hard_update(getattr(self.policy, part), getattr(self.policy, twins[part]))

    def _candidates(self, obs: torch.Tensor, n: int, noise: NoiseSource) -> tuple[torch.Tensor, torch.Tensor]:
        """Normalized obs (B, obs_dim) -> actions in [-1, 1] (B, n, act_dim) and values (B, n)."""
        return self._kernel(self._inference_actor(), obs, n, noise)  # type: ignore[arg-type]

    def _predict_normalized(self, obs: torch.Tensor, noise: NoiseSource) -> torch.Tensor:
        """The decision rule of the sampler settings: ``n_candidates`` actions from the
        ``inference_actor``, one kept by ``selection`` (softmax over the target critic's min-Q at
        ``temperature``, drawn from ``noise``; or the argmax), or their mean. The critic runs only
        where it chooses."""
        if self.selection == "mean" or self.n_candidates == 1:
            actions = self._kernel.sample(self._inference_actor(), obs, self.n_candidates, noise)  # type: ignore[arg-type]
            return actions.mean(dim=1)
        actions, values = self._candidates(obs, self.n_candidates, noise)
        choice = self._choice(values, noise)
        return actions[torch.arange(actions.shape[0], device=actions.device), choice]

    def _choice(self, values: torch.Tensor, noise: NoiseSource) -> torch.Tensor:
        """Values (B, n) -> the index (B,) that ``selection`` keeps: the argmax, or a draw from
        softmax(values / temperature)."""
        if self.selection == "argmax":
            return values.argmax(dim=1)
        return noise.categorical(torch.softmax(values / self.temperature, dim=1))

    def propose(self, obs_batch: np.ndarray, n: int) -> tuple[np.ndarray, np.ndarray]:
        """The teacher interface: flat observations (B, obs_dim) in observation units ->
        candidate actions (B, n, act_dim) in action units and their values min(Q1', Q2') (B, n),
        sampled from the ``inference_actor`` with the model's generator."""
        with torch.inference_mode():
            normalized = self._teacher_batch(obs_batch)
            actions, values = self._candidates(normalized, n, SharedStream(self._generator, normalized.shape[0]))
        return self.unscale_action(actions.cpu().numpy()), values.cpu().numpy()

    def choose(self, values: np.ndarray) -> np.ndarray:
        """The teacher interface's decision rule: the values (B, n) of :meth:`propose`'s candidates
        -> the index (B,) of the one this model's ``selection`` keeps, drawn with its generator.
        The rule chooses among the first ``n_candidates`` of them, as many as a decision samples
        (the candidates are independent draws): a one-sample model keeps the first, whatever the
        critic says. The mean rule keeps none of them (HI's ``label_target: mean`` imitates it)."""
        if self.selection == "mean":
            raise ValueError(
                "this DQL teacher decides by the mean of its candidates (selection: mean), not by one of them: "
                "habitize it with label_target=mean"
            )
        scores = torch.as_tensor(np.asarray(values, dtype=np.float32), device=self._generator.device)
        if scores.ndim != 2:
            raise ValueError(f"choose() expects values of shape (B, n), got {tuple(scores.shape)}")
        scores = scores[:, : self.n_candidates]
        return self._choice(scores, SharedStream(self._generator, scores.shape[0])).cpu().numpy()

    def action_values(self, obs_batch: np.ndarray, actions: np.ndarray) -> np.ndarray:
        """The target critic's min(Q1', Q2') of given actions: flat observations (B, obs_dim) and
        actions (B, n, act_dim), both in their units -> values (B, n), as :meth:`propose` scores
        its own candidates (e.g. to rank another policy's candidates, as the Habi release does)."""
        acts = np.asarray(actions, dtype=np.float32)
        if acts.ndim != 3 or acts.shape[0] != len(obs_batch) or acts.shape[2] != self.act_dim:
            raise ValueError(
                f"action_values() expects actions of shape ({len(obs_batch)}, n, {self.act_dim}), got {acts.shape}"
            )
        batch, n = acts.shape[:2]
        with torch.inference_mode():
            obs = self._teacher_batch(obs_batch).repeat_interleave(n, dim=0)
            scaled = torch.from_numpy(self.scale_action(acts.reshape(batch * n, -1))).to(obs)
            values = self.policy.critic_target.q_min(obs, scaled)
        return values.reshape(batch, n).cpu().numpy()


def _ends(terminals: np.ndarray, rewards: np.ndarray, reward_terminals: bool) -> np.ndarray:
    """(N,) float32: 1 where a transition does not bootstrap. Timeouts bootstrap."""
    ends = terminals | (rewards > 0) if reward_terminals else terminals
    return ends.astype(np.float32)


def _shape_rewards(rewards: np.ndarray, mode: str) -> np.ndarray:
    if mode == "cql_antmaze":
        return (rewards - 0.5) * 4.0
    if mode == "minus_one":
        return rewards - 1.0
    if mode == "standardize":
        return (rewards - rewards.mean()) / max(float(rewards.std()), 1e-6)
    return rewards
