# The runs behind bench/native-3seeds/ (the measured tables of the book's
# "The constraint head and AEC" and "TQC, AECTQC and TD3" chapters): AECSAC,
# SACLag, AECSAC without AEC, TQC and AECTQC on the three native tasks,
# seeds 0-2, the presets as shipped (20k steps). 45 runs.
#   aec grid examples/grids/native_3seeds.yaml
#   aec table grids/native_3seeds --policy stochastic
#   aec grid export grids/native_3seeds --to bench/native-3seeds/export
configs: ../configs
tasks: [point_run, point_circle, point_goal]
algorithms: [aecsac, saclag, aecsac_no_aec, tqc, aectqc]
seeds: [0, 1, 2]
set:
  train.threads: 1
