# habi-zoo campaign: the DQL locomotion teachers trained long, then habitized (issue 24).
#   habi-zoo campaign run campaigns/locomotion.yml --jobs 2     # resumable: kill it, run it again
#   habi-zoo campaign status campaigns/locomotion.yml
#   habi-zoo campaign plot campaigns/locomotion.yml --out docs/figures
# Targets are 80% of the paper's DQL* (Table 1 of the Habi paper, on D4RL's own data); our scores
# are on the regenerated habi-zoo/<env>/<level>-v0 datasets (docs/datasets.md). Each curve point
# evaluates the checkpoint under both decision rules; the better one is bundled.
name: locomotion
log_folder: logs/campaigns/locomotion
defaults:
  algo: dql
  step_cap: 200000
  eval_every: 25000
  save_every: 5000               # a resume point; the curve keeps only its own
  eval_episodes: 20
  final_episodes: 100
  eval_envs: 10
  min_steps: 100000
  plateau_evals: 3
  rules:
    ema-argmax: {inference_actor: ema, selection: argmax}
    online-softmax: {inference_actor: online, selection: softmax}   # the published rule
  habit: {}                      # HI with its hyperparams/hi.yml recipe and budget for the task
runs:
  # first the two the issue names, to a 200,000-step cap, with their curves
  - {task: hopper-medium, target: 82, paper: 102.3}
  - {task: walker2d-medium, target: 72, paper: 90.0}
  - {task: halfcheetah-medium, target: 42, paper: 52.3}
  - {task: halfcheetah-medium-replay, target: 38, paper: 47.8}
  # On the medium-expert mixtures the short-budget critic picks its mistakes: the bundled 15,000-step
  # halfcheetah file scored 3.1 by ema-argmax (100 episodes) and 32.7 by one EMA sample (10), so
  # their curves also record that rule.
  - task: halfcheetah-medium-expert
    target: 77
    paper: 96.0
    rules: &medium_expert_rules
      ema-argmax: {inference_actor: ema, selection: argmax}
      online-softmax: {inference_actor: online, selection: softmax}
      ema-single: {inference_actor: ema, n_candidates: 1}
    # Its habit: a decoder of two hidden layers, 80,000 steps, the best of every 20,000 under two
    # rules, the paper's N=5 and one prior sample, on 50 episodes. The latent critic learns its
    # teacher's values, which choose badly here; of the 75,000-step teacher (77.5 by one sample) the
    # habit scored 33.4 / 50.8 (N=5 / N=1, 100 episodes) at 20,000 steps, 66.4 / 70.3 at 40,000;
    # twenty episodes ranked the checkpoints badly (79.5 at 60,000 was 63.5 over 100; docs/results.md).
    habit: &medium_expert_habit
      n_timesteps: 80000
      select_every: 20000
      select_episodes: 50
      rules: {critic-5: {n_candidates: 5}, prior-1: {n_candidates: 1}}
      hyperparameters: {decoder_layers: 2}
  - {task: hopper-medium-replay, target: 82, paper: 102.2}
  - {task: hopper-medium-expert, target: 89, paper: 111.4}
  - {task: walker2d-medium-replay, target: 81, paper: 101.2}
  # the other medium-expert mixture takes halfcheetah's rules and habit on that evidence
  - {task: walker2d-medium-expert, target: 89, paper: 111.7, rules: *medium_expert_rules, habit: *medium_expert_habit}
