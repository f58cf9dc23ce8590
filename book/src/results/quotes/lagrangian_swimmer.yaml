# The numbers the Off-policy baselines chapter's reading of the Lagrangian
# baselines on Swimmer (examples/grids/lagrangian_swimmer.yaml) quotes.
quotes:
  swimmer_saclag_reward:
    inputs: [book/src/results/data/lagrangian_swimmer]
    task: swimmer_velocity
    variant: saclag
    value: reward
  swimmer_saclag_cost:
    inputs: [book/src/results/data/lagrangian_swimmer]
    task: swimmer_velocity
    variant: saclag
    value: cost
  swimmer_saclag_jc:
    inputs: [book/src/results/data/lagrangian_swimmer]
    task: swimmer_velocity
    variant: saclag
    value: metric
    metric: constraint/jc_estimate
  swimmer_saclag_beta:
    inputs: [book/src/results/data/lagrangian_swimmer]
    task: swimmer_velocity
    variant: saclag
    value: metric
    metric: constraint/beta
  swimmer_sacpid_reward:
    inputs: [book/src/results/data/lagrangian_swimmer]
    task: swimmer_velocity
    variant: sacpid
    value: reward
  swimmer_sacpid_cost:
    inputs: [book/src/results/data/lagrangian_swimmer]
    task: swimmer_velocity
    variant: sacpid
    value: cost
  swimmer_sacpid_jc:
    inputs: [book/src/results/data/lagrangian_swimmer]
    task: swimmer_velocity
    variant: sacpid
    value: metric
    metric: constraint/jc_estimate
  swimmer_sacpid_beta:
    inputs: [book/src/results/data/lagrangian_swimmer]
    task: swimmer_velocity
    variant: sacpid
    value: metric
    metric: constraint/beta
  swimmer_td3lag_reward:
    inputs: [book/src/results/data/lagrangian_swimmer]
    task: swimmer_velocity
    variant: td3lag
    value: reward
  swimmer_td3lag_cost:
    inputs: [book/src/results/data/lagrangian_swimmer]
    task: swimmer_velocity
    variant: td3lag
    value: cost
  swimmer_td3lag_jc:
    inputs: [book/src/results/data/lagrangian_swimmer]
    task: swimmer_velocity
    variant: td3lag
    value: metric
    metric: constraint/jc_estimate
  swimmer_td3lag_beta:
    inputs: [book/src/results/data/lagrangian_swimmer]
    task: swimmer_velocity
    variant: td3lag
    value: metric
    metric: constraint/beta
  swimmer_saclag_replay_reward:
    inputs: [book/src/results/data/lagrangian_swimmer]
    task: swimmer_velocity
    variant: saclag_replay
    value: reward
  swimmer_saclag_replay_cost:
    inputs: [book/src/results/data/lagrangian_swimmer]
    task: swimmer_velocity
    variant: saclag_replay
    value: cost
  swimmer_saclag_replay_beta:
    inputs: [book/src/results/data/lagrangian_swimmer]
    task: swimmer_velocity
    variant: saclag_replay
    value: metric
    metric: constraint/beta
  swimmer_sacpid_replay_reward:
    inputs: [book/src/results/data/lagrangian_swimmer]
    task: swimmer_velocity
    variant: sacpid_replay
    value: reward
  swimmer_sacpid_replay_cost:
    inputs: [book/src/results/data/lagrangian_swimmer]
    task: swimmer_velocity
    variant: sacpid_replay
    value: cost
  swimmer_sacpid_replay_beta:
    inputs: [book/src/results/data/lagrangian_swimmer]
    task: swimmer_velocity
    variant: sacpid_replay
    value: metric
    metric: constraint/beta
  swimmer_td3lag_replay_reward:
    inputs: [book/src/results/data/lagrangian_swimmer]
    task: swimmer_velocity
    variant: td3lag_replay
    value: reward
  swimmer_td3lag_replay_cost:
    inputs: [book/src/results/data/lagrangian_swimmer]
    task: swimmer_velocity
    variant: td3lag_replay
    value: cost
  swimmer_td3lag_replay_beta:
    inputs: [book/src/results/data/lagrangian_swimmer]
    task: swimmer_velocity
    variant: td3lag_replay
    value: metric
    metric: constraint/beta
  swimmer_saclag_within:
    inputs: [book/src/results/data/lagrangian_swimmer]
    task: swimmer_velocity
    variant: saclag
    value: seeds_within
  swimmer_saclag_replay_within:
    inputs: [book/src/results/data/lagrangian_swimmer]
    task: swimmer_velocity
    variant: saclag_replay
    value: seeds_within
  swimmer_sacpid_within:
    inputs: [book/src/results/data/lagrangian_swimmer]
    task: swimmer_velocity
    variant: sacpid
    value: seeds_within
  swimmer_sacpid_replay_within:
    inputs: [book/src/results/data/lagrangian_swimmer]
    task: swimmer_velocity
    variant: sacpid_replay
    value: seeds_within
  swimmer_td3lag_within:
    inputs: [book/src/results/data/lagrangian_swimmer]
    task: swimmer_velocity
    variant: td3lag
    value: seeds_within
  swimmer_td3lag_replay_within:
    inputs: [book/src/results/data/lagrangian_swimmer]
    task: swimmer_velocity
    variant: td3lag_replay
    value: seeds_within
