seed: 18446744073709551615
env: { type: point_goal, hazards: .nan }
agent: { type: td3, gamma: 1e309, batch_size: -1 }
train: { steps: 0x10, log_every: ~ }
