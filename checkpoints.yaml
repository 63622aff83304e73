# habi-zoo checkpoint registry (DESIGN section 5); `habi-zoo list` shows it, `habi-zoo upload` updates it.
format_version: 1
checkpoints:
  dql-maze2d-umaze:
    algo: dql
    task: maze2d-umaze
    status: bundled
    dataset_id: habi-zoo/pointmaze/umaze-v2
    file: dql-maze2d-umaze.zip
    sha256: 1654b17f7f174db6ace6e82088f680e64e6d34dd38aa4a808515ac70bb10dcf3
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
      normalized_score: 16.484
      normalized_score_se: 1.302
      paper_score: 90.051
      paper_score_se: 5.985
      paper_metric: steps after the first arrival, on D4RL maze2d-umaze-v1's references
      mean_return: 47.44
      return_se: 2.666
      success_rate: 0.86
      episodes: 100
      decisions_per_second: 320.7
      seed: 0
      n_envs: 10
      deterministic: true
      noise: 'episode streams: NoiseStreams.for_episodes(seed + i)'
      sampler:
        n_candidates: 50
        selection: softmax
        temperature: 1.0
        inference_actor: ema
      dataset_id: habi-zoo/pointmaze/umaze-v2
      note: CPU budget (2% of the paper's steps), under-trained; evaluated with habi-zoo eval --episodes 100 --n-envs 10 on
        habi-zoo/pointmaze/umaze-v2 references
  dql-maze2d-medium:
    algo: dql
    task: maze2d-medium
    status: bundled
    dataset_id: habi-zoo/pointmaze/medium-v2
    file: dql-maze2d-medium.zip
    sha256: 2bf4740324f01f223508ba69563bcafbaf20da6e35309b2cb0ea8704220aafab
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
      normalized_score: 23.15
      normalized_score_se: 2.805
      paper_score: 115.106
      paper_score_se: 8.433
      paper_metric: steps after the first arrival, on D4RL maze2d-medium-v1's references
      mean_return: 97.86
      return_se: 9.605
      success_rate: 0.7
      episodes: 100
      decisions_per_second: 890.1
      seed: 0
      n_envs: 10
      deterministic: true
      noise: 'episode streams: NoiseStreams.for_episodes(seed + i)'
      sampler:
        n_candidates: 50
        selection: argmax
        temperature: 1.0
        inference_actor: ema
      dataset_id: habi-zoo/pointmaze/medium-v2
      note: CPU budget (2% of the paper's steps); evaluated with habi-zoo eval --episodes 100 --n-envs 10 on habi-zoo/pointmaze/medium-v2
        references
  dql-maze2d-large:
    algo: dql
    task: maze2d-large
    status: bundled
    dataset_id: habi-zoo/pointmaze/large-v2
    file: dql-maze2d-large.zip
    sha256: f03b0884713d2bb13be3718a8cd755301f79b467b804d6aec5902dbc78236089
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
      normalized_score: 16.35
      normalized_score_se: 1.766
      paper_score: 107.243
      paper_score_se: 11.407
      paper_metric: steps after the first arrival, on D4RL maze2d-large-v1's references
      mean_return: 77.83
      return_se: 8.104
      success_rate: 0.5
      episodes: 100
      decisions_per_second: 999.2
      seed: 0
      n_envs: 10
      deterministic: true
      noise: 'episode streams: NoiseStreams.for_episodes(seed + i)'
      sampler:
        n_candidates: 50
        selection: argmax
        temperature: 1.0
        inference_actor: ema
      dataset_id: habi-zoo/pointmaze/large-v2
      note: CPU budget (2% of the paper's steps); evaluated with habi-zoo eval --episodes 100 --n-envs 10 on habi-zoo/pointmaze/large-v2
        references
  dql-hopper-medium:
    algo: dql
    task: hopper-medium
    status: bundled
    dataset_id: habi-zoo/hopper/medium-v0
    file: dql-hopper-medium.zip
    sha256: 2b42266fa94bd58868fcee3cb3921ceb306cf53fb1c296a39bdb023c53cedd1b
    bundled_path: zoo/dql-hopper-medium.zip
    budget:
      gradient_steps: 75000
      paper_gradient_steps: 2000000
      profile: cpu
      machine: 2-core AMD EPYC, torch 2.13.0+cpu, 1 thread(s)
      rule: ema-argmax
      campaign_train_seconds: 5982.3
      hyperparameters: {}
    results:
      normalized_score: 65.513
      normalized_score_se: 1.583
      paper_score: 65.513
      paper_score_se: 1.583
      paper_metric: D4RL's references (d4rl/infos.py)
      mean_return: 2111.902
      return_se: 51.522
      success_rate: null
      episodes: 100
      decisions_per_second: 483.1
      seed: 0
      n_envs: 10
      deterministic: true
      noise: 'episode streams: NoiseStreams.for_episodes(seed + i)'
      sampler:
        n_candidates: 50
        selection: argmax
        temperature: 1.0
        inference_actor: ema
      dataset_id: habi-zoo/hopper/medium-v0
  dql-hopper-medium-replay:
    algo: dql
    task: hopper-medium-replay
    status: bundled
    dataset_id: habi-zoo/hopper/medium-replay-v0
    file: dql-hopper-medium-replay.zip
    sha256: d4f1a119c23b1b169a2a052b7db748f9b6505bd5675d2ed076e7757019a16481
    bundled_path: zoo/dql-hopper-medium-replay.zip
    budget:
      gradient_steps: 75000
      paper_gradient_steps: 2000000
      profile: cpu
      machine: 2-core AMD EPYC, torch 2.13.0+cpu, 1 thread(s)
      rule: ema-argmax
      campaign_train_seconds: 3833.2
      hyperparameters:
        grad_norm: 4.0
    results:
      normalized_score: 99.204
      normalized_score_se: 0.512
      paper_score: 99.204
      paper_score_se: 0.512
      paper_metric: D4RL's references (d4rl/infos.py)
      mean_return: 3208.391
      return_se: 16.673
      success_rate: null
      episodes: 100
      decisions_per_second: 435.6
      seed: 0
      n_envs: 10
      deterministic: true
      noise: 'episode streams: NoiseStreams.for_episodes(seed + i)'
      sampler:
        n_candidates: 50
        selection: argmax
        temperature: 1.0
        inference_actor: ema
      dataset_id: habi-zoo/hopper/medium-replay-v0
  dql-hopper-medium-expert:
    algo: dql
    task: hopper-medium-expert
    status: bundled
    dataset_id: habi-zoo/hopper/medium-expert-v0
    file: dql-hopper-medium-expert.zip
    sha256: 6740b78a901a0b0e2f8c4f6c0763bce974710fc1674431f074b1e141c0652551
    bundled_path: zoo/dql-hopper-medium-expert.zip
    budget:
      gradient_steps: 50000
      paper_gradient_steps: 2000000
      profile: cpu
      machine: 2-core AMD EPYC, torch 2.13.0+cpu, 1 thread(s)
      rule: online-softmax
      hyperparameters:
        grad_norm: 5.0
      campaign_train_seconds: 4958.1
    results:
      normalized_score: 111.099
      normalized_score_se: 1.144
      paper_score: 111.099
      paper_score_se: 1.144
      paper_metric: D4RL's references (d4rl/infos.py)
      mean_return: 3595.541
      return_se: 37.22
      success_rate: null
      episodes: 100
      decisions_per_second: 423.2
      seed: 0
      n_envs: 10
      deterministic: true
      noise: 'episode streams: NoiseStreams.for_episodes(seed + i)'
      sampler:
        n_candidates: 50
        selection: softmax
        temperature: 1.0
        inference_actor: online
      dataset_id: habi-zoo/hopper/medium-expert-v0
  dql-halfcheetah-medium:
    algo: dql
    task: halfcheetah-medium
    status: bundled
    dataset_id: habi-zoo/halfcheetah/medium-v0
    file: dql-halfcheetah-medium.zip
    sha256: c6d391db7f773d816959b85bc7849049efd17e1b1e2feba32559ab0b59756483
    bundled_path: zoo/dql-halfcheetah-medium.zip
    budget:
      gradient_steps: 45000
      paper_gradient_steps: 2000000
      profile: cpu
      rule: ema-argmax
      machine: 2-core AMD EPYC, torch 2.13.0+cpu, 1 thread(s)
      train_wall_time_s: 4710
      train_wall_time_note: from the run's TensorBoard wall times over three segments (15,000 steps before the campaign took
        the run over), beside one to three other jobs
    results:
      normalized_score: 53.614
      normalized_score_se: 0.071
      paper_score: 53.614
      paper_score_se: 0.071
      paper_metric: D4RL's references (d4rl/infos.py)
      mean_return: 6376.11
      return_se: 8.772
      success_rate: null
      episodes: 100
      decisions_per_second: 287.7
      seed: 0
      n_envs: 10
      deterministic: true
      noise: 'episode streams: NoiseStreams.for_episodes(seed + i)'
      sampler:
        n_candidates: 50
        selection: argmax
        temperature: 1.0
        inference_actor: ema
      dataset_id: habi-zoo/halfcheetah/medium-v0
  dql-halfcheetah-medium-replay:
    algo: dql
    task: halfcheetah-medium-replay
    status: bundled
    dataset_id: habi-zoo/halfcheetah/medium-replay-v0
    file: dql-halfcheetah-medium-replay.zip
    sha256: 3ac7229c6804d63fc229c7cba57e6002ebe3295d1b598ec5c5dc3d4e219d1812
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
      normalized_score: 44.787
      normalized_score_se: 0.375
      paper_score: 44.787
      paper_score_se: 0.375
      paper_metric: D4RL's references (d4rl/infos.py)
      mean_return: 5280.208
      return_se: 46.578
      success_rate: null
      episodes: 100
      decisions_per_second: 409.7
      seed: 0
      n_envs: 10
      deterministic: true
      noise: 'episode streams: NoiseStreams.for_episodes(seed + i)'
      sampler:
        n_candidates: 50
        selection: argmax
        temperature: 1.0
        inference_actor: ema
      dataset_id: habi-zoo/halfcheetah/medium-replay-v0
      note: CPU budget (0.75% of the paper's steps), under-trained; evaluated with habi-zoo eval --episodes 100 --n-envs 10
        on habi-zoo's regenerated halfcheetah-medium-replay data (D4RL's procedure, not D4RL's files)
  dql-halfcheetah-medium-expert:
    algo: dql
    task: halfcheetah-medium-expert
    status: bundled
    dataset_id: habi-zoo/halfcheetah/medium-expert-v0
    file: dql-halfcheetah-medium-expert.zip
    sha256: 04d18f828f0497e19ef4b904213833439d65350e4fd2536be2171570ad7295ba
    bundled_path: zoo/dql-halfcheetah-medium-expert.zip
    budget:
      gradient_steps: 75000
      paper_gradient_steps: 2000000
      profile: cpu
      machine: 2-core AMD EPYC, torch 2.13.0+cpu, 1 thread(s)
      rule: ema-single
      hyperparameters:
        grad_norm: 7.0
      campaign_train_seconds: 4128.1
    results:
      normalized_score: 77.52
      normalized_score_se: 2.957
      paper_score: 77.52
      paper_score_se: 2.957
      paper_metric: D4RL's references (d4rl/infos.py)
      mean_return: 9344.081
      return_se: 367.163
      success_rate: null
      episodes: 100
      decisions_per_second: 5672.3
      seed: 0
      n_envs: 10
      deterministic: true
      noise: 'episode streams: NoiseStreams.for_episodes(seed + i)'
      sampler:
        n_candidates: 1
        selection: softmax
        temperature: 1.0
        inference_actor: ema
      dataset_id: habi-zoo/halfcheetah/medium-expert-v0
  dql-walker2d-medium:
    algo: dql
    task: walker2d-medium
    status: bundled
    dataset_id: habi-zoo/walker2d/medium-v0
    file: dql-walker2d-medium.zip
    sha256: 2229440617d974832498c37a6e3d9af0e2283cb20d5f2c286e97dc29828c5bee
    bundled_path: zoo/dql-walker2d-medium.zip
    budget:
      gradient_steps: 50000
      paper_gradient_steps: 2000000
      profile: cpu
      machine: 2-core AMD EPYC, torch 2.13.0+cpu, 1 thread(s)
      rule: ema-argmax
      campaign_train_seconds: 2709.1
      hyperparameters:
        grad_norm: 1.0
    results:
      normalized_score: 77.507
      normalized_score_se: 1.295
      paper_score: 77.507
      paper_score_se: 1.295
      paper_metric: D4RL's references (d4rl/infos.py)
      mean_return: 3559.705
      return_se: 59.445
      success_rate: null
      episodes: 100
      decisions_per_second: 404.5
      seed: 0
      n_envs: 10
      deterministic: true
      noise: 'episode streams: NoiseStreams.for_episodes(seed + i)'
      sampler:
        n_candidates: 50
        selection: argmax
        temperature: 1.0
        inference_actor: ema
      dataset_id: habi-zoo/walker2d/medium-v0
  dql-walker2d-medium-replay:
    algo: dql
    task: walker2d-medium-replay
    status: bundled
    dataset_id: habi-zoo/walker2d/medium-replay-v0
    file: dql-walker2d-medium-replay.zip
    sha256: 2f084f4be8fe7767f0ca163961048f9e42c8cf1ee3b9bcc503ef9c2e4286ded4
    bundled_path: zoo/dql-walker2d-medium-replay.zip
    budget:
      gradient_steps: 150000
      paper_gradient_steps: 2000000
      profile: cpu
      machine: 2-core AMD EPYC, torch 2.13.0+cpu, 1 thread(s)
      rule: ema-argmax
      hyperparameters:
        grad_norm: 4.0
      campaign_train_seconds: 12025.8
    results:
      normalized_score: 83.447
      normalized_score_se: 1.242
      paper_score: 83.447
      paper_score_se: 1.242
      paper_metric: D4RL's references (d4rl/infos.py)
      mean_return: 3832.409
      return_se: 57.025
      success_rate: null
      episodes: 100
      decisions_per_second: 445.0
      seed: 0
      n_envs: 10
      deterministic: true
      noise: 'episode streams: NoiseStreams.for_episodes(seed + i)'
      sampler:
        n_candidates: 50
        selection: argmax
        temperature: 1.0
        inference_actor: ema
      dataset_id: habi-zoo/walker2d/medium-replay-v0
  dql-walker2d-medium-expert:
    algo: dql
    task: walker2d-medium-expert
    status: bundled
    dataset_id: habi-zoo/walker2d/medium-expert-v0
    file: dql-walker2d-medium-expert.zip
    sha256: ea83ecfe197c2de0eb3f69b5dfa971b317deaf716469bbf382648d2c1204977e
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
      normalized_score: 27.15
      normalized_score_se: 1.413
      paper_score: 27.15
      paper_score_se: 1.413
      paper_metric: D4RL's references (d4rl/infos.py)
      mean_return: 1247.981
      return_se: 64.873
      success_rate: null
      episodes: 100
      decisions_per_second: 383.5
      seed: 0
      n_envs: 10
      deterministic: true
      noise: 'episode streams: NoiseStreams.for_episodes(seed + i)'
      sampler:
        n_candidates: 50
        selection: softmax
        temperature: 1.0
        inference_actor: ema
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
    sha256: ba97ab868dd909ee3e5cce300a76d18419f0652cdb86979462baeb0dd790dc8a
    bundled_path: zoo/dql-kitchen-partial-scripted.zip
    budget:
      gradient_steps: 100000
      paper_gradient_steps: 1000000
      profile: cpu
      machine: 2-core AMD EPYC, torch 2.13.0+cpu, 1 thread(s)
      rule: ema-mean
      campaign_train_seconds: 6619.3
    results:
      normalized_score: 96.5
      normalized_score_se: 1.119
      paper_score: 96.5
      paper_score_se: 1.119
      paper_metric: sub-tasks done x 25
      mean_return: 3.86
      return_se: 0.045
      success_rate: null
      episodes: 100
      decisions_per_second: 673.8
      seed: 0
      n_envs: 10
      deterministic: true
      noise: 'episode streams: NoiseStreams.for_episodes(seed + i)'
      sampler:
        n_candidates: 10
        selection: mean
        temperature: 1.0
        inference_actor: ema
      dataset_id: habi-zoo/kitchen/partial-scripted-v0
      stochastic:
        normalized_score: 96.5
        normalized_score_se: 1.119
        paper_score: 96.5
        paper_score_se: 1.119
        paper_metric: sub-tasks done x 25
        mean_return: 3.86
        return_se: 0.045
        success_rate: null
        episodes: 100
        decisions_per_second: 488.5
        seed: 0
        n_envs: 10
        deterministic: false
        noise: model generator (seeded 0)
        sampler:
          n_candidates: 10
          selection: mean
          temperature: 1.0
          inference_actor: ema
        dataset_id: habi-zoo/kitchen/partial-scripted-v0
      note: the 100,000-step file bundled before (ema-single, 69.8), deciding by the mean of 10 EMA samples
  dql-kitchen-mixed-scripted:
    algo: dql
    task: kitchen-mixed-scripted
    status: bundled
    dataset_id: habi-zoo/kitchen/mixed-scripted-v0
    file: dql-kitchen-mixed-scripted.zip
    sha256: ba2fbded58723e8a493c482f055eae8f4fe6073eedc733924a4067643a102c18
    bundled_path: zoo/dql-kitchen-mixed-scripted.zip
    budget:
      gradient_steps: 175000
      paper_gradient_steps: 1000000
      profile: cpu
      machine: 2-core AMD EPYC, torch 2.13.0+cpu, 1 thread(s)
      rule: online-softmax
      hyperparameters:
        eta: 0.005
        grad_norm: 10.0
      campaign_train_seconds: 12544.1
    results:
      normalized_score: 50.5
      normalized_score_se: 1.457
      paper_score: 50.5
      paper_score_se: 1.457
      paper_metric: sub-tasks done x 25
      mean_return: 2.02
      return_se: 0.058
      success_rate: null
      episodes: 100
      decisions_per_second: 166.0
      seed: 0
      n_envs: 10
      deterministic: true
      noise: 'episode streams: NoiseStreams.for_episodes(seed + i)'
      sampler:
        n_candidates: 50
        selection: softmax
        temperature: 1.0
        inference_actor: online
      dataset_id: habi-zoo/kitchen/mixed-scripted-v0
  dql-antmaze-medium-play:
    algo: dql
    task: antmaze-medium-play
    status: not_trained
    dataset_id: habi-zoo/antmaze/medium-play-v0
    reason: 'not trained yet: D4RL''s antmaze data need Farama''s unpublished goal-reaching ant; on habi-zoo''s own data (Minari''s
      recipe driven by habi-zoo''s ant, not D4RL''s; `habi-zoo datasets generate`, docs/datasets.md) the first teacher trains
      in campaigns/antmaze.yml (antmaze-medium-diverse; docs/results.md)'
  dql-antmaze-medium-diverse:
    algo: dql
    task: antmaze-medium-diverse
    status: bundled
    dataset_id: habi-zoo/antmaze/medium-diverse-v0
    file: dql-antmaze-medium-diverse.zip
    sha256: ccd277e69cc32871f6ccf1b27155edad303cb626029dfcad1d1404120c8eed7a
    bundled_path: zoo/dql-antmaze-medium-diverse.zip
    budget:
      gradient_steps: 20000
      paper_gradient_steps: 1000000
      profile: cpu
      machine: 2-core AMD EPYC, torch 2.13.0+cpu, 1 thread(s)
      rule: ema-argmax
      hyperparameters:
        eta: 3.0
        grad_norm: 1.0
        max_q_backup: true
        reward_mode: cql_antmaze
        reward_terminals: true
      campaign_train_seconds: 3572.0
    results:
      normalized_score: 0.0
      normalized_score_se: 0.0
      paper_score: 0.0
      paper_score_se: 0.0
      paper_metric: success x 100
      mean_return: 0.0
      return_se: 0.0
      success_rate: 0.0
      episodes: 100
      decisions_per_second: 418.6
      seed: 0
      n_envs: 10
      deterministic: true
      noise: 'episode streams: NoiseStreams.for_episodes(seed + i)'
      sampler:
        n_candidates: 50
        selection: argmax
        temperature: 1.0
        inference_actor: ema
      dataset_id: habi-zoo/antmaze/medium-diverse-v0
  dql-antmaze-large-play:
    algo: dql
    task: antmaze-large-play
    status: not_trained
    dataset_id: habi-zoo/antmaze/large-play-v0
    reason: 'not trained yet: D4RL''s antmaze data need Farama''s unpublished goal-reaching ant; on habi-zoo''s own data (Minari''s
      recipe driven by habi-zoo''s ant, not D4RL''s; `habi-zoo datasets generate`, docs/datasets.md) the first teacher trains
      in campaigns/antmaze.yml (antmaze-medium-diverse; docs/results.md)'
  dql-antmaze-large-diverse:
    algo: dql
    task: antmaze-large-diverse
    status: not_trained
    dataset_id: habi-zoo/antmaze/large-diverse-v0
    reason: 'not trained yet: D4RL''s antmaze data need Farama''s unpublished goal-reaching ant; on habi-zoo''s own data (Minari''s
      recipe driven by habi-zoo''s ant, not D4RL''s; `habi-zoo datasets generate`, docs/datasets.md) the first teacher trains
      in campaigns/antmaze.yml (antmaze-medium-diverse; docs/results.md)'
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
      normalized_score: 100.859
      normalized_score_se: 1.852
      paper_score: 144.403
      paper_score_se: 2.676
      paper_metric: steps after the first arrival, on D4RL maze2d-umaze-v1's references
      mean_return: 220.25
      return_se: 3.793
      success_rate: 1.0
      episodes: 100
      decisions_per_second: 11.6
      seed: 0
      n_envs: 10
      deterministic: true
      noise: 'episode streams: NoiseStreams.for_episodes(seed + i)'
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
    sha256: 4a4402fb7135df641d601c594125eb6956fa1f091fd1c7cda3a4b483d4769e8f
    bundled_path: zoo/dv-maze2d-medium.zip
    budget:
      gradient_steps: 40000
      paper_gradient_steps: 1000000
      profile: cpu
      machine: 2-core AMD EPYC, torch 2.13.0+cpu, 1 thread(s)
      rule: default
      campaign_train_seconds: 5226.3
      hyperparameters:
        batch_size: 64
        d_model: 128
        ema_decay: 0.999
        ema_start: 500
    results:
      normalized_score: 111.412
      normalized_score_se: 3.172
      paper_score: 147.537
      paper_score_se: 4.111
      paper_metric: steps after the first arrival, on D4RL maze2d-medium-v1's references
      mean_return: 400.12
      return_se: 10.863
      success_rate: 1.0
      episodes: 100
      decisions_per_second: 20.4
      seed: 0
      n_envs: 10
      deterministic: true
      noise: 'episode streams: NoiseStreams.for_episodes(seed + i)'
      sampler:
        n_candidates: 10
        sampling_steps: 10
      dataset_id: habi-zoo/pointmaze/medium-v2
  dv-maze2d-large:
    algo: dv
    task: maze2d-large
    status: bundled
    dataset_id: habi-zoo/pointmaze/large-v2
    file: dv-maze2d-large.zip
    sha256: 513cb348687ccba3cade024bc9ca14215ea3695d87eb914477486be1fa228aca
    bundled_path: zoo/dv-maze2d-large.zip
    budget:
      gradient_steps: 40000
      paper_gradient_steps: 1000000
      profile: cpu
      machine: 2-core AMD EPYC, torch 2.13.0+cpu, 1 thread(s)
      rule: default
      campaign_train_seconds: 12440.1
      hyperparameters:
        batch_size: 64
        d_model: 128
        ema_decay: 0.999
        ema_start: 500
    results:
      normalized_score: 43.5
      normalized_score_se: 6.248
      paper_score: 76.108
      paper_score_se: 11.062
      paper_metric: steps after the first arrival, on D4RL maze2d-large-v1's references
      mean_return: 202.39
      return_se: 28.666
      success_rate: 0.35
      episodes: 100
      decisions_per_second: 24.6
      seed: 0
      n_envs: 10
      deterministic: true
      noise: 'episode streams: NoiseStreams.for_episodes(seed + i)'
      sampler:
        n_candidates: 10
        sampling_steps: 10
      dataset_id: habi-zoo/pointmaze/large-v2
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
      normalized_score: 1.0
      normalized_score_se: 0.49
      paper_score: 1.0
      paper_score_se: 0.49
      paper_metric: sub-tasks done x 25
      mean_return: 0.04
      return_se: 0.02
      success_rate: null
      episodes: 100
      decisions_per_second: 16.4
      seed: 0
      n_envs: 10
      deterministic: true
      noise: 'episode streams: NoiseStreams.for_episodes(seed + i)'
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
      normalized_score: 0.5
      normalized_score_se: 0.35
      paper_score: 0.5
      paper_score_se: 0.35
      paper_metric: sub-tasks done x 25
      mean_return: 0.02
      return_se: 0.014
      success_rate: null
      episodes: 100
      decisions_per_second: 10.7
      seed: 0
      n_envs: 10
      deterministic: true
      noise: 'episode streams: NoiseStreams.for_episodes(seed + i)'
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
    dataset_id: habi-zoo/antmaze/medium-play-v0
    reason: 'not trained yet: D4RL''s antmaze data need Farama''s unpublished goal-reaching ant; on habi-zoo''s own data (Minari''s
      recipe driven by habi-zoo''s ant, not D4RL''s; `habi-zoo datasets generate`, docs/datasets.md) the first teacher trains
      in campaigns/antmaze.yml (antmaze-medium-diverse; docs/results.md)'
  dv-antmaze-medium-diverse:
    algo: dv
    task: antmaze-medium-diverse
    status: not_trained
    dataset_id: habi-zoo/antmaze/medium-diverse-v0
    reason: 'not trained yet: D4RL''s antmaze data need Farama''s unpublished goal-reaching ant; on habi-zoo''s own data (Minari''s
      recipe driven by habi-zoo''s ant, not D4RL''s; `habi-zoo datasets generate`, docs/datasets.md) the first teacher trains
      in campaigns/antmaze.yml (antmaze-medium-diverse; docs/results.md)'
  dv-antmaze-large-play:
    algo: dv
    task: antmaze-large-play
    status: not_trained
    dataset_id: habi-zoo/antmaze/large-play-v0
    reason: 'not trained yet: D4RL''s antmaze data need Farama''s unpublished goal-reaching ant; on habi-zoo''s own data (Minari''s
      recipe driven by habi-zoo''s ant, not D4RL''s; `habi-zoo datasets generate`, docs/datasets.md) the first teacher trains
      in campaigns/antmaze.yml (antmaze-medium-diverse; docs/results.md)'
  dv-antmaze-large-diverse:
    algo: dv
    task: antmaze-large-diverse
    status: not_trained
    dataset_id: habi-zoo/antmaze/large-diverse-v0
    reason: 'not trained yet: D4RL''s antmaze data need Farama''s unpublished goal-reaching ant; on habi-zoo''s own data (Minari''s
      recipe driven by habi-zoo''s ant, not D4RL''s; `habi-zoo datasets generate`, docs/datasets.md) the first teacher trains
      in campaigns/antmaze.yml (antmaze-medium-diverse; docs/results.md)'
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
      normalized_score: 95.928
      normalized_score_se: 1.857
      paper_score: 145.997
      paper_score_se: 2.505
      paper_metric: steps after the first arrival, on D4RL maze2d-umaze-v1's references
      mean_return: 210.15
      return_se: 3.803
      success_rate: 1.0
      episodes: 100
      decisions_per_second: 7311.1
      seed: 0
      n_envs: 10
      deterministic: true
      noise: 'episode streams: NoiseStreams.for_episodes(seed + i)'
      sampler:
        n_candidates: 5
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
    sha256: 8e2ae40e16889f5e737a3f85bd12460cfa9fa382b5d04f459690f0fe48eb30ec
    bundled_path: zoo/hi-dql-maze2d-umaze.zip
    budget:
      gradient_steps: 20000
      paper_gradient_steps: 1000000
      profile: cpu
      labeled_states: 100000
      teacher_candidates: 50
      stored_candidates: 20
      label_target: rule
      seed: 0
      machine: 2-core AMD EPYC, torch 2.13.0+cpu, 1 thread, beside two jobs
      train_wall_time_s: 675
    results:
      normalized_score: 15.073
      normalized_score_se: 1.596
      paper_score: 102.906
      paper_score_se: 7.551
      paper_metric: steps after the first arrival, on D4RL maze2d-umaze-v1's references
      mean_return: 44.55
      return_se: 3.269
      success_rate: 0.73
      episodes: 100
      decisions_per_second: 6344.4
      seed: 0
      n_envs: 10
      deterministic: true
      noise: 'episode streams: NoiseStreams.for_episodes(seed + i)'
      sampler:
        n_candidates: 5
        batch_precision: float32
      dataset_id: habi-zoo/pointmaze/umaze-v2
      n1:
        normalized_score: 15.61
        normalized_score_se: 1.393
        paper_score: 89.993
        paper_score_se: 6.259
        paper_metric: steps after the first arrival, on D4RL maze2d-umaze-v1's references
        mean_return: 45.65
        return_se: 2.854
        success_rate: 0.84
        episodes: 100
        decisions_per_second: 15265.7
        seed: 0
        n_envs: 10
        deterministic: true
        noise: 'episode streams: NoiseStreams.for_episodes(seed + i)'
        sampler:
          n_candidates: 1
          batch_precision: float32
        dataset_id: habi-zoo/pointmaze/umaze-v2
  hi-maze2d-medium:
    algo: hi
    task: maze2d-medium
    status: bundled
    dataset_id: habi-zoo/pointmaze/medium-v2
    teacher: dv-maze2d-medium
    file: hi-maze2d-medium.zip
    sha256: 3509e25621c1eeb9d64086944961716d3b3c470cb770a8751f7a751a985fddbd
    bundled_path: zoo/hi-maze2d-medium.zip
    budget:
      gradient_steps: 20000
      paper_gradient_steps: 1000000
      profile: cpu
      machine: 2-core AMD EPYC, torch 2.13.0+cpu, 1 thread
      teacher: dv-maze2d-medium
      train_wall_time_s: 2256
      labeled_states: 20000
      teacher_candidates: 20
      visit_rounds: 3
      visit_every: 5000
      visit_episodes: 5
      visited_states: 9000
    results:
      normalized_score: 106.994
      normalized_score_se: 5.129
      paper_score: 144.07
      paper_score_se: 6.739
      paper_metric: steps after the first arrival, on D4RL maze2d-medium-v1's references
      mean_return: 384.99
      return_se: 17.565
      success_rate: 0.86
      episodes: 100
      decisions_per_second: 5246.7
      seed: 0
      n_envs: 10
      deterministic: true
      noise: 'episode streams: NoiseStreams.for_episodes(seed + i)'
      sampler:
        n_candidates: 5
        batch_precision: float32
      dataset_id: habi-zoo/pointmaze/medium-v2
      n1:
        normalized_score: 107.741
        normalized_score_se: 4.759
        paper_score: 143.669
        paper_score_se: 6.138
        paper_metric: steps after the first arrival, on D4RL maze2d-medium-v1's references
        mean_return: 387.55
        return_se: 16.298
        success_rate: 0.94
        episodes: 100
        decisions_per_second: 15712.9
        seed: 0
        n_envs: 10
        deterministic: true
        noise: 'episode streams: NoiseStreams.for_episodes(seed + i)'
        sampler:
          n_candidates: 1
          batch_precision: float32
        dataset_id: habi-zoo/pointmaze/medium-v2
      note: habitized from the 40,000-step dv-maze2d-medium with 3 rounds of teacher labels on the habit's own states (visit_rounds;
        habi-zoo's option, not the paper's HI)
  hi-dql-maze2d-medium:
    algo: hi
    task: maze2d-medium
    status: bundled
    dataset_id: habi-zoo/pointmaze/medium-v2
    teacher: dql-maze2d-medium
    file: hi-dql-maze2d-medium.zip
    sha256: b515cdd2ba8a44cfe832204d3506bbd64a2eb7ccf0f13b9702addff0a4afcd92
    bundled_path: zoo/hi-dql-maze2d-medium.zip
    budget:
      gradient_steps: 20000
      paper_gradient_steps: 1000000
      profile: cpu
      labeled_states: 100000
      teacher_candidates: 50
      stored_candidates: 20
      latent_dim: 128
      hidden_size: 128
      seed: 0
      train_wall_time_s: 598
      machine: 2-core AMD EPYC, torch 2.13.0+cpu, 1 thread, beside another job
    results:
      normalized_score: 18.828
      normalized_score_se: 2.432
      paper_score: 103.027
      paper_score_se: 8.572
      paper_metric: steps after the first arrival, on D4RL maze2d-medium-v1's references
      mean_return: 83.06
      return_se: 8.33
      success_rate: 0.65
      episodes: 100
      decisions_per_second: 24521.1
      seed: 0
      n_envs: 10
      deterministic: true
      noise: 'episode streams: NoiseStreams.for_episodes(seed + i)'
      sampler:
        n_candidates: 5
        batch_precision: float32
      dataset_id: habi-zoo/pointmaze/medium-v2
      n1:
        normalized_score: 17.29
        normalized_score_se: 2.453
        paper_score: 105.203
        paper_score_se: 8.523
        paper_metric: steps after the first arrival, on D4RL maze2d-medium-v1's references
        mean_return: 77.79
        return_se: 8.402
        success_rate: 0.66
        episodes: 100
        decisions_per_second: 42157.1
        seed: 0
        n_envs: 10
        deterministic: true
        noise: 'episode streams: NoiseStreams.for_episodes(seed + i)'
        sampler:
          n_candidates: 1
          batch_precision: float32
        dataset_id: habi-zoo/pointmaze/medium-v2
      note: CPU budget, habitized from the bundled dql-maze2d-medium with 128-wide nets (the 256-wide habit of the same recipe
        scored alike and decided 1.0-1.6x slower for one observation); evaluated with habi-zoo eval --episodes 100 --n-envs
        10 on habi-zoo/pointmaze/medium-v2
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
      normalized_score: 25.749
      normalized_score_se: 4.517
      paper_score: 60.305
      paper_score_se: 10.495
      paper_metric: steps after the first arrival, on D4RL maze2d-large-v1's references
      mean_return: 120.95
      return_se: 20.725
      success_rate: 0.28
      episodes: 100
      decisions_per_second: 8187.6
      seed: 0
      n_envs: 10
      deterministic: true
      noise: 'episode streams: NoiseStreams.for_episodes(seed + i)'
      sampler:
        n_candidates: 5
        batch_precision: float32
      dataset_id: habi-zoo/pointmaze/large-v2
      note: CPU budget, habitized from the 20,000-step dv-maze2d-large (10.2; bundled before the 40,000-step one) with 20,000
        labeled states, 20 teacher candidates each; evaluated with habi-zoo eval --episodes 100 --n-envs 10 on habi-zoo/pointmaze/large-v2
        references
  hi-dql-maze2d-large:
    algo: hi
    task: maze2d-large
    status: bundled
    dataset_id: habi-zoo/pointmaze/large-v2
    teacher: dql-maze2d-large
    file: hi-dql-maze2d-large.zip
    sha256: 7ec7edf12228496109f537f54371f72411a71122bb221d6effb673a2988470c7
    bundled_path: zoo/hi-dql-maze2d-large.zip
    budget:
      gradient_steps: 20000
      paper_gradient_steps: 1000000
      profile: cpu
      labeled_states: 100000
      teacher_candidates: 50
      stored_candidates: 20
      latent_dim: 128
      hidden_size: 128
      seed: 0
      train_wall_time_s: 962
      machine: 2-core AMD EPYC, torch 2.13.0+cpu, 1 thread, beside another job
    results:
      normalized_score: 14.898
      normalized_score_se: 1.876
      paper_score: 92.151
      paper_score_se: 11.493
      paper_metric: steps after the first arrival, on D4RL maze2d-large-v1's references
      mean_return: 71.17
      return_se: 8.607
      success_rate: 0.43
      episodes: 100
      decisions_per_second: 25474.3
      seed: 0
      n_envs: 10
      deterministic: true
      noise: 'episode streams: NoiseStreams.for_episodes(seed + i)'
      sampler:
        n_candidates: 5
        batch_precision: float32
      dataset_id: habi-zoo/pointmaze/large-v2
      n1:
        normalized_score: 15.668
        normalized_score_se: 1.99
        paper_score: 91.455
        paper_score_se: 11.516
        paper_metric: steps after the first arrival, on D4RL maze2d-large-v1's references
        mean_return: 74.7
        return_se: 9.129
        success_rate: 0.42
        episodes: 100
        decisions_per_second: 44417.0
        seed: 0
        n_envs: 10
        deterministic: true
        noise: 'episode streams: NoiseStreams.for_episodes(seed + i)'
        sampler:
          n_candidates: 1
          batch_precision: float32
        dataset_id: habi-zoo/pointmaze/large-v2
      note: CPU budget, habitized from the bundled dql-maze2d-large with 128-wide nets (the 256-wide habit of the same recipe
        scored alike and decided 1.0-1.6x slower for one observation); evaluated with habi-zoo eval --episodes 100 --n-envs
        10 on habi-zoo/pointmaze/large-v2
  hi-hopper-medium:
    algo: hi
    task: hopper-medium
    status: bundled
    dataset_id: habi-zoo/hopper/medium-v0
    teacher: dql-hopper-medium
    file: hi-hopper-medium.zip
    sha256: b0b93ec56e99abd079f4f34be1f6dc52069c36c5e971d3313925ac3bc7fa82ef
    bundled_path: zoo/hi-hopper-medium.zip
    budget:
      gradient_steps: 40000
      paper_gradient_steps: 1000000
      profile: cpu
      machine: 2-core AMD EPYC, torch 2.13.0+cpu, 1 thread
      teacher: dql-hopper-medium
      train_wall_time_s: 1580
      labeled_states: 100000
      visit_rounds: 19
      visit_every: 2000
      visit_episodes: 20
      visited_states: 139541
    results:
      normalized_score: 54.866
      normalized_score_se: 0.931
      paper_score: 54.866
      paper_score_se: 0.931
      paper_metric: D4RL's references (d4rl/infos.py)
      mean_return: 1765.37
      return_se: 30.292
      success_rate: null
      episodes: 100
      decisions_per_second: 5954.6
      seed: 0
      n_envs: 10
      deterministic: true
      noise: 'episode streams: NoiseStreams.for_episodes(seed + i)'
      sampler:
        n_candidates: 5
        batch_precision: float32
      dataset_id: habi-zoo/hopper/medium-v0
      n1:
        normalized_score: 48.577
        normalized_score_se: 0.574
        paper_score: 48.577
        paper_score_se: 0.574
        paper_metric: D4RL's references (d4rl/infos.py)
        mean_return: 1560.692
        return_se: 18.674
        success_rate: null
        episodes: 100
        decisions_per_second: 14011.3
        seed: 0
        n_envs: 10
        deterministic: true
        noise: 'episode streams: NoiseStreams.for_episodes(seed + i)'
        sampler:
          n_candidates: 1
          batch_precision: float32
        dataset_id: habi-zoo/hopper/medium-v0
      note: habitized from dql-hopper-medium with 19 rounds of teacher labels on the habit's own states (visit_rounds; habi-zoo's
        option, not the paper's HI)
  hi-hopper-medium-replay:
    algo: hi
    task: hopper-medium-replay
    status: bundled
    dataset_id: habi-zoo/hopper/medium-replay-v0
    teacher: dql-hopper-medium-replay
    file: hi-hopper-medium-replay.zip
    sha256: c3d4eb8c43dfd7b96b6fb3507ff584482fdf86583075a05e26aae6f8c020aab5
    bundled_path: zoo/hi-hopper-medium-replay.zip
    budget:
      gradient_steps: 40000
      paper_gradient_steps: 1000000
      profile: cpu
      machine: 2-core AMD EPYC, torch 2.13.0+cpu, 1 thread(s)
      teacher: dql-hopper-medium-replay
      train_wall_time_s: 2003.8
      hyperparameters:
        beta_learning_rate: 0.02
        label_stored: 10
        max_states: 100000
        visit_episodes: 20
        visit_every: 2000
        visit_rounds: 19
    results:
      normalized_score: 79.4
      normalized_score_se: 2.427
      paper_score: 79.4
      paper_score_se: 2.427
      paper_metric: D4RL's references (d4rl/infos.py)
      mean_return: 2563.851
      return_se: 78.999
      success_rate: null
      episodes: 100
      decisions_per_second: 9451.6
      seed: 0
      n_envs: 10
      deterministic: true
      noise: 'episode streams: NoiseStreams.for_episodes(seed + i)'
      sampler:
        n_candidates: 5
        batch_precision: float32
      dataset_id: habi-zoo/hopper/medium-replay-v0
  hi-hopper-medium-expert:
    algo: hi
    task: hopper-medium-expert
    status: bundled
    dataset_id: habi-zoo/hopper/medium-expert-v0
    teacher: dql-hopper-medium-expert
    file: hi-hopper-medium-expert.zip
    sha256: 5c8c5d29ee754df83556e4186f34ee59d1bb55b9e049e97d8a079ac77aae7fbc
    bundled_path: zoo/hi-hopper-medium-expert.zip
    budget:
      gradient_steps: 30000
      paper_gradient_steps: 1000000
      profile: cpu
      machine: 2-core AMD EPYC, torch 2.13.0+cpu, 1 thread, beside two jobs
      teacher: dql-hopper-medium-expert
      hyperparameters:
        beta_learning_rate: 0.02
        label_stored: 10
        max_states: 100000
        visit_rounds: 19
        visit_every: 2000
        visit_episodes: 20
        label_target: rule
      train_wall_time_s: 1748
    results:
      normalized_score: 111.725
      normalized_score_se: 0.499
      paper_score: 111.725
      paper_score_se: 0.499
      paper_metric: D4RL's references (d4rl/infos.py)
      mean_return: 3615.895
      return_se: 16.255
      success_rate: null
      episodes: 100
      decisions_per_second: 6399.6
      seed: 0
      n_envs: 10
      deterministic: true
      noise: 'episode streams: NoiseStreams.for_episodes(seed + i)'
      sampler:
        n_candidates: 5
        batch_precision: float32
      dataset_id: habi-zoo/hopper/medium-expert-v0
      n1:
        normalized_score: 112.134
        normalized_score_se: 0.055
        paper_score: 112.134
        paper_score_se: 0.055
        paper_metric: D4RL's references (d4rl/infos.py)
        mean_return: 3629.208
        return_se: 1.795
        success_rate: null
        episodes: 100
        decisions_per_second: 15652.3
        seed: 0
        n_envs: 10
        deterministic: true
        noise: 'episode streams: NoiseStreams.for_episodes(seed + i)'
        sampler:
          n_candidates: 1
          batch_precision: float32
        dataset_id: habi-zoo/hopper/medium-expert-v0
  hi-halfcheetah-medium:
    algo: hi
    task: halfcheetah-medium
    status: bundled
    dataset_id: habi-zoo/halfcheetah/medium-v0
    teacher: dql-halfcheetah-medium
    file: hi-halfcheetah-medium.zip
    sha256: 427e152423f4c202a2250ffc0508dee08f6c85cf9d6e484808f5b99e839d0912
    bundled_path: zoo/hi-halfcheetah-medium.zip
    budget:
      gradient_steps: 20000
      paper_gradient_steps: 1000000
      profile: cpu
      teacher: dql-halfcheetah-medium
      machine: 2-core AMD EPYC, torch 2.13.0+cpu, 1 thread(s)
      train_wall_time_s: 792
      train_wall_time_note: the 20,000 HI steps; labeling 100,000 states x 50 candidates came before, beside two other jobs
    results:
      normalized_score: 52.879
      normalized_score_se: 0.093
      paper_score: 52.879
      paper_score_se: 0.093
      paper_metric: D4RL's references (d4rl/infos.py)
      mean_return: 6284.813
      return_se: 11.603
      success_rate: null
      episodes: 100
      decisions_per_second: 7265.4
      seed: 0
      n_envs: 10
      deterministic: true
      noise: 'episode streams: NoiseStreams.for_episodes(seed + i)'
      sampler:
        n_candidates: 5
        batch_precision: float32
      dataset_id: habi-zoo/halfcheetah/medium-v0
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
      normalized_score: 44.139
      normalized_score_se: 0.081
      paper_score: 44.139
      paper_score_se: 0.081
      paper_metric: D4RL's references (d4rl/infos.py)
      mean_return: 5199.815
      return_se: 10.008
      success_rate: null
      episodes: 100
      decisions_per_second: 9703.4
      seed: 0
      n_envs: 10
      deterministic: true
      noise: 'episode streams: NoiseStreams.for_episodes(seed + i)'
      sampler:
        n_candidates: 5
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
    sha256: 8696d4250e69516cacb47296ab5c73880f5a12985e972dc32aed75c70ed53fa1
    bundled_path: zoo/hi-halfcheetah-medium-expert.zip
    budget:
      gradient_steps: 40000
      paper_gradient_steps: 1000000
      profile: cpu
      machine: 2-core AMD EPYC, torch 2.13.0+cpu, 1 thread(s)
      teacher: dql-halfcheetah-medium-expert
      rule: prior-1
      hyperparameters:
        beta_learning_rate: 0.02
        decoder_layers: 2
        label_stored: 10
        label_target: rule
        max_states: 100000
      train_wall_time_s: 1474.4
    results:
      normalized_score: 70.315
      normalized_score_se: 3.063
      paper_score: 70.315
      paper_score_se: 3.063
      paper_metric: D4RL's references (d4rl/infos.py)
      mean_return: 8449.616
      return_se: 380.229
      success_rate: null
      episodes: 100
      decisions_per_second: 29463.5
      seed: 0
      n_envs: 10
      deterministic: true
      noise: 'episode streams: NoiseStreams.for_episodes(seed + i)'
      sampler:
        n_candidates: 1
        batch_precision: float32
      dataset_id: habi-zoo/halfcheetah/medium-expert-v0
      n1:
        normalized_score: 70.315
        normalized_score_se: 3.063
        paper_score: 70.315
        paper_score_se: 3.063
        paper_metric: D4RL's references (d4rl/infos.py)
        mean_return: 8449.616
        return_se: 380.229
        success_rate: null
        episodes: 100
        decisions_per_second: 29463.5
        seed: 0
        n_envs: 10
        deterministic: true
        noise: 'episode streams: NoiseStreams.for_episodes(seed + i)'
        sampler:
          n_candidates: 1
          batch_precision: float32
        dataset_id: habi-zoo/halfcheetah/medium-expert-v0
      n5:
        normalized_score: 66.369
        normalized_score_se: 3.05
        paper_score: 66.369
        paper_score_se: 3.05
        paper_metric: D4RL's references (d4rl/infos.py)
        mean_return: 7959.615
        return_se: 378.686
        success_rate: null
        episodes: 100
        decisions_per_second: 7127.8
        seed: 0
        n_envs: 10
        deterministic: true
        noise: 'episode streams: NoiseStreams.for_episodes(seed + i)'
        sampler:
          n_candidates: 5
          batch_precision: float32
        dataset_id: habi-zoo/halfcheetah/medium-expert-v0
      note: '40,000 steps (20,000 resumed to 80,000, the best of 40k/60k/80k over 100 episodes); decides by one prior sample;
        N=5: 66.4'
  hi-walker2d-medium:
    algo: hi
    task: walker2d-medium
    status: bundled
    dataset_id: habi-zoo/walker2d/medium-v0
    teacher: dql-walker2d-medium
    file: hi-walker2d-medium.zip
    sha256: e8305dbb5dad4e1af418b65cc488ee861a7e2300311876aececa7886037a8bdc
    bundled_path: zoo/hi-walker2d-medium.zip
    budget:
      gradient_steps: 20000
      paper_gradient_steps: 1000000
      profile: cpu
      machine: 2-core AMD EPYC, torch 2.13.0+cpu, 1 thread(s)
      teacher: dql-walker2d-medium
      train_wall_time_s: 907.6
      hyperparameters:
        beta_learning_rate: 0.02
        label_stored: 10
        max_states: 100000
    results:
      normalized_score: 81.148
      normalized_score_se: 0.779
      paper_score: 81.148
      paper_score_se: 0.779
      paper_metric: D4RL's references (d4rl/infos.py)
      mean_return: 3726.889
      return_se: 35.772
      success_rate: null
      episodes: 100
      decisions_per_second: 11777.2
      seed: 0
      n_envs: 10
      deterministic: true
      noise: 'episode streams: NoiseStreams.for_episodes(seed + i)'
      sampler:
        n_candidates: 5
        batch_precision: float32
      dataset_id: habi-zoo/walker2d/medium-v0
  hi-walker2d-medium-replay:
    algo: hi
    task: walker2d-medium-replay
    status: bundled
    dataset_id: habi-zoo/walker2d/medium-replay-v0
    teacher: dql-walker2d-medium-replay
    file: hi-walker2d-medium-replay.zip
    sha256: c1732deef4fe2c0a8edd3f6f14ef152dc6b4542a05327fe1ae36eb444a592215
    bundled_path: zoo/hi-walker2d-medium-replay.zip
    budget:
      gradient_steps: 20000
      paper_gradient_steps: 1000000
      profile: cpu
      machine: 2-core AMD EPYC, torch 2.13.0+cpu, 1 thread(s)
      teacher: dql-walker2d-medium-replay
      hyperparameters:
        beta_learning_rate: 0.02
        label_stored: 10
        max_states: 100000
      train_wall_time_s: 905.5
    results:
      normalized_score: 80.105
      normalized_score_se: 1.507
      paper_score: 80.105
      paper_score_se: 1.507
      paper_metric: D4RL's references (d4rl/infos.py)
      mean_return: 3678.999
      return_se: 69.191
      success_rate: null
      episodes: 100
      decisions_per_second: 11736.1
      seed: 0
      n_envs: 10
      deterministic: true
      noise: 'episode streams: NoiseStreams.for_episodes(seed + i)'
      sampler:
        n_candidates: 5
        batch_precision: float32
      dataset_id: habi-zoo/walker2d/medium-replay-v0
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
      normalized_score: 13.528
      normalized_score_se: 0.717
      paper_score: 13.528
      paper_score_se: 0.717
      paper_metric: D4RL's references (d4rl/infos.py)
      mean_return: 622.632
      return_se: 32.904
      success_rate: null
      episodes: 100
      decisions_per_second: 5408.2
      seed: 0
      n_envs: 10
      deterministic: true
      noise: 'episode streams: NoiseStreams.for_episodes(seed + i)'
      sampler:
        n_candidates: 5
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
      normalized_score: 0.0
      normalized_score_se: 0.0
      paper_score: 0.0
      paper_score_se: 0.0
      paper_metric: sub-tasks done x 25
      mean_return: 0.0
      return_se: 0.0
      success_rate: null
      episodes: 100
      decisions_per_second: 6671.8
      seed: 0
      n_envs: 10
      deterministic: true
      noise: 'episode streams: NoiseStreams.for_episodes(seed + i)'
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
      normalized_score: 0.0
      normalized_score_se: 0.0
      paper_score: 0.0
      paper_score_se: 0.0
      paper_metric: sub-tasks done x 25
      mean_return: 0.0
      return_se: 0.0
      success_rate: null
      episodes: 100
      decisions_per_second: 6106.6
      seed: 0
      n_envs: 10
      deterministic: true
      noise: 'episode streams: NoiseStreams.for_episodes(seed + i)'
      sampler:
        n_candidates: 5
        batch_precision: float32
      dataset_id: habi-zoo/kitchen/mixed-scripted-v0
      note: CPU budget (2% of the paper's steps), habitized from dv-kitchen-mixed-scripted; evaluated with habi-zoo eval --episodes
        100 --n-envs 10 on habi-zoo/kitchen/mixed-scripted-v0 (scripted demonstrations, not D4RL's)
  hi-dql-kitchen-partial-scripted:
    algo: hi
    task: kitchen-partial-scripted
    status: bundled
    dataset_id: habi-zoo/kitchen/partial-scripted-v0
    teacher: dql-kitchen-partial-scripted
    file: hi-dql-kitchen-partial-scripted.zip
    sha256: a79cd9b938dd85061e25701035e1792e768096cb17d0c7b4bc97639bfbe638ea
    bundled_path: zoo/hi-dql-kitchen-partial-scripted.zip
    budget:
      gradient_steps: 60000
      paper_gradient_steps: 1000000
      profile: cpu
      machine: 2-core AMD EPYC, torch 2.13.0+cpu, 1 thread, beside two or three jobs
      teacher: dql-kitchen-partial-scripted
      hyperparameters:
        beta_learning_rate: 0.02
        label_candidates: 1
        label_stored: 1
        max_states: null
        latent_dim: 128
        hidden_size: 128
        decoder_layers: 2
      train_wall_time_s: 1315
    results:
      normalized_score: 78.5
      normalized_score_se: 3.0
      paper_score: 78.5
      paper_score_se: 3.0
      paper_metric: sub-tasks done x 25
      mean_return: 3.14
      return_se: 0.12
      success_rate: null
      episodes: 100
      decisions_per_second: 5217.2
      seed: 0
      n_envs: 10
      deterministic: true
      noise: 'episode streams: NoiseStreams.for_episodes(seed + i)'
      sampler:
        n_candidates: 5
        batch_precision: float32
      dataset_id: habi-zoo/kitchen/partial-scripted-v0
  hi-dql-kitchen-mixed-scripted:
    algo: hi
    task: kitchen-mixed-scripted
    status: bundled
    dataset_id: habi-zoo/kitchen/mixed-scripted-v0
    teacher: dql-kitchen-mixed-scripted
    file: hi-dql-kitchen-mixed-scripted.zip
    sha256: 83c66b1635d222c8634818900897d070bd14eca40bede130bee24f56916acfd8
    bundled_path: zoo/hi-dql-kitchen-mixed-scripted.zip
    budget:
      gradient_steps: 80000
      paper_gradient_steps: 1000000
      profile: cpu
      machine: 2-core AMD EPYC, torch 2.13.0+cpu, 1 thread(s)
      teacher: dql-kitchen-mixed-scripted
      hyperparameters:
        beta_learning_rate: 0.02
        decoder_layers: 2
        hidden_size: 128
        label_candidates: 1
        label_stored: 1
        latent_dim: 128
      train_wall_time_s: 1656.0
    results:
      normalized_score: 17.75
      normalized_score_se: 1.427
      paper_score: 17.75
      paper_score_se: 1.427
      paper_metric: sub-tasks done x 25
      mean_return: 0.71
      return_se: 0.057
      success_rate: null
      episodes: 100
      decisions_per_second: 7287.8
      seed: 0
      n_envs: 10
      deterministic: true
      noise: 'episode streams: NoiseStreams.for_episodes(seed + i)'
      sampler:
        n_candidates: 5
        batch_precision: float32
      dataset_id: habi-zoo/kitchen/mixed-scripted-v0
  hi-antmaze-medium-play:
    algo: hi
    task: antmaze-medium-play
    status: not_trained
    dataset_id: habi-zoo/antmaze/medium-play-v0
    teacher: dql-antmaze-medium-play
    reason: 'not trained yet: D4RL''s antmaze data need Farama''s unpublished goal-reaching ant; on habi-zoo''s own data (Minari''s
      recipe driven by habi-zoo''s ant, not D4RL''s; `habi-zoo datasets generate`, docs/datasets.md) the first teacher trains
      in campaigns/antmaze.yml (antmaze-medium-diverse; docs/results.md)'
  hi-antmaze-medium-diverse:
    algo: hi
    task: antmaze-medium-diverse
    status: not_trained
    dataset_id: habi-zoo/antmaze/medium-diverse-v0
    teacher: dql-antmaze-medium-diverse
    reason: 'not trained yet: D4RL''s antmaze data need Farama''s unpublished goal-reaching ant; on habi-zoo''s own data (Minari''s
      recipe driven by habi-zoo''s ant, not D4RL''s; `habi-zoo datasets generate`, docs/datasets.md) the first teacher trains
      in campaigns/antmaze.yml (antmaze-medium-diverse; docs/results.md)'
  hi-antmaze-large-play:
    algo: hi
    task: antmaze-large-play
    status: not_trained
    dataset_id: habi-zoo/antmaze/large-play-v0
    teacher: dql-antmaze-large-play
    reason: 'not trained yet: D4RL''s antmaze data need Farama''s unpublished goal-reaching ant; on habi-zoo''s own data (Minari''s
      recipe driven by habi-zoo''s ant, not D4RL''s; `habi-zoo datasets generate`, docs/datasets.md) the first teacher trains
      in campaigns/antmaze.yml (antmaze-medium-diverse; docs/results.md)'
  hi-antmaze-large-diverse:
    algo: hi
    task: antmaze-large-diverse
    status: not_trained
    dataset_id: habi-zoo/antmaze/large-diverse-v0
    teacher: dql-antmaze-large-diverse
    reason: 'not trained yet: D4RL''s antmaze data need Farama''s unpublished goal-reaching ant; on habi-zoo''s own data (Minari''s
      recipe driven by habi-zoo''s ant, not D4RL''s; `habi-zoo datasets generate`, docs/datasets.md) the first teacher trains
      in campaigns/antmaze.yml (antmaze-medium-diverse; docs/results.md)'
