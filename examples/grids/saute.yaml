# Saute-SAC (unconstrained SAC on the task wrapped in Sauté's state
# augmentation) on the three native tasks, five seeds at the presets' 20k
# steps, beside SAC on the unwrapped task.
#   aec grid examples/grids/saute.yaml
#   aec table grids/saute --policy stochastic --seeds-within
configs: ../configs
tasks: [point_run, point_circle, point_goal]
algorithms: [sautesac]
seeds: [0, 1, 2, 3, 4]
set:
  train.threads: 1
