# What the Off-policy baselines chapter says of CAL on Hopper-v4
# (examples/grids/cal_hopper.yaml, 50k steps, a sixth of CAL's 300k), checked
# by `aec claims`: against the limit, and against SACLag (on replayed states)
# and AECSAC of the Hopper precision grid's fp32 runs, two seeds each, at the
# same 50k steps.
claims:
  - claim: CAL keeps the limit
    inputs: [book/src/results/data/cal_hopper]
    task: hopper_velocity
    a: cal
    b: limit
    measure: cost
    expect: lower
    why: three seeds at a sixth of CAL's MuJoCo budget
  - claim: CAL earns more than SACLag
    inputs: [book/src/results/data/cal_hopper, book/src/results/data/precision_hopper]
    task: hopper_velocity
    a: cal
    b: saclag-precision=fp32
    measure: reward
    expect: higher
    why: three seeds against two at 50k steps; SACLag on replayed states
  - claim: AECSAC earns more than CAL
    inputs: [book/src/results/data/cal_hopper, book/src/results/data/precision_hopper]
    task: hopper_velocity
    a: aecsac-precision=fp32
    b: cal
    measure: reward
    expect: higher
    why: two seeds against three at 50k steps
