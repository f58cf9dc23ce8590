# CVPO and AEC-CVPO against SACLag and AECSAC on the three native tasks,
# three seeds at the presets' 20k steps: 3 × 4 × 3 = 36 runs, no Python.
#   aec grid examples/grids/cvpo.yaml
#   aec table grids/cvpo --policy stochastic
# On two cores it takes about an hour (CVPO's update values 16 actions per
# state, so its runs take about twice as long as AECSAC's).
configs: ../configs
tasks: [point_run, point_circle, point_goal]
algorithms: [cvpo, aeccvpo, saclag, aecsac]
seeds: [0, 1, 2]
set:
  train.threads: 1
