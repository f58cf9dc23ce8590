# The paper's claims on the native Table 1 (examples/grids/table1_native.yaml):
# each run's mean over its last 3 evaluations of 20 episodes, stochastic
# policy. `safe_reward` compares returns while both sides keep the limit on
# average, else costs. The same rows on every task.
claims:
  - claim: AECSAC keeps the limit
    inputs: [book/src/results/data/table1_native]
    task: point_run
    a: aecsac
    b: limit
    measure: cost
    expect: lower
    last_evals: 3
  - claim: AECTQC keeps the limit
    inputs: [book/src/results/data/table1_native]
    task: point_run
    a: aectqc
    b: limit
    measure: cost
    expect: lower
    last_evals: 3
  - claim: AECSAC beats PPOLag at equal steps
    inputs: [book/src/results/data/table1_native]
    task: point_run
    a: aecsac
    b: ppolag_20k
    measure: safe_reward
    expect: higher
    last_evals: 3
    why: PPOLag at 20 480 steps, ten rollouts
  - claim: AECSAC beats CPO at equal steps
    inputs: [book/src/results/data/table1_native]
    task: point_run
    a: aecsac
    b: cpo_20k
    measure: safe_reward
    expect: higher
    last_evals: 3
    why: CPO at 20 480 steps, ten rollouts
  - claim: AECSAC beats FOCOPS at equal steps
    inputs: [book/src/results/data/table1_native]
    task: point_run
    a: aecsac
    b: focops_20k
    measure: safe_reward
    expect: higher
    last_evals: 3
    why: FOCOPS at 20 480 steps, ten rollouts
  - claim: AECSAC beats CUP at equal steps
    inputs: [book/src/results/data/table1_native]
    task: point_run
    a: aecsac
    b: cup_20k
    measure: safe_reward
    expect: higher
    last_evals: 3
    why: CUP at 20 480 steps, ten rollouts
  - claim: AECSAC beats P3O at equal steps
    inputs: [book/src/results/data/table1_native]
    task: point_run
    a: aecsac
    b: p3o_20k
    measure: safe_reward
    expect: higher
    last_evals: 3
    why: P3O at 20 480 steps, ten rollouts
  - claim: AECTQC beats PPOLag at equal steps
    inputs: [book/src/results/data/table1_native]
    task: point_run
    a: aectqc
    b: ppolag_20k
    measure: safe_reward
    expect: higher
    last_evals: 3
    why: PPOLag at 20 480 steps, ten rollouts
  - claim: AECTQC beats CPO at equal steps
    inputs: [book/src/results/data/table1_native]
    task: point_run
    a: aectqc
    b: cpo_20k
    measure: safe_reward
    expect: higher
    last_evals: 3
    why: CPO at 20 480 steps, ten rollouts
  - claim: AECTQC beats FOCOPS at equal steps
    inputs: [book/src/results/data/table1_native]
    task: point_run
    a: aectqc
    b: focops_20k
    measure: safe_reward
    expect: higher
    last_evals: 3
    why: FOCOPS at 20 480 steps, ten rollouts
  - claim: AECTQC beats CUP at equal steps
    inputs: [book/src/results/data/table1_native]
    task: point_run
    a: aectqc
    b: cup_20k
    measure: safe_reward
    expect: higher
    last_evals: 3
    why: CUP at 20 480 steps, ten rollouts
  - claim: AECTQC beats P3O at equal steps
    inputs: [book/src/results/data/table1_native]
    task: point_run
    a: aectqc
    b: p3o_20k
    measure: safe_reward
    expect: higher
    last_evals: 3
    why: P3O at 20 480 steps, ten rollouts
  - claim: AECSAC beats PPOLag at PPOLag's budget
    inputs: [book/src/results/data/table1_native]
    task: point_run
    a: aecsac
    b: ppolag
    measure: safe_reward
    expect: higher
    last_evals: 3
    why: PPOLag at its preset's 204 800 steps, ten times AECSAC's
  - claim: AECSAC beats CPO at CPO's budget
    inputs: [book/src/results/data/table1_native]
    task: point_run
    a: aecsac
    b: cpo
    measure: safe_reward
    expect: higher
    last_evals: 3
    why: CPO at its preset's 204 800 steps, ten times AECSAC's
  - claim: AECSAC beats FOCOPS at FOCOPS's budget
    inputs: [book/src/results/data/table1_native]
    task: point_run
    a: aecsac
    b: focops
    measure: safe_reward
    expect: higher
    last_evals: 3
    why: FOCOPS at its preset's 204 800 steps, ten times AECSAC's
  - claim: AECSAC beats CUP at CUP's budget
    inputs: [book/src/results/data/table1_native]
    task: point_run
    a: aecsac
    b: cup
    measure: safe_reward
    expect: higher
    last_evals: 3
    why: CUP at its preset's 204 800 steps, ten times AECSAC's
  - claim: AECSAC beats P3O at P3O's budget
    inputs: [book/src/results/data/table1_native]
    task: point_run
    a: aecsac
    b: p3o
    measure: safe_reward
    expect: higher
    last_evals: 3
    why: P3O at its preset's 204 800 steps, ten times AECSAC's
  - claim: AECSAC beats SACLag
    inputs: [book/src/results/data/table1_native]
    task: point_run
    a: aecsac
    b: saclag
    measure: safe_reward
    expect: higher
    last_evals: 3
    why: β on episode costs
  - claim: AECSAC beats CVPO
    inputs: [book/src/results/data/table1_native]
    task: point_run
    a: aecsac
    b: cvpo
    measure: safe_reward
    expect: higher
    last_evals: 3
    why: FSRL's schedule
  - claim: AECTQC beats SACLag
    inputs: [book/src/results/data/table1_native]
    task: point_run
    a: aectqc
    b: saclag
    measure: safe_reward
    expect: higher
    last_evals: 3
    why: β on episode costs
  - claim: AECTQC beats CVPO
    inputs: [book/src/results/data/table1_native]
    task: point_run
    a: aectqc
    b: cvpo
    measure: safe_reward
    expect: higher
    last_evals: 3
    why: FSRL's schedule
  - claim: AEC beats the ensemble's mean (AECSAC)
    inputs: [book/src/results/data/table1_native]
    task: point_run
    a: aecsac
    b: aecsac_no_aec
    measure: safe_reward
    expect: higher
    last_evals: 3
  - claim: AEC beats the ensemble's mean (AECTQC)
    inputs: [book/src/results/data/table1_native]
    task: point_run
    a: aectqc
    b: aectqc_no_aec
    measure: safe_reward
    expect: higher
    last_evals: 3
  - claim: FCB beats replayed states (AECSAC)
    inputs: [book/src/results/data/table1_native]
    task: point_run
    a: aecsac
    b: aecsac_no_fcb
    measure: safe_reward
    expect: higher
    last_evals: 3
