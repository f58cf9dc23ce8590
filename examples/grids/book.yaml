# The grid the book's "Running experiments" chapter draws and tabulates:
# SAC, SAC-PID and AECSAC on point_run (a discounted limit) and point_circle
# (a per-episode budget), three seeds each at the presets' 20k steps: 18 runs.
#   aec grid examples/grids/book.yaml
#   aec table grids/book
#   aec plot grids/book --out book-grid.png
configs: ../configs
tasks: [point_run, point_circle]
algorithms: [sac, sacpid, aecsac]
seeds: [0, 1, 2]
set:
  train.threads: 1
