seed: 2
env:
  type: point_goal
  arena: 2.0
  hazards: 8
  hazard_radius: 0.25
  goal_radius: 0.3
  goal_bonus: 1.0
  lidar_bins: 16
  lidar_range: 3.0
  max_episode_steps: 1000
  cost:
    limit: 25.0
    kind: per_episode
agent:
  type: ppo_lag
  gamma: 0.99
  gae_lambda: 0.95
  rollout_steps: 2048
  epochs: 10
  minibatch_size: 64
  target_kl: 0.02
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
    lr: 0.0003
    weight_decay: 0.001
  cost:
    gamma: null
    gae_lambda: 0.95
  update:
    clip: 0.2
    multiplier:
      type: lagrangian
      lr: 0.1
      beta_init: 0.001
      parametrization: beta
      beta_max: 100.0
      optimizer: adam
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
