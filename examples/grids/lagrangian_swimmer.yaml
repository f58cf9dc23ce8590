# The Lagrangian baselines on Swimmer-v4 through the gymnasium bridge, beta
# driven by the last ten training episodes' discounted cost (`saclag`,
# `sacpid`, `td3lag`) against the paper's replay-state strawman (`*_replay`),
# five seeds at 20k steps, the first 10k the presets' random warm-up, as the
# other Swimmer grids: 6 x 5 = 30 runs of about 10 minutes each on one core.
#   AEC_GYM_VENV=.venv-gym aec grid examples/grids/lagrangian_swimmer.yaml
#   aec table grids/lagrangian_swimmer --policy stochastic --seeds-within --metric constraint/jc_estimate
configs: ../configs
tasks: [swimmer_velocity]
algorithms: [saclag, sacpid, td3lag, saclag_replay, sacpid_replay, td3lag_replay]
seeds: [0, 1, 2, 3, 4]
set:
  train.threads: 1
  train.steps: 20000
  train.checkpoint_every: 5000
