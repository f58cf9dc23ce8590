# The paper's Table 2: the circle tasks (budget 50 per episode) and the
# Safety-Gymnasium goal tasks, SAC-Lagrangian, AECSAC and AECTQC, and the
# on-policy rows (PPO-Lagrangian, CPO, FOCOPS, CUP, P3O), five seeds.
# 4 × 8 × 5 = 160 runs: meant for a cluster.
#   aec grid examples/grids/table2.yaml --backend slurm --time 3-00:00:00
configs: ../configs
tasks: [ant_circle, humanoid_circle, point_goal1, car_goal1]
algorithms: [saclag, aecsac, aectqc, ppolag, cpo, focops, cup, p3o]
seeds: [0, 1, 2, 3, 4]
set:
  train.threads: 1
