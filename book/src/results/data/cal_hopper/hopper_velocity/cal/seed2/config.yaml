seed: 2
env:
  type: gymnasium
  id: Hopper-v4
  kwargs: {}
  max_episode_steps: null
  imports: []
  wrapper:
    type: velocity
  cost:
    limit: 82.748
    kind: discounted
    gamma: 0.99
  obs_dim: 11
  action_dim: 3
  process: worker
  python: null
  restart_on_crash: 0
agent:
  type: sac
  gamma: 0.99
  tau: 0.005
  batch_size: 12
  actor:
    hidden:
    - 256
    - 256
    lr: 0.0003
  entropy:
    learn: true
    target: auto
    initial_alpha: 1.0
    lr: 0.0003
  reward_critic:
    ensemble:
      type: mlp
      members: 2
      hidden:
      - 256
      - 256
      lr: 0.0003
      bootstrap: 1.0
      prior_scale: 0.0
    reducer:
      type: min
  actor_value: reduced
  cost_critic:
    gamma: null
    jc_source: start_states
    recent_episodes: 10
    ensemble:
      type: mlp
      members: 4
      hidden:
      - 256
      - 256
      lr: 0.0003
      bootstrap: 1.0
      prior_scale: 0.0
    reducer:
      type: mean
    policy_reducer:
      type: ucb
      k: 0.5
    multiplier:
      type: cal_lagrangian
      lr: 0.0003
      lambda_init: 0.6931
      c: 10.0
      beta_max: 1000000.0
    start_states:
      type: replay
    jc_every: 1
    jc_batch: 12
    actor_weighting: plain
    probe_every: 5000
    probe_horizon: 1000
    probe_tail_weight: 0.05
    probe_episodes: 4
train:
  steps: 50000
  envs: 1
  warmup_steps: 5000
  updates_per_step: 10
  replay_capacity: 1000000
  eval_every: 10000
  eval_episodes: 10
  eval_envs: 1
  log_every: 5000
  threads: 1
  checkpoint_every: 10000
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
