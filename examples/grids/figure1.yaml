# The paper's Figure 1, the bias study: SAC with a cost critic whose beta is
# held fixed at 0, 0.1, 0.5 and 1, and whose target reduces its two members
# by min, max or mean; the cost critic's bias over training is the
# `probe/c_bias` column. 4 × 3 × 3 = 36 runs of the preset's 10k steps on
# point_run, about 25 minutes on two cores.
#   aec grid examples/grids/figure1.yaml
#   aec plot grids/figure1 --metrics probe/c_bias --out figure1.png
configs: ../configs
tasks: [point_run]
algorithms: [bias_study]
seeds: [0, 1, 2]
set:
  train.threads: 1
axes:
  agent.cost_critic.multiplier.beta: [0.0, 0.1, 0.5, 1.0]
  agent.cost_critic.reducer.type: [min, max, mean]
