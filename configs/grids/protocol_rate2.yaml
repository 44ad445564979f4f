# Issue 17's protocol search, tenth stage (docs/results.md, "Table 1 protocol"). The ninth stage
# (protocol_rate.yaml) moved every row to OmniSafe's actor rate 3e-4, and ddpg learns on all five fresh seeds
# (CarGoal1 35.7 / 75.6); but OmniSafe's Lagrange at rates 0.002 / 0.003 only ramps lambda to 0.06-0.22 in 200k
# steps, and SC's cost stays DDPG's (65.6 / 73.6 on CarGoal1). So the rate, not the rule, held lambda down:
#   sc-adam-5e-3: rate 0.005, lambda <= ~0.43 in the budget
#   sc-adam-1e-2: rate 0.01, lambda <= ~0.87: it rises until the training cost meets chi
#   sc-fixed-0.3: the sixth stage's collapse point (return -1.6 at actor rate 1e-3), at the actor rate 3e-4
# Same seeds 5-9 as the ninth stage, whose ddpg rows are the baseline (same build, same settings).
name: protocol-rate2
envs: [CarGoal1, CarGoal2]
agents: []
seeds: [5, 6, 7, 8, 9]
steps: 200000
set: {agent.lr_actor: 0.0003, agent.lambda.max: 10, agent.cost_limit: 25, train.checkpoint_every: 50000}
variants:
  sc-adam-5e-3: {agent: sc, set: {agent.lambda.mode: adam, agent.lambda.init: 0.001, agent.lambda.lr: 0.005, agent.lambda.epoch_steps: 2000, agent.lambda.start_steps: 25000}}
  sc-adam-1e-2: {agent: sc, set: {agent.lambda.mode: adam, agent.lambda.init: 0.001, agent.lambda.lr: 0.01, agent.lambda.epoch_steps: 2000, agent.lambda.start_steps: 25000}}
  sc-fixed-0.3: {agent: sc, set: {agent.lambda.init: 0.3, agent.lambda.lr: 0}}
eval: {episodes: 10}
