#!/usr/bin/env bash
# Regenerates every table and figure of the book's Results chapter from the
# grid exports committed under book/src/results/data. A test
# (crates/cli/tests/results.rs) runs each `aec table` and `aec plot` line
# below again and compares: tables byte for byte, figures by size and by the
# hash of the data they draw. Keep each such line plain words on one line.
#
# The exports were made, once each grid had run, by
#   aec grid export GRID_DIR --to book/src/results/data/NAME
# (see the chapter for each grid's command, budget and wall time).
set -euo pipefail
cd "$(dirname "$0")/../../.."
aec() { "${AEC:-target/release/aec}" "$@"; }

# bf16 against fp32 (examples/grids/precision.yaml and precision_more.yaml)
aec table book/src/results/data/precision book/src/results/data/precision_more --policy stochastic --metric loss/reward_critic --metric probe/q_bias --metric probe/c_bias --out book/src/results/precision.md
aec plot book/src/results/data/precision book/src/results/data/precision_more --stochastic --metrics probe/c_bias --out book/src/results/precision.png

# The native Table 1 (examples/grids/native.yaml)
aec table book/src/results/data/native --policy stochastic --metric wall_s --out book/src/results/native.md
