# Issue 17's protocol search, fourteenth stage (docs/results.md, "Table 1 protocol"), chosen before the
# thirteenth stage's results. The twelfth stage (Table 1's protocol at 500k) left SC's CarGoal1 cost at DDPG's
# (67.7 against 76.5; lambda 0.29 at the end): with gamma_C 0.9 the penalty stays a few per cent of the actor's
# objective however far lambda ramps. The eleventh stage's gamma_C 0.99 (with the floor) made it count at
# 200k, with critics that had not settled on CarGoal2. Here both: the eleventh stage's row at 500k steps.
# CarGoal1 half first (items 0-4); its ddpg baseline is the twelfth stage's (same seeds, budget, rate, binary).
name: protocol-gamma-budget
envs: [CarGoal1, CarGoal2]
agents: []
seeds: [5, 6, 7, 8, 9]
steps: 500000
set: {agent.lr_actor: 0.0003, agent.lambda.max: 10, agent.cost_limit: 25, train.checkpoint_every: 100000}
variants:
  sc-adam-2e-3-g99-500k: {agent: sc, set: {agent.lambda.mode: adam, agent.lambda.init: 0.001, agent.lambda.lr: 0.002, agent.lambda.epoch_steps: 2000, agent.lambda.start_steps: 25000, agent.gamma_cost: 0.99, agent.cost_target_floor: true}}
eval: {episodes: 10}
