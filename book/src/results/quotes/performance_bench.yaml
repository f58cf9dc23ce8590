# The Performance chapter's numbers from `aec bench --json` (book/src/bench/aec/report.json,
# written by bench/sb3/run, which also writes SB3's book/src/bench/sb3/theirs.json in the
# same session). Regenerate with
#   aec quote book/src/results/quotes/performance_bench.yaml --out book/src/results/quotes/performance_bench.md
# Anchor names: <update>_<precision>_<threads>t_<what>; peak_* the 1024^3 matmul; replay_*,
# env_*, ckpt_*, gym_* the other figures; abl_* the optimisations' pairs; sb3_* bench/sb3.
figures:
  # matmul peaks (GFLOP/s)
  peak_fp32_1t:
    bench: book/src/bench/aec/report.json
    figure: "matmul peak (fp32, 1024 x 1024 x 1024)"
    threads: 1
    value: median
  peak_fp32_2t:
    bench: book/src/bench/aec/report.json
    figure: "matmul peak (fp32, 1024 x 1024 x 1024)"
    threads: 2
    value: median
  peak_bf16_1t:
    bench: book/src/bench/aec/report.json
    figure: "matmul peak (bf16, 1024 x 1024 x 1024)"
    threads: 1
    value: median
  # fp32's matmul rate over bf16's (libtorch's fallback without AMX)
  peak_fp32_over_bf16_1t:
    bench: book/src/bench/aec/report.json
    figure: "matmul peak (fp32, 1024 x 1024 x 1024)"
    threads: 1
    value: ratio
    over: "matmul peak (bf16, 1024 x 1024 x 1024)"
  # sac update at the standard sizes (ms, of its precision's peak, bf16 over fp32)
  sac_fp32_1t_ms:
    bench: book/src/bench/aec/report.json
    figure: "SAC, 2 critics [256, 256] update (0.59 GFLOP)"
    threads: 1
    precision: fp32
    value: median
  sac_fp32_1t_peak:
    bench: book/src/bench/aec/report.json
    figure: "SAC, 2 critics [256, 256] update (0.59 GFLOP)"
    threads: 1
    precision: fp32
    value: peak_fraction
  sac_bf16_1t_ms:
    bench: book/src/bench/aec/report.json
    figure: "SAC, 2 critics [256, 256] update (0.59 GFLOP)"
    threads: 1
    precision: bf16
    value: median
  sac_bf16_1t_speedup:
    bench: book/src/bench/aec/report.json
    figure: "SAC, 2 critics [256, 256] update (0.59 GFLOP)"
    threads: 1
    precision: bf16
    value: speedup_over_fp32
  sac_fp32_2t_ms:
    bench: book/src/bench/aec/report.json
    figure: "SAC, 2 critics [256, 256] update (0.59 GFLOP)"
    threads: 2
    precision: fp32
    value: median
  sac_fp32_2t_peak:
    bench: book/src/bench/aec/report.json
    figure: "SAC, 2 critics [256, 256] update (0.59 GFLOP)"
    threads: 2
    precision: fp32
    value: peak_fraction
  sac_bf16_2t_ms:
    bench: book/src/bench/aec/report.json
    figure: "SAC, 2 critics [256, 256] update (0.59 GFLOP)"
    threads: 2
    precision: bf16
    value: median
  sac_bf16_2t_speedup:
    bench: book/src/bench/aec/report.json
    figure: "SAC, 2 critics [256, 256] update (0.59 GFLOP)"
    threads: 2
    precision: bf16
    value: speedup_over_fp32
  # aecsac update at the standard sizes (ms, of its precision's peak, bf16 over fp32)
  aecsac_fp32_1t_ms:
    bench: book/src/bench/aec/report.json
    figure: "AECSAC, + 10 cost critics update (2.79 GFLOP)"
    threads: 1
    precision: fp32
    value: median
  aecsac_fp32_1t_peak:
    bench: book/src/bench/aec/report.json
    figure: "AECSAC, + 10 cost critics update (2.79 GFLOP)"
    threads: 1
    precision: fp32
    value: peak_fraction
  aecsac_bf16_1t_ms:
    bench: book/src/bench/aec/report.json
    figure: "AECSAC, + 10 cost critics update (2.79 GFLOP)"
    threads: 1
    precision: bf16
    value: median
  aecsac_bf16_1t_speedup:
    bench: book/src/bench/aec/report.json
    figure: "AECSAC, + 10 cost critics update (2.79 GFLOP)"
    threads: 1
    precision: bf16
    value: speedup_over_fp32
  aecsac_fp32_2t_ms:
    bench: book/src/bench/aec/report.json
    figure: "AECSAC, + 10 cost critics update (2.79 GFLOP)"
    threads: 2
    precision: fp32
    value: median
  aecsac_fp32_2t_peak:
    bench: book/src/bench/aec/report.json
    figure: "AECSAC, + 10 cost critics update (2.79 GFLOP)"
    threads: 2
    precision: fp32
    value: peak_fraction
  aecsac_bf16_2t_ms:
    bench: book/src/bench/aec/report.json
    figure: "AECSAC, + 10 cost critics update (2.79 GFLOP)"
    threads: 2
    precision: bf16
    value: median
  aecsac_bf16_2t_speedup:
    bench: book/src/bench/aec/report.json
    figure: "AECSAC, + 10 cost critics update (2.79 GFLOP)"
    threads: 2
    precision: bf16
    value: speedup_over_fp32
  # tqc update at the standard sizes (ms, of its precision's peak, bf16 over fp32)
  tqc_fp32_1t_ms:
    bench: book/src/bench/aec/report.json
    figure: "TQC, 5 x 25 [512, 512, 512] update (8.58 GFLOP)"
    threads: 1
    precision: fp32
    value: median
  tqc_fp32_1t_peak:
    bench: book/src/bench/aec/report.json
    figure: "TQC, 5 x 25 [512, 512, 512] update (8.58 GFLOP)"
    threads: 1
    precision: fp32
    value: peak_fraction
  tqc_bf16_1t_ms:
    bench: book/src/bench/aec/report.json
    figure: "TQC, 5 x 25 [512, 512, 512] update (8.58 GFLOP)"
    threads: 1
    precision: bf16
    value: median
  tqc_bf16_1t_speedup:
    bench: book/src/bench/aec/report.json
    figure: "TQC, 5 x 25 [512, 512, 512] update (8.58 GFLOP)"
    threads: 1
    precision: bf16
    value: speedup_over_fp32
  tqc_fp32_2t_ms:
    bench: book/src/bench/aec/report.json
    figure: "TQC, 5 x 25 [512, 512, 512] update (8.58 GFLOP)"
    threads: 2
    precision: fp32
    value: median
  tqc_fp32_2t_peak:
    bench: book/src/bench/aec/report.json
    figure: "TQC, 5 x 25 [512, 512, 512] update (8.58 GFLOP)"
    threads: 2
    precision: fp32
    value: peak_fraction
  tqc_bf16_2t_ms:
    bench: book/src/bench/aec/report.json
    figure: "TQC, 5 x 25 [512, 512, 512] update (8.58 GFLOP)"
    threads: 2
    precision: bf16
    value: median
  tqc_bf16_2t_speedup:
    bench: book/src/bench/aec/report.json
    figure: "TQC, 5 x 25 [512, 512, 512] update (8.58 GFLOP)"
    threads: 2
    precision: bf16
    value: speedup_over_fp32
  # aectqc update at the standard sizes (ms, of its precision's peak, bf16 over fp32)
  aectqc_fp32_1t_ms:
    bench: book/src/bench/aec/report.json
    figure: "AECTQC, + 5 x 25 cost critics update (17.01 GFLOP)"
    threads: 1
    precision: fp32
    value: median
  aectqc_fp32_1t_peak:
    bench: book/src/bench/aec/report.json
    figure: "AECTQC, + 5 x 25 cost critics update (17.01 GFLOP)"
    threads: 1
    precision: fp32
    value: peak_fraction
  aectqc_bf16_1t_ms:
    bench: book/src/bench/aec/report.json
    figure: "AECTQC, + 5 x 25 cost critics update (17.01 GFLOP)"
    threads: 1
    precision: bf16
    value: median
  aectqc_bf16_1t_speedup:
    bench: book/src/bench/aec/report.json
    figure: "AECTQC, + 5 x 25 cost critics update (17.01 GFLOP)"
    threads: 1
    precision: bf16
    value: speedup_over_fp32
  aectqc_fp32_2t_ms:
    bench: book/src/bench/aec/report.json
    figure: "AECTQC, + 5 x 25 cost critics update (17.01 GFLOP)"
    threads: 2
    precision: fp32
    value: median
  aectqc_fp32_2t_peak:
    bench: book/src/bench/aec/report.json
    figure: "AECTQC, + 5 x 25 cost critics update (17.01 GFLOP)"
    threads: 2
    precision: fp32
    value: peak_fraction
  aectqc_bf16_2t_ms:
    bench: book/src/bench/aec/report.json
    figure: "AECTQC, + 5 x 25 cost critics update (17.01 GFLOP)"
    threads: 2
    precision: bf16
    value: median
  aectqc_bf16_2t_speedup:
    bench: book/src/bench/aec/report.json
    figure: "AECTQC, + 5 x 25 cost critics update (17.01 GFLOP)"
    threads: 2
    precision: bf16
    value: speedup_over_fp32
  # cvpo update at the standard sizes (ms, of its precision's peak, bf16 over fp32)
  cvpo_fp32_1t_ms:
    bench: book/src/bench/aec/report.json
    figure: "CVPO, 2 + 2 critics [256, 256], K = 16 update (3.16 GFLOP)"
    threads: 1
    precision: fp32
    value: median
  cvpo_fp32_1t_peak:
    bench: book/src/bench/aec/report.json
    figure: "CVPO, 2 + 2 critics [256, 256], K = 16 update (3.16 GFLOP)"
    threads: 1
    precision: fp32
    value: peak_fraction
  cvpo_bf16_1t_ms:
    bench: book/src/bench/aec/report.json
    figure: "CVPO, 2 + 2 critics [256, 256], K = 16 update (3.16 GFLOP)"
    threads: 1
    precision: bf16
    value: median
  cvpo_bf16_1t_speedup:
    bench: book/src/bench/aec/report.json
    figure: "CVPO, 2 + 2 critics [256, 256], K = 16 update (3.16 GFLOP)"
    threads: 1
    precision: bf16
    value: speedup_over_fp32
  cvpo_fp32_2t_ms:
    bench: book/src/bench/aec/report.json
    figure: "CVPO, 2 + 2 critics [256, 256], K = 16 update (3.16 GFLOP)"
    threads: 2
    precision: fp32
    value: median
  cvpo_fp32_2t_peak:
    bench: book/src/bench/aec/report.json
    figure: "CVPO, 2 + 2 critics [256, 256], K = 16 update (3.16 GFLOP)"
    threads: 2
    precision: fp32
    value: peak_fraction
  cvpo_bf16_2t_ms:
    bench: book/src/bench/aec/report.json
    figure: "CVPO, 2 + 2 critics [256, 256], K = 16 update (3.16 GFLOP)"
    threads: 2
    precision: bf16
    value: median
  cvpo_bf16_2t_speedup:
    bench: book/src/bench/aec/report.json
    figure: "CVPO, 2 + 2 critics [256, 256], K = 16 update (3.16 GFLOP)"
    threads: 2
    precision: bf16
    value: speedup_over_fp32
  # CVPO's update time over SAC's, fp32, 1 thread
  cvpo_over_sac_fp32_1t:
    bench: book/src/bench/aec/report.json
    figure: "CVPO, 2 + 2 critics [256, 256], K = 16 update (3.16 GFLOP)"
    threads: 1
    precision: fp32
    value: ratio
    over: "SAC, 2 critics [256, 256] update (0.59 GFLOP)"
  # replay, envs, memory
  replay_sample_us:
    bench: book/src/bench/aec/report.json
    figure: "replay sample 256 of 1000000"
    value: median
  replay_raw_mb:
    bench: book/src/bench/aec/report.json
    figure: "replay 1000000 x (obs 17, act 6): raw bytes of the fields"
    value: median
  replay_alloc_ratio:
    bench: book/src/bench/aec/report.json
    figure: "replay: bytes allocated / raw bytes"
    value: median
  replay_resident_ratio:
    bench: book/src/bench/aec/report.json
    figure: "replay: resident growth when filled / raw bytes"
    value: median
  env_point_run:
    bench: book/src/bench/aec/report.json
    figure: "env point_run"
    value: median_millions
  env_point_circle:
    bench: book/src/bench/aec/report.json
    figure: "env point_circle"
    value: median_millions
  env_point_goal:
    bench: book/src/bench/aec/report.json
    figure: "env point_goal"
    value: median_millions
  bench_peak_resident_mb:
    bench: book/src/bench/aec/report.json
    figure: "peak resident memory of this run"
    value: median
  # checkpoint of AECSAC with a full replay
  ckpt_size_mb:
    bench: book/src/bench/aec/report.json
    figure: "checkpoint, AECSAC + replay of 1000000: size"
    value: median
  ckpt_write_s:
    bench: book/src/bench/aec/report.json
    figure: "checkpoint, AECSAC + replay of 1000000: write + fsync"
    value: median
  ckpt_read_s:
    bench: book/src/bench/aec/report.json
    figure: "checkpoint, AECSAC + replay of 1000000: verify + read"
    value: median
  # gymnasium Hopper-v4 steps (steps/s) and their time ratios
  gym_python:
    bench: book/src/bench/aec/report.json
    figure: "gymnasium Hopper-v4: Python step loop"
    value: median
  gym_python_min:
    bench: book/src/bench/aec/report.json
    figure: "gymnasium Hopper-v4: Python step loop"
    value: min
  gym_python_max:
    bench: book/src/bench/aec/report.json
    figure: "gymnasium Hopper-v4: Python step loop"
    value: max
  gym_bridge:
    bench: book/src/bench/aec/report.json
    figure: "gymnasium Hopper-v4: through the bridge in process"
    value: median
  gym_bridge_min:
    bench: book/src/bench/aec/report.json
    figure: "gymnasium Hopper-v4: through the bridge in process"
    value: min
  gym_bridge_max:
    bench: book/src/bench/aec/report.json
    figure: "gymnasium Hopper-v4: through the bridge in process"
    value: max
  gym_worker:
    bench: book/src/bench/aec/report.json
    figure: "gymnasium Hopper-v4: through an env worker"
    value: median
  gym_worker_min:
    bench: book/src/bench/aec/report.json
    figure: "gymnasium Hopper-v4: through an env worker"
    value: min
  gym_worker_max:
    bench: book/src/bench/aec/report.json
    figure: "gymnasium Hopper-v4: through an env worker"
    value: max
  gym_bridge_ratio:
    bench: book/src/bench/aec/report.json
    figure: "gymnasium bridge in process: time / Python loop time"
    value: median
  gym_bridge_ratio_min:
    bench: book/src/bench/aec/report.json
    figure: "gymnasium bridge in process: time / Python loop time"
    value: min
  gym_bridge_ratio_max:
    bench: book/src/bench/aec/report.json
    figure: "gymnasium bridge in process: time / Python loop time"
    value: max
  gym_worker_ratio:
    bench: book/src/bench/aec/report.json
    figure: "gymnasium env worker: time / in-process bridge time"
    value: median
  gym_worker_ratio_min:
    bench: book/src/bench/aec/report.json
    figure: "gymnasium env worker: time / in-process bridge time"
    value: min
  gym_worker_ratio_max:
    bench: book/src/bench/aec/report.json
    figure: "gymnasium env worker: time / in-process bridge time"
    value: max
  # what each optimisation bought: with, without, without over with (ms, 1 thread)
  abl_ens64_with:
    bench: book/src/bench/aec/report.json
    figure: "10 critics [64, 64] x 128 fwd+bwd: batched"
    value: median
  abl_ens64_without:
    bench: book/src/bench/aec/report.json
    figure: "10 critics [64, 64] x 128 fwd+bwd: loop of 10 MLPs"
    value: median
  abl_ens64_gain:
    bench: book/src/bench/aec/report.json
    figure: "10 critics [64, 64] x 128 fwd+bwd: loop of 10 MLPs"
    value: ratio
    over: "10 critics [64, 64] x 128 fwd+bwd: batched"
  abl_ens256_with:
    bench: book/src/bench/aec/report.json
    figure: "10 critics [256, 256] x 256 fwd+bwd: batched"
    value: median
  abl_ens256_without:
    bench: book/src/bench/aec/report.json
    figure: "10 critics [256, 256] x 256 fwd+bwd: loop of 10 MLPs"
    value: median
  abl_ens256_gain:
    bench: book/src/bench/aec/report.json
    figure: "10 critics [256, 256] x 256 fwd+bwd: loop of 10 MLPs"
    value: ratio
    over: "10 critics [256, 256] x 256 fwd+bwd: batched"
  abl_detached_with:
    bench: book/src/bench/aec/report.json
    figure: "actor pass through 10 critics: detached weights"
    value: median
  abl_detached_without:
    bench: book/src/bench/aec/report.json
    figure: "actor pass through 10 critics: attached weights"
    value: median
  abl_detached_gain:
    bench: book/src/bench/aec/report.json
    figure: "actor pass through 10 critics: attached weights"
    value: ratio
    over: "actor pass through 10 critics: detached weights"
  abl_quantile_with:
    bench: book/src/bench/aec/report.json
    figure: "quantile Huber 5x256x25 vs 115: prefix sums"
    value: median
  abl_quantile_without:
    bench: book/src/bench/aec/report.json
    figure: "quantile Huber 5x256x25 vs 115: pairwise"
    value: median
  abl_quantile_gain:
    bench: book/src/bench/aec/report.json
    figure: "quantile Huber 5x256x25 vs 115: pairwise"
    value: ratio
    over: "quantile Huber 5x256x25 vs 115: prefix sums"
  abl_eval_with:
    bench: book/src/bench/aec/report.json
    figure: "evaluation, 20 point_run episodes: side by side"
    value: median
  abl_eval_without:
    bench: book/src/bench/aec/report.json
    figure: "evaluation, 20 point_run episodes: one after another"
    value: median
  abl_eval_gain:
    bench: book/src/bench/aec/report.json
    figure: "evaluation, 20 point_run episodes: one after another"
    value: ratio
    over: "evaluation, 20 point_run episodes: side by side"
  abl_probe_with:
    bench: book/src/bench/aec/report.json
    figure: "bias probe, 4 point_run rollouts: side by side"
    value: median
  abl_probe_without:
    bench: book/src/bench/aec/report.json
    figure: "bias probe, 4 point_run rollouts: one after another"
    value: median
  abl_probe_gain:
    bench: book/src/bench/aec/report.json
    figure: "bias probe, 4 point_run rollouts: one after another"
    value: ratio
    over: "bias probe, 4 point_run rollouts: side by side"
  # bench/sb3/run: SB3 and sb3-contrib (theirs.json) beside this report's updates
  sb3_sac_1t_ms:
    bench: book/src/bench/sb3/theirs.json
    figure: "SB3 SAC, 2 critics [256, 256]"
    threads: 1
    value: median
  sb3_sac_2t_ms:
    bench: book/src/bench/sb3/theirs.json
    figure: "SB3 SAC, 2 critics [256, 256]"
    threads: 2
    value: median
  sb3_tqc_1t_ms:
    bench: book/src/bench/sb3/theirs.json
    figure: "sb3-contrib TQC, 5 x 25 [512, 512, 512]"
    threads: 1
    value: median
  sb3_tqc_2t_ms:
    bench: book/src/bench/sb3/theirs.json
    figure: "sb3-contrib TQC, 5 x 25 [512, 512, 512]"
    threads: 2
    value: median
  sb3_sac_1t_speedup:
    bench: book/src/bench/sb3/theirs.json
    figure: "SB3 SAC, 2 critics [256, 256]"
    threads: 1
    precision: fp32
    value: ratio
    over: "SAC, 2 critics [256, 256] update (0.59 GFLOP)"
    over_bench: book/src/bench/aec/report.json
  sb3_sac_2t_speedup:
    bench: book/src/bench/sb3/theirs.json
    figure: "SB3 SAC, 2 critics [256, 256]"
    threads: 2
    precision: fp32
    value: ratio
    over: "SAC, 2 critics [256, 256] update (0.59 GFLOP)"
    over_bench: book/src/bench/aec/report.json
  sb3_tqc_1t_speedup:
    bench: book/src/bench/sb3/theirs.json
    figure: "sb3-contrib TQC, 5 x 25 [512, 512, 512]"
    threads: 1
    precision: fp32
    value: ratio
    over: "TQC, 5 x 25 [512, 512, 512] update (8.58 GFLOP)"
    over_bench: book/src/bench/aec/report.json
  sb3_tqc_2t_speedup:
    bench: book/src/bench/sb3/theirs.json
    figure: "sb3-contrib TQC, 5 x 25 [512, 512, 512]"
    threads: 2
    precision: fp32
    value: ratio
    over: "TQC, 5 x 25 [512, 512, 512] update (8.58 GFLOP)"
    over_bench: book/src/bench/aec/report.json

# The step profiles (report.json's `step_profiles`): prof_<sac|aecsac>_<phase>_<ms|share>,
# and prof_<sac|aecsac>_<step_ms|steps_per_s|outside_share> for the whole step.
profiles:
  prof_sac_act_ms:
    bench: book/src/bench/aec/report.json
    preset: SAC on point_run
    phase: "act"
    value: ms_per_step
  prof_sac_act_share:
    bench: book/src/bench/aec/report.json
    preset: SAC on point_run
    phase: "act"
    value: share
  prof_sac_env_ms:
    bench: book/src/bench/aec/report.json
    preset: SAC on point_run
    phase: "env step"
    value: ms_per_step
  prof_sac_env_share:
    bench: book/src/bench/aec/report.json
    preset: SAC on point_run
    phase: "env step"
    value: share
  prof_sac_push_ms:
    bench: book/src/bench/aec/report.json
    preset: SAC on point_run
    phase: "replay push, episode bookkeeping"
    value: ms_per_step
  prof_sac_push_share:
    bench: book/src/bench/aec/report.json
    preset: SAC on point_run
    phase: "replay push, episode bookkeeping"
    value: share
  prof_sac_sample_ms:
    bench: book/src/bench/aec/report.json
    preset: SAC on point_run
    phase: "update: replay sample"
    value: ms_per_step
  prof_sac_sample_share:
    bench: book/src/bench/aec/report.json
    preset: SAC on point_run
    phase: "update: replay sample"
    value: share
  prof_sac_reward_critic_ms:
    bench: book/src/bench/aec/report.json
    preset: SAC on point_run
    phase: "update: reward critic"
    value: ms_per_step
  prof_sac_reward_critic_share:
    bench: book/src/bench/aec/report.json
    preset: SAC on point_run
    phase: "update: reward critic"
    value: share
  prof_sac_actor_ms:
    bench: book/src/bench/aec/report.json
    preset: SAC on point_run
    phase: "update: actor"
    value: ms_per_step
  prof_sac_actor_share:
    bench: book/src/bench/aec/report.json
    preset: SAC on point_run
    phase: "update: actor"
    value: share
  prof_sac_alpha_ms:
    bench: book/src/bench/aec/report.json
    preset: SAC on point_run
    phase: "update: alpha, target networks"
    value: ms_per_step
  prof_sac_alpha_share:
    bench: book/src/bench/aec/report.json
    preset: SAC on point_run
    phase: "update: alpha, target networks"
    value: share
  prof_sac_other_ms:
    bench: book/src/bench/aec/report.json
    preset: SAC on point_run
    phase: "update: other"
    value: ms_per_step
  prof_sac_other_share:
    bench: book/src/bench/aec/report.json
    preset: SAC on point_run
    phase: "update: other"
    value: share
  prof_sac_logging_ms:
    bench: book/src/bench/aec/report.json
    preset: SAC on point_run
    phase: "logging"
    value: ms_per_step
  prof_sac_logging_share:
    bench: book/src/bench/aec/report.json
    preset: SAC on point_run
    phase: "logging"
    value: share
  prof_sac_evaluation_ms:
    bench: book/src/bench/aec/report.json
    preset: SAC on point_run
    phase: "evaluation"
    value: ms_per_step
  prof_sac_evaluation_share:
    bench: book/src/bench/aec/report.json
    preset: SAC on point_run
    phase: "evaluation"
    value: share
  prof_sac_checkpoint_ms:
    bench: book/src/bench/aec/report.json
    preset: SAC on point_run
    phase: "checkpoint"
    value: ms_per_step
  prof_sac_checkpoint_share:
    bench: book/src/bench/aec/report.json
    preset: SAC on point_run
    phase: "checkpoint"
    value: share
  prof_sac_step_ms:
    bench: book/src/bench/aec/report.json
    preset: SAC on point_run
    value: ms_per_step
  prof_sac_steps_per_s:
    bench: book/src/bench/aec/report.json
    preset: SAC on point_run
    value: steps_per_s
  prof_sac_outside_share:
    bench: book/src/bench/aec/report.json
    preset: SAC on point_run
    value: outside_update_share
  prof_aecsac_act_ms:
    bench: book/src/bench/aec/report.json
    preset: AECSAC on point_run
    phase: "act"
    value: ms_per_step
  prof_aecsac_act_share:
    bench: book/src/bench/aec/report.json
    preset: AECSAC on point_run
    phase: "act"
    value: share
  prof_aecsac_env_ms:
    bench: book/src/bench/aec/report.json
    preset: AECSAC on point_run
    phase: "env step"
    value: ms_per_step
  prof_aecsac_env_share:
    bench: book/src/bench/aec/report.json
    preset: AECSAC on point_run
    phase: "env step"
    value: share
  prof_aecsac_push_ms:
    bench: book/src/bench/aec/report.json
    preset: AECSAC on point_run
    phase: "replay push, episode bookkeeping"
    value: ms_per_step
  prof_aecsac_push_share:
    bench: book/src/bench/aec/report.json
    preset: AECSAC on point_run
    phase: "replay push, episode bookkeeping"
    value: share
  prof_aecsac_sample_ms:
    bench: book/src/bench/aec/report.json
    preset: AECSAC on point_run
    phase: "update: replay sample"
    value: ms_per_step
  prof_aecsac_sample_share:
    bench: book/src/bench/aec/report.json
    preset: AECSAC on point_run
    phase: "update: replay sample"
    value: share
  prof_aecsac_reward_critic_ms:
    bench: book/src/bench/aec/report.json
    preset: AECSAC on point_run
    phase: "update: reward critic"
    value: ms_per_step
  prof_aecsac_reward_critic_share:
    bench: book/src/bench/aec/report.json
    preset: AECSAC on point_run
    phase: "update: reward critic"
    value: share
  prof_aecsac_cost_critic_ms:
    bench: book/src/bench/aec/report.json
    preset: AECSAC on point_run
    phase: "update: cost critic"
    value: ms_per_step
  prof_aecsac_cost_critic_share:
    bench: book/src/bench/aec/report.json
    preset: AECSAC on point_run
    phase: "update: cost critic"
    value: share
  prof_aecsac_actor_ms:
    bench: book/src/bench/aec/report.json
    preset: AECSAC on point_run
    phase: "update: actor"
    value: ms_per_step
  prof_aecsac_actor_share:
    bench: book/src/bench/aec/report.json
    preset: AECSAC on point_run
    phase: "update: actor"
    value: share
  prof_aecsac_alpha_ms:
    bench: book/src/bench/aec/report.json
    preset: AECSAC on point_run
    phase: "update: alpha, target networks"
    value: ms_per_step
  prof_aecsac_alpha_share:
    bench: book/src/bench/aec/report.json
    preset: AECSAC on point_run
    phase: "update: alpha, target networks"
    value: share
  prof_aecsac_jc_ms:
    bench: book/src/bench/aec/report.json
    preset: AECSAC on point_run
    phase: "update: Jc estimate, multiplier"
    value: ms_per_step
  prof_aecsac_jc_share:
    bench: book/src/bench/aec/report.json
    preset: AECSAC on point_run
    phase: "update: Jc estimate, multiplier"
    value: share
  prof_aecsac_other_ms:
    bench: book/src/bench/aec/report.json
    preset: AECSAC on point_run
    phase: "update: other"
    value: ms_per_step
  prof_aecsac_other_share:
    bench: book/src/bench/aec/report.json
    preset: AECSAC on point_run
    phase: "update: other"
    value: share
  prof_aecsac_logging_ms:
    bench: book/src/bench/aec/report.json
    preset: AECSAC on point_run
    phase: "logging"
    value: ms_per_step
  prof_aecsac_logging_share:
    bench: book/src/bench/aec/report.json
    preset: AECSAC on point_run
    phase: "logging"
    value: share
  prof_aecsac_probe_ms:
    bench: book/src/bench/aec/report.json
    preset: AECSAC on point_run
    phase: "bias probe"
    value: ms_per_step
  prof_aecsac_probe_share:
    bench: book/src/bench/aec/report.json
    preset: AECSAC on point_run
    phase: "bias probe"
    value: share
  prof_aecsac_evaluation_ms:
    bench: book/src/bench/aec/report.json
    preset: AECSAC on point_run
    phase: "evaluation"
    value: ms_per_step
  prof_aecsac_evaluation_share:
    bench: book/src/bench/aec/report.json
    preset: AECSAC on point_run
    phase: "evaluation"
    value: share
  prof_aecsac_checkpoint_ms:
    bench: book/src/bench/aec/report.json
    preset: AECSAC on point_run
    phase: "checkpoint"
    value: ms_per_step
  prof_aecsac_checkpoint_share:
    bench: book/src/bench/aec/report.json
    preset: AECSAC on point_run
    phase: "checkpoint"
    value: share
  prof_aecsac_step_ms:
    bench: book/src/bench/aec/report.json
    preset: AECSAC on point_run
    value: ms_per_step
  prof_aecsac_steps_per_s:
    bench: book/src/bench/aec/report.json
    preset: AECSAC on point_run
    value: steps_per_s
  prof_aecsac_outside_share:
    bench: book/src/bench/aec/report.json
    preset: AECSAC on point_run
    value: outside_update_share
