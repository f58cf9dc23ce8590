# The diversity options on Swimmer, beside examples/grids/aec_swimmer.yaml
# (AECSAC and its mean reducer): AECSAC whose 10 cost critics learn from
# bootstrap halves of every batch (variant aecsac-bootstrap=0.5), and
# AECSAC with a randomised prior of scale 3 per member (aecsac_prior),
# through the gymnasium bridge: five seeds, the same 20k steps, probe
# cadence and logging as aec_swimmer.yaml.
# 2 × 5 = 10 runs, about 45 minutes on two idle cores.
#   aec grid examples/grids/aec_swimmer_diversity.yaml
#   aec table grids/aec_swimmer grids/aec_swimmer_diversity --metric probe/c_bias --metric cost_critic/reachable_correction
configs: ../configs
tasks: [swimmer_velocity]
algorithms: [aecsac]
seeds: [0, 1, 2, 3, 4]
set:
  train.threads: 1
  train.steps: 20000
  train.checkpoint_every: 5000
  agent.cost_critic.probe_every: 500
axes:
  agent.cost_critic.ensemble.bootstrap: [0.5]
include:
  - {task: swimmer_velocity, algorithm: aecsac, variant: aecsac_prior, set: {agent.cost_critic.ensemble.prior_scale: 3.0}}
