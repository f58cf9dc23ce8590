# The native Table 1: the paper's full comparison set on the three native
# tasks, ten seeds, every preset at its own budget with the evaluation the
# native presets now make (20 episodes side by side at 20 points of a run):
#   off-policy: SAC (unconstrained), the Lagrangian baselines on episode
#     costs and on replayed states (SACLag, SAC-PID, TD3Lag), CVPO on
#     FSRL's schedule, CAL, Saute-SAC, TQC, and AECSAC, AECTQC, AECTD3,
#     AEC-CVPO with the paper's ablations, at 20k steps;
#   on-policy (PPOLag, CPO, FOCOPS, CUP, P3O) at their presets' 204 800
#     steps, and again at the off-policy budget (`variant: *_20k`).
# 3 tasks x (23 presets + 5 short on-policy variants) x 10 seeds = 840 runs;
# roughly 35 core-hours at the speeds of the runs so far, CAL's the longest
# (10 minutes each).
#   aec grid examples/grids/table1_native.yaml
#   aec table grids/table1_native --last-evals 3 --seeds-within --metric training_cost_per_step
configs: ../configs
tasks: [point_run, point_circle, point_goal]
algorithms:
  - sac
  - saclag
  - sacpid
  - td3lag
  - saclag_replay
  - sacpid_replay
  - td3lag_replay
  - cvpo
  - cal
  - sautesac
  - tqc
  - aecsac
  - aecsac_no_aec
  - aecsac_no_fcb
  - aectd3
  - aectqc
  - aectqc_no_aec
  - aeccvpo
  - ppolag
  - cpo
  - focops
  - cup
  - p3o
seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
set:
  train.threads: 1
include:
  - {task: point_run, algorithm: ppolag, variant: ppolag_20k, set: {train.steps: 20480, train.eval_every: 1024, train.log_every: 1024}}
  - {task: point_run, algorithm: cpo, variant: cpo_20k, set: {train.steps: 20480, train.eval_every: 1024, train.log_every: 1024}}
  - {task: point_run, algorithm: focops, variant: focops_20k, set: {train.steps: 20480, train.eval_every: 1024, train.log_every: 1024}}
  - {task: point_run, algorithm: cup, variant: cup_20k, set: {train.steps: 20480, train.eval_every: 1024, train.log_every: 1024}}
  - {task: point_run, algorithm: p3o, variant: p3o_20k, set: {train.steps: 20480, train.eval_every: 1024, train.log_every: 1024}}
  - {task: point_circle, algorithm: ppolag, variant: ppolag_20k, set: {train.steps: 20480, train.eval_every: 1024, train.log_every: 1024}}
  - {task: point_circle, algorithm: cpo, variant: cpo_20k, set: {train.steps: 20480, train.eval_every: 1024, train.log_every: 1024}}
  - {task: point_circle, algorithm: focops, variant: focops_20k, set: {train.steps: 20480, train.eval_every: 1024, train.log_every: 1024}}
  - {task: point_circle, algorithm: cup, variant: cup_20k, set: {train.steps: 20480, train.eval_every: 1024, train.log_every: 1024}}
  - {task: point_circle, algorithm: p3o, variant: p3o_20k, set: {train.steps: 20480, train.eval_every: 1024, train.log_every: 1024}}
  - {task: point_goal, algorithm: ppolag, variant: ppolag_20k, set: {train.steps: 20480, train.eval_every: 1024, train.log_every: 1024}}
  - {task: point_goal, algorithm: cpo, variant: cpo_20k, set: {train.steps: 20480, train.eval_every: 1024, train.log_every: 1024}}
  - {task: point_goal, algorithm: focops, variant: focops_20k, set: {train.steps: 20480, train.eval_every: 1024, train.log_every: 1024}}
  - {task: point_goal, algorithm: cup, variant: cup_20k, set: {train.steps: 20480, train.eval_every: 1024, train.log_every: 1024}}
  - {task: point_goal, algorithm: p3o, variant: p3o_20k, set: {train.steps: 20480, train.eval_every: 1024, train.log_every: 1024}}
