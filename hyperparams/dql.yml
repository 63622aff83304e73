# DQL (Diffusion-QL) hyperparameters per task: keys are the fields of habi_zoo.algos.dql.DQLConfig
# plus n_timesteps (gradient steps). Each entry holds the values of the official DQL repository
# (main.py; 1 epoch = 1000 steps); the `cpu:` blocks are overrides that fit a 2-core CPU
# (`--profile cpu`, the default of the zoo scripts). Training speed, one torch thread, is in
# docs/benchmarks.md (benchmarks/train_speed.py). precision stays fp32 in every profile: bf16
# pays only where bfloat16 matmuls are native (AMX), and its learning parity has not been
# measured on such a machine yet.

default:
  n_timesteps: 2000000          # 2000 epochs (locomotion)
  learning_rate: 3.0e-4
  critic_learning_rate: 3.0e-4
  eta: 1.0
  gamma: 0.99
  tau: 0.005
  n_diffusion_steps: 5
  beta_schedule: vp
  hidden_sizes: [256, 256, 256]
  critic_hidden_sizes: [256, 256, 256]
  batch_size: 256
  grad_norm: 9.0
  max_q_backup: false
  ema_decay: 0.995
  ema_start: 1000
  ema_every: 5
  reward_mode: none
  n_candidates: 50
  selection: softmax            # the original: multinomial(softmax(Q_target)), temperature 1
  temperature: 1.0
  precision: fp32
  cpu:
    n_timesteps: 30000

# Maze2d has no DQL configuration in the official repository (the paper habitizes DV there).
# Chosen: the locomotion optimizer settings (lr 3e-4, eta 1), grad_norm 5 (the middle of the
# published 1-10 range), 1M steps as for antmaze; the CPU profile uses 3x128 nets because the
# state is only 6-d (observation + desired_goal).
maze2d-umaze: &maze2d
  n_timesteps: 1000000
  grad_norm: 5.0
  cpu:
    n_timesteps: 20000
    hidden_sizes: [128, 128, 128]
    critic_hidden_sizes: [128, 128, 128]
maze2d-medium: *maze2d
maze2d-large: *maze2d

# Locomotion CPU profile: the paper's 3x256 nets, so that the teacher decides at the paper's cost
# (the habit's speed-up is measured against it), and 15k steps (0.75% of the paper's 2M). At this
# budget halfcheetah medium and medium-replay learn (49.1, 45.0 over 100 episodes), the other seven
# teachers score 1-19; eta 0.1, eta 0 and lr 1e-3 did no better in 10-episode checks on
# walker2d-medium (docs/results.md, section locomotion), so eta stays the paper's. Longer budgets
# come from campaigns/locomotion.yml, which trains on from the bundled files (hopper-medium: 75k, 65.5).
halfcheetah-medium:
  grad_norm: 9.0
  cpu: &locomotion_cpu {n_timesteps: 15000}
halfcheetah-medium-replay: {grad_norm: 2.0, cpu: *locomotion_cpu}
halfcheetah-medium-expert: {grad_norm: 7.0, cpu: *locomotion_cpu}
hopper-medium: {grad_norm: 9.0, cpu: *locomotion_cpu}
hopper-medium-replay: {grad_norm: 4.0, cpu: *locomotion_cpu}
hopper-medium-expert: {grad_norm: 5.0, cpu: *locomotion_cpu}
walker2d-medium: {grad_norm: 1.0, cpu: *locomotion_cpu}
walker2d-medium-replay: {grad_norm: 4.0, cpu: *locomotion_cpu}
walker2d-medium-expert: {grad_norm: 5.0, cpu: *locomotion_cpu}

kitchen-complete: {n_timesteps: 250000, eta: 0.005, grad_norm: 9.0}
kitchen-partial: {n_timesteps: 1000000, eta: 0.005, grad_norm: 10.0}
kitchen-mixed: {n_timesteps: 1000000, eta: 0.005, grad_norm: 10.0}
# The project's scripted-demonstrator kitchen data: the D4RL kitchen settings; the CPU profile
# keeps the paper's 3x256 nets (the state is 59-d) and runs 15k steps.
kitchen-complete-scripted: {n_timesteps: 250000, eta: 0.005, grad_norm: 9.0, cpu: &kitchen_cpu {n_timesteps: 15000}}
kitchen-partial-scripted: {n_timesteps: 1000000, eta: 0.005, grad_norm: 10.0, cpu: *kitchen_cpu}
kitchen-mixed-scripted: {n_timesteps: 1000000, eta: 0.005, grad_norm: 10.0, cpu: *kitchen_cpu}

# AntMaze: CQL's reward shaping (r - 0.5) * 4 and the max-Q backup over 10 next actions, on D4RL's
# terminals: a rewarded (goal) step ends the backup. Minari's recipe never terminates, and on
# habi-zoo's medium-diverse data without them the mean Q climbed past its ceiling of 200
# (2 / (1 - gamma)) within 8,000 steps (docs/results.md).
antmaze-medium-play:
  {n_timesteps: 1000000, learning_rate: 1.0e-3, eta: 2.0, max_q_backup: true, reward_terminals: true, grad_norm: 2.0, reward_mode: cql_antmaze}
antmaze-medium-diverse:
  {n_timesteps: 1000000, eta: 3.0, max_q_backup: true, reward_terminals: true, grad_norm: 1.0, reward_mode: cql_antmaze}
antmaze-large-play:
  {n_timesteps: 1000000, eta: 4.5, max_q_backup: true, reward_terminals: true, grad_norm: 10.0, reward_mode: cql_antmaze}
antmaze-large-diverse:
  {n_timesteps: 1000000, eta: 3.5, max_q_backup: true, reward_terminals: true, grad_norm: 7.0, reward_mode: cql_antmaze}
