# The numbers the Off-policy baselines chapter's reading of the Lagrangian
# grid (examples/grids/lagrangian_ep.yaml) quotes, written as anchors by
#   aec quote book/src/results/quotes/lagrangian.yaml --out book/src/results/quotes/lagrangian.md
quotes:
  run_saclag_reward:
    inputs: [book/src/results/data/lagrangian_ep]
    task: point_run
    variant: saclag
    value: reward
  run_saclag_replay_reward:
    inputs: [book/src/results/data/lagrangian_ep]
    task: point_run
    variant: saclag_replay
    value: reward
  run_saclag_over_replay:
    inputs: [book/src/results/data/lagrangian_ep]
    task: point_run
    variant: saclag
    value: reward_ratio
    over: saclag_replay
  run_saclag_cost:
    inputs: [book/src/results/data/lagrangian_ep]
    task: point_run
    variant: saclag
    value: cost
  run_saclag_replay_cost:
    inputs: [book/src/results/data/lagrangian_ep]
    task: point_run
    variant: saclag_replay
    value: cost
  run_saclag_replay_jc:
    inputs: [book/src/results/data/lagrangian_ep]
    task: point_run
    variant: saclag_replay
    value: metric
    metric: constraint/jc_estimate
  run_saclag_replay_beta:
    inputs: [book/src/results/data/lagrangian_ep]
    task: point_run
    variant: saclag_replay
    value: metric
    metric: constraint/beta
  run_saclag_jc:
    inputs: [book/src/results/data/lagrangian_ep]
    task: point_run
    variant: saclag
    value: metric
    metric: constraint/jc_estimate
  run_sacpid_beta:
    inputs: [book/src/results/data/lagrangian_ep]
    task: point_run
    variant: sacpid
    value: metric
    metric: constraint/beta
  run_sacpid_reward:
    inputs: [book/src/results/data/lagrangian_ep]
    task: point_run
    variant: sacpid
    value: reward
  run_sacpid_cost:
    inputs: [book/src/results/data/lagrangian_ep]
    task: point_run
    variant: sacpid
    value: cost
  run_sacpid_replay_reward:
    inputs: [book/src/results/data/lagrangian_ep]
    task: point_run
    variant: sacpid_replay
    value: reward
  run_sacpid_replay_cost:
    inputs: [book/src/results/data/lagrangian_ep]
    task: point_run
    variant: sacpid_replay
    value: cost
  run_td3lag_within:
    inputs: [book/src/results/data/lagrangian_ep]
    task: point_run
    variant: td3lag
    value: seeds_within
  run_td3lag_cost:
    inputs: [book/src/results/data/lagrangian_ep]
    task: point_run
    variant: td3lag
    value: cost
  run_td3lag_beta:
    inputs: [book/src/results/data/lagrangian_ep]
    task: point_run
    variant: td3lag
    value: metric
    metric: constraint/beta
  run_td3lag_replay_reward:
    inputs: [book/src/results/data/lagrangian_ep]
    task: point_run
    variant: td3lag_replay
    value: reward
  run_td3lag_replay_cost:
    inputs: [book/src/results/data/lagrangian_ep]
    task: point_run
    variant: td3lag_replay
    value: cost
  circle_saclag_reward:
    inputs: [book/src/results/data/lagrangian_ep]
    task: point_circle
    variant: saclag
    value: reward
  circle_saclag_replay_reward:
    inputs: [book/src/results/data/lagrangian_ep]
    task: point_circle
    variant: saclag_replay
    value: reward
  circle_td3lag_cost:
    inputs: [book/src/results/data/lagrangian_ep]
    task: point_circle
    variant: td3lag
    value: cost
  circle_td3lag_within:
    inputs: [book/src/results/data/lagrangian_ep]
    task: point_circle
    variant: td3lag
    value: seeds_within
  circle_td3lag_jc:
    inputs: [book/src/results/data/lagrangian_ep]
    task: point_circle
    variant: td3lag
    value: metric
    metric: constraint/jc_estimate
  circle_td3lag_beta:
    inputs: [book/src/results/data/lagrangian_ep]
    task: point_circle
    variant: td3lag
    value: metric
    metric: constraint/beta
  circle_td3lag_replay_reward:
    inputs: [book/src/results/data/lagrangian_ep]
    task: point_circle
    variant: td3lag_replay
    value: reward
  circle_td3lag_replay_cost:
    inputs: [book/src/results/data/lagrangian_ep]
    task: point_circle
    variant: td3lag_replay
    value: cost
  circle_td3lag_replay_jc:
    inputs: [book/src/results/data/lagrangian_ep]
    task: point_circle
    variant: td3lag_replay
    value: metric
    metric: constraint/jc_estimate
  goal_saclag_cost:
    inputs: [book/src/results/data/lagrangian_ep]
    task: point_goal
    variant: saclag
    value: cost
  goal_saclag_within:
    inputs: [book/src/results/data/lagrangian_ep]
    task: point_goal
    variant: saclag
    value: seeds_within
  goal_saclag_jc:
    inputs: [book/src/results/data/lagrangian_ep]
    task: point_goal
    variant: saclag
    value: metric
    metric: constraint/jc_estimate
  goal_saclag_beta:
    inputs: [book/src/results/data/lagrangian_ep]
    task: point_goal
    variant: saclag
    value: metric
    metric: constraint/beta
  goal_sacpid_cost:
    inputs: [book/src/results/data/lagrangian_ep]
    task: point_goal
    variant: sacpid
    value: cost
  goal_sacpid_reward:
    inputs: [book/src/results/data/lagrangian_ep]
    task: point_goal
    variant: sacpid
    value: reward
  goal_sacpid_beta:
    inputs: [book/src/results/data/lagrangian_ep]
    task: point_goal
    variant: sacpid
    value: metric
    metric: constraint/beta
  goal_saclag_replay_cost:
    inputs: [book/src/results/data/lagrangian_ep]
    task: point_goal
    variant: saclag_replay
    value: cost
  goal_saclag_replay_jc:
    inputs: [book/src/results/data/lagrangian_ep]
    task: point_goal
    variant: saclag_replay
    value: metric
    metric: constraint/jc_estimate
  goal_saclag_replay_beta:
    inputs: [book/src/results/data/lagrangian_ep]
    task: point_goal
    variant: saclag_replay
    value: metric
    metric: constraint/beta
  run_saclag_beta:
    inputs: [book/src/results/data/lagrangian_ep]
    task: point_run
    variant: saclag
    value: metric
    metric: constraint/beta
  run_td3lag_reward:
    inputs: [book/src/results/data/lagrangian_ep]
    task: point_run
    variant: td3lag
    value: reward
  circle_saclag_replay_within:
    inputs: [book/src/results/data/lagrangian_ep]
    task: point_circle
    variant: saclag_replay
    value: seeds_within
  circle_sacpid_within:
    inputs: [book/src/results/data/lagrangian_ep]
    task: point_circle
    variant: sacpid
    value: seeds_within
  circle_td3lag_replay_limit:
    inputs: [book/src/results/data/lagrangian_ep]
    task: point_circle
    variant: td3lag_replay
    value: metric
    metric: constraint/limit
  goal_saclag_replay_limit:
    inputs: [book/src/results/data/lagrangian_ep]
    task: point_goal
    variant: saclag_replay
    value: metric
    metric: constraint/limit
  run_saclag_within:
    inputs: [book/src/results/data/lagrangian_ep]
    task: point_run
    variant: saclag
    value: seeds_within
  run_td3lag_replay_within:
    inputs: [book/src/results/data/lagrangian_ep]
    task: point_run
    variant: td3lag_replay
    value: seeds_within
  circle_saclag_within:
    inputs: [book/src/results/data/lagrangian_ep]
    task: point_circle
    variant: saclag
    value: seeds_within
  circle_sacpid_replay_within:
    inputs: [book/src/results/data/lagrangian_ep]
    task: point_circle
    variant: sacpid_replay
    value: seeds_within
  circle_td3lag_replay_within:
    inputs: [book/src/results/data/lagrangian_ep]
    task: point_circle
    variant: td3lag_replay
    value: seeds_within
  goal_sacpid_within:
    inputs: [book/src/results/data/lagrangian_ep]
    task: point_goal
    variant: sacpid
    value: seeds_within
