# PPO-Lagrangian on Hopper-v4 (the paper's velocity cost and discounted
# limit), the preset's 1M steps (OmniSafe's rollouts of about 20k steps),
# three seeds, through the gymnasium bridge.
#   aec grid examples/grids/on_policy_hopper.yaml --workers 1
#   aec table grids/on_policy_hopper
# On one core of two a run takes about 20 minutes.
configs: ../configs
tasks: [hopper_velocity]
algorithms: [ppolag]
seeds: [0, 1, 2]
set:
  train.threads: 1
