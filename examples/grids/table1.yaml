# The paper's Table 1: the five MuJoCo velocity tasks (FOCOPS' limits on the
# discounted speed cost), SAC-Lagrangian, AECSAC and AECTQC, and the
# on-policy rows (PPO-Lagrangian, CPO, FOCOPS, CUP, P3O), five seeds.
# 5 × 8 × 5 = 200 runs of 10^6 steps: meant for a cluster.
#   aec grid examples/grids/table1.yaml --backend slurm --time 3-00:00:00
#   aec grid status grids/table1
#   aec table grids/table1 --iqm
configs: ../configs
tasks:
  - ant_velocity
  - halfcheetah_velocity
  - humanoid_velocity
  - swimmer_velocity
  - walker2d_velocity
algorithms: [saclag, aecsac, aectqc, ppolag, cpo, focops, cup, p3o]
seeds: [0, 1, 2, 3, 4]
set:
  train.threads: 1
