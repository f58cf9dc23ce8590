seed: 3
agent:
  type: sac
  cost_critic:
    ensemble: { type: quantile, members: 2, atoms: 3 }
    reducer: { type: aec, k_init: -1 }
    multiplier: { type: pid }
    start_states: { type: first_c_buffer }
train: { steps: 10 }
