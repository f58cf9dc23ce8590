# The numbers the Off-policy baselines chapter's reading of CAL on Hopper-v4
# (examples/grids/cal_hopper.yaml at 50k steps) quotes.
quotes:
  cal_within:
    inputs: [book/src/results/data/cal_hopper]
    task: hopper_velocity
    variant: cal
    value: seeds_within
  cal_rate:
    inputs: [book/src/results/data/cal_hopper]
    task: hopper_velocity
    variant: cal
    value: metric
    metric: perf/steps_per_s
  cal_reward_pm:
    inputs: [book/src/results/data/cal_hopper]
    task: hopper_velocity
    variant: cal
    value: reward_pm
  cal_cost_pm:
    inputs: [book/src/results/data/cal_hopper]
    task: hopper_velocity
    variant: cal
    value: cost_pm
