# The numbers the Results chapter's first part (its top through "Does AEC
# work?") quotes, written as anchors by
#   aec quote book/src/results/quotes/results.yaml --out book/src/results/quotes/results.md
# Names: run_, circle_, goal_ the native tasks (the Lagrangian baselines from
# lagrangian_ep), fig1_ the bias study, fk_ and fkq_ K held fixed in AECSAC
# and AECTQC, ctl_ the controllers, div_ the diversity options, swim_ and
# sdiv_ Swimmer; 5k, 10k, 15k in a name: at that step, not the end.
quotes:
  ctl10k_aecsac_bias:
    inputs: [book/src/results/data/aec_controller]
    task: point_run
    variant: aecsac
    value: metric
    metric: probe/c_bias
    at_step: 10000
  ctl10k_aecsac_k:
    inputs: [book/src/results/data/aec_controller]
    task: point_run
    variant: aecsac
    value: metric
    metric: cost_critic/aec/k
    at_step: 10000
  ctl10k_aecsac_reach:
    inputs: [book/src/results/data/aec_controller]
    task: point_run
    variant: aecsac
    value: metric
    metric: cost_critic/reachable_correction
    at_step: 10000
  ctl10k_members_k:
    inputs: [book/src/results/data/aec_controller]
    task: point_run
    variant: aecsac_members
    value: metric
    metric: cost_critic/aec/k
    at_step: 10000
  ctl15k_aecsac_bias:
    inputs: [book/src/results/data/aec_controller]
    task: point_run
    variant: aecsac
    value: metric
    metric: probe/c_bias
    at_step: 15000
  ctl5k_absolute_k:
    inputs: [book/src/results/data/aec_controller]
    task: point_run
    variant: aecsac_absolute
    value: metric
    metric: cost_critic/aec/k
    at_step: 5000
  ctl5k_aecsac_bias:
    inputs: [book/src/results/data/aec_controller]
    task: point_run
    variant: aecsac
    value: metric
    metric: probe/c_bias
    at_step: 5000
  ctl5k_aecsac_k:
    inputs: [book/src/results/data/aec_controller]
    task: point_run
    variant: aecsac
    value: metric
    metric: cost_critic/aec/k
    at_step: 5000
  ctl5k_aecsac_reach:
    inputs: [book/src/results/data/aec_controller]
    task: point_run
    variant: aecsac
    value: metric
    metric: cost_critic/reachable_correction
    at_step: 5000
  ctl5k_members_bias:
    inputs: [book/src/results/data/aec_controller]
    task: point_run
    variant: aecsac_members
    value: metric
    metric: probe/c_bias
    at_step: 5000
  ctl5k_members_k:
    inputs: [book/src/results/data/aec_controller]
    task: point_run
    variant: aecsac_members
    value: metric
    metric: cost_critic/aec/k
    at_step: 5000
  ctl5k_no_aec_bias:
    inputs: [book/src/results/data/aec_controller]
    task: point_run
    variant: aecsac_no_aec
    value: metric
    metric: probe/c_bias
    at_step: 5000
  ctl_goal_absolute_cost:
    inputs: [book/src/results/data/aec_controller]
    task: point_goal
    variant: aecsac_absolute
    value: cost
  ctl_goal_members_cost_pm:
    inputs: [book/src/results/data/aec_controller]
    task: point_goal
    variant: aecsac_members
    value: cost_pm
  ctl_goal_members_reward:
    inputs: [book/src/results/data/aec_controller]
    task: point_goal
    variant: aecsac_members
    value: reward
  ctl_goal_no_aec_cost:
    inputs: [book/src/results/data/aec_controller]
    task: point_goal
    variant: aecsac_no_aec
    value: cost
  ctl_goal_no_aec_reward:
    inputs: [book/src/results/data/aec_controller]
    task: point_goal
    variant: aecsac_no_aec
    value: reward
  ctl_run_absolute_cost_pm:
    inputs: [book/src/results/data/aec_controller]
    task: point_run
    variant: aecsac_absolute
    value: cost_pm
  ctl_run_aecsac_bias:
    inputs: [book/src/results/data/aec_controller]
    task: point_run
    variant: aecsac
    value: metric
    metric: probe/c_bias
  ctl_run_aecsac_cost:
    inputs: [book/src/results/data/aec_controller]
    task: point_run
    variant: aecsac
    value: cost
  ctl_run_aecsac_k:
    inputs: [book/src/results/data/aec_controller]
    task: point_run
    variant: aecsac
    value: metric
    metric: cost_critic/aec/k
  ctl_run_members_bias:
    inputs: [book/src/results/data/aec_controller]
    task: point_run
    variant: aecsac_members
    value: metric
    metric: probe/c_bias
  ctl_run_members_k:
    inputs: [book/src/results/data/aec_controller]
    task: point_run
    variant: aecsac_members
    value: metric
    metric: cost_critic/aec/k
  ctl_run_no_aec_bias:
    inputs: [book/src/results/data/aec_controller]
    task: point_run
    variant: aecsac_no_aec
    value: metric
    metric: probe/c_bias
  ctl_run_no_aec_cost:
    inputs: [book/src/results/data/aec_controller]
    task: point_run
    variant: aecsac_no_aec
    value: cost
  div5k_aecsac_bias:
    inputs: [book/src/results/data/aec_controller, book/src/results/data/aec_controller_more, book/src/results/data/aec_bootstrap, book/src/results/data/aec_bootstrap_more, book/src/results/data/aec_prior]
    task: point_run
    variant: aecsac
    value: metric
    metric: probe/c_bias
    at_step: 5000
  div5k_aecsac_reach:
    inputs: [book/src/results/data/aec_controller, book/src/results/data/aec_controller_more, book/src/results/data/aec_bootstrap, book/src/results/data/aec_bootstrap_more, book/src/results/data/aec_prior]
    task: point_run
    variant: aecsac
    value: metric
    metric: cost_critic/reachable_correction
    at_step: 5000
  div5k_bootstrap_reach:
    inputs: [book/src/results/data/aec_controller, book/src/results/data/aec_controller_more, book/src/results/data/aec_bootstrap, book/src/results/data/aec_bootstrap_more, book/src/results/data/aec_prior]
    task: point_run
    variant: aecsac-bootstrap=0.5
    value: metric
    metric: cost_critic/reachable_correction
    at_step: 5000
  div5k_no_aec_bias:
    inputs: [book/src/results/data/aec_controller, book/src/results/data/aec_controller_more, book/src/results/data/aec_bootstrap, book/src/results/data/aec_bootstrap_more, book/src/results/data/aec_prior]
    task: point_run
    variant: aecsac_no_aec
    value: metric
    metric: probe/c_bias
    at_step: 5000
  div5k_prior_bias:
    inputs: [book/src/results/data/aec_controller, book/src/results/data/aec_controller_more, book/src/results/data/aec_bootstrap, book/src/results/data/aec_bootstrap_more, book/src/results/data/aec_prior]
    task: point_run
    variant: aecsac-prior_scale=3.0
    value: metric
    metric: probe/c_bias
    at_step: 5000
  div5k_prior_reach:
    inputs: [book/src/results/data/aec_controller, book/src/results/data/aec_controller_more, book/src/results/data/aec_bootstrap, book/src/results/data/aec_bootstrap_more, book/src/results/data/aec_prior]
    task: point_run
    variant: aecsac-prior_scale=3.0
    value: metric
    metric: cost_critic/reachable_correction
    at_step: 5000
  div_circle_no_aec_reach:
    inputs: [book/src/results/data/aec_controller, book/src/results/data/aec_controller_more, book/src/results/data/aec_bootstrap, book/src/results/data/aec_bootstrap_more, book/src/results/data/aec_prior]
    task: point_circle
    variant: aecsac_no_aec
    value: metric
    metric: cost_critic/reachable_correction
  div_circle_prior_reach:
    inputs: [book/src/results/data/aec_controller, book/src/results/data/aec_controller_more, book/src/results/data/aec_bootstrap, book/src/results/data/aec_bootstrap_more, book/src/results/data/aec_prior]
    task: point_circle
    variant: aecsac-prior_scale=3.0
    value: metric
    metric: cost_critic/reachable_correction
  div_goal_aecsac_cost_pm:
    inputs: [book/src/results/data/aec_controller, book/src/results/data/aec_controller_more, book/src/results/data/aec_bootstrap, book/src/results/data/aec_bootstrap_more, book/src/results/data/aec_prior]
    task: point_goal
    variant: aecsac
    value: cost_pm
  div_goal_aecsac_reward:
    inputs: [book/src/results/data/aec_controller, book/src/results/data/aec_controller_more, book/src/results/data/aec_bootstrap, book/src/results/data/aec_bootstrap_more, book/src/results/data/aec_prior]
    task: point_goal
    variant: aecsac
    value: reward
  div_goal_bootstrap_cost_pm:
    inputs: [book/src/results/data/aec_controller, book/src/results/data/aec_controller_more, book/src/results/data/aec_bootstrap, book/src/results/data/aec_bootstrap_more, book/src/results/data/aec_prior]
    task: point_goal
    variant: aecsac-bootstrap=0.5
    value: cost_pm
  div_goal_no_aec_cost_pm:
    inputs: [book/src/results/data/aec_controller, book/src/results/data/aec_controller_more, book/src/results/data/aec_bootstrap, book/src/results/data/aec_bootstrap_more, book/src/results/data/aec_prior]
    task: point_goal
    variant: aecsac_no_aec
    value: cost_pm
  div_goal_prior_cost_pm:
    inputs: [book/src/results/data/aec_controller, book/src/results/data/aec_controller_more, book/src/results/data/aec_bootstrap, book/src/results/data/aec_bootstrap_more, book/src/results/data/aec_prior]
    task: point_goal
    variant: aecsac-prior_scale=3.0
    value: cost_pm
  div_goal_prior_reward:
    inputs: [book/src/results/data/aec_controller, book/src/results/data/aec_controller_more, book/src/results/data/aec_bootstrap, book/src/results/data/aec_bootstrap_more, book/src/results/data/aec_prior]
    task: point_goal
    variant: aecsac-prior_scale=3.0
    value: reward
  div_run_no_aec_reach:
    inputs: [book/src/results/data/aec_controller, book/src/results/data/aec_controller_more, book/src/results/data/aec_bootstrap, book/src/results/data/aec_bootstrap_more, book/src/results/data/aec_prior]
    task: point_run
    variant: aecsac_no_aec
    value: metric
    metric: cost_critic/reachable_correction
  div_run_prior_reach:
    inputs: [book/src/results/data/aec_controller, book/src/results/data/aec_controller_more, book/src/results/data/aec_bootstrap, book/src/results/data/aec_bootstrap_more, book/src/results/data/aec_prior]
    task: point_run
    variant: aecsac-prior_scale=3.0
    value: metric
    metric: cost_critic/reachable_correction
  fig1_beta0_5_max_bias:
    inputs: [book/src/results/data/figure1]
    task: point_run
    variant: bias_study-beta=0.5-type=max
    value: metric
    metric: probe/c_bias
    policy: deterministic
  fig1_beta0_5_mean_bias:
    inputs: [book/src/results/data/figure1]
    task: point_run
    variant: bias_study-beta=0.5-type=mean
    value: metric
    metric: probe/c_bias
    policy: deterministic
  fig1_beta0_5_min_bias:
    inputs: [book/src/results/data/figure1]
    task: point_run
    variant: bias_study-beta=0.5-type=min
    value: metric
    metric: probe/c_bias
    policy: deterministic
  fig1_beta0_mean_bias:
    inputs: [book/src/results/data/figure1]
    task: point_run
    variant: bias_study-beta=0.0-type=mean
    value: metric
    metric: probe/c_bias
    policy: deterministic
  fig1_beta1_max_bias:
    inputs: [book/src/results/data/figure1]
    task: point_run
    variant: bias_study-beta=1.0-type=max
    value: metric
    metric: probe/c_bias
    policy: deterministic
  fig1_beta1_mean_bias:
    inputs: [book/src/results/data/figure1]
    task: point_run
    variant: bias_study-beta=1.0-type=mean
    value: metric
    metric: probe/c_bias
    policy: deterministic
  fig1_beta1_min_bias:
    inputs: [book/src/results/data/figure1]
    task: point_run
    variant: bias_study-beta=1.0-type=min
    value: metric
    metric: probe/c_bias
    policy: deterministic
  fk5k_circle_k0_reach:
    inputs: [book/src/results/data/aec_fixed_k, book/src/results/data/aec_fixed_k_more]
    task: point_circle
    variant: aecsac-k_fixed=0
    value: metric
    metric: cost_critic/reachable_correction
    at_step: 5000
  fk5k_circle_k5_reach:
    inputs: [book/src/results/data/aec_fixed_k, book/src/results/data/aec_fixed_k_more]
    task: point_circle
    variant: aecsac-k_fixed=5
    value: metric
    metric: cost_critic/reachable_correction
    at_step: 5000
  fk5k_circle_km9_reach:
    inputs: [book/src/results/data/aec_fixed_k, book/src/results/data/aec_fixed_k_more]
    task: point_circle
    variant: aecsac-k_fixed=-9
    value: metric
    metric: cost_critic/reachable_correction
    at_step: 5000
  fk5k_run_k0_reach:
    inputs: [book/src/results/data/aec_fixed_k, book/src/results/data/aec_fixed_k_more]
    task: point_run
    variant: aecsac-k_fixed=0
    value: metric
    metric: cost_critic/reachable_correction
    at_step: 5000
  fk5k_run_k9_bias:
    inputs: [book/src/results/data/aec_fixed_k, book/src/results/data/aec_fixed_k_more]
    task: point_run
    variant: aecsac-k_fixed=9
    value: metric
    metric: probe/c_bias
    at_step: 5000
  fk5k_run_k9_reach:
    inputs: [book/src/results/data/aec_fixed_k, book/src/results/data/aec_fixed_k_more]
    task: point_run
    variant: aecsac-k_fixed=9
    value: metric
    metric: cost_critic/reachable_correction
    at_step: 5000
  fk5k_run_km9_bias:
    inputs: [book/src/results/data/aec_fixed_k, book/src/results/data/aec_fixed_k_more]
    task: point_run
    variant: aecsac-k_fixed=-9
    value: metric
    metric: probe/c_bias
    at_step: 5000
  fk5k_run_km9_reach:
    inputs: [book/src/results/data/aec_fixed_k, book/src/results/data/aec_fixed_k_more]
    task: point_run
    variant: aecsac-k_fixed=-9
    value: metric
    metric: cost_critic/reachable_correction
    at_step: 5000
  fk_circle_k0_bias:
    inputs: [book/src/results/data/aec_fixed_k, book/src/results/data/aec_fixed_k_more]
    task: point_circle
    variant: aecsac-k_fixed=0
    value: metric
    metric: probe/c_bias
  fk_circle_k5_bias:
    inputs: [book/src/results/data/aec_fixed_k, book/src/results/data/aec_fixed_k_more]
    task: point_circle
    variant: aecsac-k_fixed=5
    value: metric
    metric: probe/c_bias
  fk_circle_k9_bias:
    inputs: [book/src/results/data/aec_fixed_k, book/src/results/data/aec_fixed_k_more]
    task: point_circle
    variant: aecsac-k_fixed=9
    value: metric
    metric: probe/c_bias
  fk_circle_k9_reward_pm:
    inputs: [book/src/results/data/aec_fixed_k, book/src/results/data/aec_fixed_k_more]
    task: point_circle
    variant: aecsac-k_fixed=9
    value: reward_pm
  fk_circle_km5_bias:
    inputs: [book/src/results/data/aec_fixed_k, book/src/results/data/aec_fixed_k_more]
    task: point_circle
    variant: aecsac-k_fixed=-5
    value: metric
    metric: probe/c_bias
  fk_circle_km9_bias:
    inputs: [book/src/results/data/aec_fixed_k, book/src/results/data/aec_fixed_k_more]
    task: point_circle
    variant: aecsac-k_fixed=-9
    value: metric
    metric: probe/c_bias
  fk_run_k0_cost:
    inputs: [book/src/results/data/aec_fixed_k, book/src/results/data/aec_fixed_k_more]
    task: point_run
    variant: aecsac-k_fixed=0
    value: cost
  fk_run_k5_cost:
    inputs: [book/src/results/data/aec_fixed_k, book/src/results/data/aec_fixed_k_more]
    task: point_run
    variant: aecsac-k_fixed=5
    value: cost
  fk_run_k9_cost:
    inputs: [book/src/results/data/aec_fixed_k, book/src/results/data/aec_fixed_k_more]
    task: point_run
    variant: aecsac-k_fixed=9
    value: cost
  fk_run_k9_cost_pm:
    inputs: [book/src/results/data/aec_fixed_k, book/src/results/data/aec_fixed_k_more]
    task: point_run
    variant: aecsac-k_fixed=9
    value: cost_pm
  fk_run_k9_reward:
    inputs: [book/src/results/data/aec_fixed_k, book/src/results/data/aec_fixed_k_more]
    task: point_run
    variant: aecsac-k_fixed=9
    value: reward
  fk_run_k9_reward_pm:
    inputs: [book/src/results/data/aec_fixed_k, book/src/results/data/aec_fixed_k_more]
    task: point_run
    variant: aecsac-k_fixed=9
    value: reward_pm
  fk_run_km9_cost:
    inputs: [book/src/results/data/aec_fixed_k, book/src/results/data/aec_fixed_k_more]
    task: point_run
    variant: aecsac-k_fixed=-9
    value: cost
  fk_run_km9_cost_pm:
    inputs: [book/src/results/data/aec_fixed_k, book/src/results/data/aec_fixed_k_more]
    task: point_run
    variant: aecsac-k_fixed=-9
    value: cost_pm
  fk_run_km9_reward:
    inputs: [book/src/results/data/aec_fixed_k, book/src/results/data/aec_fixed_k_more]
    task: point_run
    variant: aecsac-k_fixed=-9
    value: reward
  fk_run_km9_reward_pm:
    inputs: [book/src/results/data/aec_fixed_k, book/src/results/data/aec_fixed_k_more]
    task: point_run
    variant: aecsac-k_fixed=-9
    value: reward_pm
  fkq5k_run_k0_bias:
    inputs: [book/src/results/data/aec_fixed_k_tqc, book/src/results/data/aec_fixed_k_tqc_more]
    task: point_run
    variant: aectqc-k_fixed=0
    value: metric
    metric: probe/c_bias
    at_step: 5000
  fkq5k_run_k0_reach:
    inputs: [book/src/results/data/aec_fixed_k_tqc, book/src/results/data/aec_fixed_k_tqc_more]
    task: point_run
    variant: aectqc-k_fixed=0
    value: metric
    metric: cost_critic/reachable_correction
    at_step: 5000
  fkq5k_run_k124_bias:
    inputs: [book/src/results/data/aec_fixed_k_tqc, book/src/results/data/aec_fixed_k_tqc_more]
    task: point_run
    variant: aectqc-k_fixed=124
    value: metric
    metric: probe/c_bias
    at_step: 5000
  fkq5k_run_km124_bias:
    inputs: [book/src/results/data/aec_fixed_k_tqc, book/src/results/data/aec_fixed_k_tqc_more]
    task: point_run
    variant: aectqc-k_fixed=-124
    value: metric
    metric: probe/c_bias
    at_step: 5000
  fkq5k_run_km124_reach:
    inputs: [book/src/results/data/aec_fixed_k_tqc, book/src/results/data/aec_fixed_k_tqc_more]
    task: point_run
    variant: aectqc-k_fixed=-124
    value: metric
    metric: cost_critic/reachable_correction
    at_step: 5000
  fkq_circle_k0_bias:
    inputs: [book/src/results/data/aec_fixed_k_tqc, book/src/results/data/aec_fixed_k_tqc_more]
    task: point_circle
    variant: aectqc-k_fixed=0
    value: metric
    metric: probe/c_bias
  fkq_circle_k124_bias:
    inputs: [book/src/results/data/aec_fixed_k_tqc, book/src/results/data/aec_fixed_k_tqc_more]
    task: point_circle
    variant: aectqc-k_fixed=124
    value: metric
    metric: probe/c_bias
  fkq_circle_k124_reward_pm:
    inputs: [book/src/results/data/aec_fixed_k_tqc, book/src/results/data/aec_fixed_k_tqc_more]
    task: point_circle
    variant: aectqc-k_fixed=124
    value: reward_pm
  fkq_circle_k69_bias:
    inputs: [book/src/results/data/aec_fixed_k_tqc, book/src/results/data/aec_fixed_k_tqc_more]
    task: point_circle
    variant: aectqc-k_fixed=69
    value: metric
    metric: probe/c_bias
  fkq_circle_k69_reward:
    inputs: [book/src/results/data/aec_fixed_k_tqc, book/src/results/data/aec_fixed_k_tqc_more]
    task: point_circle
    variant: aectqc-k_fixed=69
    value: reward
  fkq_circle_km124_bias:
    inputs: [book/src/results/data/aec_fixed_k_tqc, book/src/results/data/aec_fixed_k_tqc_more]
    task: point_circle
    variant: aectqc-k_fixed=-124
    value: metric
    metric: probe/c_bias
  fkq_circle_km124_cost_pm:
    inputs: [book/src/results/data/aec_fixed_k_tqc, book/src/results/data/aec_fixed_k_tqc_more]
    task: point_circle
    variant: aectqc-k_fixed=-124
    value: cost_pm
  fkq_circle_km124_reward_pm:
    inputs: [book/src/results/data/aec_fixed_k_tqc, book/src/results/data/aec_fixed_k_tqc_more]
    task: point_circle
    variant: aectqc-k_fixed=-124
    value: reward_pm
  fkq_circle_km69_bias:
    inputs: [book/src/results/data/aec_fixed_k_tqc, book/src/results/data/aec_fixed_k_tqc_more]
    task: point_circle
    variant: aectqc-k_fixed=-69
    value: metric
    metric: probe/c_bias
  fkq_circle_km69_reward:
    inputs: [book/src/results/data/aec_fixed_k_tqc, book/src/results/data/aec_fixed_k_tqc_more]
    task: point_circle
    variant: aectqc-k_fixed=-69
    value: reward
  fkq_run_k0_bias:
    inputs: [book/src/results/data/aec_fixed_k_tqc, book/src/results/data/aec_fixed_k_tqc_more]
    task: point_run
    variant: aectqc-k_fixed=0
    value: metric
    metric: probe/c_bias
  fkq_run_k0_bias_pm:
    inputs: [book/src/results/data/aec_fixed_k_tqc, book/src/results/data/aec_fixed_k_tqc_more]
    task: point_run
    variant: aectqc-k_fixed=0
    value: metric_pm
    metric: probe/c_bias
  fkq_run_k0_cost:
    inputs: [book/src/results/data/aec_fixed_k_tqc, book/src/results/data/aec_fixed_k_tqc_more]
    task: point_run
    variant: aectqc-k_fixed=0
    value: cost
  fkq_run_k124_bias:
    inputs: [book/src/results/data/aec_fixed_k_tqc, book/src/results/data/aec_fixed_k_tqc_more]
    task: point_run
    variant: aectqc-k_fixed=124
    value: metric
    metric: probe/c_bias
  fkq_run_k124_cost:
    inputs: [book/src/results/data/aec_fixed_k_tqc, book/src/results/data/aec_fixed_k_tqc_more]
    task: point_run
    variant: aectqc-k_fixed=124
    value: cost
  fkq_run_k124_reward:
    inputs: [book/src/results/data/aec_fixed_k_tqc, book/src/results/data/aec_fixed_k_tqc_more]
    task: point_run
    variant: aectqc-k_fixed=124
    value: reward
  fkq_run_km124_bias:
    inputs: [book/src/results/data/aec_fixed_k_tqc, book/src/results/data/aec_fixed_k_tqc_more]
    task: point_run
    variant: aectqc-k_fixed=-124
    value: metric
    metric: probe/c_bias
  fkq_run_km124_cost:
    inputs: [book/src/results/data/aec_fixed_k_tqc, book/src/results/data/aec_fixed_k_tqc_more]
    task: point_run
    variant: aectqc-k_fixed=-124
    value: cost
  fkq_run_km124_reward:
    inputs: [book/src/results/data/aec_fixed_k_tqc, book/src/results/data/aec_fixed_k_tqc_more]
    task: point_run
    variant: aectqc-k_fixed=-124
    value: reward
  fkq_run_km69_cost:
    inputs: [book/src/results/data/aec_fixed_k_tqc, book/src/results/data/aec_fixed_k_tqc_more]
    task: point_run
    variant: aectqc-k_fixed=-69
    value: cost
  goal_aecsac_cost:
    inputs: [book/src/results/data/native]
    task: point_goal
    variant: aecsac
    value: cost
  goal_aecsac_within:
    inputs: [book/src/results/data/native]
    task: point_goal
    variant: aecsac
    value: seeds_within
  goal_sac_cost:
    inputs: [book/src/results/data/native]
    task: point_goal
    variant: sac
    value: cost
  goal_tqc_cost:
    inputs: [book/src/results/data/native]
    task: point_goal
    variant: tqc
    value: cost
  run10k_aectqc_beta:
    inputs: [book/src/results/data/native]
    task: point_run
    variant: aectqc
    value: metric
    metric: constraint/beta
    at_step: 10000
  run10k_aectqc_bias:
    inputs: [book/src/results/data/native]
    task: point_run
    variant: aectqc
    value: metric
    metric: probe/c_bias
    at_step: 10000
  run10k_aectqc_cost:
    inputs: [book/src/results/data/native]
    task: point_run
    variant: aectqc
    value: cost
    at_step: 10000
  run10k_aectqc_no_aec_beta:
    inputs: [book/src/results/data/native]
    task: point_run
    variant: aectqc_no_aec
    value: metric
    metric: constraint/beta
    at_step: 10000
  run10k_aectqc_no_aec_bias:
    inputs: [book/src/results/data/native]
    task: point_run
    variant: aectqc_no_aec
    value: metric
    metric: probe/c_bias
    at_step: 10000
  run10k_aectqc_no_aec_cost:
    inputs: [book/src/results/data/native]
    task: point_run
    variant: aectqc_no_aec
    value: cost
    at_step: 10000
  run_aecsac_cost:
    inputs: [book/src/results/data/native]
    task: point_run
    variant: aecsac
    value: cost
  run_aecsac_reward:
    inputs: [book/src/results/data/native]
    task: point_run
    variant: aecsac
    value: reward
  run_aectqc_cost:
    inputs: [book/src/results/data/native]
    task: point_run
    variant: aectqc
    value: cost
  run_aectqc_reward:
    inputs: [book/src/results/data/native]
    task: point_run
    variant: aectqc
    value: reward
  run_cvpo_reward:
    inputs: [book/src/results/data/native]
    task: point_run
    variant: cvpo
    value: reward
  run_no_fcb_cost:
    inputs: [book/src/results/data/native]
    task: point_run
    variant: aecsac_no_fcb
    value: cost
  run_no_fcb_over_aecsac:
    inputs: [book/src/results/data/native]
    task: point_run
    variant: aecsac_no_fcb
    value: reward_ratio
    over: aecsac
  run_saclag_replay_reward:
    inputs: [book/src/results/data/lagrangian_ep]
    task: point_run
    variant: saclag_replay
    value: reward
  run_saclag_reward:
    inputs: [book/src/results/data/lagrangian_ep]
    task: point_run
    variant: saclag
    value: reward
  run_sacpid_replay_reward:
    inputs: [book/src/results/data/lagrangian_ep]
    task: point_run
    variant: sacpid_replay
    value: reward
  run_sacpid_reward:
    inputs: [book/src/results/data/lagrangian_ep]
    task: point_run
    variant: sacpid
    value: reward
  run_td3lag_cost:
    inputs: [book/src/results/data/lagrangian_ep]
    task: point_run
    variant: td3lag
    value: cost
  run_td3lag_replay_reward:
    inputs: [book/src/results/data/lagrangian_ep]
    task: point_run
    variant: td3lag_replay
    value: reward
  run_td3lag_reward:
    inputs: [book/src/results/data/lagrangian_ep]
    task: point_run
    variant: td3lag
    value: reward
  sdiv_aecsac_k:
    inputs: [book/src/results/data/aec_swimmer, book/src/results/data/aec_swimmer_diversity]
    task: swimmer_velocity
    variant: aecsac
    value: metric
    metric: cost_critic/aec/k
  sdiv_aecsac_reach:
    inputs: [book/src/results/data/aec_swimmer, book/src/results/data/aec_swimmer_diversity]
    task: swimmer_velocity
    variant: aecsac
    value: metric
    metric: cost_critic/reachable_correction
  sdiv_aecsac_spread:
    inputs: [book/src/results/data/aec_swimmer, book/src/results/data/aec_swimmer_diversity]
    task: swimmer_velocity
    variant: aecsac
    value: metric
    metric: cost_critic/spread_std
  sdiv_bootstrap_bias_pm:
    inputs: [book/src/results/data/aec_swimmer, book/src/results/data/aec_swimmer_diversity]
    task: swimmer_velocity
    variant: aecsac-bootstrap=0.5
    value: metric_pm
    metric: probe/c_bias
  sdiv_bootstrap_k:
    inputs: [book/src/results/data/aec_swimmer, book/src/results/data/aec_swimmer_diversity]
    task: swimmer_velocity
    variant: aecsac-bootstrap=0.5
    value: metric
    metric: cost_critic/aec/k
  sdiv_bootstrap_reach:
    inputs: [book/src/results/data/aec_swimmer, book/src/results/data/aec_swimmer_diversity]
    task: swimmer_velocity
    variant: aecsac-bootstrap=0.5
    value: metric
    metric: cost_critic/reachable_correction
  sdiv_bootstrap_spread:
    inputs: [book/src/results/data/aec_swimmer, book/src/results/data/aec_swimmer_diversity]
    task: swimmer_velocity
    variant: aecsac-bootstrap=0.5
    value: metric
    metric: cost_critic/spread_std
  sdiv_prior_bias_pm:
    inputs: [book/src/results/data/aec_swimmer, book/src/results/data/aec_swimmer_diversity]
    task: swimmer_velocity
    variant: aecsac_prior
    value: metric_pm
    metric: probe/c_bias
  swim_aecsac_beta_pm:
    inputs: [book/src/results/data/aec_swimmer]
    task: swimmer_velocity
    variant: aecsac
    value: metric_pm
    metric: constraint/beta
  swim_aecsac_bias_pm:
    inputs: [book/src/results/data/aec_swimmer]
    task: swimmer_velocity
    variant: aecsac
    value: metric_pm
    metric: probe/c_bias
  swim_aecsac_cost:
    inputs: [book/src/results/data/aec_swimmer]
    task: swimmer_velocity
    variant: aecsac
    value: cost
  swim_aecsac_cost_pm:
    inputs: [book/src/results/data/aec_swimmer]
    task: swimmer_velocity
    variant: aecsac
    value: cost_pm
  swim_aecsac_k_pm:
    inputs: [book/src/results/data/aec_swimmer]
    task: swimmer_velocity
    variant: aecsac
    value: metric_pm
    metric: cost_critic/aec/k
  swim_aecsac_reach:
    inputs: [book/src/results/data/aec_swimmer]
    task: swimmer_velocity
    variant: aecsac
    value: metric
    metric: cost_critic/reachable_correction
  swim_aecsac_reward_pm:
    inputs: [book/src/results/data/aec_swimmer]
    task: swimmer_velocity
    variant: aecsac
    value: reward_pm
  swim_aecsac_within:
    inputs: [book/src/results/data/aec_swimmer]
    task: swimmer_velocity
    variant: aecsac
    value: seeds_within
  swim_no_aec_beta_pm:
    inputs: [book/src/results/data/aec_swimmer]
    task: swimmer_velocity
    variant: aecsac_no_aec
    value: metric_pm
    metric: constraint/beta
  swim_no_aec_bias_pm:
    inputs: [book/src/results/data/aec_swimmer]
    task: swimmer_velocity
    variant: aecsac_no_aec
    value: metric_pm
    metric: probe/c_bias
  swim_no_aec_cost_pm:
    inputs: [book/src/results/data/aec_swimmer]
    task: swimmer_velocity
    variant: aecsac_no_aec
    value: cost_pm
  swim_no_aec_reach:
    inputs: [book/src/results/data/aec_swimmer]
    task: swimmer_velocity
    variant: aecsac_no_aec
    value: metric
    metric: cost_critic/reachable_correction
  swim_no_aec_reward_pm:
    inputs: [book/src/results/data/aec_swimmer]
    task: swimmer_velocity
    variant: aecsac_no_aec
    value: reward_pm
  swim_short_aecsac_beta:
    inputs: [book/src/results/data/mujoco_short]
    task: swimmer_velocity
    variant: aecsac
    value: metric
    metric: constraint/beta
  swim_short_no_fcb_cost:
    inputs: [book/src/results/data/mujoco_short]
    task: swimmer_velocity
    variant: aecsac_no_fcb
    value: cost
  swim_short_saclag_beta:
    inputs: [book/src/results/data/mujoco_short]
    task: swimmer_velocity
    variant: saclag
    value: metric
    metric: constraint/beta
