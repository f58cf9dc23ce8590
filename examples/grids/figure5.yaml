# The paper's Figures 5 and 6: AECSAC on Walker2d with N = 5, 10 and 20 cost
# critics; the C-value bias is the `probe/c_bias` column. 3 × 5 = 15 runs,
# folders `aecsac-members=5`, ... from the axis.
#   aec plot grids/figure5 --out figure5.png --metrics probe/c_bias,cost_critic/aec/k
configs: ../configs
tasks: [walker2d_velocity]
algorithms: [aecsac]
seeds: [0, 1, 2, 3, 4]
set:
  train.threads: 1
axes:
  agent.cost_critic.ensemble.members: [5, 10, 20]
