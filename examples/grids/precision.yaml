# bf16 against fp32 at equal steps: AECSAC on the three native tasks, three
# seeds each, at the presets' 20k steps. 3 × 2 × 3 = 18 runs, no Python.
#   aec grid examples/grids/precision.yaml
#   aec table grids/precision --policy stochastic
# On a CPU without AMX bf16 runs emulated (the same numbers, somewhat
# slower than fp32); see the Performance chapter.
configs: ../configs
tasks: [point_run, point_circle, point_goal]
algorithms: [aecsac]
seeds: [0, 1, 2]
set:
  train.threads: 1
axes:
  train.precision: [fp32, bf16]
