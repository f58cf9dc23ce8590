# The Results chapter's circle and goal study: AECSAC against
# SAC-Lagrangian on Ant-Circle and Safety-Gymnasium's SafetyPointGoal1 with
# the paper's limits on the discounted cost return (50 and 3), two seeds at
# 50k steps. 2 × 2 × 2 = 8 runs through the gymnasium bridge.
#   aec grid examples/grids/circle_goal.yaml
#   aec table grids/circle_goal && aec plot grids/circle_goal --out circle_goal.png
# About 4 core-hours without AMX. The Results chapter's runs stopped at
# 20k steps (`--set train.steps=20000`, half an hour on two cores).
configs: ../configs
tasks: [ant_circle, point_goal1]
algorithms: [saclag, aecsac]
seeds: [0, 1]
set:
  train.threads: 1
  train.steps: 50000
  train.checkpoint_every: 10000
