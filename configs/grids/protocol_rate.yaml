# Issue 17's protocol search, ninth stage (docs/results.md, "Table 1 protocol"), chosen from the sixth stage's
# curve before running it: at 200k steps on CarGoal1 a fixed lambda of 0.1 keeps DDPG's return and cuts its cost
# by a third, 0.3 loses the return, so the acceptance's corner (cost <= 1/2, return >= 1/2 of DDPG's) can only lie
# between. OmniSafe's Lagrange (Adam on -lambda (Jbar_C - chi), once per 2000 steps, no update in the first 25k)
# moves lambda by about its rate per update, so the rate bounds where lambda can get within 200k steps:
#   sc-adam-2e-3: rate 0.002, lambda <= ~0.17
#   sc-adam-3e-3: rate 0.003, lambda <= ~0.26
# Every row, ddpg included, uses OmniSafe's actor rate 3e-4 (ours 1e-3), which revived the first stage's dead
# ddpg seed (one run). Fresh seeds 5-9: seeds 0-4 chose the rows.
name: protocol-rate
envs: [CarGoal1, CarGoal2]
agents: [ddpg]
seeds: [5, 6, 7, 8, 9]
steps: 200000
set: {agent.lr_actor: 0.0003, agent.lambda.max: 10, agent.cost_limit: 25, train.checkpoint_every: 50000}
variants:
  sc-adam-2e-3: {agent: sc, set: {agent.lambda.mode: adam, agent.lambda.init: 0.001, agent.lambda.lr: 0.002, agent.lambda.epoch_steps: 2000, agent.lambda.start_steps: 25000}}
  sc-adam-3e-3: {agent: sc, set: {agent.lambda.mode: adam, agent.lambda.init: 0.001, agent.lambda.lr: 0.003, agent.lambda.epoch_steps: 2000, agent.lambda.start_steps: 25000}}
eval: {episodes: 10}
