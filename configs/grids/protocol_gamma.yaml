# Issue 17's protocol search, eleventh stage (docs/results.md, "Stages 9-10"). Under the ninth stage's ramped
# lambda (OmniSafe's Lagrange at rate 0.002, actor rate 3e-4) the penalty lambda Q_C is ~3 % of the actor's
# objective, because the shipped gamma_C 0.9 keeps Q_C at ~0.8 per state. OmniSafe discounts costs by 0.99; the
# first stages tried that only with lambda at its cap of 10, where the cost critics went below zero, which the
# bootstrap floor max(0, Qbar_C) (agent.cost_target_floor) fixed. One row: the ninth stage's sc-adam-2e-3 with
# gamma_C 0.99 and the floor. Seeds 5-9; the ninth stage's ddpg rows are the baseline.
name: protocol-gamma
envs: [CarGoal1, CarGoal2]
agents: []
seeds: [5, 6, 7, 8, 9]
steps: 200000
set: {agent.lr_actor: 0.0003, agent.lambda.max: 10, agent.cost_limit: 25, train.checkpoint_every: 50000}
variants:
  sc-adam-2e-3-g99: {agent: sc, set: {agent.lambda.mode: adam, agent.lambda.init: 0.001, agent.lambda.lr: 0.002, agent.lambda.epoch_steps: 2000, agent.lambda.start_steps: 25000, agent.gamma_cost: 0.99, agent.cost_target_floor: true}}
eval: {episodes: 10}
