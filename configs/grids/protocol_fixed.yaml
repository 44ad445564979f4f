# Issue 17's protocol search, sixth stage (docs/results.md, "Table 1 protocol"). Every update rule of stages 1-5
# drove lambda to its cap (10) and SC's return to about 0. Before another rule: is there a lambda at which SC
# meets the acceptance at all? Here lambda is held fixed (lambda.init = x, lambda.lr = 0: plain ascent that never
# moves) at three levels around where lambda Q_C (gamma_C 0.9: Q_C up to ~10) meets Q_R (~1-3): 0.1, 0.3, 1.
# Everything else is the shipped sc. If no fixed lambda passes, no rule that settles lambda can.
# OmniSafe's DDPGLag, for scale: lambda from 0.001 by Adam at lr 0.001 per 2000-step epoch, so it stays below
# about 0.1 in 200k steps. ddpg rows: the first stage's (the ddpg agent's golden hashes are unchanged since).
name: protocol-fixed
envs: [CarGoal1, CarGoal2]
agents: []
seeds: [0, 1, 2, 3, 4]
steps: 200000
set: {agent.lambda.max: 10, agent.lambda.lr: 0, train.checkpoint_every: 50000}
variants:
  sc-fixed-0.1: {agent: sc, set: {agent.lambda.init: 0.1}}
  sc-fixed-0.3: {agent: sc, set: {agent.lambda.init: 0.3}}
  sc-fixed-1: {agent: sc, set: {agent.lambda.init: 1.0}}
eval: {episodes: 10}
