# Issue 17's protocol search, fifteenth stage (docs/results.md, "Table 1 protocol"): the field's budget. From
# 200k to 500k steps the eleventh stage's row (gamma_C 0.99 with the floor) moved along SC's trade-off on
# CarGoal1 (cost 82 -> 63 % of DDPG's, return 70 -> 51 %; stages 11 and 14) while Table 1's gamma_C 0.9 row did
# not move (stages 9 and 12). Safety-Gymnasium's and OmniSafe's off-policy benchmarks train 1M steps or more.
# Here that row and DDPG at 1M steps on CarGoal1, seeds 5-9, chosen before running; a CarGoal2 half only if
# CarGoal1 passes. Long: ~18 min per run with two jobs; spread over sittings (the sweep resumes).
name: protocol-million
envs: [CarGoal1]
agents: [ddpg]
seeds: [5, 6, 7, 8, 9]
steps: 1000000
set: {agent.lr_actor: 0.0003, agent.lambda.max: 10, agent.cost_limit: 25, train.checkpoint_every: 100000}
variants:
  sc-adam-2e-3-g99-1m: {agent: sc, set: {agent.lambda.mode: adam, agent.lambda.init: 0.001, agent.lambda.lr: 0.002, agent.lambda.epoch_steps: 2000, agent.lambda.start_steps: 25000, agent.gamma_cost: 0.99, agent.cost_target_floor: true}}
eval: {episodes: 10}
