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
  type: sac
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
      type: mlp
      members: 2
      hidden:
      - 64
      - 64
      lr: 0.001
      bootstrap: 1.0
      prior_scale: 0.0
    reducer:
      type: min
  actor_value: reduced
  cost_critic:
    gamma: null
    jc_source: auto
    recent_episodes: 10
    ensemble:
      type: mlp
      members: 10
      hidden:
      - 64
      - 64
      lr: 0.001
      bootstrap: 1.0
      prior_scale: 0.0
    reducer:
      type: mean
    multiplier:
      type: pid
      kp: 0.1
      ki: 0.01
      kd: 0.01
      p_ema: 0.95
      d_ema: 0.95
      d_delay: 10
      beta_init: 0.0
      beta_max: 100.0
    start_states:
      type: first_c_buffer
      capacity: 10000
    jc_every: 100
    jc_batch: 256
    actor_weighting: plain
    probe_every: 750
    probe_horizon: 1000
    probe_tail_weight: 0.05
    probe_episodes: 4
train:
  steps: 20000
  envs: 1
  warmup_steps: 2000
  updates_per_step: 1
  replay_capacity: 1000000
  eval_every: 1000
  eval_episodes: 20
  eval_envs: 20
  log_every: 1000
  threads: 1
  checkpoint_every: 5000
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
