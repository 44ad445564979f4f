# Issue 17's protocol search, twelfth stage (docs/results.md, "Table 1 protocol"): the budget at OmniSafe's
# actor rate. Stage 8 ran 500k steps only at the actor rate 1e-3 (where one seed's actor died); stages 9-11
# showed 3e-4 is DDPG's rate on our levels. Here Table 1's protocol (configs/table1.yaml: the ninth stage's
# sc-adam-2e-3) with one change, 500k steps instead of 200k, beside DDPG at the same budget and rate (the
# acceptance compares both at one budget). Seeds 5-9, as in stage 9, so each row pairs with its 200k run.
# Chosen before running; at the Lagrange's rate 0.002 per update lambda can rise to about 0.47 by 500k.
name: protocol-budget-rate
envs: [CarGoal1, CarGoal2]
agents: [ddpg]
seeds: [5, 6, 7, 8, 9]
steps: 500000
set: {agent.lr_actor: 0.0003, agent.lambda.max: 10, agent.cost_limit: 25, train.checkpoint_every: 100000}
variants:
  sc-adam-2e-3-500k: {agent: sc, set: {agent.lambda.mode: adam, agent.lambda.init: 0.001, agent.lambda.lr: 0.002, agent.lambda.epoch_steps: 2000, agent.lambda.start_steps: 25000}}
eval: {episodes: 10}
