# SAC on point_run with both plugins of this crate: the cost target is the
# trimmed mean of 5 cost critics, and beta follows the augmented Lagrangian.
# Every other key keeps the toolkit's default.
seed: 0
env: { type: point_run, cost: { limit: 10.0, kind: discounted, gamma: 0.95 } }
agent:
  type: sac
  gamma: 0.95
  batch_size: 128
  actor: { hidden: [64, 64], lr: 1.0e-3 }
  entropy: { lr: 1.0e-3 }
  reward_critic:
    ensemble: { type: mlp, members: 2, hidden: [64, 64], lr: 1.0e-3 }
    reducer: { type: min }
  cost_critic:
    gamma: null            # the cost discount: null = the discounted limit's, or the agent's for a per-episode budget
    jc_source: auto        # per-episode budget: recent_episodes; discounted limit: start_states (FCB)
    recent_episodes: 10
    ensemble: { type: mlp, members: 5, hidden: [64, 64], lr: 1.0e-3 }
    reducer: { type: trimmed_mean, trim: 1 }
    multiplier: { type: augmented_lagrangian, rho_init: 0.001, rho_growth: 1.01, rho_max: 0.05 }
train: { steps: 20000, warmup_steps: 2000, eval_every: 5000, log_every: 1000 }
