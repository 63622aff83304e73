# habi-zoo campaign: the antmaze pair that proves the path end to end (issue 26, part 3), DQL with
# the paper's antmaze settings (max-Q backup, reward (r - 0.5) x 4; hyperparams/dql.yml) and its
# habit, on habi-zoo's own habi-zoo/antmaze/medium-diverse-v0 (Minari's recipe driven by habi-zoo's
# goal-reaching ant; not D4RL's data, docs/datasets.md). The data are generated when absent.
#   habi-zoo campaign run campaigns/antmaze.yml --jobs 1     # resumable: kill it, run it again
# The target is 80% of the paper's DQL* on D4RL's data (82.6): a reference line, not a comparison.
name: antmaze
log_folder: logs/campaigns/antmaze
defaults:
  algo: dql
  step_cap: 200000
  eval_every: 10000
  save_every: 5000
  eval_episodes: 20
  final_episodes: 100
  eval_envs: 10
  min_steps: 100000
  plateau_evals: 3
  rules:
    ema-argmax: {inference_actor: ema, selection: argmax}
    online-softmax: {inference_actor: online, selection: softmax}   # the published rule
  habit:
    hyperparameters: {label_target: rule}   # a* as the teacher decides (docs/results.md)
runs:
  - {task: antmaze-medium-diverse, target: 66, paper: 82.6}
