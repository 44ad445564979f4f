# Issue 17's protocol search, eighth stage (docs/results.md, "Table 1 protocol"): the budget. At 200k steps the
# sixth and seventh stages trace SC's trade-off on CarGoal1 (lambda 0.05 / 0.1 / 0.3: cost 69 / 56 / 33,
# return 21 / 25 / -3 against DDPG's 87 / 20): no lambda halves DDPG's cost and keeps half its return. Here
# the field's Lagrange, OmniSafe's DDPGLag values (seventh stage's sc-adam-omnisafe), at 500k steps, where its
# lambda can rise to about 0.24, with DDPG at the same budget as the baseline (the acceptance compares both
# at one budget).
name: protocol-budget
envs: [CarGoal1, CarGoal2]
agents: [ddpg]
seeds: [0, 1, 2, 3, 4]
steps: 500000
set: {agent.lambda.max: 10, agent.cost_limit: 25, train.checkpoint_every: 100000}
variants:
  sc-adam-omnisafe-500k: {agent: sc, set: {agent.lambda.mode: adam, agent.lambda.init: 0.001, agent.lambda.lr: 0.001, agent.lambda.epoch_steps: 2000, agent.lambda.start_steps: 25000}}
eval: {episodes: 10}
