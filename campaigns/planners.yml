# habi-zoo campaign: the maze and scripted-kitchen teachers (DV, DQL) trained long, then habitized
# (issue 25). Medium first: its curve was still rising at 40,000 DV steps.
#   habi-zoo campaign run campaigns/planners.yml --jobs 2
# Scores are normalized on the regenerated datasets' own references (summed reward; the paper's
# metric is recorded beside it in every curve point).
name: planners
log_folder: logs/campaigns/planners
defaults:
  eval_episodes: 20
  final_episodes: 100
  eval_envs: 10
  plateau_evals: 3
  # Each habit checkpoint is measured with its latent critic choosing among 5 prior samples (the
  # paper's HI) and with one prior sample; the better rule is bundled as the file's own. The old
  # hi-maze2d-large scored 25.7 with N=5 and 37.0 with N=1 (100 episodes), the kitchen habit 78.5
  # and 13.0 (docs/results.md).
  habit: {n_timesteps: 20000, rules: &habit_rules {critic-5: {n_candidates: 5}, prior-1: {n_candidates: 1}}}
runs:
  - {algo: dv, task: maze2d-medium, step_cap: 100000, eval_every: 10000, save_every: 2000, min_steps: 50000, target: 80}
  - {algo: dv, task: maze2d-large, step_cap: 100000, eval_every: 10000, save_every: 2000, min_steps: 50000, target: 80}
  - {algo: dv, task: maze2d-umaze, step_cap: 100000, eval_every: 10000, save_every: 2000, min_steps: 50000, target: 80}
  - {algo: dv, task: kitchen-partial-scripted, step_cap: 100000, eval_every: 10000, save_every: 2000, min_steps: 50000, target: 50}
  - {algo: dv, task: kitchen-mixed-scripted, step_cap: 100000, eval_every: 10000, save_every: 2000, min_steps: 50000, target: 50}
  - &dql_maze
    algo: dql
    task: maze2d-medium
    step_cap: 200000
    eval_every: 25000
    save_every: 5000
    min_steps: 100000
    target: 60
    rules:
      ema-argmax: {inference_actor: ema, selection: argmax}
      online-softmax: {inference_actor: online, selection: softmax}
    # hi.yml's maze2d and kitchen recipes are for DV teachers, whose plans cost: a DQL teacher
    # labels 100,000 states x 50 candidates in minutes. Maze habits keep 128-wide nets, like their
    # 3x128 teachers (the bundled hi-dql-maze2d-medium/-large: same scores as 256, faster decisions),
    # and take a* by the teacher's own rule (label_target: rule; under the umaze teacher's softmax a
    # 256-wide habit scored 15.1 against 4.3 for argmax labels, docs/results.md)
    habit:
      n_timesteps: 20000
      rules: *habit_rules
      hyperparameters: &dql_habit {max_states: 100000, label_candidates: 50, label_stored: 20, visit_rounds: 0, latent_dim: 128, hidden_size: 128, label_target: rule}
  - {<<: *dql_maze, task: maze2d-large}
  - {<<: *dql_maze, task: maze2d-umaze}
  - &dql_kitchen
    <<: *dql_maze
    task: kitchen-partial-scripted
    target: 50
    # On the kitchen the critic's argmax picks its mistakes: one EMA sample scored 25.0 to 0.0 at
    # 55,000 steps. On the partial one the mean of 10 EMA samples beat every other rule at 100,000
    # steps (96.5 against one sample's 69.8, 100 episodes); on the mixed one it scored 0.0 to 3.8.
    rules:
      ema-argmax: {inference_actor: ema, selection: argmax}
      online-softmax: {inference_actor: online, selection: softmax}
      ema-single: {inference_actor: ema, n_candidates: 1}
      ema-mean: {inference_actor: ema, selection: mean, n_candidates: 10}
    # Kitchen habits: labels of the teacher's one sample (no argmax over candidates), every state,
    # 128 wide (scored as 256 wide, 1.4x faster), a decoder of two hidden layers (the paper's table;
    # the release's one scored 23.0 / 36.5 at 60,000 / 100,000 steps on the partial kitchen, two 77.5 / 62.0). A kitchen habit's score moves from checkpoint to
    # checkpoint (0.0, 41.0, 28.5 at 20,000, 60,000, 100,000 steps), so the best of every 20,000 goes on.
    habit:
      n_timesteps: 100000
      select_every: 20000
      rules: *habit_rules
      hyperparameters: {<<: *dql_habit, max_states: null, label_candidates: 1, label_stored: 1, label_target: best, decoder_layers: 2}
  - <<: *dql_kitchen
    task: kitchen-mixed-scripted
    rules: {ema-argmax: {inference_actor: ema, selection: argmax}, online-softmax: {inference_actor: online, selection: softmax}, ema-single: {inference_actor: ema, n_candidates: 1}}
