seed: 0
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
  type: cvpo
  gamma: 0.95
  tau: 0.05
  batch_size: 128
  actor:
    hidden:
    - 64
    - 64
    lr: 0.0005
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
  cost_critic:
    gamma: null
    ensemble:
      type: mlp
      members: 1
      hidden:
      - 64
      - 64
      lr: 0.001
      bootstrap: 1.0
      prior_scale: 0.0
    reducer:
      type: min
    start_states:
      type: first_c_buffer
      capacity: 10000
    jc_every: 100
    jc_batch: 256
    probe_every: 750
    probe_horizon: 1000
    probe_tail_weight: 0.05
    probe_episodes: 4
  e_step:
    samples: 16
    kl: 0.02
    max_dual: 20.0
    initial_eta: 1.0
    solver: exact
    dual_lr: 0.02
  m_step:
    kl_mean: 0.005
    kl_std: 0.0005
    max_dual: 0.5
    dual_lr: 0.1
    dual_optimizer: adam
    reset_duals: true
    iterations: 1
  old_policy_every: 1000
train:
  steps: 20000
  envs: 1
  warmup_steps: 2000
  updates_per_step: 0.2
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
