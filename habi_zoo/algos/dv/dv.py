"""DV: Diffusion Veteran, the diffusion planner the Habi paper habitizes on maze2d and kitchen.

A DiT plans H future states ``stride`` env steps apart, with the first token inpainted to the
current state (continuous VP schedule, epsilon prediction, 20-step DDIM, EMA weights). N plans
are sampled per decision and scored by a horizon critic (or the sum of a state value over the
plan); a small diffusion inverse-dynamics model turns (s_t, best plan's next token) into the
action. It replans at every step.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any, ClassVar

import numpy as np
import torch
import torch.nn.functional as F
from torch import nn

from habi_zoo.algos.base import OfflineAlgorithm, SamplerSetting
from habi_zoo.algos.dv.config import DVConfig, DVSampler
from habi_zoo.algos.dv.returns import returns_to_go, shaped_rewards
from habi_zoo.common.checkpoint import CheckpointError
from habi_zoo.common.ema import ema_update, frozen_copy, hard_update, polyak_update
from habi_zoo.common.noise import NoiseSource, SharedStream
from habi_zoo.common.optim import adam, adamw
from habi_zoo.common.precision import native_bf16
from habi_zoo.diffusion.sampler import ddpm_sample, epsilon_loss
from habi_zoo.diffusion.schedules import ContinuousVP, DiscreteSchedule
from habi_zoo.diffusion.solvers import continuous_epsilon_loss, ddim_sample
from habi_zoo.nn.batch_invariance import pad_rows
from habi_zoo.nn.critics import HorizonCritic, StateValue
from habi_zoo.nn.dit import DiT1d
from habi_zoo.nn.noise_net import NoiseNet


class DVPolicy(nn.Module):
    """Every DV network in one module: planner (+EMA), critic, inverse dynamics (+EMA), value (+target)."""

    def __init__(self, obs_dim: int, act_dim: int, cfg: DVConfig) -> None:
        super().__init__()
        self.planner = DiT1d(obs_dim, cfg.horizon, cfg.d_model, cfg.depth, cfg.n_heads, cfg.time_dim)
        self.planner_ema = frozen_copy(self.planner)
        self.invdyn = NoiseNet(2 * obs_dim, act_dim, cfg.invdyn_hidden_sizes, cfg.invdyn_time_dim)
        self.invdyn_ema = frozen_copy(self.invdyn)
        self.critic: nn.Module
        if cfg.value_mode == "horizon_critic":
            self.critic = HorizonCritic(obs_dim, cfg.horizon, cfg.d_model, cfg.critic_depth, cfg.n_heads)
        else:
            self.critic = StateValue(obs_dim)
            self.critic_target = frozen_copy(self.critic)


class DV(OfflineAlgorithm):
    """Diffusion Veteran. Hyperparameters: :class:`~habi_zoo.algos.dv.config.DVConfig`."""

    algorithm_name: ClassVar[str] = "DV"
    config_class = DVConfig
    sampler_class = DVSampler
    sampler: DVSampler
    n_candidates = SamplerSetting[int]()
    sampling_steps = SamplerSetting[int]()
    policy_aliases: ClassVar[dict[str, type[nn.Module]]] = {"MlpPolicy": DVPolicy}
    config: DVConfig
    policy: DVPolicy

    def _build(self) -> None:
        cfg = self.config
        self.policy = DVPolicy(self.obs_dim, self.act_dim, cfg).to(self.device)
        self.schedule = ContinuousVP()
        self.invdyn_schedule = DiscreteSchedule.named(cfg.invdyn_schedule, cfg.invdyn_steps).to(self.device)
        nets = self.policy
        self.planner_optimizer = adamw(nets.planner.parameters(), lr=cfg.learning_rate, weight_decay=cfg.weight_decay)
        self.critic_optimizer = adam(nets.critic.parameters(), lr=cfg.critic_learning_rate)
        self.invdyn_optimizer = adamw(
            nets.invdyn.parameters(), lr=cfg.invdyn_learning_rate, weight_decay=cfg.invdyn_weight_decay
        )
        mask = torch.zeros(1, cfg.horizon, 1, dtype=torch.bool, device=self.device)
        mask[:, 0] = True
        self._first_token = mask
        self._train: dict[str, Any] | None = None
        self._bf16_planner: DiT1d | None = None
        self._bf16_planner_step = -1

    def set_dataset(self, dataset: Any) -> None:
        super().set_dataset(dataset)
        self._train = None

    # ---- training data ----------------------------------------------------------------------

    def _training_data(self) -> dict[str, Any]:
        """Normalized states, plan windows with their critic targets, and inverse-dynamics pairs."""
        if self._train is None:
            cfg, data = self.config, self._require_dataset()

            def tensor(x: np.ndarray, dtype: torch.dtype = torch.float32) -> torch.Tensor:
                return torch.as_tensor(np.ascontiguousarray(x), dtype=dtype, device=self.device)

            rewards = shaped_rewards(data.rewards, data.terminals, cfg.return_mode)
            rtg = returns_to_go(rewards, data.episode_lengths, cfg.gamma)
            lo, hi = float(rtg.min()), float(rtg.max())
            windows = data.windows(cfg.horizon, cfg.stride, pad=cfg.pad_windows)
            if len(windows) == 0:
                raise ValueError(
                    f"no episode of {data.dataset_id!r} is long enough for a full window of "
                    f"{cfg.horizon} x {cfg.stride} steps; use pad_windows=True"
                )
            pairs = data.windows(2, cfg.stride, pad=True)
            all_rows = np.arange(len(pairs))
            self._train = {
                "states": tensor(self.obs_normalizer.normalize(data.observations)),
                "window_index": tensor(windows.state_indices(np.arange(len(windows))), torch.long),
                # the critic regresses the min-max normalized return-to-go of the window start, in [-1, 1]
                "window_value": tensor(2 * (rtg[windows.transition_index] - lo) / max(hi - lo, 1e-8) - 1),
                "pair_index": tensor(pairs.state_indices(all_rows), torch.long),
                "pair_action": tensor(self.scale_action(data.actions[pairs.transition_index])),
                "rewards": tensor(rewards),
                "obs_index": tensor(data.obs_index, torch.long),
                "not_done": tensor(1.0 - data.terminals.astype(np.float32)),
            }
        return self._train

    def _invdyn_condition(self, state: torch.Tensor, target: torch.Tensor) -> torch.Tensor:
        """[s_t, s_target] with the target's xy relative to s_t when ``rebase_xy``: (B, 2 obs_dim)."""
        if self.config.rebase_xy:
            target = torch.cat([target[:, :2] - state[:, :2], target[:, 2:]], dim=1)
        return torch.cat([state, target], dim=1)

    def train_step(self) -> dict[str, float]:
        cfg, nets, data = self.config, self.policy, self._training_data()
        g = self._generator
        rows = torch.randint(0, data["window_index"].shape[0], (cfg.batch_size,), device=self.device, generator=g)
        windows = data["states"][data["window_index"][rows]]  # (B, H, obs_dim)
        metrics: dict[str, float] = {}

        with self._autocast():
            planner_loss = continuous_epsilon_loss(nets.planner, self.schedule, windows, self._first_token, generator=g)
        self.planner_optimizer.zero_grad(set_to_none=True)
        planner_loss.backward()
        self.planner_optimizer.step()
        metrics["planner_loss"] = planner_loss.item()

        if cfg.value_mode == "horizon_critic":
            with self._autocast():
                values = nets.critic(windows)
            critic_loss = F.mse_loss(values.float(), data["window_value"][rows])
        else:
            critic_loss = self._state_value_loss(data)
        self.critic_optimizer.zero_grad(set_to_none=True)
        critic_loss.backward()
        self.critic_optimizer.step()
        metrics["critic_loss"] = critic_loss.item()

        pairs = torch.randint(0, data["pair_index"].shape[0], (cfg.batch_size,), device=self.device, generator=g)
        states = data["states"][data["pair_index"][pairs]]  # (B, 2, obs_dim)
        cond = self._invdyn_condition(states[:, 0], states[:, 1])
        with self._autocast():
            invdyn_loss = epsilon_loss(
                nets.invdyn, self.invdyn_schedule, data["pair_action"][pairs], cond, generator=g
            ).float()
        self.invdyn_optimizer.zero_grad(set_to_none=True)
        invdyn_loss.backward()
        self.invdyn_optimizer.step()
        metrics["invdyn_loss"] = invdyn_loss.item()

        step = self.num_timesteps + 1
        for ema, online, decay in (
            (nets.planner_ema, nets.planner, cfg.ema_decay),
            (nets.invdyn_ema, nets.invdyn, cfg.invdyn_ema_decay),
        ):
            if step < cfg.ema_start:
                hard_update(ema, online)
            else:
                ema_update(ema, online, decay)
        if cfg.value_mode == "state_value":
            polyak_update(nets.critic_target, nets.critic, cfg.value_tau)
        return metrics

    def _state_value_loss(self, data: dict[str, Any]) -> torch.Tensor:
        """TD on dataset transitions: V(s) <- r + gamma (1 - d) V_target(s')."""
        cfg, nets = self.config, self.policy
        idx = torch.randint(
            0, data["rewards"].shape[0], (cfg.batch_size,), device=self.device, generator=self._generator
        )
        state_idx = data["obs_index"][idx]
        with torch.no_grad(), self._autocast():
            next_value = nets.critic_target(data["states"][state_idx + 1]).float()
        target = data["rewards"][idx] + cfg.gamma * data["not_done"][idx] * next_value
        with self._autocast():
            value = nets.critic(data["states"][state_idx])
        return F.mse_loss(value.float(), target)

    # ---- inference --------------------------------------------------------------------------

    def _inference_planner(self) -> Callable[[torch.Tensor, torch.Tensor], torch.Tensor]:
        """The EMA planner as an eps model; with ``bf16_inference`` on a device that multiplies
        bfloat16 natively, a cached bfloat16 copy.

        The copy's time embedding stays float32: its Fourier angles (up to ~100 rad) would lose
        their phase in bfloat16. State arithmetic of the sampler stays float32 throughout.
        """
        ema = self.policy.planner_ema
        if not (self.config.bf16_inference and native_bf16(self.device)):
            return ema
        if self._bf16_planner is None or self._bf16_planner_step != self.num_timesteps:
            copy_ = frozen_copy(ema).to(torch.bfloat16)
            copy_.time = frozen_copy(ema.time)
            self._bf16_planner, self._bf16_planner_step = copy_, self.num_timesteps
        planner = self._bf16_planner
        return lambda x, t: planner(x.to(torch.bfloat16), t).float()

    def warm_up(self, max_batch: int = 1) -> None:
        self._inference_planner()

    def _sample_plans(self, obs: torch.Tensor, n: int, noise: NoiseSource) -> torch.Tensor:
        """Normalized obs (B, obs_dim) -> normalized plans (B, n, H, obs_dim), token 0 = obs; row b's
        initial noise (n, H, obs_dim) is drawn from ``noise``."""
        cfg = self.config
        fixed = obs.repeat_interleave(n, dim=0)[:, None, :]
        shape = (fixed.shape[0], cfg.horizon, self.obs_dim)
        plans = ddim_sample(
            self._inference_planner(),
            self.schedule,
            shape,
            self.sampling_steps,
            fixed=fixed,
            mask=self._first_token,
            temperature=cfg.temperature,
            device=self.device,
            noise=noise.randn(n, cfg.horizon, self.obs_dim, device=self.device).view(shape),
        )
        return plans.view(obs.shape[0], n, cfg.horizon, self.obs_dim)

    def _plan_values(self, plans: torch.Tensor) -> torch.Tensor:
        """(B, n, H, obs_dim) -> (B, n): the horizon critic, or V summed over tokens 1..H-1."""
        b, n, h, d = plans.shape
        flat = plans.reshape(b * n, h, d)
        values = (
            self.policy.critic(flat)
            if self.config.value_mode == "horizon_critic"
            else self.policy.critic(flat[:, 1:]).sum(dim=1)
        )
        return values.view(b, n)

    def _actions_towards(self, states: torch.Tensor, targets: torch.Tensor, noise: NoiseSource) -> torch.Tensor:
        """Inverse dynamics: (M, obs_dim) states and next plan tokens -> actions in [-1, 1] (M, act_dim);
        row m's chain noise (steps, act_dim) is drawn from ``noise`` (M rows)."""
        cfg = self.config
        # padded to MIN_ROWS rows, so that a row's action does not depend on the batch
        chain_noise = pad_rows(noise.randn(cfg.invdyn_steps, self.act_dim, device=self.device))
        chain_noise = chain_noise.transpose(0, 1).contiguous()
        chain_noise[-1] *= cfg.invdyn_temperature  # the temperature scales only the initial sample
        actions = ddpm_sample(
            self.policy.invdyn_ema,
            self.invdyn_schedule,
            pad_rows(self._invdyn_condition(states, targets)),
            self.act_dim,
            clip=1.0,
            noise=chain_noise,
        )
        return actions[: states.shape[0]]

    def inference_parts(self) -> tuple[str, ...]:
        """The EMA planner and inverse dynamics, and the critic that picks a plan."""
        return ("planner_ema", "invdyn_ema", "critic")

    def _restore_omitted(self, omitted: Sequence[str]) -> None:
        """The online planner and inverse dynamics from their EMA copies."""
        for part in omitted:
            if part not in ("planner", "invdyn"):
                raise CheckpointError(f"a DV checkpoint cannot omit {part!r}: it is needed to act")
            hard_update(getattr(self.policy, part), getattr(self.policy, f"{part}_ema"))

    def _predict_normalized(self, obs: torch.Tensor, noise: NoiseSource) -> torch.Tensor:
        plans = self._sample_plans(obs, self.n_candidates, noise)
        best = self._plan_values(plans).argmax(dim=1)
        targets = plans[torch.arange(obs.shape[0], device=obs.device), best, 1]
        return self._actions_towards(obs, targets, noise)

    def plan(self, observation: Any, n_candidates: int | None = None) -> np.ndarray:
        """Sampled plans in observation units: (N, H, obs_dim) for one observation, (B, N, H, obs_dim) for a batch.

        Token 0 of every plan is the (flattened) observation itself.
        """
        batch, single = self.adapter.to_batch(observation)
        n = n_candidates or self.n_candidates
        with torch.inference_mode():
            normalized = torch.from_numpy(self.obs_normalizer.normalize(batch)).to(self.device)
            plans = self._sample_plans(normalized, n, SharedStream(self._generator, normalized.shape[0]))
        out = self.obs_normalizer.unnormalize(plans.cpu().numpy())
        return out[0] if single else out

    def _valued_plans(self, obs_batch: np.ndarray, n: int) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """Flat observations (B, obs_dim) -> normalized (B, obs_dim), n sampled plans (B, n, H, obs_dim)
        from the model's own stream, and their values (B, n)."""
        normalized = self._teacher_batch(obs_batch)
        plans = self._sample_plans(normalized, n, SharedStream(self._generator, normalized.shape[0]))
        return normalized, plans, self._plan_values(plans)

    def best_plans(self, obs_batch: np.ndarray, n: int) -> tuple[np.ndarray, np.ndarray]:
        """The plan the critic ranks first among ``n`` sampled ones, per flat observation: plans
        (B, H, obs_dim) in observation units (token 0 is the observation) and their values (B,)."""
        with torch.inference_mode():
            normalized, plans, values = self._valued_plans(obs_batch, n)
            best = values.argmax(dim=1)
            rows = torch.arange(normalized.shape[0], device=normalized.device)
            chosen, chosen_values = plans[rows, best], values[rows, best]
        return self.obs_normalizer.unnormalize(chosen.cpu().numpy()), chosen_values.cpu().numpy()

    def propose(self, obs_batch: np.ndarray, n: int) -> tuple[np.ndarray, np.ndarray]:
        """The teacher interface: flat observations (B, obs_dim) -> actions (B, n, act_dim) toward each
        of n sampled plans, in action units, and the plans' values (B, n)."""
        with torch.inference_mode():
            normalized, plans, values = self._valued_plans(obs_batch, n)
            states = normalized.repeat_interleave(n, dim=0)
            actions = self._actions_towards(
                states, plans[:, :, 1].reshape(-1, self.obs_dim), SharedStream(self._generator, states.shape[0])
            )
        batch = normalized.shape[0]
        return self.unscale_action(actions.view(batch, n, self.act_dim).cpu().numpy()), values.cpu().numpy()
