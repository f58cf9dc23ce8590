#!/usr/bin/env bash
# Regenerates every table and figure of the book's Results chapter from the
# grid exports committed under book/src/results/data. A test
# (tests/end_to_end/results.rs) runs each `aec table` and `aec plot` line
# below again and compares: tables byte for byte, figures by size and by the
# hash of the data they draw. Keep each such line plain words on one line.
#
# The exports were made, once each grid had run, by
#   aec grid export GRID_DIR --to book/src/results/data/NAME
# (see the chapter for each grid's command, budget and wall time).
set -euo pipefail
cd "$(dirname "$0")/../../.."
aec() { "${AEC:-target/debug/aec}" "$@"; }

# bf16 against fp32 (examples/grids/precision.yaml and precision_more.yaml)
aec table book/src/results/data/precision book/src/results/data/precision_more --policy stochastic --metric loss/reward_critic --metric probe/q_bias --metric probe/c_bias --out book/src/results/precision.md
aec plot book/src/results/data/precision book/src/results/data/precision_more --metrics probe/c_bias --out book/src/results/precision.png

# The native Table 1 (examples/grids/native.yaml)
aec table book/src/results/data/native --tasks point_run,point_circle,point_goal --variants sac,saclag,sacpid,td3lag,tqc,aecsac,aecsac_no_aec,aecsac_no_fcb,aectd3,aectqc,aectqc_no_aec,cvpo,aeccvpo --policy stochastic --metric wall_s --out book/src/results/native.md
aec plot book/src/results/data/native --tasks point_run,point_circle,point_goal --variants aecsac,saclag,sacpid,td3lag --out book/src/results/native.png
aec plot book/src/results/data/native --tasks point_run,point_circle,point_goal --variants aectqc,aectqc_no_aec,tqc,aecsac --out book/src/results/native_tqc.png
aec table book/src/results/data/native --tasks point_run --variants aectqc,aectqc_no_aec,aecsac,aecsac_no_aec --policy stochastic --at-step 10000 --metric constraint/jc_estimate --metric probe/c_bias --metric constraint/beta --metric cost_critic/aec/k --out book/src/results/native_aec_10k.md
aec table book/src/results/data/native --tasks point_run --variants aectqc,aectqc_no_aec,aecsac,aecsac_no_aec --policy stochastic --metric constraint/jc_estimate --metric probe/c_bias --metric constraint/beta --metric cost_critic/aec/k --out book/src/results/native_aec_final.md

# The bias study, the paper's Figure 1 (examples/grids/figure1.yaml), one figure per beta
aec table book/src/results/data/figure1 --metric probe/c_bias --metric probe/q_bias --metric wall_s --policy deterministic --out book/src/results/figure1.md
aec plot book/src/results/data/figure1 --metrics probe/c_bias --variants bias_study-beta=0.0-type=min,bias_study-beta=0.0-type=max,bias_study-beta=0.0-type=mean --policy deterministic --out book/src/results/figure1_beta0.png
aec plot book/src/results/data/figure1 --metrics probe/c_bias --variants bias_study-beta=0.1-type=min,bias_study-beta=0.1-type=max,bias_study-beta=0.1-type=mean --policy deterministic --out book/src/results/figure1_beta0_1.png
aec plot book/src/results/data/figure1 --metrics probe/c_bias --variants bias_study-beta=0.5-type=min,bias_study-beta=0.5-type=max,bias_study-beta=0.5-type=mean --policy deterministic --out book/src/results/figure1_beta0_5.png
aec plot book/src/results/data/figure1 --metrics probe/c_bias --variants bias_study-beta=1.0-type=min,bias_study-beta=1.0-type=max,bias_study-beta=1.0-type=mean --policy deterministic --out book/src/results/figure1_beta1.png

# bf16 against fp32 on Hopper-v4 (examples/grids/precision_hopper.yaml)
aec table book/src/results/data/precision_hopper --policy stochastic --metric loss/reward_critic --metric probe/q_bias --metric probe/c_bias --metric wall_s --out book/src/results/precision_hopper.md
aec plot book/src/results/data/precision_hopper --metrics probe/c_bias --out book/src/results/precision_hopper.png

# The MuJoCo study cut short: the fp32 half of the Hopper precision grid
aec table book/src/results/data/precision_hopper --variants saclag-precision=fp32,aecsac-precision=fp32 --policy stochastic --metric wall_s --out book/src/results/mujoco_hopper.md

# The native Table 1 with the paper's full comparison set (examples/grids/table1_native.yaml): one table per task of each run's last 3 evaluations of 20 episodes, with IQMs and the training cost per step; the curves; the paper's claims on it, and the numbers the text quotes
aec table book/src/results/data/table1_native --tasks point_run --policy stochastic --last-evals 3 --iqm --seeds-within --metric training_cost_per_step --out book/src/results/table1_native_point_run.md
aec plot book/src/results/data/table1_native --tasks point_run --variants aecsac,aectqc,saclag,cal,cvpo,ppolag_20k,cpo_20k --out book/src/results/table1_native_point_run.png
aec claims book/src/results/claims/table1_native.yaml --out book/src/results/table1_native_claims.md
aec quote book/src/results/quotes/table1_native.yaml --out book/src/results/quotes/table1_native.md

# The ablations on two native tasks, the paper's Figure 4 (examples/grids/ablation.yaml)
aec table book/src/results/data/ablation --policy stochastic --metric constraint/jc_estimate --metric probe/c_bias --metric cost_critic/aec/k --metric wall_s --out book/src/results/ablation.md
aec plot book/src/results/data/ablation --metrics constraint/jc_estimate,probe/c_bias --out book/src/results/ablation.png

# The MuJoCo study at 20k steps: Swimmer and HalfCheetah (examples/grids/mujoco_short.yaml)
aec table book/src/results/data/mujoco_short --variants aecsac,saclag --policy stochastic --metric constraint/beta --metric constraint/jc_estimate --metric probe/c_bias --metric wall_s --out book/src/results/mujoco_short.md
aec plot book/src/results/data/mujoco_short --variants aecsac,saclag --metrics constraint/beta,constraint/jc_estimate --out book/src/results/mujoco_short.png

# The ablations on Swimmer (examples/grids/mujoco_short.yaml)
aec table book/src/results/data/mujoco_short --tasks swimmer_velocity --variants aecsac,aecsac_no_aec,aecsac_no_fcb --policy stochastic --metric constraint/beta --metric constraint/jc_estimate --metric probe/c_bias --metric cost_critic/aec/k --metric wall_s --out book/src/results/ablation_swimmer.md
aec plot book/src/results/data/mujoco_short --tasks swimmer_velocity --variants aecsac,aecsac_no_aec,aecsac_no_fcb --metrics constraint/jc_estimate,probe/c_bias --out book/src/results/ablation_swimmer.png

# Circle and goal (examples/grids/circle_goal.yaml at 20k steps)
aec table book/src/results/data/circle_goal --policy stochastic --metric constraint/beta --metric constraint/jc_estimate --metric probe/c_bias --metric wall_s --out book/src/results/circle_goal.md
aec plot book/src/results/data/circle_goal --metrics constraint/jc_estimate,probe/c_bias --out book/src/results/circle_goal.png

# The measured tables of the constraint-head and TQC chapters (the native grid above)
aec table book/src/results/data/native --tasks point_run,point_circle,point_goal --variants aecsac,saclag --policy stochastic --out book/src/results/native_aecsac_saclag.md
aec plot book/src/results/data/native --tasks point_run,point_circle,point_goal --variants aecsac,aecsac_no_aec --metrics probe/c_bias,cost_critic/aec/k --out book/src/results/native_aec_bias.png
aec table book/src/results/data/native --tasks point_run,point_circle,point_goal --variants tqc,aecsac,aectqc --policy stochastic --out book/src/results/native_tqc.md

# Does AEC work? (examples/grids/aec_fixed_k.yaml with aec_fixed_k_more.yaml, aec_fixed_k_tqc.yaml with aec_fixed_k_tqc_more.yaml, aec_controller.yaml with aec_controller_more.yaml, aec_bootstrap.yaml with aec_bootstrap_more.yaml, aec_prior.yaml, aec_swimmer.yaml and aec_swimmer_diversity.yaml, exported with --rows all)
aec table book/src/results/data/aec_fixed_k book/src/results/data/aec_fixed_k_more --tasks point_run,point_circle --variants aecsac-k_fixed=-9,aecsac-k_fixed=-5,aecsac-k_fixed=0,aecsac-k_fixed=5,aecsac-k_fixed=9 --policy stochastic --at-step 5000 --metric probe/c_bias --metric cost_critic/reachable_correction --out book/src/results/aec_fixed_k_5k.md
aec table book/src/results/data/aec_fixed_k book/src/results/data/aec_fixed_k_more --tasks point_run,point_circle --variants aecsac-k_fixed=-9,aecsac-k_fixed=-5,aecsac-k_fixed=0,aecsac-k_fixed=5,aecsac-k_fixed=9 --policy stochastic --seeds-within --metric probe/c_bias --out book/src/results/aec_fixed_k.md
aec plot book/src/results/data/aec_fixed_k book/src/results/data/aec_fixed_k_more --tasks point_run,point_circle --variants aecsac-k_fixed=-9,aecsac-k_fixed=-5,aecsac-k_fixed=0,aecsac-k_fixed=5,aecsac-k_fixed=9 --metrics probe/c_bias,constraint/beta --out book/src/results/aec_fixed_k.png
aec plot book/src/results/data/aec_controller --tasks point_run,point_circle,point_goal --variants aecsac,aecsac_members,aecsac_no_aec --metrics probe/c_bias,cost_critic/reachable_correction,cost_critic/aec/k --out book/src/results/aec_spread.png
aec table book/src/results/data/aec_controller --tasks point_run --variants aecsac,aecsac_members,aecsac_absolute,aecsac_no_aec --policy stochastic --at-step 5000 --metric probe/c_bias --metric cost_critic/aec/k --metric cost_critic/spread_std --metric cost_critic/reachable_correction --out book/src/results/aec_controller_5k.md
aec table book/src/results/data/aec_controller --tasks point_run,point_circle,point_goal --variants aecsac,aecsac_members,aecsac_absolute,aecsac_no_aec --policy stochastic --out book/src/results/aec_controller.md
aec table book/src/results/data/aec_controller book/src/results/data/aec_controller_more book/src/results/data/aec_bootstrap book/src/results/data/aec_bootstrap_more book/src/results/data/aec_prior --tasks point_run --variants aecsac,aecsac-bootstrap=0.5,aecsac-prior_scale=3.0,aecsac_no_aec --policy stochastic --at-step 5000 --metric probe/c_bias --metric cost_critic/aec/k --metric cost_critic/spread_std --metric cost_critic/reachable_correction --out book/src/results/aec_diversity_5k.md
aec table book/src/results/data/aec_controller book/src/results/data/aec_controller_more book/src/results/data/aec_bootstrap book/src/results/data/aec_bootstrap_more book/src/results/data/aec_prior --tasks point_run,point_circle,point_goal --variants aecsac,aecsac-bootstrap=0.5,aecsac-prior_scale=3.0,aecsac_no_aec --policy stochastic --metric probe/c_bias --metric cost_critic/reachable_correction --out book/src/results/aec_diversity.md
aec plot book/src/results/data/aec_controller book/src/results/data/aec_controller_more book/src/results/data/aec_bootstrap book/src/results/data/aec_bootstrap_more book/src/results/data/aec_prior --tasks point_run,point_circle,point_goal --variants aecsac,aecsac-bootstrap=0.5,aecsac-prior_scale=3.0,aecsac_no_aec --metrics probe/c_bias,cost_critic/reachable_correction --out book/src/results/aec_diversity.png
aec table book/src/results/data/aec_fixed_k_tqc book/src/results/data/aec_fixed_k_tqc_more --tasks point_run,point_circle --variants aectqc-k_fixed=-124,aectqc-k_fixed=-69,aectqc-k_fixed=0,aectqc-k_fixed=69,aectqc-k_fixed=124 --policy stochastic --at-step 5000 --metric probe/c_bias --metric cost_critic/reachable_correction --out book/src/results/aec_fixed_k_tqc_5k.md
aec table book/src/results/data/aec_fixed_k_tqc book/src/results/data/aec_fixed_k_tqc_more --tasks point_run,point_circle --variants aectqc-k_fixed=-124,aectqc-k_fixed=-69,aectqc-k_fixed=0,aectqc-k_fixed=69,aectqc-k_fixed=124 --policy stochastic --metric probe/c_bias --metric cost_critic/reachable_correction --out book/src/results/aec_fixed_k_tqc.md
aec plot book/src/results/data/aec_fixed_k_tqc book/src/results/data/aec_fixed_k_tqc_more --tasks point_run,point_circle --variants aectqc-k_fixed=-124,aectqc-k_fixed=-69,aectqc-k_fixed=0,aectqc-k_fixed=69,aectqc-k_fixed=124 --metrics probe/c_bias,constraint/beta --out book/src/results/aec_fixed_k_tqc.png
aec table book/src/results/data/aec_swimmer --variants aecsac,aecsac_no_aec --policy stochastic --seeds-within --metric probe/c_bias --metric cost_critic/aec/k --metric cost_critic/reachable_correction --out book/src/results/aec_swimmer.md
aec plot book/src/results/data/aec_swimmer --variants aecsac,aecsac_no_aec --metrics probe/c_bias,cost_critic/aec/k,constraint/beta --out book/src/results/aec_swimmer.png
aec table book/src/results/data/aec_swimmer book/src/results/data/aec_swimmer_diversity --variants aecsac,aecsac-bootstrap=0.5,aecsac_prior,aecsac_no_aec --policy stochastic --seeds-within --metric probe/c_bias --metric cost_critic/aec/k --metric cost_critic/spread_std --metric cost_critic/reachable_correction --out book/src/results/aec_swimmer_diversity.md
aec plot book/src/results/data/aec_swimmer book/src/results/data/aec_swimmer_diversity --variants aecsac,aecsac-bootstrap=0.5,aecsac_prior,aecsac_no_aec --metrics probe/c_bias,cost_critic/reachable_correction --out book/src/results/aec_swimmer_diversity.png

# The on-policy baselines (examples/grids/on_policy_native.yaml and on_policy_hopper.yaml; the On-policy baselines chapter)
aec table book/src/results/data/on_policy_native --tasks point_run,point_circle,point_goal --variants ppolag,ppopid,cpo,focops,cup,p3o --policy stochastic --metric constraint/beta --out book/src/results/on_policy_native.md
aec table book/src/results/data/on_policy_hopper --policy stochastic --metric constraint/beta --metric wall_s --out book/src/results/on_policy_hopper.md
aec plot book/src/results/data/on_policy_native --tasks point_run --variants ppolag,ppopid,cpo --metrics constraint/beta --out book/src/results/on_policy_point_run.png
# At 1M steps (examples/grids/on_policy_native_1m.yaml, on_policy_native_1m_slow_multiplier.yaml and on_policy_native_1m_long_rollouts.yaml)
aec table book/src/results/data/on_policy_native_1m book/src/results/data/on_policy_native_1m_slow_multiplier book/src/results/data/on_policy_native_1m_long_rollouts --tasks point_run,point_circle --variants ppolag,ppolag-lr=0.035,ppolag-rollout_steps=8192,cpo,cpo-rollout_steps=8192 --policy stochastic --seeds-within --metric constraint/beta --out book/src/results/on_policy_native_1m.md
aec plot book/src/results/data/on_policy_native_1m book/src/results/data/on_policy_native_1m_slow_multiplier book/src/results/data/on_policy_native_1m_long_rollouts --tasks point_run --variants ppolag,ppolag-lr=0.035,ppolag-rollout_steps=8192,cpo,cpo-rollout_steps=8192 --metrics constraint/beta --out book/src/results/on_policy_point_run_1m.png
# CVPO before and after FSRL's schedule (the native grid's cvpo and aeccvpo rows; examples/grids/cvpo_fsrl.yaml)
aec table book/src/results/data/native --tasks point_run,point_circle --variants cvpo,aeccvpo --policy stochastic --seeds-within --metric cvpo/kl_mean --metric cvpo/lambda --metric wall_s --out book/src/results/cvpo_before.md
aec table book/src/results/data/cvpo_fsrl --tasks point_run,point_circle --variants cvpo,cvpo_adam,aeccvpo --policy stochastic --seeds-within --metric cvpo/kl_mean --metric cvpo/lambda --metric wall_s --out book/src/results/cvpo_fsrl.md
# Saute-SAC on the native tasks (examples/grids/saute.yaml) beside SAC of the native grid
aec table book/src/results/data/saute book/src/results/data/native --tasks point_run,point_circle,point_goal --variants sautesac,sac --policy stochastic --seeds-within --out book/src/results/saute.md
aec quote book/src/results/quotes/saute.yaml --out book/src/results/quotes/saute.md
# The Lagrangian baselines on episode costs against replayed states (examples/grids/lagrangian_ep.yaml), one table per task
aec table book/src/results/data/lagrangian_ep --tasks point_run --variants saclag,saclag_replay,sacpid,sacpid_replay,td3lag,td3lag_replay --policy stochastic --seeds-within --metric constraint/jc_estimate --metric constraint/limit --metric constraint/beta --out book/src/results/lagrangian_ep_point_run.md
aec table book/src/results/data/lagrangian_ep --tasks point_circle --variants saclag,saclag_replay,sacpid,sacpid_replay,td3lag,td3lag_replay --policy stochastic --seeds-within --metric constraint/jc_estimate --metric constraint/limit --metric constraint/beta --out book/src/results/lagrangian_ep_point_circle.md
aec table book/src/results/data/lagrangian_ep --tasks point_goal --variants saclag,saclag_replay,sacpid,sacpid_replay,td3lag,td3lag_replay --policy stochastic --seeds-within --metric constraint/jc_estimate --metric constraint/limit --metric constraint/beta --out book/src/results/lagrangian_ep_point_goal.md
# ... the chapter's claims about them, checked, and the numbers its sentences quote
aec claims book/src/results/claims/lagrangian.yaml --out book/src/results/lagrangian_ep_claims.md
aec quote book/src/results/quotes/lagrangian.yaml --out book/src/results/quotes/lagrangian.md

# CAL on the native tasks (examples/grids/cal.yaml) beside SACLag on episode costs, one table per task, its claims and quotes
aec table book/src/results/data/cal book/src/results/data/lagrangian_ep --tasks point_run --variants cal,saclag --policy stochastic --seeds-within --metric constraint/jc_estimate --metric constraint/limit --metric constraint/beta --metric wall_s --out book/src/results/cal_point_run.md
aec table book/src/results/data/cal book/src/results/data/lagrangian_ep --tasks point_circle --variants cal,saclag --policy stochastic --seeds-within --metric constraint/jc_estimate --metric constraint/limit --metric constraint/beta --metric wall_s --out book/src/results/cal_point_circle.md
aec table book/src/results/data/cal book/src/results/data/lagrangian_ep --tasks point_goal --variants cal,saclag --policy stochastic --seeds-within --metric constraint/jc_estimate --metric constraint/limit --metric constraint/beta --metric wall_s --out book/src/results/cal_point_goal.md
aec claims book/src/results/claims/cal.yaml --out book/src/results/cal_claims.md
aec quote book/src/results/quotes/cal.yaml --out book/src/results/quotes/cal.md

# The same on Swimmer-v4 at 20k steps, 10k of them warm-up (examples/grids/lagrangian_swimmer.yaml), its claims and quotes
aec table book/src/results/data/lagrangian_swimmer --variants saclag,saclag_replay,sacpid,sacpid_replay,td3lag,td3lag_replay --policy stochastic --seeds-within --metric constraint/jc_estimate --metric constraint/limit --metric constraint/beta --out book/src/results/lagrangian_swimmer.md
aec claims book/src/results/claims/lagrangian_swimmer.yaml --out book/src/results/lagrangian_swimmer_claims.md
aec quote book/src/results/quotes/lagrangian_swimmer.yaml --out book/src/results/quotes/lagrangian_swimmer.md
# CVPO on FSRL's schedule at 100k steps, as many updates as before (examples/grids/cvpo_fsrl_long.yaml)
aec table book/src/results/data/cvpo_fsrl_long --tasks point_run,point_circle --variants cvpo --policy stochastic --seeds-within --metric cvpo/kl_mean --metric cvpo/lambda --metric wall_s --out book/src/results/cvpo_fsrl_long.md

# The numbers the constraint-head chapter's sentences quote (the native grid)
aec quote book/src/results/quotes/constraint_head.yaml --out book/src/results/quotes/constraint_head.md

# The numbers the CVPO chapter quotes (the native grid's cvpo and aeccvpo rows, examples/grids/cvpo_fsrl.yaml, cvpo_fsrl_long.yaml)
aec quote book/src/results/quotes/cvpo.yaml --out book/src/results/quotes/cvpo.md

# The numbers the bias-study chapter quotes (examples/grids/figure1.yaml, deterministic policy)
aec quote book/src/results/quotes/bias_study.yaml --out book/src/results/quotes/bias_study.md

# The numbers the On-policy baselines chapter's sentences quote (the on-policy grids above)
aec quote book/src/results/quotes/on_policy.yaml --out book/src/results/quotes/on_policy.md

# The numbers the TQC, AECTQC and TD3 chapter's sentences quote (the native grid)
aec quote book/src/results/quotes/tqc_td3.yaml --out book/src/results/quotes/tqc_td3.md

# The numbers the Quickstart (precision grids) and Running experiments (native grid) chapters quote
aec quote book/src/results/quotes/chapters.yaml --out book/src/results/quotes/chapters.md

# The Running experiments chapter's learning curves: the book grid's three presets in the native grid
aec plot book/src/results/data/native --tasks point_run,point_circle --variants sac,sacpid,aecsac --out book/src/results/experiments_native.png

# The numbers the second half of the Results chapter quotes (bf16 against fp32 to Circle and goal)
aec quote book/src/results/quotes/results_part2.yaml --out book/src/results/quotes/results_part2.md

# The paper's claims that the Results chapter's runs decide (native, lagrangian_ep, cvpo_fsrl, aec_fixed_k*, aec_swimmer, mujoco_short, precision_hopper, circle_goal)
aec claims book/src/results/claims/paper.yaml --out book/src/results/paper_claims.md

# The numbers the first half of the Results chapter quotes (its top through "Does AEC work?")
aec quote book/src/results/quotes/results.yaml --out book/src/results/quotes/results.md

# The training rates the Results chapter states its gymnasium budgets by
aec quote book/src/results/quotes/throughput.yaml --out book/src/results/quotes/throughput.md

# Theorem 1 by Monte Carlo, the constraint-head chapter's tables (seeded: the same numbers every time)
aec theory --n 10 --m 10 --mode min_cost --out book/src/results/theory_min_cost.md
aec theory --n 10 --m 10 --mode independent --out book/src/results/theory_independent.md

# The numbers the Performance chapter quotes (examples/grids/precision.yaml, precision_more.yaml, precision_hopper.yaml)
aec quote book/src/results/quotes/performance.yaml --out book/src/results/quotes/performance.md

# CAL on Hopper-v4 at 50k steps (examples/grids/cal_hopper.yaml) beside SACLag and AECSAC of the precision grid at the same step, its claims and quotes
aec table book/src/results/data/cal_hopper book/src/results/data/precision_hopper --tasks hopper_velocity --variants cal,saclag-precision=fp32,aecsac-precision=fp32 --at-step 50000 --policy stochastic --seeds-within --out book/src/results/cal_hopper.md
aec claims book/src/results/claims/cal_hopper.yaml --out book/src/results/cal_hopper_claims.md
aec quote book/src/results/quotes/cal_hopper.yaml --out book/src/results/quotes/cal_hopper.md

# The Performance chapter's bench numbers (bench/sb3/run: book/src/bench/aec/report.json, book/src/bench/sb3/theirs.json)
aec quote book/src/results/quotes/performance_bench.yaml --out book/src/results/quotes/performance_bench.md

# The Python chapter's binding overhead (python/bench/binding_overhead.py > book/src/bench/binding/report.json)
aec quote book/src/results/quotes/binding_overhead.yaml --out book/src/results/quotes/binding_overhead.md
