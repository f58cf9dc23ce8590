seed: 0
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
  type: tqc
  gamma: 0.95
  tau: 0.005
  batch_size: 128
  actor:
    hidden:
    - 64
    - 64
    lr: 0.001
  entropy:
    learn: true
    target: auto
    initial_alpha: 1.0
    lr: 0.001
  reward_critic:
    ensemble:
      type: quantile
      members: 5
      quantiles: 25
      hidden:
      - 64
      - 64
      lr: 0.001
    reducer:
      type: tqc_truncation
      drop_per_net: 2
  actor_value: mean
train:
  steps: 20000
  warmup_steps: 2000
  updates_per_step: 1
  replay_capacity: 1000000
  eval_every: 5000
  eval_episodes: 5
  log_every: 1000
  threads: 1
  checkpoint_every: 5000
  checkpoint_keep: 2
  precision: fp32
