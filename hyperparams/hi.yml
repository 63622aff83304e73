# HI (Habitual Inference) hyperparameters per task: keys are the fields of habi_zoo.algos.hi.HIConfig
# plus n_timesteps and teacher_algo (the teacher the paper habitizes: DV for maze2d and kitchen,
# DQL for locomotion and antmaze). Values follow the Habi release: latent 256, Mish MLPs of 256,
# sigma = softplus + 0.01, adaptive beta from 1e-6 towards KL = 1 nat, Adam 3e-4, batch 256,
# 1M steps; 50 teacher candidates per state, of which 20 (maze2d, kitchen), 10 (locomotion) or
# 1 (antmaze) are kept for the critic; 5 prior samples per decision.
# CPU profile: 20k steps, and beta's learning rate raised to 0.02 - at 3e-4 log beta moves only
# about 6 in 20k steps, so the KL would not reach its target within the budget. DV-taught maze2d tasks
# label a recorded random subset of 20,000 states with 20 teacher plans each (the bundled
# dv-maze2d-umaze with 10 DDIM steps), the recipe of the bundled hi-maze2d-umaze.

default:
  n_timesteps: 1000000
  teacher_algo: dql
  latent_dim: 256
  hidden_size: 256
  learning_rate: 3.0e-4
  batch_size: 256
  kl_target: 1.0
  beta_init: 1.0e-6
  beta_learning_rate: 3.0e-4
  n_candidates: 5
  label_candidates: 50
  label_stored: 10
  precision: fp32               # bf16 only with native bfloat16 matmuls; parity not measured yet
  cpu:
    n_timesteps: 20000
    beta_learning_rate: 0.02

maze2d-umaze: &dv_taught
  teacher_algo: dv
  label_stored: 20
  cpu: {n_timesteps: 20000, beta_learning_rate: 0.02, max_states: 20000, label_candidates: 20}
# maze2d-medium adds 3 rounds of the teacher's labels on 5 habit episodes (visit_rounds, not in the
# paper; 9,000 more DV labels): the dataset's planner picked a new goal on arrival, so without them
# the habit of the 40k-step DV never learns to stop at the goal (46.0 against its teacher's 111.4;
# with them 107.0, docs/results.md). maze2d-large takes the same rounds, chosen because its data
# show even fewer states at rest near their goal (benchmarks/maze2d_arrivals.py); with the 40k-step
# large DV (43.5) they gave 23.0, short of its teacher; umaze's habit keeps up without them (95.9
# against 100.9).
maze2d-medium: &dv_taught_visiting
  teacher_algo: dv
  label_stored: 20
  cpu:
    n_timesteps: 20000
    beta_learning_rate: 0.02
    max_states: 20000
    label_candidates: 20
    visit_rounds: 3
    visit_every: 5000
    visit_episodes: 5
maze2d-large: *dv_taught_visiting
kitchen-complete: *dv_taught
kitchen-partial: *dv_taught
kitchen-mixed: *dv_taught
# The scripted kitchen tasks: 10,000 labeled states, because a kitchen DV plan (59-d states,
# 32 tokens) costs more than a maze2d one.
kitchen-complete-scripted: &dv_taught_kitchen
  teacher_algo: dv
  label_stored: 20
  cpu: {n_timesteps: 20000, beta_learning_rate: 0.02, max_states: 10000, label_candidates: 20}
kitchen-partial-scripted: *dv_taught_kitchen
kitchen-mixed-scripted: *dv_taught_kitchen

# Locomotion CPU profile: label a recorded random subset of 100,000 states (20k steps of batch 256
# see each about 50 times) with 50 DQL candidates each. a* is the candidate the teacher's own rule
# keeps (label_target: rule; the paper's argmax where the teacher decides by argmax): the
# hopper-medium-expert teacher decides by softmax at 111.1 and by argmax at 1.3 (10 episodes), and
# its habit of argmax labels fell like the argmax (1.3), of its rule's labels it scores 111.7 (N=5,
# 100 episodes, 30,000 steps; docs/results.md).
halfcheetah-medium: &dql_taught_locomotion
  cpu: {n_timesteps: 20000, beta_learning_rate: 0.02, max_states: 100000, label_target: rule}
# hopper-medium adds the teacher's labels of the habit's own states (visit_rounds, not in the paper):
# a hopper habit of dataset labels alone falls (23.1 against its teacher's 65.5; all 999,000 states
# 23.5), with 19 rounds of 20 episodes and 40k steps it scores 54.9 (docs/results.md).
# hopper-medium-replay takes the same rounds: its habit of dataset labels alone scored 37.3 against
# its teacher's 99.2 (79.4 with the rounds). hopper-medium-expert takes them on that evidence.
hopper-medium: &dql_taught_hopper
  cpu:
    n_timesteps: 40000
    beta_learning_rate: 0.02
    max_states: 100000
    label_target: rule
    visit_rounds: 19
    visit_every: 2000
    visit_episodes: 20
hopper-medium-replay: *dql_taught_hopper
hopper-medium-expert: *dql_taught_hopper
halfcheetah-medium-replay: *dql_taught_locomotion
halfcheetah-medium-expert: *dql_taught_locomotion
walker2d-medium: *dql_taught_locomotion
walker2d-medium-replay: *dql_taught_locomotion
walker2d-medium-expert: *dql_taught_locomotion

# AntMaze CPU profile: the locomotion one's 100,000 labeled states (all 1M would cost the 3x256
# teacher 50M candidates) with the paper's one stored candidate, labels by the teacher's rule.
antmaze-medium-play: &antmaze
  label_stored: 1
  cpu: {n_timesteps: 20000, beta_learning_rate: 0.02, max_states: 100000, label_target: rule}
antmaze-medium-diverse: *antmaze
antmaze-large-play: *antmaze
antmaze-large-diverse: *antmaze
