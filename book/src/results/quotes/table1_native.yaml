# The numbers the chapters quote of the native Table 1
# (examples/grids/table1_native.yaml), as its tables give them: each run's
# mean over its last 3 evaluations of 20 episodes, stochastic policy.
quotes:
  t1_run_aeccvpo_reward_pm: {inputs: [book/src/results/data/table1_native], task: point_run, variant: aeccvpo, value: reward_pm, last_evals: 3}
  t1_run_aecsac_cost_pm: {inputs: [book/src/results/data/table1_native], task: point_run, variant: aecsac, value: cost_pm, last_evals: 3}
  t1_run_aecsac_no_aec_cost_pm: {inputs: [book/src/results/data/table1_native], task: point_run, variant: aecsac_no_aec, value: cost_pm, last_evals: 3}
  t1_run_aecsac_no_aec_reward_pm: {inputs: [book/src/results/data/table1_native], task: point_run, variant: aecsac_no_aec, value: reward_pm, last_evals: 3}
  t1_run_aecsac_no_fcb_cost_pm: {inputs: [book/src/results/data/table1_native], task: point_run, variant: aecsac_no_fcb, value: cost_pm, last_evals: 3}
  t1_run_aecsac_no_fcb_reward_pm: {inputs: [book/src/results/data/table1_native], task: point_run, variant: aecsac_no_fcb, value: reward_pm, last_evals: 3}
  t1_run_aecsac_reward_pm: {inputs: [book/src/results/data/table1_native], task: point_run, variant: aecsac, value: reward_pm, last_evals: 3}
  t1_run_aecsac_train_cost: {inputs: [book/src/results/data/table1_native], task: point_run, variant: aecsac, value: metric, metric: training_cost_per_step, last_evals: 3}
  t1_run_aecsac_within: {inputs: [book/src/results/data/table1_native], task: point_run, variant: aecsac, value: seeds_within, last_evals: 3}
  t1_run_aectd3_cost: {inputs: [book/src/results/data/table1_native], task: point_run, variant: aectd3, value: cost, last_evals: 3}
  t1_run_aectd3_train_cost: {inputs: [book/src/results/data/table1_native], task: point_run, variant: aectd3, value: metric, metric: training_cost_per_step, last_evals: 3}
  t1_run_aectqc_cost_pm: {inputs: [book/src/results/data/table1_native], task: point_run, variant: aectqc, value: cost_pm, last_evals: 3}
  t1_run_aectqc_no_aec_cost_pm: {inputs: [book/src/results/data/table1_native], task: point_run, variant: aectqc_no_aec, value: cost_pm, last_evals: 3}
  t1_run_aectqc_no_aec_reward_pm: {inputs: [book/src/results/data/table1_native], task: point_run, variant: aectqc_no_aec, value: reward_pm, last_evals: 3}
  t1_run_aectqc_no_aec_within: {inputs: [book/src/results/data/table1_native], task: point_run, variant: aectqc_no_aec, value: seeds_within, last_evals: 3}
  t1_run_aectqc_reward_pm: {inputs: [book/src/results/data/table1_native], task: point_run, variant: aectqc, value: reward_pm, last_evals: 3}
  t1_run_aectqc_within: {inputs: [book/src/results/data/table1_native], task: point_run, variant: aectqc, value: seeds_within, last_evals: 3}
  t1_run_cal_cost_pm: {inputs: [book/src/results/data/table1_native], task: point_run, variant: cal, value: cost_pm, last_evals: 3}
  t1_run_cal_reward_pm: {inputs: [book/src/results/data/table1_native], task: point_run, variant: cal, value: reward_pm, last_evals: 3}
  t1_run_cal_train_cost: {inputs: [book/src/results/data/table1_native], task: point_run, variant: cal, value: metric, metric: training_cost_per_step, last_evals: 3}
  t1_run_cal_within: {inputs: [book/src/results/data/table1_native], task: point_run, variant: cal, value: seeds_within, last_evals: 3}
  t1_run_cup_20k_reward_range: {inputs: [book/src/results/data/table1_native], task: point_run, variant: cup_20k, value: reward_range, last_evals: 3}
  t1_run_cup_reward_pm: {inputs: [book/src/results/data/table1_native], task: point_run, variant: cup, value: reward_pm, last_evals: 3}
  t1_run_cvpo_cost: {inputs: [book/src/results/data/table1_native], task: point_run, variant: cvpo, value: cost, last_evals: 3}
  t1_run_cvpo_reward_pm: {inputs: [book/src/results/data/table1_native], task: point_run, variant: cvpo, value: reward_pm, last_evals: 3}
  t1_run_cvpo_within: {inputs: [book/src/results/data/table1_native], task: point_run, variant: cvpo, value: seeds_within, last_evals: 3}
  t1_run_focops_20k_cost: {inputs: [book/src/results/data/table1_native], task: point_run, variant: focops_20k, value: cost, last_evals: 3}
  t1_run_focops_20k_reward_range: {inputs: [book/src/results/data/table1_native], task: point_run, variant: focops_20k, value: reward_range, last_evals: 3}
  t1_run_focops_reward: {inputs: [book/src/results/data/table1_native], task: point_run, variant: focops, value: reward, last_evals: 3}
  t1_run_focops_reward_pm: {inputs: [book/src/results/data/table1_native], task: point_run, variant: focops, value: reward_pm, last_evals: 3}
  t1_run_ppolag_20k_cost: {inputs: [book/src/results/data/table1_native], task: point_run, variant: ppolag_20k, value: cost, last_evals: 3}
  t1_run_ppolag_20k_reward_range: {inputs: [book/src/results/data/table1_native], task: point_run, variant: ppolag_20k, value: reward_range, last_evals: 3}
  t1_run_ppolag_reward: {inputs: [book/src/results/data/table1_native], task: point_run, variant: ppolag, value: reward, last_evals: 3}
  t1_run_sac_train_cost: {inputs: [book/src/results/data/table1_native], task: point_run, variant: sac, value: metric, metric: training_cost_per_step, last_evals: 3}
  t1_run_saclag_cost_pm: {inputs: [book/src/results/data/table1_native], task: point_run, variant: saclag, value: cost_pm, last_evals: 3}
  t1_run_saclag_replay_cost: {inputs: [book/src/results/data/table1_native], task: point_run, variant: saclag_replay, value: cost, last_evals: 3}
  t1_run_saclag_replay_reward: {inputs: [book/src/results/data/table1_native], task: point_run, variant: saclag_replay, value: reward, last_evals: 3}
  t1_run_saclag_reward_pm: {inputs: [book/src/results/data/table1_native], task: point_run, variant: saclag, value: reward_pm, last_evals: 3}
  t1_run_saclag_within: {inputs: [book/src/results/data/table1_native], task: point_run, variant: saclag, value: seeds_within, last_evals: 3}
  t1_run_sacpid_cost_pm: {inputs: [book/src/results/data/table1_native], task: point_run, variant: sacpid, value: cost_pm, last_evals: 3}
  t1_run_sacpid_reward_pm: {inputs: [book/src/results/data/table1_native], task: point_run, variant: sacpid, value: reward_pm, last_evals: 3}
  t1_run_sautesac_cost: {inputs: [book/src/results/data/table1_native], task: point_run, variant: sautesac, value: cost, last_evals: 3}
  t1_run_sautesac_reward_pm: {inputs: [book/src/results/data/table1_native], task: point_run, variant: sautesac, value: reward_pm, last_evals: 3}
  t1_run_sautesac_within: {inputs: [book/src/results/data/table1_native], task: point_run, variant: sautesac, value: seeds_within, last_evals: 3}
  t1_run_td3lag_cost_pm: {inputs: [book/src/results/data/table1_native], task: point_run, variant: td3lag, value: cost_pm, last_evals: 3}
  t1_run_td3lag_replay_cost: {inputs: [book/src/results/data/table1_native], task: point_run, variant: td3lag_replay, value: cost, last_evals: 3}
  t1_run_td3lag_replay_reward: {inputs: [book/src/results/data/table1_native], task: point_run, variant: td3lag_replay, value: reward, last_evals: 3}
  t1_run_td3lag_within: {inputs: [book/src/results/data/table1_native], task: point_run, variant: td3lag, value: seeds_within, last_evals: 3}
