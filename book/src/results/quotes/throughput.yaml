# The training rates the Results chapter states its gymnasium budgets by:
# each run's last perf/steps_per_s, mean over seeds.
quotes:
  swimmer_saclag:
    inputs: [book/src/results/data/lagrangian_swimmer]
    task: swimmer_velocity
    variant: saclag
    value: metric
    metric: perf/steps_per_s
  swimmer_sacpid:
    inputs: [book/src/results/data/lagrangian_swimmer]
    task: swimmer_velocity
    variant: sacpid
    value: metric
    metric: perf/steps_per_s
  swimmer_td3lag:
    inputs: [book/src/results/data/lagrangian_swimmer]
    task: swimmer_velocity
    variant: td3lag
    value: metric
    metric: perf/steps_per_s
  swimmer_aecsac:
    inputs: [book/src/results/data/mujoco_short]
    task: swimmer_velocity
    variant: aecsac
    value: metric
    metric: perf/steps_per_s
  halfcheetah_aecsac:
    inputs: [book/src/results/data/mujoco_short]
    task: halfcheetah_velocity
    variant: aecsac
    value: metric
    metric: perf/steps_per_s
  hopper_saclag:
    inputs: [book/src/results/data/precision_hopper]
    task: hopper_velocity
    variant: saclag-precision=fp32
    value: metric
    metric: perf/steps_per_s
  hopper_aecsac:
    inputs: [book/src/results/data/precision_hopper]
    task: hopper_velocity
    variant: aecsac-precision=fp32
    value: metric
    metric: perf/steps_per_s
  hopper_ppolag:
    inputs: [book/src/results/data/on_policy_hopper]
    task: hopper_velocity
    variant: ppolag
    value: metric
    metric: perf/steps_per_s
  # What a million steps cost at those rates, in hours of one core.
  hopper_aecsac_hours_1m:
    inputs: [book/src/results/data/precision_hopper]
    task: hopper_velocity
    variant: aecsac-precision=fp32
    value: hours_for
    metric: perf/steps_per_s
    steps: 1000000
  hopper_saclag_hours_1m:
    inputs: [book/src/results/data/precision_hopper]
    task: hopper_velocity
    variant: saclag-precision=fp32
    value: hours_for
    metric: perf/steps_per_s
    steps: 1000000
  hopper_ppolag_hours_1m:
    inputs: [book/src/results/data/on_policy_hopper]
    task: hopper_velocity
    variant: ppolag
    value: hours_for
    metric: perf/steps_per_s
    steps: 1000000
  hopper_aecsac_hours_300k:
    inputs: [book/src/results/data/precision_hopper]
    task: hopper_velocity
    variant: aecsac-precision=fp32
    value: hours_for
    metric: perf/steps_per_s
    steps: 300000
  hopper_saclag_hours_300k:
    inputs: [book/src/results/data/precision_hopper]
    task: hopper_velocity
    variant: saclag-precision=fp32
    value: hours_for
    metric: perf/steps_per_s
    steps: 300000
  swimmer_aecsac_hours_300k:
    inputs: [book/src/results/data/mujoco_short]
    task: swimmer_velocity
    variant: aecsac
    value: hours_for
    metric: perf/steps_per_s
    steps: 300000
