seed: 2
env:
  type: point_circle
  radius: 1.5
  x_limit: 1.125
  start_on_circle: true
  max_episode_steps: 500
  cost:
    limit: 50.0
    kind: per_episode
agent:
  type: cpo
  gamma: 0.99
  gae_lambda: 0.95
  rollout_steps: 2048
  epochs: 10
  minibatch_size: 128
  target_kl: 0.01
  standardize_advantages: true
  normalize_obs: true
  obs_clip: 5.0
  anneal_lr: true
  max_grad_norm: 40.0
  entropy_coef: 0.0
  actor:
    hidden:
    - 64
    - 64
    lr: 0.0003
    init_log_std: 0.0
  critic:
    hidden:
    - 64
    - 64
    lr: 0.001
    weight_decay: 0.001
  cost:
    gamma: null
    gae_lambda: 0.95
  update:
    cg_iterations: 15
    cg_damping: 0.1
    line_search_steps: 20
    line_search_decay: 0.8
train:
  steps: 20480
  envs: 4
  warmup_steps: 0
  updates_per_step: 1
  replay_capacity: 1000000
  eval_every: 1024
  eval_episodes: 20
  eval_envs: 20
  log_every: 1024
  threads: 1
  checkpoint_every: 40960
  checkpoint_keep: 2
  video_every: 0
  precision: fp32
  trackers:
  - csv
  - tensorboard
  mlflow:
    tracking_uri: ''
    experiment: ''
    run_name: ''
    tags: {}
