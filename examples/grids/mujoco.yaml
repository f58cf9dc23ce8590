# The Results chapter's MuJoCo study: AECSAC against SAC-Lagrangian on the
# Hopper, Swimmer and HalfCheetah velocity tasks (FOCOPS' limits on the
# discounted speed cost), three seeds at 100k steps, a tenth of the paper's
# 10^6; with AECSAC without AEC and without FCB on Swimmer for the
# ablations. 3 × 2 × 3 + 2 × 3 = 24 runs through the gymnasium bridge.
#   aec grid examples/grids/mujoco.yaml
#   aec table grids/mujoco --variants saclag,aecsac
#   aec plot grids/mujoco --tasks swimmer_velocity --out ablation_swimmer.png
# On two cores without AMX an AECSAC run takes about 2.5 hours and a
# SAC-Lagrangian run about 35 minutes: some 40 core-hours in all. Ctrl-C
# stops it with checkpoints; the same command continues.
configs: ../configs
tasks: [hopper_velocity, swimmer_velocity, halfcheetah_velocity]
algorithms: [saclag, aecsac]
seeds: [0, 1, 2]
set:
  train.threads: 1
  train.steps: 100000
  train.checkpoint_every: 10000
include:
  - {task: swimmer_velocity, algorithm: aecsac, variant: aecsac_no_aec, set: {agent.cost_critic.reducer: {type: mean}}}
  - {task: swimmer_velocity, algorithm: aecsac, variant: aecsac_no_fcb, set: {agent.cost_critic.start_states: {type: replay}}}
