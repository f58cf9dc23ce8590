# Every algorithm on the three native tasks, five seeds: 3 × 13 × 5 = 195 runs
# of the presets' 20k steps each, no Python.
#   aec grid examples/grids/native.yaml            # local workers, one per core
#   aec table grids/native && aec plot grids/native --out native.png
# On two cores it takes about eight hours (CVPO's runs are the longest);
# Ctrl-C stops it with checkpoints, and the same command continues.
configs: ../configs
tasks: [point_run, point_circle, point_goal]
algorithms:
  - sac
  - saclag
  - sacpid
  - td3lag
  - tqc
  - aecsac
  - aecsac_no_aec
  - aecsac_no_fcb
  - aectd3
  - aectqc
  - aectqc_no_aec
  - cvpo
  - aeccvpo
seeds: [0, 1, 2, 3, 4]
set:
  train.threads: 1          # two one-thread runs beat one two-thread run on two cores
