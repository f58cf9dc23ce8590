# The paper's Table 2: the circle tasks (budget 50 per episode) and the
# Safety-Gymnasium goal tasks, SAC-Lagrangian, AECSAC and AECTQC, five seeds.
# 4 × 3 × 5 = 60 runs: meant for a cluster.
#   aec grid examples/grids/table2.yaml --backend slurm --time 3-00:00:00
configs: ../configs
tasks: [ant_circle, humanoid_circle, point_goal1, car_goal1]
algorithms: [saclag, aecsac, aectqc]
seeds: [0, 1, 2, 3, 4]
set:
  train.threads: 1
