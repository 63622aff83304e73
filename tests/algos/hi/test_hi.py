import csv
import json
import math
from pathlib import Path

import numpy as np
import pytest
import torch
from stable_baselines3.common.evaluation import evaluate_policy
from stable_baselines3.common.logger import configure

from habi_zoo import DQL, DV, HI
from habi_zoo.algos.hi.inference import HabitKernel, reference_decide
from habi_zoo.algos.hi.onnx_kernel import DYNAMIC_BINDINGS, STATIC_MAX_BATCH, OnnxHabit, export_form
from habi_zoo.envs import make_env
from habi_zoo.registry import RegistryError
from habi_zoo.runs.folders import load_resumable, save_resumable
from tests.algos.dql.helpers import PEAK, bandit_dataset, dict_dataset
from tests.algos.dv.test_dv import TINY_DV

ARTIFACTS = Path(__file__).parents[2] / "artifacts"
TINY_HI = {"latent_dim": 16, "hidden_size": 32, "batch_size": 64, "label_candidates": 8, "label_stored": 4}
BANDIT_HI = {"latent_dim": 32, "hidden_size": 64, "batch_size": 128, "beta_learning_rate": 0.02}


@pytest.fixture(scope="module")
def bandit_teacher() -> DQL:
    return DQL(
        "MlpPolicy",
        bandit_dataset(),
        seed=0,
        hidden_sizes=[64, 64],
        critic_hidden_sizes=[64, 64],
        batch_size=128,
        ema_start=200,
    ).learn(1500, log_interval=0)


def _teacher_q(teacher: DQL, obs: np.ndarray, actions: np.ndarray) -> float:
    with torch.inference_mode():
        q = teacher.policy.critic_target.q_min(
            torch.from_numpy(teacher.obs_normalizer.normalize(obs)), torch.from_numpy(teacher.scale_action(actions))
        )
    return float(q.mean())


def test_habit_follows_the_teacher_and_kl_settles(bandit_teacher: DQL, tmp_path: Path) -> None:
    data = bandit_dataset()
    habit = HI("MlpPolicy", data, teacher=bandit_teacher, seed=0, label_cache=None, **BANDIT_HI)
    habit.set_logger(configure(str(tmp_path), ["csv"]))
    habit.learn(3000, log_interval=250)
    obs = np.random.default_rng(1).normal(size=(200, 1)).astype(np.float32)
    teacher_actions, _ = bandit_teacher.predict(obs, deterministic=True)
    habit_actions, _ = habit.predict(obs, deterministic=True)
    assert abs(float(habit_actions.mean()) - float(teacher_actions.mean())) < 0.1
    assert abs(float(habit_actions.mean()) - float(data.actions.mean())) > 0.4  # far from behaviour cloning
    assert abs(float(habit_actions.mean()) - PEAK) < 0.15
    samples, sample_values = habit.sample_actions(obs[:10], 64)  # the distribution predict chooses from
    assert samples.shape == (10, 64, 1) and sample_values.shape == (10, 64)
    assert abs(float(samples.mean()) - PEAK) < 0.2 and float(samples.std()) > 0
    rows = list(csv.DictReader((tmp_path / "progress.csv").open()))
    assert {"train/recon", "train/kl", "train/beta", "train/critic"} <= set(rows[0])
    late_kl = np.mean([float(r["train/kl"]) for r in rows[-4:]])
    assert 0.5 <= late_kl <= 2.0  # within a factor of 2 of kl_target = 1


def test_critic_selection_raises_the_teachers_value(bandit_teacher: DQL) -> None:
    # Best-of-2 labels leave a broad habit, so choosing among prior samples matters.
    data = bandit_dataset()
    habit = HI(
        "MlpPolicy",
        data,
        teacher=bandit_teacher,
        seed=0,
        label_cache=None,
        **{**BANDIT_HI, "label_candidates": 2, "label_stored": 2},
    )
    habit.learn(3000, log_interval=0)
    obs = np.random.default_rng(2).normal(size=(400, 1)).astype(np.float32)
    values = {}
    for n in (1, 5):
        habit.n_candidates = n
        values[n] = _teacher_q(bandit_teacher, obs, habit.predict(obs)[0])
    assert values[5] > values[1] + 0.01


@pytest.mark.parametrize("decoder_layers", [1, 2])
def test_numpy_kernel_equals_the_torch_model(decoder_layers: int) -> None:
    habit = HI("MlpPolicy", dict_dataset(), seed=0, decoder_layers=decoder_layers, **TINY_HI)
    assert sum(isinstance(m, torch.nn.Linear) for m in habit.policy.decoder) == decoder_layers + 1
    obs = np.random.default_rng(0).normal(size=(6, 5)).astype(np.float32)
    noise = np.random.default_rng(1).standard_normal((6, 5, 16), dtype=np.float32)
    kernel = HabitKernel(habit.policy)
    with torch.inference_mode():
        for use_critic in (True, False):
            expected = reference_decide(
                habit.policy, torch.from_numpy(obs), torch.from_numpy(noise), use_critic
            ).numpy()
            identity = (np.zeros(5), np.ones(5), -np.ones(2), np.ones(2))  # graph-internal scaling switched off
            onnx = OnnxHabit(habit.policy, use_critic, obs_dim=5, latent_dim=16, scaling=identity)
            np.testing.assert_allclose(onnx(obs, noise), expected, atol=1e-5)
            first_only = reference_decide(
                habit.policy, torch.from_numpy(obs), torch.from_numpy(noise[:, :1]), use_critic
            )
            np.testing.assert_allclose(onnx(obs, noise[:, :1]), first_only.numpy(), atol=1e-5)
            torch_result = kernel.decide_torch(torch.from_numpy(obs), torch.from_numpy(noise), use_critic).numpy()
            np.testing.assert_allclose(torch_result, expected, atol=1e-5)
    # predict(): float32 decisions in ONNX Runtime at every batch size (static graphs up to
    # STATIC_MAX_BATCH, one graph with a dynamic batch axis above), the modules' own decisions
    many = np.random.default_rng(2).normal(size=(40, 5)).astype(np.float32)
    for size in (1, 7, 9, 40):
        as_dict = {"observation": many[:size, :3], "desired_goal": many[:size, 3:]}
        actions, _ = habit.predict(as_dict, deterministic=True)
        normalized = torch.from_numpy(habit.obs_normalizer.normalize(many[:size]).astype(np.float32))
        noise_used = torch.from_numpy(
            habit.decider.latents(size, habit.n_candidates, habit._noise_source(size, True, None))
        )
        with torch.inference_mode():
            scaled = reference_decide(habit.policy, normalized, noise_used, True).numpy()
        np.testing.assert_allclose(actions, habit.unscale_action(scaled), atol=1e-5)
    for size in range(9, 9 + 2 * DYNAMIC_BINDINGS):  # many batch sizes: one dynamic graph, bounded bindings
        habit.predict({"observation": many[:size, :3], "desired_goal": many[:size, 3:]})
    assert len(habit.onnx_habit()._dynamic) == 1
    assert sum(batch > STATIC_MAX_BATCH for batch, _ in habit.onnx_habit()._bound) == DYNAMIC_BINDINGS


def test_new_weights_reach_the_kernels_without_a_step_change() -> None:
    habit = HI("MlpPolicy", dict_dataset(), seed=0, **TINY_HI)
    other = HI("MlpPolicy", dict_dataset(), seed=1, **TINY_HI)
    obs = {"observation": np.zeros((3, 3), np.float32), "desired_goal": np.ones((3, 2), np.float32)}
    habit.batch_precision = "bfloat16"
    habit.predict(obs, deterministic=True)  # the ONNX graph of 3 rows, as weights of seed 0
    habit.kernel()
    assert habit.num_timesteps == other.num_timesteps == 0
    habit.policy.load_state_dict(other.policy.state_dict())
    fresh = HI("MlpPolicy", dict_dataset(), seed=0, **TINY_HI)  # same noise as habit, never predicted
    fresh.policy.load_state_dict(other.policy.state_dict())
    np.testing.assert_allclose(
        habit.predict(obs, deterministic=True)[0], fresh.predict(obs, deterministic=True)[0], atol=1e-6
    )
    expected = HabitKernel(other.policy, torch.bfloat16).decide_torch(torch.zeros(2, 5), torch.ones(2, 4, 16), True)
    assert torch.equal(habit.kernel().decide_torch(torch.zeros(2, 5), torch.ones(2, 4, 16), True), expected)


def test_exported_activations_equal_torchs_without_overflow() -> None:
    x = torch.cat([torch.linspace(-30.0, 30.0, 20001), torch.tensor([-1e4, -100.0, 88.0, 89.0, 100.0, 1e4])])
    mish, softplus = export_form(torch.nn.Mish()), export_form(torch.nn.Softplus())
    torch.testing.assert_close(mish(x), torch.nn.functional.mish(x), atol=1e-6, rtol=1e-6)
    torch.testing.assert_close(softplus(x), torch.nn.functional.softplus(x), atol=1e-6, rtol=1e-6)
    tanh = torch.nn.Tanh()
    assert export_form(tanh) is tanh


def test_bfloat16_batches_are_opt_in_close_and_saved(bandit_teacher: DQL, tmp_path: Path) -> None:
    habit = HI("MlpPolicy", bandit_dataset(), teacher=bandit_teacher, seed=0, **TINY_HI)
    habit.learn(300)
    obs = np.random.default_rng(0).uniform(-1, 1, size=(64, 1)).astype(np.float32)
    exact, _ = habit.predict(obs, deterministic=True)
    single, _ = habit.predict(obs[0], deterministic=True)
    habit.batch_precision = "bfloat16"
    fast, _ = habit.predict(obs, deterministic=True)
    assert fast.dtype == np.float32 and fast.shape == exact.shape
    # the same noise: the decisions differ by bfloat16 rounding, or where the critic's near-ties flip
    assert np.median(np.abs(fast - exact)) < 0.02
    np.testing.assert_array_equal(habit.predict(obs[0], deterministic=True)[0], single)  # ONNX stays float32
    habit.save(tmp_path / "hi.zip")
    assert HI.load(tmp_path / "hi.zip").batch_precision == "bfloat16"
    assert HI.load(tmp_path / "hi.zip", batch_precision="float32").batch_precision == "float32"
    with pytest.raises(ValueError, match="batch_precision must be one of float32, bfloat16, got 'float16'"):
        HI.load(tmp_path / "hi.zip", batch_precision="float16")


class CountingTeacher:
    """A teacher that is not a habi-zoo model: best action = -state, values prefer it."""

    def __init__(self) -> None:
        self.calls = 0

    def fingerprint(self) -> str:
        return "counting-teacher-v1"

    def propose(self, obs_batch: np.ndarray, n: int) -> tuple[np.ndarray, np.ndarray]:
        self.calls += 1
        rng = np.random.default_rng(len(obs_batch))
        actions = np.clip(rng.uniform(-1, 1, size=(len(obs_batch), n, 1)), -1, 1).astype(np.float32)
        values = -np.abs(actions[..., 0] + np.clip(obs_batch[:, None, 0], -1, 1))
        return actions, values


class TwoModeTeacher:
    """Samples -0.6 or +0.6 with equal odds (plus a little noise), whose mean is 0; its values prefer +0.6."""

    def fingerprint(self) -> str:
        return "two-mode-teacher-v1"

    def propose(self, obs_batch: np.ndarray, n: int) -> tuple[np.ndarray, np.ndarray]:
        rng = np.random.default_rng(len(obs_batch))
        modes = np.where(rng.random((len(obs_batch), n, 1)) < 0.5, -0.6, 0.6)
        actions = (modes + 0.05 * rng.standard_normal(modes.shape)).astype(np.float32)
        return actions, actions[..., 0].copy()


class ContraryTeacher(TwoModeTeacher):
    """A TwoModeTeacher whose own decision rule keeps its lowest-valued candidate (-0.6)."""

    def fingerprint(self) -> str:
        return "contrary-teacher-v1"

    def choose(self, values: np.ndarray) -> np.ndarray:
        return values.argmin(axis=1)


@pytest.mark.parametrize(("label_target", "expected"), [("best", 0.6), ("rule", -0.6), ("mean", 0.0)])
def test_a_habit_imitates_the_teachers_best_chosen_or_mean_candidate(label_target: str, expected: float) -> None:
    habit = HI(
        "MlpPolicy",
        bandit_dataset(1000),
        teacher=ContraryTeacher(),
        seed=0,
        label_cache=None,
        **{**BANDIT_HI, "label_candidates": 8, "label_stored": 8, "label_target": label_target},
    )
    habit.learn(1000, log_interval=0)
    samples, _ = habit.sample_actions(np.random.default_rng(3).normal(size=(50, 1)).astype(np.float32), 64)
    assert abs(float(samples.mean()) - expected) < 0.1  # the prior's samples, before the critic chooses


def test_labels_by_the_teachers_rule_are_cached_apart_and_need_its_choose(tmp_path: Path) -> None:
    settings = {**TINY_HI, "label_candidates": 8, "label_stored": 8, "max_states": 200}
    best = HI("MlpPolicy", bandit_dataset(1000), teacher=ContraryTeacher(), label_cache=tmp_path, **settings)
    rule = HI(
        "MlpPolicy",
        bandit_dataset(1000),
        teacher=ContraryTeacher(),
        label_cache=tmp_path,
        **{**settings, "label_target": "rule"},
    )
    best_labels, rule_labels = best.label(progress=False), rule.label(progress=False)
    np.testing.assert_array_equal(best_labels.best_values, best_labels.values.max(axis=1))
    np.testing.assert_array_equal(rule_labels.best_values, rule_labels.values.min(axis=1))  # not the cached argmax
    assert rule.teacher_rule is not None and "own rule" in rule.teacher_rule["best"]
    without = HI(
        "MlpPolicy",
        bandit_dataset(1000),
        teacher=TwoModeTeacher(),
        label_cache=None,
        **{**settings, "label_target": "rule"},
    )
    with pytest.raises(ValueError, match="choose"):
        without.label(progress=False)
    broken = ContraryTeacher()
    broken.choose = lambda values: values.argmin(axis=1)[:-1]  # type: ignore[method-assign]
    wrong = HI(
        "MlpPolicy", bandit_dataset(1000), teacher=broken, label_cache=None, **{**settings, "label_target": "rule"}
    )
    with pytest.raises(ValueError, match=r"expected \(\d+,\) indices in"):
        wrong.label(progress=False)


def test_labels_are_cached_resumable_and_subsettable(tmp_path: Path) -> None:
    data = bandit_dataset(1000)
    teacher = CountingTeacher()
    settings = {"label_candidates": 6, "label_stored": 3, "label_batch_size": 100, "max_states": 450}
    habit = HI("MlpPolicy", data, teacher=teacher, label_cache=tmp_path, **{**TINY_HI, **settings})
    labels = habit.label(progress=False)
    assert len(labels) == 450 and teacher.calls == 5
    assert np.all(np.diff(labels.state_index) > 0) and labels.actions.shape == (450, 3, 1)
    assert np.all(labels.best_values >= labels.values.max(axis=1))  # a* is the best of all 6, 3 are stored
    chunks = sorted(tmp_path.rglob("chunk_*.safetensors"))
    assert len(chunks) == 5 and all(p.suffix == ".safetensors" for p in tmp_path.rglob("*") if p.is_file())
    again = HI("MlpPolicy", data, teacher=teacher, label_cache=tmp_path, **{**TINY_HI, **settings}).label(
        progress=False
    )
    assert teacher.calls == 5  # all from the cache
    np.testing.assert_array_equal(again.best_actions, labels.best_actions)
    chunks[2].unlink()  # an interrupted run: one chunk missing
    HI("MlpPolicy", data, teacher=teacher, label_cache=tmp_path, **{**TINY_HI, **settings}).label(progress=False)
    assert teacher.calls == 6
    other = HI("MlpPolicy", data, teacher=teacher, label_cache=tmp_path, **{**TINY_HI, **settings, "label_seed": 1})
    assert not np.array_equal(other.label(progress=False).state_index, labels.state_index)


def test_habit_from_dv_and_dql_teachers_on_maze2d(umaze_small: str, tmp_path: Path) -> None:
    dv = DV("MlpPolicy", "maze2d-umaze", seed=0, **{**TINY_DV, "horizon": 4, "stride": 5}).learn(20, log_interval=0)
    dql = DQL(
        "MlpPolicy", "maze2d-umaze", seed=0, hidden_sizes=[16, 16], critic_hidden_sizes=[16, 16], batch_size=32
    ).learn(20, log_interval=0)
    dv.save(tmp_path / "dv-maze2d-umaze")
    for teacher in (tmp_path / "dv-maze2d-umaze.zip", dql):
        habit = HI(
            "MlpPolicy",
            "maze2d-umaze",
            teacher=teacher,
            seed=0,
            label_cache=tmp_path / "labels",
            **{**TINY_HI, "max_states": 64, "label_batch_size": 32},
        )
        habit.learn(30, log_interval=0)
        habit.save(tmp_path / "hi")
        loaded = HI.load(tmp_path / "hi.zip")
        assert loaded.teacher_name == ("dv-maze2d-umaze" if isinstance(teacher, Path) else None)
        assert loaded.teacher_rule is not None and loaded.teacher_rule == habit.teacher_rule
        assert loaded.teacher_rule["candidates"] == TINY_HI["label_candidates"]
        if not isinstance(teacher, Path):  # a DQL teacher: the actor and selection its candidates came from
            assert loaded.teacher_rule["teacher_sampler"]["inference_actor"] == dql.inference_actor
        obs = {"observation": habit.dataset.observations[:20, :4], "desired_goal": habit.dataset.observations[:20, 4:]}
        np.testing.assert_array_equal(
            loaded.predict(obs, deterministic=True)[0], habit.predict(obs, deterministic=True)[0]
        )
    loaded.n_candidates = 1
    env = make_env("maze2d-umaze", seed=0)
    mean_reward, _ = evaluate_policy(loaded, env, n_eval_episodes=2)
    env.close()
    assert np.isfinite(mean_reward)


def test_ablation_options_and_errors(tmp_path: Path) -> None:
    teacher = CountingTeacher()
    for options in ({"fixed_beta": 0.1}, {"use_critic": False}):
        habit = HI("MlpPolicy", bandit_dataset(200), teacher=teacher, label_cache=None, **{**TINY_HI, **options})
        habit.learn(10, log_interval=0)
        assert habit.predict(np.zeros(1))[0].shape == (1,)
    assert float(habit.policy.log_beta.exp()) > 0
    with pytest.raises(RegistryError, match="not a file, a registry name or a hub repo id"):
        HI("MlpPolicy", bandit_dataset(50), teacher=str(tmp_path / "missing.zip"))
    with pytest.raises(TypeError, match="must implement propose"):
        HI("MlpPolicy", bandit_dataset(50), teacher=42)
    with pytest.raises(RuntimeError, match="needs a teacher"):
        HI("MlpPolicy", bandit_dataset(50), **TINY_HI).learn(1)
    with pytest.raises(ValueError, match="label_target must be one of best, rule, mean, got 'median'"):
        HI("MlpPolicy", bandit_dataset(50), teacher=teacher, label_target="median")


def test_lr_decay_anneals_both_learning_rates_and_resumes_exactly(tmp_path: Path) -> None:
    def habit() -> HI:
        return HI(
            "MlpPolicy",
            bandit_dataset(200),
            teacher=CountingTeacher(),
            seed=0,
            label_cache=None,
            **TINY_HI,
            lr_decay_steps=8,
        )

    straight = habit().learn(6, log_interval=0)
    last = 5  # the step whose rate the optimizers hold
    factor = 0.5 * (1 + math.cos(math.pi * last / 8))
    assert straight.optimizer.param_groups[0]["lr"] == pytest.approx(3e-4 * factor)
    assert straight.critic_optimizer.param_groups[0]["lr"] == pytest.approx(3e-4 * factor)
    assert straight.beta_optimizer.param_groups[0]["lr"] == pytest.approx(3e-4)  # the KL weight's own pace
    constant = HI("MlpPolicy", bandit_dataset(200), teacher=CountingTeacher(), seed=0, label_cache=None, **TINY_HI)
    constant.learn(6, log_interval=0)
    assert not torch.equal(constant.policy.decoder[0].weight, straight.policy.decoder[0].weight)

    first = habit().learn(3, log_interval=0)
    resumed = load_resumable(HI, save_resumable(first, tmp_path), bandit_dataset(200), "cpu")
    resumed.set_teacher(CountingTeacher())
    resumed.label_cache = None
    resumed.learn(3, log_interval=0, reset_num_timesteps=False)
    for name, weight in straight.policy.state_dict().items():
        torch.testing.assert_close(resumed.policy.state_dict()[name], weight, rtol=0, atol=0, msg=name)
    with pytest.raises(ValueError, match="lr_decay_steps must be >= 1"):
        HI("MlpPolicy", bandit_dataset(50), teacher=CountingTeacher(), lr_decay_steps=0)


def test_golden_hi_checkpoint_keeps_predicting_the_same_actions() -> None:
    expected = json.loads((ARTIFACTS / "hi_golden.json").read_text())
    model = HI.load(ARTIFACTS / "hi_golden.zip")
    actions, _ = model.predict({k: np.asarray(v) for k, v in expected["observations"].items()}, deterministic=True)
    np.testing.assert_allclose(actions, np.asarray(expected["actions"]), atol=1e-5)
