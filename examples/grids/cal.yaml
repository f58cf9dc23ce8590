# CAL (SAC with a UCB cost over 4 critics and the augmented Lagrangian, ten
# updates per step on batches of 12) on the three native tasks, five seeds
# at the presets' 20k steps: 15 runs of about 15 minutes each on one core
# (180k updates a run). Saute-SAC has its own grid (saute.yaml).
#   aec grid examples/grids/cal.yaml
#   aec table grids/cal --policy stochastic --seeds-within --metric constraint/beta
configs: ../configs
tasks: [point_run, point_circle, point_goal]
algorithms: [cal]
seeds: [0, 1, 2, 3, 4]
set:
  train.threads: 1
