"""OfflineAlgorithm: the Stable-Baselines3 base of DQL, DV and HI, for learning from a fixed dataset.

It keeps what SB3 users rely on - ``learn()`` with SB3 callbacks, logger and progress bar,
``predict()``, ``set_random_seed``, ``evaluate_policy`` - and replaces what does not fit
offline RL: spaces come from the dataset, a timestep is one gradient step, and checkpoints are
the pickle-free zip of :mod:`habi_zoo.common.checkpoint`.
"""

from __future__ import annotations

import dataclasses
import os
import sys
import time
from abc import abstractmethod
from collections.abc import Sequence
from pathlib import Path
from typing import Any, ClassVar, Generic, Self, TypeVar, overload

import numpy as np
import torch
from gymnasium import spaces
from minari.serialization import deserialize_space, serialize_space
from stable_baselines3.common import utils as sb3_utils
from stable_baselines3.common.base_class import BaseAlgorithm
from stable_baselines3.common.callbacks import (
    BaseCallback,
    CallbackList,
    ConvertCallback,
    ProgressBarCallback,
)
from stable_baselines3.common.type_aliases import MaybeCallback
from torch import nn

from habi_zoo.algos import algorithm_key
from habi_zoo.algos.hyperparams import load_hyperparams, split_zoo_keys
from habi_zoo.algos.observations import ObservationAdapter
from habi_zoo.common.checkpoint import (
    CheckpointError,
    CheckpointHeader,
    DatasetRecord,
    load_state_strict,
    read_checkpoint,
    write_checkpoint,
)
from habi_zoo.common.config import AlgoConfig, SamplerSettings
from habi_zoo.common.noise import FixedStream, NoiseSource, NoiseStreams, SharedStream
from habi_zoo.common.normalization import GaussianNormalizer
from habi_zoo.common.precision import training_autocast, warn_if_emulated
from habi_zoo.common.training_state import load_training_state, save_training_state
from habi_zoo.data.dataset import OfflineDataset, load_dataset
from habi_zoo.envs import make_env
from habi_zoo.registry import resolve

T = TypeVar("T")


class SamplerSetting(Generic[T]):
    """A model attribute that is one field of ``model.sampler`` (e.g. ``model.n_candidates``):
    reading it reads the field; setting it replaces the frozen settings through their validation."""

    def __set_name__(self, owner: type, name: str) -> None:
        self.name = name

    @overload
    def __get__(self, model: None, owner: type) -> SamplerSetting[T]: ...
    @overload
    def __get__(self, model: OfflineAlgorithm, owner: type) -> T: ...
    def __get__(self, model: OfflineAlgorithm | None, owner: type) -> T | SamplerSetting[T]:
        if model is None:
            return self
        value: T = getattr(model.sampler, self.name)
        return value

    def __set__(self, model: OfflineAlgorithm, value: T) -> None:
        model._apply_sampler_settings({self.name: value})


class GradientStepProgressBar(ProgressBarCallback):
    """SB3's progress bar, counting one gradient step per call (there is no training env)."""

    def _on_step(self) -> bool:
        self.pbar.update(1)
        return True


class OfflineAlgorithm(BaseAlgorithm):
    """Base of the offline algorithms.

    :param policy: ``"MlpPolicy"``, the Stable-Baselines3 signature's alias: each algorithm has one
        policy, built from its hyperparameters, and any other name is a ValueError
    :param dataset: a task name (``"maze2d-umaze"``), a Minari dataset id, or an OfflineDataset
    :param env: optional evaluation env, only used by evaluation callbacks
    :param device: ``"auto"``, ``"cpu"`` or ``"cuda"``
    :param seed: seeds training (batches, noise) and the sampler used by ``predict()``
    :param hyperparams: fields of the algorithm's config dataclass; unknown keys are an error
    """

    algorithm_name: ClassVar[str]
    config_class: ClassVar[type[AlgoConfig]]
    policy_aliases: ClassVar[dict[str, type[nn.Module]]] = {}  # type: ignore[assignment]
    sampler_class: ClassVar[type[SamplerSettings]] = SamplerSettings
    """The algorithm's inference settings; ``model.sampler`` is an instance."""
    learns_from_teacher: ClassVar[bool] = False
    """True for algorithms trained on a teacher's labels (HI): runs record and reattach the teacher."""

    policy: nn.Module  # type: ignore[assignment]
    observation_space: spaces.Space[Any]
    action_space: spaces.Box

    def __init__(
        self,
        policy: str | type[nn.Module],
        dataset: str | OfflineDataset | None,
        *,
        env: Any = None,
        device: torch.device | str = "auto",
        seed: int | None = None,
        tensorboard_log: str | None = None,
        verbose: int = 0,
        _init_setup_model: bool = True,
        **hyperparams: Any,
    ) -> None:
        if policy not in self.policy_aliases and policy not in self.policy_aliases.values():
            raise ValueError(
                f"{type(self).__name__} has one policy, 'MlpPolicy' (built from its hyperparameters); got {policy!r}"
            )
        self.config = self.config_class.from_kwargs(hyperparams)
        super().__init__(
            policy=policy,  # type: ignore[arg-type]
            env=None,
            learning_rate=float(getattr(self.config, "learning_rate", 0.0)),
            tensorboard_log=tensorboard_log,
            verbose=verbose,
            device=device,
            seed=seed,
        )
        self.n_envs = 1
        self.dataset: OfflineDataset | None = None
        self.task_name: str | None = None
        self.dataset_ref_scores: tuple[float, float] | None = None
        """(ref_min, ref_max) of the training dataset, kept so scores can be normalized without it."""
        self.teacher_name: str | None = None
        if env is not None:
            try:  # lets EvalCallback see a training env of its own type
                self.env = self._wrap_env(env, self.verbose)
            except (NotImplementedError, ValueError, AssertionError):
                self.env = None  # e.g. kitchen's nested Dict, which SB3's VecEnv rejects
        if dataset is not None:
            self.set_dataset(dataset)
        elif _init_setup_model:
            raise ValueError(
                f"{type(self).__name__} needs a dataset: a task name, a Minari dataset id or an OfflineDataset"
            )
        if _init_setup_model:
            self._setup_model()

    @classmethod
    def zoo_hyperparams(cls, task: str, profile: str = "cpu") -> tuple[dict[str, Any], int]:
        """(constructor kwargs, n_timesteps) for ``task`` from ``hyperparams/<algo>.yml``.

        ``profile="paper"`` gives the published values, ``"cpu"`` the overrides that fit a 2-core CPU.
        """
        kwargs, zoo = split_zoo_keys(
            load_hyperparams(algorithm_key(cls.algorithm_name), task, cls.config_class, profile)
        )
        return kwargs, int(zoo["n_timesteps"])

    # ---- data -------------------------------------------------------------------------------

    def set_dataset(self, dataset: str | OfflineDataset) -> None:
        """Attach the training data (spaces, key order and normalizer come from it)."""
        if isinstance(dataset, str):
            dataset = load_dataset(dataset)
        if not isinstance(dataset, OfflineDataset):
            raise TypeError(
                f"dataset must be a task name, a Minari id or an OfflineDataset, got {type(dataset).__name__}"
            )
        if not isinstance(dataset.action_space, spaces.Box):
            raise ValueError(f"{self.algorithm_name} needs a Box action space, got {dataset.action_space}")
        normalizer = (
            dataset.obs_normalizer if self._normalizes_observations() else _identity_normalizer(dataset.obs_dim)
        )
        if self.dataset is not None or hasattr(self, "adapter"):
            self._check_same_spec(dataset)
        self.dataset = dataset
        self.task_name = dataset.task.name if dataset.task else None
        self.dataset_ref_scores = dataset.ref_scores
        self._set_spec(
            dataset.observation_space,
            dataset.action_space,
            dataset.obs_keys,
            normalizer,
            dataset.dataset_id,
            dataset.checksum,
        )

    def _set_spec(
        self,
        observation_space: spaces.Space[Any],
        action_space: spaces.Box,
        obs_keys: Any,
        normalizer: GaussianNormalizer,
        dataset_id: str,
        dataset_checksum: str,
    ) -> None:
        self.observation_space = observation_space
        self.action_space = action_space
        self.adapter = ObservationAdapter(observation_space, obs_keys)
        self.obs_keys = self.adapter.obs_keys
        self.obs_normalizer = normalizer
        self.dataset_id = dataset_id
        self.dataset_checksum = dataset_checksum
        self.obs_dim = self.adapter.obs_dim
        self.act_dim = int(np.prod(action_space.shape))
        self._act_low = action_space.low.astype(np.float32).reshape(-1)
        self._act_high = action_space.high.astype(np.float32).reshape(-1)
        if not (np.isfinite(self._act_low).all() and np.isfinite(self._act_high).all()):
            raise ValueError(f"the action space must have finite bounds, got {action_space}")

    def _check_same_spec(self, dataset: OfflineDataset) -> None:
        if dataset.obs_dim != self.obs_dim or dataset.act_dim != self.act_dim or dataset.obs_keys != self.obs_keys:
            raise ValueError(
                f"dataset {dataset.dataset_id!r} (obs {dataset.obs_dim}, act {dataset.act_dim}, "
                f"keys {dataset.obs_keys}) "
                f"does not match the model (obs {self.obs_dim}, act {self.act_dim}, keys {self.obs_keys})"
            )

    def get_env(self) -> Any:
        """The (vectorized) env SB3 callbacks see: the one given, else the task's evaluation env."""
        if self.env is None and self.task_name is not None:
            try:
                self.env = self._wrap_env(make_env(self.task_name), self.verbose)  # type: ignore[arg-type]
            except (NotImplementedError, ValueError, AssertionError):
                return None  # e.g. kitchen's nested Dict, which SB3's VecEnvs reject
        return self.env

    def _normalizes_observations(self) -> bool:
        return bool(getattr(self.config, "normalize_obs", True))

    def _require_dataset(self) -> OfflineDataset:
        if self.dataset is None:
            raise RuntimeError(
                f"this {self.algorithm_name} model has no dataset (it was loaded from a checkpoint); "
                "call model.set_dataset(task_or_dataset) before learn()"
            )
        return self.dataset

    # ---- actions ----------------------------------------------------------------------------

    def scale_action(self, action: np.ndarray) -> np.ndarray:
        """Action units -> [-1, 1]."""
        return 2.0 * (action - self._act_low) / (self._act_high - self._act_low) - 1.0

    def unscale_action(self, scaled: np.ndarray) -> np.ndarray:
        """[-1, 1] -> action units."""
        return self._act_low + 0.5 * (scaled + 1.0) * (self._act_high - self._act_low)

    # ---- the model --------------------------------------------------------------------------

    def _setup_model(self) -> None:
        self.set_random_seed(self.seed)
        self._generator = torch.Generator(device=self.device)
        self._generator.manual_seed(self._base_seed)
        self._fixed_stream = FixedStream(self._base_seed)
        self.sampler = self.sampler_class.from_config(self.config)
        self.omitted_parts: tuple[str, ...] = ()
        """Submodules the loaded file left out (an inference-only checkpoint); rebuilt, not trained."""
        self._build()

    @property
    def _base_seed(self) -> int:
        return 0 if self.seed is None else int(self.seed)

    def set_random_seed(self, seed: int | None = None) -> None:
        super().set_random_seed(seed)
        if seed is not None and hasattr(self, "_generator"):
            self._generator.manual_seed(seed)

    @abstractmethod
    def _build(self) -> None:
        """Create ``self.policy`` (an nn.Module holding every network) and the optimizers."""

    @abstractmethod
    def train_step(self) -> dict[str, float]:
        """One gradient step on a batch from the dataset; returns the metrics to log."""

    def _autocast(self) -> torch.autocast:
        """The context of a training step's forward passes, from ``precision`` (fp32: a no-op)."""
        return training_autocast(self.config.precision, self.device)

    @abstractmethod
    def _predict_normalized(self, obs: torch.Tensor, noise: NoiseSource) -> torch.Tensor:
        """Normalized observations (B, obs_dim) -> actions in [-1, 1] (B, act_dim); every random
        number is drawn from ``noise`` (B rows)."""

    def _sampler_settings(self) -> dict[str, Any]:
        """The inference settings (``model.sampler``) as saved in the checkpoint."""
        return self.sampler.to_dict()

    def warm_up(self, max_batch: int = 1) -> None:
        """Build what ``predict`` would build for batches of up to ``max_batch`` observations
        (exported kernels, cached copies), drawing no random numbers, so timing loops measure
        decisions only. A no-op unless overridden."""

    def _apply_sampler_settings(self, settings: dict[str, Any]) -> None:
        """Validate and apply; refused where the settings need weights an inference-only file left out."""
        sampler = self.sampler.replace(**settings)
        previous, self.sampler = self.sampler, sampler
        missing = sorted(set(self.inference_parts()) & set(self.omitted_parts))
        if missing:
            self.sampler = previous
            raise CheckpointError(
                f"these inference settings act with {', '.join(missing)}, which this inference-only checkpoint "
                f"left out (it keeps {', '.join(sorted(set(self.inference_parts()) - set(missing)))}); load the "
                "full checkpoint from its run folder to act with them"
            )

    # ---- predict ----------------------------------------------------------------------------

    def predict(
        self,
        observation: Any,
        state: Any = None,
        episode_start: Any = None,
        deterministic: bool = False,
        *,
        noise: NoiseStreams | None = None,
    ) -> tuple[np.ndarray, Any]:
        """Actions for one observation or a batch: ``(action, state)``, clipped to the action space.

        A single observation gives (act_dim,), a batch of n gives (n, act_dim). Wrong shapes,
        missing keys, NaN or inf raise ValueError. Where the sampler's random numbers come from:

        - ``noise``: a :class:`~habi_zoo.common.noise.NoiseStreams` with one stream per row (e.g.
          one per episode, seeded with the episode's seed); each call advances them;
        - else ``deterministic=True``: every row restarts from the model's seed, so the same
          observation always gets the same action, alone or in any batch;
        - else the model's own generator (``set_random_seed``), one draw for the whole batch.
        """
        batch, single = self.adapter.to_batch(observation)
        actions = self._decide(batch, deterministic, noise).reshape(-1, *self.action_space.shape)
        return (actions[0] if single else actions), state

    def _decide(self, batch: np.ndarray, deterministic: bool, noise: NoiseStreams | None) -> np.ndarray:
        """Flat observations (B, obs_dim) in observation units -> actions (B, act_dim) in action
        units, clipped. Normalizes, then :meth:`_predict_normalized`; an algorithm with a faster
        path of its own (HI) overrides this one hook."""
        source = self._noise_source(batch.shape[0], deterministic, noise)
        normalized = (batch - self.obs_normalizer.mean) / self.obs_normalizer.std
        with torch.inference_mode():
            scaled = self._predict_normalized(torch.from_numpy(normalized).to(self.device), source)
        return self._to_action_units(scaled.float().cpu().numpy())

    def _to_action_units(self, scaled: np.ndarray) -> np.ndarray:
        """(B, act_dim) in [-1, 1] -> action units, clipped to the action space (in place)."""
        actions = self.unscale_action(scaled)
        return np.clip(actions, self._act_low, self._act_high, out=actions)

    def _noise_source(self, batch: int, deterministic: bool, noise: NoiseStreams | None) -> NoiseSource:
        """The source of a ``predict`` call's random numbers (see :meth:`predict`)."""
        if noise is not None:
            if not isinstance(noise, NoiseStreams):
                raise TypeError(f"noise must be a habi_zoo.common.noise.NoiseStreams, got {type(noise).__name__}")
            if len(noise) != batch:
                raise ValueError(f"noise has {len(noise)} streams for a batch of {batch} observations")
            return noise
        if deterministic:
            return self._fixed_stream.restart(batch)
        return SharedStream(self._generator, batch)

    def _teacher_batch(self, obs_batch: np.ndarray) -> torch.Tensor:
        """Flat observations (B, obs_dim) in observation units -> normalized tensor (for ``propose``)."""
        obs = np.asarray(obs_batch, dtype=np.float32)
        if obs.ndim != 2 or obs.shape[1] != self.obs_dim:
            raise ValueError(f"propose() expects flat observations of shape (B, {self.obs_dim}), got {obs.shape}")
        return torch.from_numpy(self.obs_normalizer.normalize(obs)).to(self.device)

    # ---- learn ------------------------------------------------------------------------------

    def _init_callback(self, callback: MaybeCallback, progress_bar: bool = False) -> BaseCallback:
        if isinstance(callback, list):
            callback = CallbackList(callback)
        if not isinstance(callback, BaseCallback):
            callback = ConvertCallback(callback)
        if progress_bar:
            callback = CallbackList([callback, GradientStepProgressBar()])
        callback.init_callback(self)
        return callback

    def learn(
        self,
        total_timesteps: int,
        callback: MaybeCallback = None,
        log_interval: int = 1000,
        tb_log_name: str | None = None,
        reset_num_timesteps: bool = True,
        progress_bar: bool = False,
    ) -> Self:
        """Run ``total_timesteps`` gradient steps, logging ``train/...`` every ``log_interval`` steps."""
        self._require_dataset()
        self.omitted_parts = ()  # training makes the rebuilt networks the model's own
        if total_timesteps < 1:
            raise ValueError(f"total_timesteps must be >= 1, got {total_timesteps}")
        self.start_time = time.time_ns()
        if reset_num_timesteps:
            self.num_timesteps = 0
            self._n_updates = 0
        else:
            total_timesteps += self.num_timesteps
        self._total_timesteps = total_timesteps
        self._num_timesteps_at_start = self.num_timesteps
        if not self._custom_logger:
            self._logger = sb3_utils.configure_logger(
                self.verbose, self.tensorboard_log, tb_log_name or self.algorithm_name, reset_num_timesteps
            )
        warn_if_emulated(self.config.precision, self.device)
        callback = self._init_callback(callback, progress_bar)
        callback.on_training_start(locals(), globals())
        self.policy.train()
        while self.num_timesteps < total_timesteps:
            metrics = self.train_step()
            self.num_timesteps += 1
            self._n_updates += 1
            self._current_progress_remaining = 1.0 - self.num_timesteps / total_timesteps
            for key, value in metrics.items():
                self.logger.record_mean(f"train/{key}", value)
            callback.update_locals(locals())
            if not callback.on_step():
                break
            if log_interval > 0 and self.num_timesteps % log_interval == 0:
                self._dump_logs()
        if log_interval > 0 and self.num_timesteps % log_interval != 0:
            self._dump_logs()
        callback.on_training_end()
        self.policy.eval()
        return self

    def _dump_logs(self) -> None:
        elapsed = max((time.time_ns() - self.start_time) / 1e9, sys.float_info.epsilon)
        self.logger.record("time/gradient_steps", self.num_timesteps)
        self.logger.record("time/steps_per_second", int((self.num_timesteps - self._num_timesteps_at_start) / elapsed))
        self.logger.record("time/time_elapsed", int(elapsed), exclude="tensorboard")
        self.logger.dump(step=self.num_timesteps)

    # ---- save / load ------------------------------------------------------------------------

    def checkpoint_header(self) -> CheckpointHeader:
        """What :meth:`save` writes beside the weights. The inference settings are saved once, as
        ``sampler``: the config's fields of the same names (a new model's defaults) are left out."""
        inference = set(self.sampler.names())
        return CheckpointHeader(
            algorithm=self.algorithm_name,
            hyperparameters={k: v for k, v in self.config.to_dict().items() if k not in inference},
            observation_space=serialize_space(self.observation_space),
            action_space=serialize_space(self.action_space),
            obs_keys=list(self.obs_keys) if self.obs_keys else None,
            normalizer=self.obs_normalizer.to_dict(),
            sampler=self._sampler_settings(),
            dataset=DatasetRecord(self.dataset_id, self.dataset_checksum, self.dataset_ref_scores),
            task=self.task_name,
            teacher_name=self.teacher_name,
            seed=self.seed,
            num_timesteps=self.num_timesteps,
            extra=self._extra_checkpoint_fields(),
        )

    def _extra_checkpoint_fields(self) -> dict[str, Any]:
        """An algorithm's own header fields (JSON values), restored by :meth:`_restore_extra_fields`."""
        return {}

    def _restore_extra_fields(self, extra: dict[str, Any]) -> None:
        """Read back what :meth:`_extra_checkpoint_fields` wrote (absent in older checkpoints)."""

    def save(  # type: ignore[override]
        self, path: str | os.PathLike[str], exclude: Any = None, include: Any = None, *, inference_only: bool = False
    ) -> None:
        """Write the checkpoint zip (``.zip`` is added to a name without suffix).

        ``inference_only=True`` leaves out the weights only training uses (:meth:`inference_parts`),
        as bundled files do; ``--trained-agent`` rebuilds them on load (:meth:`_restore_omitted`).
        """
        state = self.policy.state_dict()
        header = self.checkpoint_header()
        if inference_only:
            keep = set(self.inference_parts())
            state = {k: v for k, v in state.items() if k.split(".")[0] in keep}
            omitted = sorted({k.split(".")[0] for k in self.policy.state_dict()} - keep)
            header = dataclasses.replace(header, omitted=tuple(omitted))
        write_checkpoint(path, header, state)

    def inference_parts(self) -> tuple[str, ...]:
        """The policy's submodules that ``predict`` and ``propose`` use, with the current settings
        (default: all of them)."""
        return tuple(name for name, _ in self.policy.named_children()) + tuple(
            name for name, _ in self.policy.named_parameters(recurse=False)
        )

    def _restore_omitted(self, omitted: Sequence[str]) -> None:
        """Rebuild the submodules an inference-only file left out from those it kept (a no-op unless
        the algorithm omits any)."""

    def optimizers(self) -> dict[str, torch.optim.Optimizer]:
        """The model's optimizers by attribute name (saved for ``--resume``)."""
        return {name: value for name, value in vars(self).items() if isinstance(value, torch.optim.Optimizer)}

    def save_training_state(self, path: str | os.PathLike[str]) -> None:
        """Optimizer and RNG states and the step count, next to a checkpoint, for exact resumption."""

        save_training_state(
            Path(path),
            self.optimizers(),
            self._generator,
            {"num_timesteps": self.num_timesteps, "n_updates": self._n_updates},
            self._training_tensors(),
        )

    def load_training_state(self, path: str | os.PathLike[str]) -> None:
        """Restore :meth:`save_training_state`; the next ``learn(..., reset_num_timesteps=False)`` continues."""

        extra, tensors = load_training_state(Path(path), self.optimizers(), self._generator)
        self.num_timesteps, self._n_updates = int(extra["num_timesteps"]), int(extra["n_updates"])
        self._restore_training_tensors(tensors)

    def resume_with(self, changes: dict[str, Any]) -> None:
        """Change the :attr:`AlgoConfig.resume_settable` hyperparameters of this model, resumed
        mid-run; anything else, or a change its training so far does not agree with, is refused."""
        self.config = self.config.resumed_with(changes)

    def _training_tensors(self) -> dict[str, torch.Tensor]:
        """Tensors, other than weights, that an algorithm's training goes on from (default: none)."""
        return {}

    def _restore_training_tensors(self, tensors: dict[str, torch.Tensor]) -> None:
        """Read back :meth:`_training_tensors` (empty for a state written without them)."""

    @classmethod
    def load(  # type: ignore[override]
        cls,
        path: str | os.PathLike[str],
        env: Any = None,
        device: torch.device | str = "auto",
        **sampler_overrides: Any,
    ) -> Self:
        """Load a checkpoint: a path, a registry name (``"hi-maze2d-umaze"``) or a hub repo id.

        Registry names resolve to a verified file (bundled, cached or downloaded at the pinned
        revision; :func:`habi_zoo.registry.resolve`). ``sampler_overrides`` change inference settings.
        """

        path = resolve(path, algo=algorithm_key(cls.algorithm_name))
        config, tensors = read_checkpoint(path, device="cpu", expected_algorithm=cls.algorithm_name)
        header = CheckpointHeader.from_json(config, str(path))
        try:
            model = cls(
                "MlpPolicy",
                None,
                env=env,
                device=device,
                seed=header.seed,
                _init_setup_model=False,
                **header.hyperparameters,
            )
            model._set_spec(
                deserialize_space(header.observation_space),
                deserialize_space(header.action_space),
                header.obs_keys,
                GaussianNormalizer.from_dict(header.normalizer),
                header.dataset.id,
                header.dataset.checksum,
            )
        except (KeyError, TypeError, ValueError) as exc:
            raise CheckpointError(f"{path}: config.json is incomplete or invalid: {exc}") from exc
        model.teacher_name = header.teacher_name
        model.dataset_ref_scores = header.dataset.ref_scores
        model.task_name = header.task
        model._setup_model()
        model._restore_extra_fields(header.extra)
        load_state_strict(model.policy, tensors, str(path), header.omitted)
        model._restore_omitted(header.omitted)
        model.omitted_parts = header.omitted
        model.policy.to(model.device)
        model.policy.eval()
        model.num_timesteps = header.num_timesteps
        model._apply_sampler_settings({**header.sampler, **sampler_overrides})
        return model


def _identity_normalizer(dim: int) -> GaussianNormalizer:
    return GaussianNormalizer(np.zeros(dim, np.float32), np.ones(dim, np.float32))
