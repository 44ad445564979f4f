# The twentieth stage's DDPG reference on CarGoal2 (3 m) at 500k steps, seeds 5-9: the acceptance compares SC
# with DDPG at the same budget, and no earlier stage ran DDPG on CarGoal2 past 200k. The same settings as every
# DDPG row since stage 12 (configs/grids/protocol_gamma_budget.yaml).
name: protocol-chi-half-ddpg
envs: [CarGoal2]
agents: [ddpg]
seeds: [5, 6, 7, 8, 9]
steps: 500000
set: {agent.lr_actor: 0.0003, agent.lambda.max: 10, agent.cost_limit: 25, train.checkpoint_every: 100000}
eval: {episodes: 10}
