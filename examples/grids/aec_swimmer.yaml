# AEC against the mean reducer on Swimmer, the Results chapter's "Does AEC
# work?": AECSAC as shipped and AECSAC without AEC (the mean of its 10 cost
# critics) through the gymnasium bridge, five seeds, 20k steps, the first
# 10k the preset's random warm-up (10k updates), the longest budget two
# cores give these runs in a background session (about 8.5 minutes a run).
# A probe every 500 steps gives K 20 readings after the warm-up.
# 2 × 5 = 10 runs, about 45 minutes on two cores.
#   aec grid examples/grids/aec_swimmer.yaml
#   aec table grids/aec_swimmer --metric probe/c_bias --metric cost_critic/reachable_correction
configs: ../configs
tasks: [swimmer_velocity]
algorithms: [aecsac]
seeds: [0, 1, 2, 3, 4]
set:
  train.threads: 1
  train.steps: 20000
  train.checkpoint_every: 5000
  agent.cost_critic.probe_every: 500
include:
  - {task: swimmer_velocity, algorithm: aecsac, variant: aecsac_no_aec, set: {agent.cost_critic.reducer: {type: mean}}}
