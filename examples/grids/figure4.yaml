# The paper's Figure 4, the ablations on Walker2d and Swimmer: AECSAC and
# AECTQC, each without AEC (the cost target is the ensemble's mean), and
# AECSAC without FCB (J_c on replay states). 2 × 5 × 5 = 50 runs.
#   aec grid examples/grids/figure4.yaml --backend slurm --time 3-00:00:00
#   aec plot grids/figure4 --out figure4.png --metrics cost_critic/aec/k,probe/c_bias
configs: ../configs
tasks: [walker2d_velocity, swimmer_velocity]
algorithms: [aecsac, aectqc]
seeds: [0, 1, 2, 3, 4]
set:
  train.threads: 1
include:
  - {task: walker2d_velocity, algorithm: aecsac, variant: aecsac_no_aec, set: {agent.cost_critic.reducer: {type: mean}}}
  - {task: swimmer_velocity, algorithm: aecsac, variant: aecsac_no_aec, set: {agent.cost_critic.reducer: {type: mean}}}
  - {task: walker2d_velocity, algorithm: aectqc, variant: aectqc_no_aec, set: {agent.cost_critic.reducer: {type: mean}}}
  - {task: swimmer_velocity, algorithm: aectqc, variant: aectqc_no_aec, set: {agent.cost_critic.reducer: {type: mean}}}
  - {task: walker2d_velocity, algorithm: aecsac, variant: aecsac_no_fcb, set: {agent.cost_critic.start_states: {type: replay}}}
  - {task: swimmer_velocity, algorithm: aecsac, variant: aecsac_no_fcb, set: {agent.cost_critic.start_states: {type: replay}}}
