# Three more seeds of the point_run half of examples/grids/precision.yaml,
# where bf16 and fp32 differed most: AECSAC, 20k steps, seeds 3 to 5 in each
# precision. 2 × 3 = 6 runs; their variants are precision.yaml's, so a
# table of both grids pools the six seeds.
#   aec grid examples/grids/precision_more.yaml
#   aec table grids/precision grids/precision_more --policy stochastic
configs: ../configs
tasks: [point_run]
algorithms: [aecsac]
seeds: [3, 4, 5]
set:
  train.threads: 1
axes:
  train.precision: [fp32, bf16]
