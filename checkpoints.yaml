# habi-zoo checkpoint registry (DESIGN section 5); `habi-zoo list` shows it, `habi-zoo upload` updates it.
format_version: 1
checkpoints:
  dql-maze2d-umaze:
    algo: dql
    task: maze2d-umaze
    status: bundled
    dataset_id: habi-zoo/pointmaze/umaze-v2
    file: dql-maze2d-umaze.zip
    sha256: 3295f48d586a79359a26ce96ff89b2ad7c7c4129fd75aff6354683cdce35e1c9
    bundled_path: zoo/dql-maze2d-umaze.zip
    budget:
      gradient_steps: 20000
      paper_gradient_steps: 1000000
      profile: cpu
      hidden_sizes:
      - 128
      - 128
      - 128
      batch_size: 256
      seed: 0
      machine: 2-core Intel Xeon VM, no GPU, torch 2.13.0+cpu, 1 thread
    results:
      normalized_score: 6.508
      normalized_score_se: 2.316
      mean_return: 27.01
      return_se: 4.743
      success_rate: 0.32
      episodes: 100
      decisions_per_second: 1302.6
      dataset_id: habi-zoo/pointmaze/umaze-v2
      note: CPU budget (2% of the paper's steps), under-trained; evaluated with habi-zoo eval --episodes 100 --n-envs 10 on
        habi-zoo/pointmaze/umaze-v2 references
  dql-maze2d-medium:
    algo: dql
    task: maze2d-medium
    status: not_trained
    dataset_id: habi-zoo/pointmaze/medium-v2
    reason: not trained yet; its dataset is regenerated with `habi-zoo datasets generate maze2d-medium`
  dql-maze2d-large:
    algo: dql
    task: maze2d-large
    status: not_trained
    dataset_id: habi-zoo/pointmaze/large-v2
    reason: not trained yet; its dataset is regenerated with `habi-zoo datasets generate maze2d-large`
  dql-hopper-medium:
    algo: dql
    task: hopper-medium
    status: not_trained
    dataset_id: habi-zoo/hopper/medium-v0
    reason: its dataset comes from `habi-zoo datasets generate hopper-medium` (D4RL's procedure, about 1-3 h of one CPU core)
  dql-hopper-medium-replay:
    algo: dql
    task: hopper-medium-replay
    status: not_trained
    dataset_id: habi-zoo/hopper/medium-replay-v0
    reason: its dataset comes from `habi-zoo datasets generate hopper-medium-replay` (D4RL's procedure, about 1-3 h of one
      CPU core)
  dql-hopper-medium-expert:
    algo: dql
    task: hopper-medium-expert
    status: not_trained
    dataset_id: habi-zoo/hopper/medium-expert-v0
    reason: its dataset comes from `habi-zoo datasets generate hopper-medium-expert` (D4RL's procedure, about 1-3 h of one
      CPU core)
  dql-halfcheetah-medium:
    algo: dql
    task: halfcheetah-medium
    status: not_trained
    dataset_id: habi-zoo/halfcheetah/medium-v0
    reason: its dataset comes from `habi-zoo datasets generate halfcheetah-medium` (D4RL's procedure, about 1-3 h of one CPU
      core)
  dql-halfcheetah-medium-replay:
    algo: dql
    task: halfcheetah-medium-replay
    status: not_trained
    dataset_id: habi-zoo/halfcheetah/medium-replay-v0
    reason: its dataset comes from `habi-zoo datasets generate halfcheetah-medium-replay` (D4RL's procedure, about 1-3 h of
      one CPU core)
  dql-halfcheetah-medium-expert:
    algo: dql
    task: halfcheetah-medium-expert
    status: not_trained
    dataset_id: habi-zoo/halfcheetah/medium-expert-v0
    reason: its dataset comes from `habi-zoo datasets generate halfcheetah-medium-expert` (D4RL's procedure, about 1-3 h of
      one CPU core)
  dql-walker2d-medium:
    algo: dql
    task: walker2d-medium
    status: not_trained
    dataset_id: habi-zoo/walker2d/medium-v0
    reason: its dataset comes from `habi-zoo datasets generate walker2d-medium` (D4RL's procedure, about 1-3 h of one CPU
      core)
  dql-walker2d-medium-replay:
    algo: dql
    task: walker2d-medium-replay
    status: not_trained
    dataset_id: habi-zoo/walker2d/medium-replay-v0
    reason: its dataset comes from `habi-zoo datasets generate walker2d-medium-replay` (D4RL's procedure, about 1-3 h of one
      CPU core)
  dql-walker2d-medium-expert:
    algo: dql
    task: walker2d-medium-expert
    status: not_trained
    dataset_id: habi-zoo/walker2d/medium-expert-v0
    reason: its dataset comes from `habi-zoo datasets generate walker2d-medium-expert` (D4RL's procedure, about 1-3 h of one
      CPU core)
  dql-kitchen-complete:
    algo: dql
    task: kitchen-complete
    status: not_trained
    dataset_id: D4RL/kitchen/complete-v2
    reason: 'nothing has been trained on D4RL/kitchen/complete-v2: its human VR demonstrations cannot be obtained offline
      (with the data, `minari download D4RL/kitchen/complete-v2` and the command below train one). Trained on habi-zoo''s
      scripted demonstrations instead: dql-kitchen-complete-scripted'
  dql-kitchen-partial:
    algo: dql
    task: kitchen-partial
    status: not_trained
    dataset_id: D4RL/kitchen/partial-v2
    reason: 'nothing has been trained on D4RL/kitchen/partial-v2: its human VR demonstrations cannot be obtained offline (with
      the data, `minari download D4RL/kitchen/partial-v2` and the command below train one). Trained on habi-zoo''s scripted
      demonstrations instead: dql-kitchen-partial-scripted'
  dql-kitchen-mixed:
    algo: dql
    task: kitchen-mixed
    status: not_trained
    dataset_id: D4RL/kitchen/mixed-v2
    reason: 'nothing has been trained on D4RL/kitchen/mixed-v2: its human VR demonstrations cannot be obtained offline (with
      the data, `minari download D4RL/kitchen/mixed-v2` and the command below train one). Trained on habi-zoo''s scripted
      demonstrations instead: dql-kitchen-mixed-scripted'
  dql-kitchen-complete-scripted:
    algo: dql
    task: kitchen-complete-scripted
    status: not_trained
    dataset_id: habi-zoo/kitchen/complete-scripted-v0
    reason: its dataset comes from `habi-zoo datasets generate kitchen-complete-scripted` (habi-zoo's scripted demonstrator,
      not D4RL's human demonstrations)
  dql-kitchen-partial-scripted:
    algo: dql
    task: kitchen-partial-scripted
    status: bundled
    dataset_id: habi-zoo/kitchen/partial-scripted-v0
    file: dql-kitchen-partial-scripted.zip
    sha256: e0645c0d4ab7ff873972fc8fc727f63d54064809fe0b2390786baa76cc9c48b9
    bundled_path: zoo/dql-kitchen-partial-scripted.zip
    budget:
      gradient_steps: 15000
      paper_gradient_steps: 1000000
      profile: cpu
      hidden_sizes:
      - 256
      - 256
      - 256
      batch_size: 256
      eta: 0.005
      seed: 0
      train_wall_time_s: 1041
      machine: 2-core Intel Xeon VM, no GPU, torch 2.13.0+cpu, 1 thread
    results:
      normalized_score: 5.5
      normalized_score_se: 1.036
      mean_return: 0.22
      return_se: 0.041
      success_rate: null
      episodes: 100
      decisions_per_second: 702.9
      seed: 0
      n_envs: 10
      sampler:
        n_candidates: 50
        selection: softmax
        temperature: 1.0
      dataset_id: habi-zoo/kitchen/partial-scripted-v0
      note: CPU budget (1.5% of the paper's steps), under-trained; evaluated with habi-zoo eval --episodes 100 --n-envs 10
        on habi-zoo/kitchen/partial-scripted-v0 (scripted demonstrations, not D4RL's)
  dql-kitchen-mixed-scripted:
    algo: dql
    task: kitchen-mixed-scripted
    status: bundled
    dataset_id: habi-zoo/kitchen/mixed-scripted-v0
    file: dql-kitchen-mixed-scripted.zip
    sha256: 1867e41c8547be19cf1d2e82599412e1ed4f59dd50eee980f70e158bdf05a7e6
    bundled_path: zoo/dql-kitchen-mixed-scripted.zip
    budget:
      gradient_steps: 15000
      paper_gradient_steps: 1000000
      profile: cpu
      hidden_sizes:
      - 256
      - 256
      - 256
      batch_size: 256
      eta: 0.005
      seed: 0
      train_wall_time_s: 1032
      machine: 2-core Intel Xeon VM, no GPU, torch 2.13.0+cpu, 1 thread
    results:
      normalized_score: 0.0
      normalized_score_se: 0.0
      mean_return: 0.0
      return_se: 0.0
      success_rate: null
      episodes: 100
      decisions_per_second: 663.9
      seed: 0
      n_envs: 10
      sampler:
        n_candidates: 50
        selection: softmax
        temperature: 1.0
      dataset_id: habi-zoo/kitchen/mixed-scripted-v0
      note: CPU budget (1.5% of the paper's steps), under-trained; evaluated with habi-zoo eval --episodes 100 --n-envs 10
        on habi-zoo/kitchen/mixed-scripted-v0 (scripted demonstrations, not D4RL's)
  dql-antmaze-medium-play:
    algo: dql
    task: antmaze-medium-play
    status: not_trained
    dataset_id: D4RL/antmaze/medium-play-v1
    reason: D4RL antmaze data need Farama's goal-reaching ant policy, which cannot be obtained offline
  dql-antmaze-medium-diverse:
    algo: dql
    task: antmaze-medium-diverse
    status: not_trained
    dataset_id: D4RL/antmaze/medium-diverse-v1
    reason: D4RL antmaze data need Farama's goal-reaching ant policy, which cannot be obtained offline
  dql-antmaze-large-play:
    algo: dql
    task: antmaze-large-play
    status: not_trained
    dataset_id: D4RL/antmaze/large-play-v1
    reason: D4RL antmaze data need Farama's goal-reaching ant policy, which cannot be obtained offline
  dql-antmaze-large-diverse:
    algo: dql
    task: antmaze-large-diverse
    status: not_trained
    dataset_id: D4RL/antmaze/large-diverse-v1
    reason: D4RL antmaze data need Farama's goal-reaching ant policy, which cannot be obtained offline
  dv-maze2d-umaze:
    algo: dv
    task: maze2d-umaze
    status: bundled
    dataset_id: habi-zoo/pointmaze/umaze-v2
    file: dv-maze2d-umaze.zip
    sha256: 6c987ff6e79a22bdbb2682b9c56691dc3563bd27bbd6e8c850d9ffb113095e74
    bundled_path: zoo/dv-maze2d-umaze.zip
    budget:
      gradient_steps: 20000
      paper_gradient_steps: 1000000
      profile: cpu
      d_model: 128
      depth: 2
      batch_size: 64
      ema_decay: 0.999
      seed: 0
      train_wall_time_s: 3089
      eval_candidates: 10
      eval_sampling_steps: 10
      machine: 2-core Intel Xeon VM, no GPU, torch 2.13.0+cpu, 1 thread
    results:
      normalized_score: 58.191
      normalized_score_se: 5.113
      mean_return: 132.86
      return_se: 10.473
      success_rate: 0.7
      episodes: 100
      decisions_per_second: 53.8
      seed: 0
      n_envs: 10
      sampler:
        n_candidates: 10
        sampling_steps: 10
      dataset_id: habi-zoo/pointmaze/umaze-v2
      note: 'CPU budget (2% of the paper''s steps); sampler saved with 10 candidates and 10 DDIM steps (paper: 50 and 20);
        evaluated with habi-zoo eval --episodes 100 --n-envs 10 on habi-zoo/pointmaze/umaze-v2 references'
  dv-maze2d-medium:
    algo: dv
    task: maze2d-medium
    status: not_trained
    dataset_id: habi-zoo/pointmaze/medium-v2
    reason: not trained yet; its dataset is regenerated with `habi-zoo datasets generate maze2d-medium`
  dv-maze2d-large:
    algo: dv
    task: maze2d-large
    status: not_trained
    dataset_id: habi-zoo/pointmaze/large-v2
    reason: not trained yet; its dataset is regenerated with `habi-zoo datasets generate maze2d-large`
  dv-hopper-medium:
    algo: dv
    task: hopper-medium
    status: not_trained
    dataset_id: habi-zoo/hopper/medium-v0
    reason: its dataset comes from `habi-zoo datasets generate hopper-medium` (D4RL's procedure, about 1-3 h of one CPU core)
  dv-hopper-medium-replay:
    algo: dv
    task: hopper-medium-replay
    status: not_trained
    dataset_id: habi-zoo/hopper/medium-replay-v0
    reason: its dataset comes from `habi-zoo datasets generate hopper-medium-replay` (D4RL's procedure, about 1-3 h of one
      CPU core)
  dv-hopper-medium-expert:
    algo: dv
    task: hopper-medium-expert
    status: not_trained
    dataset_id: habi-zoo/hopper/medium-expert-v0
    reason: its dataset comes from `habi-zoo datasets generate hopper-medium-expert` (D4RL's procedure, about 1-3 h of one
      CPU core)
  dv-halfcheetah-medium:
    algo: dv
    task: halfcheetah-medium
    status: not_trained
    dataset_id: habi-zoo/halfcheetah/medium-v0
    reason: its dataset comes from `habi-zoo datasets generate halfcheetah-medium` (D4RL's procedure, about 1-3 h of one CPU
      core)
  dv-halfcheetah-medium-replay:
    algo: dv
    task: halfcheetah-medium-replay
    status: not_trained
    dataset_id: habi-zoo/halfcheetah/medium-replay-v0
    reason: its dataset comes from `habi-zoo datasets generate halfcheetah-medium-replay` (D4RL's procedure, about 1-3 h of
      one CPU core)
  dv-halfcheetah-medium-expert:
    algo: dv
    task: halfcheetah-medium-expert
    status: not_trained
    dataset_id: habi-zoo/halfcheetah/medium-expert-v0
    reason: its dataset comes from `habi-zoo datasets generate halfcheetah-medium-expert` (D4RL's procedure, about 1-3 h of
      one CPU core)
  dv-walker2d-medium:
    algo: dv
    task: walker2d-medium
    status: not_trained
    dataset_id: habi-zoo/walker2d/medium-v0
    reason: its dataset comes from `habi-zoo datasets generate walker2d-medium` (D4RL's procedure, about 1-3 h of one CPU
      core)
  dv-walker2d-medium-replay:
    algo: dv
    task: walker2d-medium-replay
    status: not_trained
    dataset_id: habi-zoo/walker2d/medium-replay-v0
    reason: its dataset comes from `habi-zoo datasets generate walker2d-medium-replay` (D4RL's procedure, about 1-3 h of one
      CPU core)
  dv-walker2d-medium-expert:
    algo: dv
    task: walker2d-medium-expert
    status: not_trained
    dataset_id: habi-zoo/walker2d/medium-expert-v0
    reason: its dataset comes from `habi-zoo datasets generate walker2d-medium-expert` (D4RL's procedure, about 1-3 h of one
      CPU core)
  dv-kitchen-complete:
    algo: dv
    task: kitchen-complete
    status: not_trained
    dataset_id: D4RL/kitchen/complete-v2
    reason: 'nothing has been trained on D4RL/kitchen/complete-v2: its human VR demonstrations cannot be obtained offline
      (with the data, `minari download D4RL/kitchen/complete-v2` and the command below train one). Trained on habi-zoo''s
      scripted demonstrations instead: dv-kitchen-complete-scripted'
  dv-kitchen-partial:
    algo: dv
    task: kitchen-partial
    status: not_trained
    dataset_id: D4RL/kitchen/partial-v2
    reason: 'nothing has been trained on D4RL/kitchen/partial-v2: its human VR demonstrations cannot be obtained offline (with
      the data, `minari download D4RL/kitchen/partial-v2` and the command below train one). Trained on habi-zoo''s scripted
      demonstrations instead: dv-kitchen-partial-scripted'
  dv-kitchen-mixed:
    algo: dv
    task: kitchen-mixed
    status: not_trained
    dataset_id: D4RL/kitchen/mixed-v2
    reason: 'nothing has been trained on D4RL/kitchen/mixed-v2: its human VR demonstrations cannot be obtained offline (with
      the data, `minari download D4RL/kitchen/mixed-v2` and the command below train one). Trained on habi-zoo''s scripted
      demonstrations instead: dv-kitchen-mixed-scripted'
  dv-kitchen-complete-scripted:
    algo: dv
    task: kitchen-complete-scripted
    status: not_trained
    dataset_id: habi-zoo/kitchen/complete-scripted-v0
    reason: its dataset comes from `habi-zoo datasets generate kitchen-complete-scripted` (habi-zoo's scripted demonstrator,
      not D4RL's human demonstrations)
  dv-kitchen-partial-scripted:
    algo: dv
    task: kitchen-partial-scripted
    status: bundled
    dataset_id: habi-zoo/kitchen/partial-scripted-v0
    file: dv-kitchen-partial-scripted.zip
    sha256: c3a25f218c6d129863fe60b842d11dfb89f24861b1b766d394419efbe2794e62
    bundled_path: zoo/dv-kitchen-partial-scripted.zip
    budget:
      gradient_steps: 20000
      paper_gradient_steps: 1000000
      profile: cpu
      d_model: 128
      depth: 2
      batch_size: 64
      ema_decay: 0.999
      seed: 0
      train_wall_time_s: 3172
      eval_candidates: 10
      eval_sampling_steps: 10
      machine: 2-core Intel Xeon VM, no GPU, torch 2.13.0+cpu, 1 thread
    results:
      normalized_score: 0.5
      normalized_score_se: 0.35
      mean_return: 0.02
      return_se: 0.014
      success_rate: null
      episodes: 100
      decisions_per_second: 40.9
      seed: 0
      n_envs: 10
      sampler:
        n_candidates: 10
        sampling_steps: 10
      dataset_id: habi-zoo/kitchen/partial-scripted-v0
      note: 'CPU budget (2% of the paper''s steps); sampler saved with 10 candidates and 10 DDIM steps (paper: 150 and 20);
        evaluated with habi-zoo eval --episodes 100 --n-envs 10 on habi-zoo/kitchen/partial-scripted-v0 (scripted demonstrations,
        not D4RL''s)'
  dv-kitchen-mixed-scripted:
    algo: dv
    task: kitchen-mixed-scripted
    status: bundled
    dataset_id: habi-zoo/kitchen/mixed-scripted-v0
    file: dv-kitchen-mixed-scripted.zip
    sha256: 9de2126bb1bef303f2e3c4b7f878def81b6253758ca3ecb9340c3b79ed2c148b
    bundled_path: zoo/dv-kitchen-mixed-scripted.zip
    budget:
      gradient_steps: 20000
      paper_gradient_steps: 1000000
      profile: cpu
      d_model: 128
      depth: 2
      batch_size: 64
      ema_decay: 0.999
      seed: 0
      train_wall_time_s: 3131
      eval_candidates: 10
      eval_sampling_steps: 10
      machine: 2-core Intel Xeon VM, no GPU, torch 2.13.0+cpu, 1 thread
    results:
      normalized_score: 1.5
      normalized_score_se: 0.594
      mean_return: 0.06
      return_se: 0.024
      success_rate: null
      episodes: 100
      decisions_per_second: 40.5
      seed: 0
      n_envs: 10
      sampler:
        n_candidates: 10
        sampling_steps: 10
      dataset_id: habi-zoo/kitchen/mixed-scripted-v0
      note: 'CPU budget (2% of the paper''s steps); sampler saved with 10 candidates and 10 DDIM steps (paper: 150 and 20);
        evaluated with habi-zoo eval --episodes 100 --n-envs 10 on habi-zoo/kitchen/mixed-scripted-v0 (scripted demonstrations,
        not D4RL''s)'
  dv-antmaze-medium-play:
    algo: dv
    task: antmaze-medium-play
    status: not_trained
    dataset_id: D4RL/antmaze/medium-play-v1
    reason: D4RL antmaze data need Farama's goal-reaching ant policy, which cannot be obtained offline
  dv-antmaze-medium-diverse:
    algo: dv
    task: antmaze-medium-diverse
    status: not_trained
    dataset_id: D4RL/antmaze/medium-diverse-v1
    reason: D4RL antmaze data need Farama's goal-reaching ant policy, which cannot be obtained offline
  dv-antmaze-large-play:
    algo: dv
    task: antmaze-large-play
    status: not_trained
    dataset_id: D4RL/antmaze/large-play-v1
    reason: D4RL antmaze data need Farama's goal-reaching ant policy, which cannot be obtained offline
  dv-antmaze-large-diverse:
    algo: dv
    task: antmaze-large-diverse
    status: not_trained
    dataset_id: D4RL/antmaze/large-diverse-v1
    reason: D4RL antmaze data need Farama's goal-reaching ant policy, which cannot be obtained offline
  hi-maze2d-umaze:
    algo: hi
    task: maze2d-umaze
    status: bundled
    dataset_id: habi-zoo/pointmaze/umaze-v2
    teacher: dv-maze2d-umaze
    file: hi-maze2d-umaze.zip
    sha256: 1ab2eaf3967f66d37294a4fd7b1783bd79b686fff54f2c48b1cc4478e51b2804
    bundled_path: zoo/hi-maze2d-umaze.zip
    budget:
      gradient_steps: 20000
      paper_gradient_steps: 1000000
      profile: cpu
      labeled_states: 20000
      teacher_candidates: 20
      stored_candidates: 20
      latent_dim: 256
      hidden_size: 256
      seed: 0
      train_wall_time_s: 415
      labeling_wall_time_s: about 1650 (DV teacher, 10 DDIM steps)
      machine: 2-core Intel Xeon VM, no GPU, torch 2.13.0+cpu, 1 thread
    results:
      normalized_score: 75.973
      normalized_score_se: 4.475
      mean_return: 169.28
      return_se: 9.166
      success_rate: 0.98
      episodes: 100
      decisions_per_second: 13310.5
      seed: 0
      n_envs: 10
      sampler:
        n_candidates: 5
        batch_precision: float32
      dataset_id: habi-zoo/pointmaze/umaze-v2
      without_critic:
        normalized_score: 32.66
        normalized_score_se: 4.59
        mean_return: 80.57
        return_se: 9.402
        success_rate: 0.59
        episodes: 100
        decisions_per_second: 29064.8
        seed: 0
        n_envs: 10
        sampler:
          n_candidates: 1
          batch_precision: float32
        dataset_id: habi-zoo/pointmaze/umaze-v2
      note: CPU budget, habitized from the bundled dv-maze2d-umaze (20,000 labeled states, 20 teacher candidates each); evaluated
        with habi-zoo eval --episodes 100 --n-envs 10 on habi-zoo/pointmaze/umaze-v2 references
  hi-dql-maze2d-umaze:
    algo: hi
    task: maze2d-umaze
    status: bundled
    dataset_id: habi-zoo/pointmaze/umaze-v2
    teacher: dql-maze2d-umaze
    file: hi-dql-maze2d-umaze.zip
    sha256: cbfff78ee4e491a395b296eed06a1dc07e0d2dafaacdc6de8d43208f92c95348
    bundled_path: zoo/hi-dql-maze2d-umaze.zip
    budget:
      gradient_steps: 20000
      paper_gradient_steps: 1000000
      profile: cpu
      labeled_states: 100000
      teacher_candidates: 50
      stored_candidates: 20
      seed: 0
      machine: 2-core Intel Xeon VM, no GPU, torch 2.13.0+cpu, 1 thread
    results:
      normalized_score: -0.933
      normalized_score_se: 1.584
      mean_return: 11.77
      return_se: 3.245
      success_rate: 0.17
      episodes: 100
      decisions_per_second: 11520.8
      dataset_id: habi-zoo/pointmaze/umaze-v2
      without_critic:
        normalized_score: 2.119
        normalized_score_se: 2.378
        mean_return: 18.02
        return_se: 4.87
        success_rate: 0.21
        episodes: 100
        decisions_per_second: 25144.3
        dataset_id: habi-zoo/pointmaze/umaze-v2
      note: CPU budget, habitized from the bundled dql-maze2d-umaze; evaluated with --episodes 100 --n-envs 10
  hi-maze2d-medium:
    algo: hi
    task: maze2d-medium
    status: not_trained
    dataset_id: habi-zoo/pointmaze/medium-v2
    teacher: dv-maze2d-medium
    reason: not trained yet; its dataset is regenerated with `habi-zoo datasets generate maze2d-medium`
  hi-dql-maze2d-medium:
    algo: hi
    task: maze2d-medium
    status: not_trained
    dataset_id: habi-zoo/pointmaze/medium-v2
    teacher: dql-maze2d-medium
    reason: not trained yet (HI habitized from the DQL teacher instead of DV); its dataset is regenerated with `habi-zoo datasets
      generate maze2d-medium`
  hi-maze2d-large:
    algo: hi
    task: maze2d-large
    status: not_trained
    dataset_id: habi-zoo/pointmaze/large-v2
    teacher: dv-maze2d-large
    reason: not trained yet; its dataset is regenerated with `habi-zoo datasets generate maze2d-large`
  hi-dql-maze2d-large:
    algo: hi
    task: maze2d-large
    status: not_trained
    dataset_id: habi-zoo/pointmaze/large-v2
    teacher: dql-maze2d-large
    reason: not trained yet (HI habitized from the DQL teacher instead of DV); its dataset is regenerated with `habi-zoo datasets
      generate maze2d-large`
  hi-hopper-medium:
    algo: hi
    task: hopper-medium
    status: not_trained
    dataset_id: habi-zoo/hopper/medium-v0
    teacher: dql-hopper-medium
    reason: its dataset comes from `habi-zoo datasets generate hopper-medium` (D4RL's procedure, about 1-3 h of one CPU core)
  hi-hopper-medium-replay:
    algo: hi
    task: hopper-medium-replay
    status: not_trained
    dataset_id: habi-zoo/hopper/medium-replay-v0
    teacher: dql-hopper-medium-replay
    reason: its dataset comes from `habi-zoo datasets generate hopper-medium-replay` (D4RL's procedure, about 1-3 h of one
      CPU core)
  hi-hopper-medium-expert:
    algo: hi
    task: hopper-medium-expert
    status: not_trained
    dataset_id: habi-zoo/hopper/medium-expert-v0
    teacher: dql-hopper-medium-expert
    reason: its dataset comes from `habi-zoo datasets generate hopper-medium-expert` (D4RL's procedure, about 1-3 h of one
      CPU core)
  hi-halfcheetah-medium:
    algo: hi
    task: halfcheetah-medium
    status: not_trained
    dataset_id: habi-zoo/halfcheetah/medium-v0
    teacher: dql-halfcheetah-medium
    reason: its dataset comes from `habi-zoo datasets generate halfcheetah-medium` (D4RL's procedure, about 1-3 h of one CPU
      core)
  hi-halfcheetah-medium-replay:
    algo: hi
    task: halfcheetah-medium-replay
    status: not_trained
    dataset_id: habi-zoo/halfcheetah/medium-replay-v0
    teacher: dql-halfcheetah-medium-replay
    reason: its dataset comes from `habi-zoo datasets generate halfcheetah-medium-replay` (D4RL's procedure, about 1-3 h of
      one CPU core)
  hi-halfcheetah-medium-expert:
    algo: hi
    task: halfcheetah-medium-expert
    status: not_trained
    dataset_id: habi-zoo/halfcheetah/medium-expert-v0
    teacher: dql-halfcheetah-medium-expert
    reason: its dataset comes from `habi-zoo datasets generate halfcheetah-medium-expert` (D4RL's procedure, about 1-3 h of
      one CPU core)
  hi-walker2d-medium:
    algo: hi
    task: walker2d-medium
    status: not_trained
    dataset_id: habi-zoo/walker2d/medium-v0
    teacher: dql-walker2d-medium
    reason: its dataset comes from `habi-zoo datasets generate walker2d-medium` (D4RL's procedure, about 1-3 h of one CPU
      core)
  hi-walker2d-medium-replay:
    algo: hi
    task: walker2d-medium-replay
    status: not_trained
    dataset_id: habi-zoo/walker2d/medium-replay-v0
    teacher: dql-walker2d-medium-replay
    reason: its dataset comes from `habi-zoo datasets generate walker2d-medium-replay` (D4RL's procedure, about 1-3 h of one
      CPU core)
  hi-walker2d-medium-expert:
    algo: hi
    task: walker2d-medium-expert
    status: not_trained
    dataset_id: habi-zoo/walker2d/medium-expert-v0
    teacher: dql-walker2d-medium-expert
    reason: its dataset comes from `habi-zoo datasets generate walker2d-medium-expert` (D4RL's procedure, about 1-3 h of one
      CPU core)
  hi-kitchen-complete:
    algo: hi
    task: kitchen-complete
    status: not_trained
    dataset_id: D4RL/kitchen/complete-v2
    teacher: dv-kitchen-complete
    reason: 'nothing has been trained on D4RL/kitchen/complete-v2: its human VR demonstrations cannot be obtained offline
      (with the data, `minari download D4RL/kitchen/complete-v2` and the command below train one). Trained on habi-zoo''s
      scripted demonstrations instead: hi-kitchen-complete-scripted'
  hi-kitchen-partial:
    algo: hi
    task: kitchen-partial
    status: not_trained
    dataset_id: D4RL/kitchen/partial-v2
    teacher: dv-kitchen-partial
    reason: 'nothing has been trained on D4RL/kitchen/partial-v2: its human VR demonstrations cannot be obtained offline (with
      the data, `minari download D4RL/kitchen/partial-v2` and the command below train one). Trained on habi-zoo''s scripted
      demonstrations instead: hi-kitchen-partial-scripted'
  hi-kitchen-mixed:
    algo: hi
    task: kitchen-mixed
    status: not_trained
    dataset_id: D4RL/kitchen/mixed-v2
    teacher: dv-kitchen-mixed
    reason: 'nothing has been trained on D4RL/kitchen/mixed-v2: its human VR demonstrations cannot be obtained offline (with
      the data, `minari download D4RL/kitchen/mixed-v2` and the command below train one). Trained on habi-zoo''s scripted
      demonstrations instead: hi-kitchen-mixed-scripted'
  hi-kitchen-complete-scripted:
    algo: hi
    task: kitchen-complete-scripted
    status: not_trained
    dataset_id: habi-zoo/kitchen/complete-scripted-v0
    teacher: dv-kitchen-complete-scripted
    reason: its dataset comes from `habi-zoo datasets generate kitchen-complete-scripted` (habi-zoo's scripted demonstrator,
      not D4RL's human demonstrations)
  hi-kitchen-partial-scripted:
    algo: hi
    task: kitchen-partial-scripted
    status: bundled
    dataset_id: habi-zoo/kitchen/partial-scripted-v0
    teacher: dv-kitchen-partial-scripted
    file: hi-kitchen-partial-scripted.zip
    sha256: 39390af03eda9d00eff0384edf764cf038743f149294dd6b18f09174a7601a22
    bundled_path: zoo/hi-kitchen-partial-scripted.zip
    budget:
      gradient_steps: 20000
      paper_gradient_steps: 1000000
      profile: cpu
      labeled_states: 10000
      teacher_candidates: 20
      stored_candidates: 20
      latent_dim: 256
      hidden_size: 256
      seed: 0
      train_wall_time_s: 460
      labeling_wall_time_s: about 930 (DV teacher, 10 DDIM steps)
      machine: 2-core Intel Xeon VM, no GPU, torch 2.13.0+cpu, 1 thread
    results:
      normalized_score: 1.0
      normalized_score_se: 0.49
      mean_return: 0.04
      return_se: 0.02
      success_rate: null
      episodes: 100
      decisions_per_second: 6545.5
      seed: 0
      n_envs: 10
      sampler:
        n_candidates: 5
        batch_precision: float32
      dataset_id: habi-zoo/kitchen/partial-scripted-v0
      note: CPU budget (2% of the paper's steps), habitized from dv-kitchen-partial-scripted; evaluated with habi-zoo eval
        --episodes 100 --n-envs 10 on habi-zoo/kitchen/partial-scripted-v0 (scripted demonstrations, not D4RL's)
  hi-kitchen-mixed-scripted:
    algo: hi
    task: kitchen-mixed-scripted
    status: bundled
    dataset_id: habi-zoo/kitchen/mixed-scripted-v0
    teacher: dv-kitchen-mixed-scripted
    file: hi-kitchen-mixed-scripted.zip
    sha256: d19c1e87cd8248a9ad283169b7e08c1f37bd0485db1420ebd1ab8ee754ea7da1
    bundled_path: zoo/hi-kitchen-mixed-scripted.zip
    budget:
      gradient_steps: 20000
      paper_gradient_steps: 1000000
      profile: cpu
      labeled_states: 10000
      teacher_candidates: 20
      stored_candidates: 20
      latent_dim: 256
      hidden_size: 256
      seed: 0
      train_wall_time_s: 493
      labeling_wall_time_s: about 920 (DV teacher, 10 DDIM steps)
      machine: 2-core Intel Xeon VM, no GPU, torch 2.13.0+cpu, 1 thread
    results:
      normalized_score: 1.25
      normalized_score_se: 0.545
      mean_return: 0.05
      return_se: 0.022
      success_rate: null
      episodes: 100
      decisions_per_second: 6807.3
      seed: 0
      n_envs: 10
      sampler:
        n_candidates: 5
        batch_precision: float32
      dataset_id: habi-zoo/kitchen/mixed-scripted-v0
      note: CPU budget (2% of the paper's steps), habitized from dv-kitchen-mixed-scripted; evaluated with habi-zoo eval --episodes
        100 --n-envs 10 on habi-zoo/kitchen/mixed-scripted-v0 (scripted demonstrations, not D4RL's)
  hi-antmaze-medium-play:
    algo: hi
    task: antmaze-medium-play
    status: not_trained
    dataset_id: D4RL/antmaze/medium-play-v1
    teacher: dql-antmaze-medium-play
    reason: D4RL antmaze data need Farama's goal-reaching ant policy, which cannot be obtained offline
  hi-antmaze-medium-diverse:
    algo: hi
    task: antmaze-medium-diverse
    status: not_trained
    dataset_id: D4RL/antmaze/medium-diverse-v1
    teacher: dql-antmaze-medium-diverse
    reason: D4RL antmaze data need Farama's goal-reaching ant policy, which cannot be obtained offline
  hi-antmaze-large-play:
    algo: hi
    task: antmaze-large-play
    status: not_trained
    dataset_id: D4RL/antmaze/large-play-v1
    teacher: dql-antmaze-large-play
    reason: D4RL antmaze data need Farama's goal-reaching ant policy, which cannot be obtained offline
  hi-antmaze-large-diverse:
    algo: hi
    task: antmaze-large-diverse
    status: not_trained
    dataset_id: D4RL/antmaze/large-diverse-v1
    teacher: dql-antmaze-large-diverse
    reason: D4RL antmaze data need Farama's goal-reaching ant policy, which cannot be obtained offline
