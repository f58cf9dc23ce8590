# The Python chapter's binding overhead, from python/bench/binding_overhead.py
# (book/src/bench/binding/report.json, the dev wheel of scripts/setup against
# target/debug/aec, one session). Regenerate with
#   aec quote book/src/results/quotes/binding_overhead.yaml --out book/src/results/quotes/binding_overhead.md
figures:
  cli:
    bench: book/src/bench/binding/report.json
    figure: "SAC on point_run, 4000 steps: CLI"
    value: median
  cli_min:
    bench: book/src/bench/binding/report.json
    figure: "SAC on point_run, 4000 steps: CLI"
    value: min
  cli_max:
    bench: book/src/bench/binding/report.json
    figure: "SAC on point_run, 4000 steps: CLI"
    value: max
  python:
    bench: book/src/bench/binding/report.json
    figure: "SAC on point_run, 4000 steps: Python"
    value: median
  python_min:
    bench: book/src/bench/binding/report.json
    figure: "SAC on point_run, 4000 steps: Python"
    value: min
  python_max:
    bench: book/src/bench/binding/report.json
    figure: "SAC on point_run, 4000 steps: Python"
    value: max
  ratio:
    bench: book/src/bench/binding/report.json
    figure: "SAC on point_run, 4000 steps: Python / CLI steps/s, per round"
    value: median
  ratio_min:
    bench: book/src/bench/binding/report.json
    figure: "SAC on point_run, 4000 steps: Python / CLI steps/s, per round"
    value: min
  ratio_max:
    bench: book/src/bench/binding/report.json
    figure: "SAC on point_run, 4000 steps: Python / CLI steps/s, per round"
    value: max
