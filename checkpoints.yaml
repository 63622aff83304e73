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
    status: bundled
    dataset_id: habi-zoo/pointmaze/medium-v2
    file: dql-maze2d-medium.zip
    sha256: f51a70a9da5b3073ec8141a299f54c240e4c4bf69f02409e7aa592a7ec104143
    bundled_path: zoo/dql-maze2d-medium.zip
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
      train_wall_time_s: 805
      machine: 2-core Intel Xeon VM, no GPU, torch 2.13.0+cpu, 1 thread, two or three jobs at once
    results:
      normalized_score: 21.711
      normalized_score_se: 3.371
      mean_return: 92.93
      return_se: 11.543
      success_rate: 0.65
      episodes: 100
      decisions_per_second: 1711.7
      seed: 0
      n_envs: 10
      sampler:
        n_candidates: 50
        selection: softmax
        temperature: 1.0
      dataset_id: habi-zoo/pointmaze/medium-v2
      note: CPU budget (2% of the paper's steps); evaluated with habi-zoo eval --episodes 100 --n-envs 10 on habi-zoo/pointmaze/medium-v2
        references
  dql-maze2d-large:
    algo: dql
    task: maze2d-large
    status: bundled
    dataset_id: habi-zoo/pointmaze/large-v2
    file: dql-maze2d-large.zip
    sha256: 62ccab208f87ce7ed7080652f9efffe902d5586ba0d936fdc1e533b9b7fe64c0
    bundled_path: zoo/dql-maze2d-large.zip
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
      train_wall_time_s: 1090
      machine: 2-core Intel Xeon VM, no GPU, torch 2.13.0+cpu, 1 thread, three jobs at once
    results:
      normalized_score: 15.626
      normalized_score_se: 1.83
      mean_return: 74.51
      return_se: 8.395
      success_rate: 0.46
      episodes: 100
      decisions_per_second: 1083.6
      seed: 0
      n_envs: 10
      sampler:
        n_candidates: 50
        selection: softmax
        temperature: 1.0
      dataset_id: habi-zoo/pointmaze/large-v2
      note: CPU budget (2% of the paper's steps); evaluated with habi-zoo eval --episodes 100 --n-envs 10 on habi-zoo/pointmaze/large-v2
        references
  dql-hopper-medium:
    algo: dql
    task: hopper-medium
    status: bundled
    dataset_id: habi-zoo/hopper/medium-v0
    file: dql-hopper-medium.zip
    sha256: 31bd5d93763b8c0feeda821dd38c8aea46407669bd644246384989252729a949
    bundled_path: zoo/dql-hopper-medium.zip
    budget:
      gradient_steps: 15000
      paper_gradient_steps: 2000000
      profile: cpu
      hidden_sizes:
      - 256
      - 256
      - 256
      batch_size: 256
      eta: 1.0
      seed: 0
      train_wall_time_s: 975
      machine: 2-core Intel Xeon VM, no GPU, torch 2.13.0+cpu, 1 thread
    results:
      normalized_score: 16.742
      normalized_score_se: 0.252
      mean_return: 524.613
      return_se: 8.213
      success_rate: null
      episodes: 100
      decisions_per_second: 706.4
      seed: 0
      n_envs: 10
      sampler:
        n_candidates: 50
        selection: softmax
        temperature: 1.0
      dataset_id: habi-zoo/hopper/medium-v0
      note: CPU budget (0.75% of the paper's steps), under-trained; evaluated with habi-zoo eval --episodes 100 --n-envs 10
        on habi-zoo's regenerated hopper-medium data (D4RL's procedure, not D4RL's files)
  dql-hopper-medium-replay:
    algo: dql
    task: hopper-medium-replay
    status: bundled
    dataset_id: habi-zoo/hopper/medium-replay-v0
    file: dql-hopper-medium-replay.zip
    sha256: 3715e2d61a0be08e56a2269a8577eea9d6c4409eeb84a1c169a17a0b62f0d5b9
    bundled_path: zoo/dql-hopper-medium-replay.zip
    budget:
      gradient_steps: 15000
      paper_gradient_steps: 2000000
      profile: cpu
      hidden_sizes:
      - 256
      - 256
      - 256
      batch_size: 256
      eta: 1.0
      seed: 0
      train_wall_time_s: 1176
      machine: 2-core Intel Xeon VM, no GPU, torch 2.13.0+cpu, 1 thread
    results:
      normalized_score: 18.727
      normalized_score_se: 0.05
      mean_return: 589.226
      return_se: 1.618
      success_rate: null
      episodes: 100
      decisions_per_second: 736.9
      seed: 0
      n_envs: 10
      sampler:
        n_candidates: 50
        selection: softmax
        temperature: 1.0
      dataset_id: habi-zoo/hopper/medium-replay-v0
      note: CPU budget (0.75% of the paper's steps), under-trained; evaluated with habi-zoo eval --episodes 100 --n-envs 10
        on habi-zoo's regenerated hopper-medium-replay data (D4RL's procedure, not D4RL's files)
  dql-hopper-medium-expert:
    algo: dql
    task: hopper-medium-expert
    status: bundled
    dataset_id: habi-zoo/hopper/medium-expert-v0
    file: dql-hopper-medium-expert.zip
    sha256: a0dcb05689f91a69b19cffa3f20945818011136df738593e54741b1ba57286d7
    bundled_path: zoo/dql-hopper-medium-expert.zip
    budget:
      gradient_steps: 15000
      paper_gradient_steps: 2000000
      profile: cpu
      hidden_sizes:
      - 256
      - 256
      - 256
      batch_size: 256
      eta: 1.0
      seed: 0
      train_wall_time_s: 1578
      machine: 2-core Intel Xeon VM, no GPU, torch 2.13.0+cpu, 1 thread
    results:
      normalized_score: 0.967
      normalized_score_se: 0.009
      mean_return: 11.187
      return_se: 0.295
      success_rate: null
      episodes: 100
      decisions_per_second: 523.9
      seed: 0
      n_envs: 10
      sampler:
        n_candidates: 50
        selection: softmax
        temperature: 1.0
      dataset_id: habi-zoo/hopper/medium-expert-v0
      note: CPU budget (0.75% of the paper's steps), under-trained; evaluated with habi-zoo eval --episodes 100 --n-envs 10
        on habi-zoo's regenerated hopper-medium-expert data (D4RL's procedure, not D4RL's files)
  dql-halfcheetah-medium:
    algo: dql
    task: halfcheetah-medium
    status: bundled
    dataset_id: habi-zoo/halfcheetah/medium-v0
    file: dql-halfcheetah-medium.zip
    sha256: 31709730def51be5c3345ca70b9582e723ef04d36763f5b0a304814cbe460606
    bundled_path: zoo/dql-halfcheetah-medium.zip
    budget:
      gradient_steps: 15000
      paper_gradient_steps: 2000000
      profile: cpu
      hidden_sizes:
      - 256
      - 256
      - 256
      batch_size: 256
      eta: 1.0
      seed: 0
      train_wall_time_s: 8287
      machine: 2-core Intel Xeon VM, no GPU, torch 2.13.0+cpu, 1 thread
      train_wall_time_note: its first 7,500 steps ran niced beside two other jobs; the resumed 7,500 took 511 s (14.7 steps/s)
    results:
      normalized_score: 49.139
      normalized_score_se: 0.078
      mean_return: 5820.576
      return_se: 9.622
      success_rate: null
      episodes: 100
      decisions_per_second: 711.5
      seed: 0
      n_envs: 10
      sampler:
        n_candidates: 50
        selection: softmax
        temperature: 1.0
      dataset_id: habi-zoo/halfcheetah/medium-v0
      note: CPU budget (0.75% of the paper's steps), under-trained; evaluated with habi-zoo eval --episodes 100 --n-envs 10
        on habi-zoo's regenerated halfcheetah-medium data (D4RL's procedure, not D4RL's files)
  dql-halfcheetah-medium-replay:
    algo: dql
    task: halfcheetah-medium-replay
    status: bundled
    dataset_id: habi-zoo/halfcheetah/medium-replay-v0
    file: dql-halfcheetah-medium-replay.zip
    sha256: 38287cf9b9a6c9faf76f4fb60612c265e0f0e32770c265581b2012271c5d180d
    bundled_path: zoo/dql-halfcheetah-medium-replay.zip
    budget:
      gradient_steps: 15000
      paper_gradient_steps: 2000000
      profile: cpu
      hidden_sizes:
      - 256
      - 256
      - 256
      batch_size: 256
      eta: 1.0
      seed: 0
      train_wall_time_s: 1399
      machine: 2-core Intel Xeon VM, no GPU, torch 2.13.0+cpu, 1 thread
    results:
      normalized_score: 44.986
      normalized_score_se: 0.314
      mean_return: 5304.949
      return_se: 38.955
      success_rate: null
      episodes: 100
      decisions_per_second: 533.9
      seed: 0
      n_envs: 10
      sampler:
        n_candidates: 50
        selection: softmax
        temperature: 1.0
      dataset_id: habi-zoo/halfcheetah/medium-replay-v0
      note: CPU budget (0.75% of the paper's steps), under-trained; evaluated with habi-zoo eval --episodes 100 --n-envs 10
        on habi-zoo's regenerated halfcheetah-medium-replay data (D4RL's procedure, not D4RL's files)
  dql-halfcheetah-medium-expert:
    algo: dql
    task: halfcheetah-medium-expert
    status: bundled
    dataset_id: habi-zoo/halfcheetah/medium-expert-v0
    file: dql-halfcheetah-medium-expert.zip
    sha256: 8515e0a27273b72c0a0bdff3d1d90e5f586403b93b93605cf9a2d5b495aa83ef
    bundled_path: zoo/dql-halfcheetah-medium-expert.zip
    budget:
      gradient_steps: 15000
      paper_gradient_steps: 2000000
      profile: cpu
      hidden_sizes:
      - 256
      - 256
      - 256
      batch_size: 256
      eta: 1.0
      seed: 0
      train_wall_time_s: 1480
      machine: 2-core Intel Xeon VM, no GPU, torch 2.13.0+cpu, 1 thread
    results:
      normalized_score: 2.979
      normalized_score_se: 0.229
      mean_return: 89.646
      return_se: 28.416
      success_rate: null
      episodes: 100
      decisions_per_second: 527.6
      seed: 0
      n_envs: 10
      sampler:
        n_candidates: 50
        selection: softmax
        temperature: 1.0
      dataset_id: habi-zoo/halfcheetah/medium-expert-v0
      note: CPU budget (0.75% of the paper's steps), under-trained; evaluated with habi-zoo eval --episodes 100 --n-envs 10
        on habi-zoo's regenerated halfcheetah-medium-expert data (D4RL's procedure, not D4RL's files)
  dql-walker2d-medium:
    algo: dql
    task: walker2d-medium
    status: bundled
    dataset_id: habi-zoo/walker2d/medium-v0
    file: dql-walker2d-medium.zip
    sha256: 5d039d7c66e16ace4f10999a5abc6900d6820bf5a84e77fbc4e4226848bdccc1
    bundled_path: zoo/dql-walker2d-medium.zip
    budget:
      gradient_steps: 15000
      paper_gradient_steps: 2000000
      profile: cpu
      hidden_sizes:
      - 256
      - 256
      - 256
      batch_size: 256
      eta: 1.0
      seed: 0
      train_wall_time_s: 1200
      machine: 2-core Intel Xeon VM, no GPU, torch 2.13.0+cpu, 1 thread
    results:
      normalized_score: 9.174
      normalized_score_se: 0.15
      mean_return: 422.791
      return_se: 6.896
      success_rate: null
      episodes: 100
      decisions_per_second: 742.9
      seed: 0
      n_envs: 10
      sampler:
        n_candidates: 50
        selection: softmax
        temperature: 1.0
      dataset_id: habi-zoo/walker2d/medium-v0
      note: CPU budget (0.75% of the paper's steps), under-trained; evaluated with habi-zoo eval --episodes 100 --n-envs 10
        on habi-zoo's regenerated walker2d-medium data (D4RL's procedure, not D4RL's files)
  dql-walker2d-medium-replay:
    algo: dql
    task: walker2d-medium-replay
    status: bundled
    dataset_id: habi-zoo/walker2d/medium-replay-v0
    file: dql-walker2d-medium-replay.zip
    sha256: ff0bb385f55fb6fbc49893b91128378d5d253f33a2adb12291a1325e6ac1143f
    bundled_path: zoo/dql-walker2d-medium-replay.zip
    budget:
      gradient_steps: 15000
      paper_gradient_steps: 2000000
      profile: cpu
      hidden_sizes:
      - 256
      - 256
      - 256
      batch_size: 256
      eta: 1.0
      seed: 0
      train_wall_time_s: 1092
      machine: 2-core Intel Xeon VM, no GPU, torch 2.13.0+cpu, 1 thread
    results:
      normalized_score: 11.148
      normalized_score_se: 0.536
      mean_return: 513.409
      return_se: 24.607
      success_rate: null
      episodes: 100
      decisions_per_second: 681.3
      seed: 0
      n_envs: 10
      sampler:
        n_candidates: 50
        selection: softmax
        temperature: 1.0
      dataset_id: habi-zoo/walker2d/medium-replay-v0
      note: CPU budget (0.75% of the paper's steps), under-trained; evaluated with habi-zoo eval --episodes 100 --n-envs 10
        on habi-zoo's regenerated walker2d-medium-replay data (D4RL's procedure, not D4RL's files)
  dql-walker2d-medium-expert:
    algo: dql
    task: walker2d-medium-expert
    status: bundled
    dataset_id: habi-zoo/walker2d/medium-expert-v0
    file: dql-walker2d-medium-expert.zip
    sha256: 4847b807c6b651a0f8199e876a8d37a147ff812d81956ddd722adacda850fd3a
    bundled_path: zoo/dql-walker2d-medium-expert.zip
    budget:
      gradient_steps: 15000
      paper_gradient_steps: 2000000
      profile: cpu
      hidden_sizes:
      - 256
      - 256
      - 256
      batch_size: 256
      eta: 1.0
      seed: 0
      train_wall_time_s: 1027
      machine: 2-core Intel Xeon VM, no GPU, torch 2.13.0+cpu, 1 thread
    results:
      normalized_score: 13.395
      normalized_score_se: 0.609
      mean_return: 616.553
      return_se: 27.962
      success_rate: null
      episodes: 100
      decisions_per_second: 365.6
      seed: 0
      n_envs: 10
      sampler:
        n_candidates: 50
        selection: softmax
        temperature: 1.0
      dataset_id: habi-zoo/walker2d/medium-expert-v0
      note: CPU budget (0.75% of the paper's steps), under-trained; evaluated with habi-zoo eval --episodes 100 --n-envs 10
        on habi-zoo's regenerated walker2d-medium-expert data (D4RL's procedure, not D4RL's files)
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
    status: bundled
    dataset_id: habi-zoo/pointmaze/medium-v2
    file: dv-maze2d-medium.zip
    sha256: 394d7180bb5fb18d452ebda1089d39563a98e608c388ac15731fa4335046b70f
    bundled_path: zoo/dv-maze2d-medium.zip
    budget:
      gradient_steps: 20000
      paper_gradient_steps: 1000000
      profile: cpu
      d_model: 128
      depth: 2
      batch_size: 64
      ema_decay: 0.999
      seed: 0
      train_wall_time_s: 4495
      eval_candidates: 10
      eval_sampling_steps: 10
      machine: 2-core Intel Xeon VM, no GPU, torch 2.13.0+cpu, 1 thread, two or three jobs at once
    results:
      normalized_score: 13.832
      normalized_score_se: 4.78
      mean_return: 65.95
      return_se: 16.37
      success_rate: 0.21
      episodes: 100
      decisions_per_second: 51.7
      seed: 0
      n_envs: 10
      sampler:
        n_candidates: 10
        sampling_steps: 10
      dataset_id: habi-zoo/pointmaze/medium-v2
      note: 'CPU budget (2% of the paper''s steps); sampler saved with 10 candidates and 10 DDIM steps (paper: 50 and 20);
        evaluated with habi-zoo eval --episodes 100 --n-envs 10 on habi-zoo/pointmaze/medium-v2 references'
  dv-maze2d-large:
    algo: dv
    task: maze2d-large
    status: bundled
    dataset_id: habi-zoo/pointmaze/large-v2
    file: dv-maze2d-large.zip
    sha256: 5d5cd66a99a31d6130d97eec156af10d7296ae58d6b1936fedf00b3c6a6e8a98
    bundled_path: zoo/dv-maze2d-large.zip
    budget:
      gradient_steps: 20000
      paper_gradient_steps: 1000000
      profile: cpu
      d_model: 128
      depth: 2
      batch_size: 64
      ema_decay: 0.999
      seed: 0
      train_wall_time_s: 4512
      eval_candidates: 10
      eval_sampling_steps: 10
      machine: 2-core Intel Xeon VM, no GPU, torch 2.13.0+cpu, 1 thread, two or three jobs at once
    results:
      normalized_score: 9.66
      normalized_score_se: 3.154
      mean_return: 47.14
      return_se: 14.47
      success_rate: 0.21
      episodes: 100
      decisions_per_second: 52.0
      seed: 0
      n_envs: 10
      sampler:
        n_candidates: 10
        sampling_steps: 10
      dataset_id: habi-zoo/pointmaze/large-v2
      note: 'CPU budget (2% of the paper''s steps); sampler saved with 10 candidates and 10 DDIM steps (paper: 50 and 20);
        evaluated with habi-zoo eval --episodes 100 --n-envs 10 on habi-zoo/pointmaze/large-v2 references'
  dv-hopper-medium:
    algo: dv
    task: hopper-medium
    status: not_trained
    dataset_id: habi-zoo/hopper/medium-v0
    reason: the paper habitizes DQL on locomotion, so the zoo's hopper-medium pair is dql-hopper-medium and hi-hopper-medium;
      its dataset comes from `habi-zoo datasets generate hopper-medium` (D4RL's procedure, about 1-3 h of one CPU core)
  dv-hopper-medium-replay:
    algo: dv
    task: hopper-medium-replay
    status: not_trained
    dataset_id: habi-zoo/hopper/medium-replay-v0
    reason: the paper habitizes DQL on locomotion, so the zoo's hopper-medium-replay pair is dql-hopper-medium-replay and
      hi-hopper-medium-replay; its dataset comes from `habi-zoo datasets generate hopper-medium-replay` (D4RL's procedure,
      about 1-3 h of one CPU core)
  dv-hopper-medium-expert:
    algo: dv
    task: hopper-medium-expert
    status: not_trained
    dataset_id: habi-zoo/hopper/medium-expert-v0
    reason: the paper habitizes DQL on locomotion, so the zoo's hopper-medium-expert pair is dql-hopper-medium-expert and
      hi-hopper-medium-expert; its dataset comes from `habi-zoo datasets generate hopper-medium-expert` (D4RL's procedure,
      about 1-3 h of one CPU core)
  dv-halfcheetah-medium:
    algo: dv
    task: halfcheetah-medium
    status: not_trained
    dataset_id: habi-zoo/halfcheetah/medium-v0
    reason: the paper habitizes DQL on locomotion, so the zoo's halfcheetah-medium pair is dql-halfcheetah-medium and hi-halfcheetah-medium;
      its dataset comes from `habi-zoo datasets generate halfcheetah-medium` (D4RL's procedure, about 1-3 h of one CPU core)
  dv-halfcheetah-medium-replay:
    algo: dv
    task: halfcheetah-medium-replay
    status: not_trained
    dataset_id: habi-zoo/halfcheetah/medium-replay-v0
    reason: the paper habitizes DQL on locomotion, so the zoo's halfcheetah-medium-replay pair is dql-halfcheetah-medium-replay
      and hi-halfcheetah-medium-replay; its dataset comes from `habi-zoo datasets generate halfcheetah-medium-replay` (D4RL's
      procedure, about 1-3 h of one CPU core)
  dv-halfcheetah-medium-expert:
    algo: dv
    task: halfcheetah-medium-expert
    status: not_trained
    dataset_id: habi-zoo/halfcheetah/medium-expert-v0
    reason: the paper habitizes DQL on locomotion, so the zoo's halfcheetah-medium-expert pair is dql-halfcheetah-medium-expert
      and hi-halfcheetah-medium-expert; its dataset comes from `habi-zoo datasets generate halfcheetah-medium-expert` (D4RL's
      procedure, about 1-3 h of one CPU core)
  dv-walker2d-medium:
    algo: dv
    task: walker2d-medium
    status: not_trained
    dataset_id: habi-zoo/walker2d/medium-v0
    reason: the paper habitizes DQL on locomotion, so the zoo's walker2d-medium pair is dql-walker2d-medium and hi-walker2d-medium;
      its dataset comes from `habi-zoo datasets generate walker2d-medium` (D4RL's procedure, about 1-3 h of one CPU core)
  dv-walker2d-medium-replay:
    algo: dv
    task: walker2d-medium-replay
    status: not_trained
    dataset_id: habi-zoo/walker2d/medium-replay-v0
    reason: the paper habitizes DQL on locomotion, so the zoo's walker2d-medium-replay pair is dql-walker2d-medium-replay
      and hi-walker2d-medium-replay; its dataset comes from `habi-zoo datasets generate walker2d-medium-replay` (D4RL's procedure,
      about 1-3 h of one CPU core)
  dv-walker2d-medium-expert:
    algo: dv
    task: walker2d-medium-expert
    status: not_trained
    dataset_id: habi-zoo/walker2d/medium-expert-v0
    reason: the paper habitizes DQL on locomotion, so the zoo's walker2d-medium-expert pair is dql-walker2d-medium-expert
      and hi-walker2d-medium-expert; its dataset comes from `habi-zoo datasets generate walker2d-medium-expert` (D4RL's procedure,
      about 1-3 h of one CPU core)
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
      decisions_per_second: 16272.3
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
        decisions_per_second: 45710.4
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
      normalized_score: 1.855
      normalized_score_se: 2.107
      mean_return: 17.48
      return_se: 4.316
      success_rate: 0.21
      episodes: 100
      decisions_per_second: 15633.4
      seed: 0
      n_envs: 10
      sampler:
        n_candidates: 5
        batch_precision: float32
      dataset_id: habi-zoo/pointmaze/umaze-v2
      without_critic:
        normalized_score: 2.119
        normalized_score_se: 2.378
        mean_return: 18.02
        return_se: 4.87
        success_rate: 0.21
        episodes: 100
        decisions_per_second: 49498.5
        seed: 0
        n_envs: 10
        sampler:
          n_candidates: 1
          batch_precision: float32
        dataset_id: habi-zoo/pointmaze/umaze-v2
      note: CPU budget, habitized from the bundled dql-maze2d-umaze; evaluated with --episodes 100 --n-envs 10
  hi-maze2d-medium:
    algo: hi
    task: maze2d-medium
    status: bundled
    dataset_id: habi-zoo/pointmaze/medium-v2
    teacher: dv-maze2d-medium
    file: hi-maze2d-medium.zip
    sha256: b30d8c0df1b462cf1c44ecadfc4f20ac31cd512986ee910158d870428aa9f583
    bundled_path: zoo/hi-maze2d-medium.zip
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
      train_wall_time_s: 474
      labeling_wall_time_s: about 1640 (DV teacher, 10 plans x 10 DDIM steps, two jobs at once)
      machine: 2-core Intel Xeon VM, no GPU, torch 2.13.0+cpu, 1 thread
    results:
      normalized_score: 25.004
      normalized_score_se: 5.864
      mean_return: 104.21
      return_se: 20.083
      success_rate: 0.27
      episodes: 100
      decisions_per_second: 20826.8
      seed: 0
      n_envs: 10
      sampler:
        n_candidates: 5
        batch_precision: float32
      dataset_id: habi-zoo/pointmaze/medium-v2
      without_critic:
        normalized_score: 35.879
        normalized_score_se: 6.554
        mean_return: 141.45
        return_se: 22.446
        success_rate: 0.29
        episodes: 100
        decisions_per_second: 58373.5
        seed: 0
        n_envs: 10
        sampler:
          n_candidates: 1
          batch_precision: float32
        dataset_id: habi-zoo/pointmaze/medium-v2
      note: CPU budget, habitized from the bundled dv-maze2d-medium (20,000 labeled states, 20 teacher candidates each); evaluated
        with habi-zoo eval --episodes 100 --n-envs 10 on habi-zoo/pointmaze/medium-v2 references
  hi-dql-maze2d-medium:
    algo: hi
    task: maze2d-medium
    status: bundled
    dataset_id: habi-zoo/pointmaze/medium-v2
    teacher: dql-maze2d-medium
    file: hi-dql-maze2d-medium.zip
    sha256: efab991ad1a61456cc5ac6d70ef9ac155d3548a3d238ac64f9aaa79b5b157521
    bundled_path: zoo/hi-dql-maze2d-medium.zip
    budget:
      gradient_steps: 20000
      paper_gradient_steps: 1000000
      profile: cpu
      labeled_states: 100000
      teacher_candidates: 50
      stored_candidates: 20
      latent_dim: 256
      hidden_size: 256
      seed: 0
      train_wall_time_s: 837
      machine: 2-core Intel Xeon VM, no GPU, torch 2.13.0+cpu, 1 thread, three jobs at once
    results:
      normalized_score: 19.842
      normalized_score_se: 2.532
      mean_return: 86.53
      return_se: 8.67
      success_rate: 0.6
      episodes: 100
      decisions_per_second: 15868.3
      seed: 0
      n_envs: 10
      sampler:
        n_candidates: 5
        batch_precision: float32
      dataset_id: habi-zoo/pointmaze/medium-v2
      without_critic:
        normalized_score: 13.362
        normalized_score_se: 2.497
        mean_return: 64.34
        return_se: 8.55
        success_rate: 0.46
        episodes: 100
        decisions_per_second: 33403.6
        seed: 0
        n_envs: 10
        sampler:
          n_candidates: 1
          batch_precision: float32
        dataset_id: habi-zoo/pointmaze/medium-v2
      note: CPU budget, habitized from the bundled dql-maze2d-medium (100,000 labeled states, 50 teacher candidates each,
        labeling included in the wall time); evaluated with habi-zoo eval --episodes 100 --n-envs 10 on habi-zoo/pointmaze/medium-v2
        references
  hi-maze2d-large:
    algo: hi
    task: maze2d-large
    status: bundled
    dataset_id: habi-zoo/pointmaze/large-v2
    teacher: dv-maze2d-large
    file: hi-maze2d-large.zip
    sha256: bd2ffecc37c5831e7f7470688e1d61f23d95656a5d94ffec21afd666e0d2246d
    bundled_path: zoo/hi-maze2d-large.zip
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
      train_wall_time_s: 477
      labeling_wall_time_s: about 1630 (DV teacher, 10 plans x 10 DDIM steps, two jobs at once)
      machine: 2-core Intel Xeon VM, no GPU, torch 2.13.0+cpu, 1 thread
    results:
      normalized_score: 22.272
      normalized_score_se: 5.189
      mean_return: 105.0
      return_se: 23.805
      success_rate: 0.19
      episodes: 100
      decisions_per_second: 21304.0
      seed: 0
      n_envs: 10
      sampler:
        n_candidates: 5
        batch_precision: float32
      dataset_id: habi-zoo/pointmaze/large-v2
      without_critic:
        normalized_score: 7.72
        normalized_score_se: 3.333
        mean_return: 38.24
        return_se: 15.29
        success_rate: 0.06
        episodes: 100
        decisions_per_second: 64787.9
        seed: 0
        n_envs: 10
        sampler:
          n_candidates: 1
          batch_precision: float32
        dataset_id: habi-zoo/pointmaze/large-v2
      note: CPU budget, habitized from the bundled dv-maze2d-large (20,000 labeled states, 20 teacher candidates each); evaluated
        with habi-zoo eval --episodes 100 --n-envs 10 on habi-zoo/pointmaze/large-v2 references
  hi-dql-maze2d-large:
    algo: hi
    task: maze2d-large
    status: bundled
    dataset_id: habi-zoo/pointmaze/large-v2
    teacher: dql-maze2d-large
    file: hi-dql-maze2d-large.zip
    sha256: a0e0925846bf765fb97260f4b871d211453636747ca9d6a3e36fb3f93e37fec6
    bundled_path: zoo/hi-dql-maze2d-large.zip
    budget:
      gradient_steps: 20000
      paper_gradient_steps: 1000000
      profile: cpu
      labeled_states: 100000
      teacher_candidates: 50
      stored_candidates: 20
      latent_dim: 256
      hidden_size: 256
      seed: 0
      train_wall_time_s: 877
      machine: 2-core Intel Xeon VM, no GPU, torch 2.13.0+cpu, 1 thread, three jobs at once
    results:
      normalized_score: 15.033
      normalized_score_se: 1.786
      mean_return: 71.79
      return_se: 8.196
      success_rate: 0.46
      episodes: 100
      decisions_per_second: 13726.3
      seed: 0
      n_envs: 10
      sampler:
        n_candidates: 5
        batch_precision: float32
      dataset_id: habi-zoo/pointmaze/large-v2
      without_critic:
        normalized_score: 13.351
        normalized_score_se: 1.794
        mean_return: 64.07
        return_se: 8.233
        success_rate: 0.41
        episodes: 100
        decisions_per_second: 33282.9
        seed: 0
        n_envs: 10
        sampler:
          n_candidates: 1
          batch_precision: float32
        dataset_id: habi-zoo/pointmaze/large-v2
      note: CPU budget, habitized from the bundled dql-maze2d-large (100,000 labeled states, 50 teacher candidates each, labeling
        included in the wall time); evaluated with habi-zoo eval --episodes 100 --n-envs 10 on habi-zoo/pointmaze/large-v2
        references
  hi-hopper-medium:
    algo: hi
    task: hopper-medium
    status: bundled
    dataset_id: habi-zoo/hopper/medium-v0
    teacher: dql-hopper-medium
    file: hi-hopper-medium.zip
    sha256: 70035d8d03c095ad4030ec2151526fcca708a2b0607c3aaf582088b5f362b199
    bundled_path: zoo/hi-hopper-medium.zip
    budget:
      gradient_steps: 20000
      paper_gradient_steps: 1000000
      profile: cpu
      labeled_states: 100000
      teacher_candidates: 50
      stored_candidates: 10
      latent_dim: 256
      hidden_size: 256
      seed: 0
      train_wall_time_s: 578
      labeling_wall_time_s: 218
      machine: 2-core Intel Xeon VM, no GPU, torch 2.13.0+cpu, 1 thread
    results:
      normalized_score: 16.422
      normalized_score_se: 0.589
      mean_return: 514.195
      return_se: 19.163
      success_rate: null
      episodes: 100
      decisions_per_second: 14983.6
      seed: 0
      n_envs: 10
      sampler:
        n_candidates: 5
        batch_precision: float32
      dataset_id: habi-zoo/hopper/medium-v0
      without_critic:
        normalized_score: 17.151
        normalized_score_se: 0.56
        mean_return: 537.909
        return_se: 18.212
        success_rate: null
        episodes: 100
        decisions_per_second: 47761.5
        seed: 0
        n_envs: 10
        sampler:
          n_candidates: 1
          batch_precision: float32
        dataset_id: habi-zoo/hopper/medium-v0
      note: habitized from dql-hopper-medium; CPU budget (2% of the paper's steps); evaluated with habi-zoo eval --episodes
        100 --n-envs 10 on habi-zoo's regenerated hopper-medium data
  hi-hopper-medium-replay:
    algo: hi
    task: hopper-medium-replay
    status: bundled
    dataset_id: habi-zoo/hopper/medium-replay-v0
    teacher: dql-hopper-medium-replay
    file: hi-hopper-medium-replay.zip
    sha256: 6dec2873c51b9e6ff99d0b6796aaacb9a7570ebd1a7d3d0a7c89e094d2fd2203
    bundled_path: zoo/hi-hopper-medium-replay.zip
    budget:
      gradient_steps: 20000
      paper_gradient_steps: 1000000
      profile: cpu
      labeled_states: 100000
      teacher_candidates: 50
      stored_candidates: 10
      latent_dim: 256
      hidden_size: 256
      seed: 0
      train_wall_time_s: 800
      labeling_wall_time_s: 278
      machine: 2-core Intel Xeon VM, no GPU, torch 2.13.0+cpu, 1 thread
    results:
      normalized_score: 17.955
      normalized_score_se: 0.153
      mean_return: 564.095
      return_se: 4.978
      success_rate: null
      episodes: 100
      decisions_per_second: 15408.5
      seed: 0
      n_envs: 10
      sampler:
        n_candidates: 5
        batch_precision: float32
      dataset_id: habi-zoo/hopper/medium-replay-v0
      without_critic:
        normalized_score: 18.099
        normalized_score_se: 0.233
        mean_return: 568.78
        return_se: 7.567
        success_rate: null
        episodes: 100
        decisions_per_second: 43568.3
        seed: 0
        n_envs: 10
        sampler:
          n_candidates: 1
          batch_precision: float32
        dataset_id: habi-zoo/hopper/medium-replay-v0
      note: habitized from dql-hopper-medium-replay; CPU budget (2% of the paper's steps); evaluated with habi-zoo eval --episodes
        100 --n-envs 10 on habi-zoo's regenerated hopper-medium-replay data
  hi-hopper-medium-expert:
    algo: hi
    task: hopper-medium-expert
    status: bundled
    dataset_id: habi-zoo/hopper/medium-expert-v0
    teacher: dql-hopper-medium-expert
    file: hi-hopper-medium-expert.zip
    sha256: 09b1f5d71ace810307fbff89f5aa9e38a6720589e17c07bc9a03f829b29130c3
    bundled_path: zoo/hi-hopper-medium-expert.zip
    budget:
      gradient_steps: 20000
      paper_gradient_steps: 1000000
      profile: cpu
      labeled_states: 100000
      teacher_candidates: 50
      stored_candidates: 10
      latent_dim: 256
      hidden_size: 256
      seed: 0
      train_wall_time_s: 664
      labeling_wall_time_s: 316
      machine: 2-core Intel Xeon VM, no GPU, torch 2.13.0+cpu, 1 thread
    results:
      normalized_score: 0.912
      normalized_score_se: 0.004
      mean_return: 9.422
      return_se: 0.115
      success_rate: null
      episodes: 100
      decisions_per_second: 15750.0
      seed: 0
      n_envs: 10
      sampler:
        n_candidates: 5
        batch_precision: float32
      dataset_id: habi-zoo/hopper/medium-expert-v0
      without_critic:
        normalized_score: 0.924
        normalized_score_se: 0.007
        mean_return: 9.791
        return_se: 0.216
        success_rate: null
        episodes: 100
        decisions_per_second: 41287.9
        seed: 0
        n_envs: 10
        sampler:
          n_candidates: 1
          batch_precision: float32
        dataset_id: habi-zoo/hopper/medium-expert-v0
      note: habitized from dql-hopper-medium-expert; CPU budget (2% of the paper's steps); evaluated with habi-zoo eval --episodes
        100 --n-envs 10 on habi-zoo's regenerated hopper-medium-expert data
  hi-halfcheetah-medium:
    algo: hi
    task: halfcheetah-medium
    status: bundled
    dataset_id: habi-zoo/halfcheetah/medium-v0
    teacher: dql-halfcheetah-medium
    file: hi-halfcheetah-medium.zip
    sha256: 505b71edc5ebe43173018c4a4b5b9772e38d521be4807ddc82471bed7e5aba66
    bundled_path: zoo/hi-halfcheetah-medium.zip
    budget:
      gradient_steps: 20000
      paper_gradient_steps: 1000000
      profile: cpu
      labeled_states: 100000
      teacher_candidates: 50
      stored_candidates: 10
      latent_dim: 256
      hidden_size: 256
      seed: 0
      train_wall_time_s: 473
      labeling_wall_time_s: 201
      machine: 2-core Intel Xeon VM, no GPU, torch 2.13.0+cpu, 1 thread
    results:
      normalized_score: 48.903
      normalized_score_se: 0.108
      mean_return: 5791.26
      return_se: 13.444
      success_rate: null
      episodes: 100
      decisions_per_second: 16734.5
      seed: 0
      n_envs: 10
      sampler:
        n_candidates: 5
        batch_precision: float32
      dataset_id: habi-zoo/halfcheetah/medium-v0
      without_critic:
        normalized_score: 48.972
        normalized_score_se: 0.087
        mean_return: 5799.82
        return_se: 10.758
        success_rate: null
        episodes: 100
        decisions_per_second: 39230.2
        seed: 0
        n_envs: 10
        sampler:
          n_candidates: 1
          batch_precision: float32
        dataset_id: habi-zoo/halfcheetah/medium-v0
      note: habitized from dql-halfcheetah-medium; CPU budget (2% of the paper's steps); evaluated with habi-zoo eval --episodes
        100 --n-envs 10 on habi-zoo's regenerated halfcheetah-medium data
  hi-halfcheetah-medium-replay:
    algo: hi
    task: halfcheetah-medium-replay
    status: bundled
    dataset_id: habi-zoo/halfcheetah/medium-replay-v0
    teacher: dql-halfcheetah-medium-replay
    file: hi-halfcheetah-medium-replay.zip
    sha256: 9f09be64e857cc5eef893acfe324a2cb80685a4fe4336390726c556b98820f06
    bundled_path: zoo/hi-halfcheetah-medium-replay.zip
    budget:
      gradient_steps: 20000
      paper_gradient_steps: 1000000
      profile: cpu
      labeled_states: 100000
      teacher_candidates: 50
      stored_candidates: 10
      latent_dim: 256
      hidden_size: 256
      seed: 0
      train_wall_time_s: 475
      labeling_wall_time_s: 331
      machine: 2-core Intel Xeon VM, no GPU, torch 2.13.0+cpu, 1 thread
    results:
      normalized_score: 43.632
      normalized_score_se: 0.086
      mean_return: 5136.806
      return_se: 10.697
      success_rate: null
      episodes: 100
      decisions_per_second: 3823.9
      seed: 0
      n_envs: 10
      sampler:
        n_candidates: 5
        batch_precision: float32
      dataset_id: habi-zoo/halfcheetah/medium-replay-v0
      without_critic:
        normalized_score: 43.184
        normalized_score_se: 0.128
        mean_return: 5081.211
        return_se: 15.904
        success_rate: null
        episodes: 100
        decisions_per_second: 49819.2
        seed: 0
        n_envs: 10
        sampler:
          n_candidates: 1
          batch_precision: float32
        dataset_id: habi-zoo/halfcheetah/medium-replay-v0
      note: habitized from dql-halfcheetah-medium-replay; CPU budget (2% of the paper's steps); evaluated with habi-zoo eval
        --episodes 100 --n-envs 10 on habi-zoo's regenerated halfcheetah-medium-replay data
  hi-halfcheetah-medium-expert:
    algo: hi
    task: halfcheetah-medium-expert
    status: bundled
    dataset_id: habi-zoo/halfcheetah/medium-expert-v0
    teacher: dql-halfcheetah-medium-expert
    file: hi-halfcheetah-medium-expert.zip
    sha256: 873a2b133959dcd799e49709f41ccdfa05688187b2f1f6fe3f16866096b067c6
    bundled_path: zoo/hi-halfcheetah-medium-expert.zip
    budget:
      gradient_steps: 20000
      paper_gradient_steps: 1000000
      profile: cpu
      labeled_states: 100000
      teacher_candidates: 50
      stored_candidates: 10
      latent_dim: 256
      hidden_size: 256
      seed: 0
      train_wall_time_s: 410
      labeling_wall_time_s: 199
      machine: 2-core Intel Xeon VM, no GPU, torch 2.13.0+cpu, 1 thread
    results:
      normalized_score: 2.219
      normalized_score_se: 0.159
      mean_return: -4.735
      return_se: 19.69
      success_rate: null
      episodes: 100
      decisions_per_second: 17044.3
      seed: 0
      n_envs: 10
      sampler:
        n_candidates: 5
        batch_precision: float32
      dataset_id: habi-zoo/halfcheetah/medium-expert-v0
      without_critic:
        normalized_score: 2.135
        normalized_score_se: 0.183
        mean_return: -15.149
        return_se: 22.693
        success_rate: null
        episodes: 100
        decisions_per_second: 49482.7
        seed: 0
        n_envs: 10
        sampler:
          n_candidates: 1
          batch_precision: float32
        dataset_id: habi-zoo/halfcheetah/medium-expert-v0
      note: habitized from dql-halfcheetah-medium-expert; CPU budget (2% of the paper's steps); evaluated with habi-zoo eval
        --episodes 100 --n-envs 10 on habi-zoo's regenerated halfcheetah-medium-expert data
  hi-walker2d-medium:
    algo: hi
    task: walker2d-medium
    status: bundled
    dataset_id: habi-zoo/walker2d/medium-v0
    teacher: dql-walker2d-medium
    file: hi-walker2d-medium.zip
    sha256: 1a26d2029caa0544fb6a08bbebf60b26df3772ab308d063fab9ce6b4bf64a468
    bundled_path: zoo/hi-walker2d-medium.zip
    budget:
      gradient_steps: 20000
      paper_gradient_steps: 1000000
      profile: cpu
      labeled_states: 100000
      teacher_candidates: 50
      stored_candidates: 10
      latent_dim: 256
      hidden_size: 256
      seed: 0
      train_wall_time_s: 484
      labeling_wall_time_s: 335
      machine: 2-core Intel Xeon VM, no GPU, torch 2.13.0+cpu, 1 thread
    results:
      normalized_score: 9.422
      normalized_score_se: 0.145
      mean_return: 434.159
      return_se: 6.642
      success_rate: null
      episodes: 100
      decisions_per_second: 15504.7
      seed: 0
      n_envs: 10
      sampler:
        n_candidates: 5
        batch_precision: float32
      dataset_id: habi-zoo/walker2d/medium-v0
      without_critic:
        normalized_score: 10.084
        normalized_score_se: 0.107
        mean_return: 464.566
        return_se: 4.898
        success_rate: null
        episodes: 100
        decisions_per_second: 36191.3
        seed: 0
        n_envs: 10
        sampler:
          n_candidates: 1
          batch_precision: float32
        dataset_id: habi-zoo/walker2d/medium-v0
      note: habitized from dql-walker2d-medium; CPU budget (2% of the paper's steps); evaluated with habi-zoo eval --episodes
        100 --n-envs 10 on habi-zoo's regenerated walker2d-medium data
  hi-walker2d-medium-replay:
    algo: hi
    task: walker2d-medium-replay
    status: bundled
    dataset_id: habi-zoo/walker2d/medium-replay-v0
    teacher: dql-walker2d-medium-replay
    file: hi-walker2d-medium-replay.zip
    sha256: 48ae875271f88fffa07b27eac759a7ae3d1943b3efdfefb01a781e1afaec1150
    bundled_path: zoo/hi-walker2d-medium-replay.zip
    budget:
      gradient_steps: 20000
      paper_gradient_steps: 1000000
      profile: cpu
      labeled_states: 100000
      teacher_candidates: 50
      stored_candidates: 10
      latent_dim: 256
      hidden_size: 256
      seed: 0
      train_wall_time_s: 431
      labeling_wall_time_s: 184
      machine: 2-core Intel Xeon VM, no GPU, torch 2.13.0+cpu, 1 thread
    results:
      normalized_score: 10.704
      normalized_score_se: 0.414
      mean_return: 492.993
      return_se: 19.002
      success_rate: null
      episodes: 100
      decisions_per_second: 15319.0
      seed: 0
      n_envs: 10
      sampler:
        n_candidates: 5
        batch_precision: float32
      dataset_id: habi-zoo/walker2d/medium-replay-v0
      without_critic:
        normalized_score: 6.551
        normalized_score_se: 0.545
        mean_return: 302.381
        return_se: 24.998
        success_rate: null
        episodes: 100
        decisions_per_second: 36549.8
        seed: 0
        n_envs: 10
        sampler:
          n_candidates: 1
          batch_precision: float32
        dataset_id: habi-zoo/walker2d/medium-replay-v0
      note: habitized from dql-walker2d-medium-replay; CPU budget (2% of the paper's steps); evaluated with habi-zoo eval
        --episodes 100 --n-envs 10 on habi-zoo's regenerated walker2d-medium-replay data
  hi-walker2d-medium-expert:
    algo: hi
    task: walker2d-medium-expert
    status: bundled
    dataset_id: habi-zoo/walker2d/medium-expert-v0
    teacher: dql-walker2d-medium-expert
    file: hi-walker2d-medium-expert.zip
    sha256: e58649865922913f9e6cdf0de9805d0ea8423a6b3105e625d1fae4dc2d842457
    bundled_path: zoo/hi-walker2d-medium-expert.zip
    budget:
      gradient_steps: 20000
      paper_gradient_steps: 1000000
      profile: cpu
      labeled_states: 100000
      teacher_candidates: 50
      stored_candidates: 10
      latent_dim: 256
      hidden_size: 256
      seed: 0
      train_wall_time_s: 726
      labeling_wall_time_s: 379
      machine: 2-core Intel Xeon VM, no GPU, torch 2.13.0+cpu, 1 thread
    results:
      normalized_score: 17.349
      normalized_score_se: 0.506
      mean_return: 798.081
      return_se: 23.238
      success_rate: null
      episodes: 100
      decisions_per_second: 13361.3
      seed: 0
      n_envs: 10
      sampler:
        n_candidates: 5
        batch_precision: float32
      dataset_id: habi-zoo/walker2d/medium-expert-v0
      without_critic:
        normalized_score: 17.878
        normalized_score_se: 0.686
        mean_return: 822.359
        return_se: 31.486
        success_rate: null
        episodes: 100
        decisions_per_second: 40057.7
        seed: 0
        n_envs: 10
        sampler:
          n_candidates: 1
          batch_precision: float32
        dataset_id: habi-zoo/walker2d/medium-expert-v0
      note: habitized from dql-walker2d-medium-expert; CPU budget (2% of the paper's steps); evaluated with habi-zoo eval
        --episodes 100 --n-envs 10 on habi-zoo's regenerated walker2d-medium-expert data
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
      normalized_score: 0.5
      normalized_score_se: 0.35
      mean_return: 0.02
      return_se: 0.014
      success_rate: null
      episodes: 100
      decisions_per_second: 7495.6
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
      decisions_per_second: 7167.2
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
