base: &b { type: mlp, members: 2 }
agent:
  type: tqc
  reward_critic: { ensemble: *b, reducer: !min {} }
env: { <<: { type: point_run }, max_episode_steps: 5 }
