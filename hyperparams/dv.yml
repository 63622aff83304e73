# DV (Diffusion Veteran) hyperparameters per task: keys are the fields of habi_zoo.algos.dv.DVConfig
# plus n_timesteps (gradient steps of planner, critic and inverse dynamics, trained together).
# Values follow the published configs (configs/veteran/*: DiT d_model 256, 20 DDIM steps, planner
# EMA 0.9999, AdamW 2e-4; inverse dynamics 10-step DDPM, temperature 0.5); the `cpu:` blocks
# fit a 2-core CPU: d_model 128 with batch 64 (training speeds in docs/benchmarks.md, from
# benchmarks/dv_speed.py and benchmarks/train_speed.py). A 0.9999 EMA needs ~10k steps to forget
# its start, so the CPU profile averages over fewer steps.
# precision stays fp32 in every profile: bf16 pays only where bfloat16 matmuls are native (AMX),
# and its learning parity has not been measured on such a machine yet (docs/benchmarks.md).

default:
  n_timesteps: 1000000
  horizon: 32
  stride: 15
  d_model: 256
  depth: 2
  n_heads: 4
  learning_rate: 2.0e-4
  batch_size: 128
  ema_decay: 0.9999
  sampling_steps: 20
  n_candidates: 50
  value_mode: horizon_critic
  return_mode: goal_steps
  gamma: 1.0
  pad_windows: true
  rebase_xy: true
  precision: fp32
  cpu:
    n_timesteps: 20000
    d_model: 128
    batch_size: 64
    ema_decay: 0.999
    ema_start: 500

# Maze2d: 32 tokens 15 steps apart (465 env steps), -1 per step until the goal, gamma 1, so the
# critic learns minus the steps to the goal; xy of the next token relative to the current one.
maze2d-umaze: {}
maze2d-medium: {}
maze2d-large: {}

# Kitchen: 32 tokens 4 steps apart, raw rewards (sub-tasks done), gamma 0.997, 150 candidates.
# The release has configs for partial and mixed only; complete uses the same.
# The bundled *-scripted checkpoints keep this training profile and are saved with a CPU sampler
# of 10 plans x 10 DDIM steps, as dv-maze2d-umaze (docs/results.md).
kitchen-complete: &kitchen {stride: 4, n_candidates: 150, return_mode: discounted, gamma: 0.997, rebase_xy: false}
kitchen-partial: *kitchen
kitchen-mixed: *kitchen
kitchen-complete-scripted: *kitchen
kitchen-partial-scripted: *kitchen
kitchen-mixed-scripted: *kitchen

# AntMaze: 40 tokens 25 steps apart and depth 8. The reference trains the planner only on
# goal-reaching segments; habi-zoo's data layer does not cut antmaze episodes at the goal yet.
antmaze-medium-play: &antmaze {horizon: 40, stride: 25, depth: 8}
antmaze-medium-diverse: *antmaze
antmaze-large-play: *antmaze
antmaze-large-diverse: *antmaze

# Locomotion: 4 tokens 1 step apart, plans scored by a state value V summed over tokens 1..3,
# V fit by TD with -100 at terminals and gamma 0.997; windows lie fully inside episodes.
hopper-medium: &mujoco
  horizon: 4
  stride: 1
  n_heads: 8
  value_mode: state_value
  return_mode: terminal_penalty
  gamma: 0.997
  pad_windows: false
  rebase_xy: false
hopper-medium-replay: *mujoco
hopper-medium-expert: *mujoco
halfcheetah-medium: *mujoco
halfcheetah-medium-replay: *mujoco
halfcheetah-medium-expert: *mujoco
walker2d-medium: *mujoco
walker2d-medium-replay: *mujoco
walker2d-medium-expert: *mujoco
