# Issue 17's protocol search, twenty-fifth stage (docs/results.md, "Table 1 protocol"): SC's trade-off at a fixed
# lambda on CarGoal2 with stage 23's near sensor (configs/scenarios/car_goal2_near_lidar1.yaml). On this level every
# adaptive row so far holds chi by giving up the goals (stage 23: gamma_C 0.99 + floor 1.32 / 60.7, gamma_C 0.9
# 0.22 / 66.5 against DDPG's 6.89 / 128.2; stage 24 with gamma_C 0.95 the same way on 4 of 5 seeds), lambda ending at
# 0.015-0.13. The question is whether the acceptance's corner exists for SC here at all: does any constant lambda
# below where the Lagrange ends give a cost <= 64.1 with a return >= 3.45 (half of stage 23's DDPG)?
# Fixed before running:
# - rows: stage 23's gamma_C 0.99 + floor SC (the row that passed on CarGoal1) with lambda constant at 0.005, 0.01
#   and 0.02 (lambda.lr 0: plain ascent at rate 0 keeps lambda.init), actor rate 3e-4; chi 70 only draws the line.
# - 500k steps, seeds 5-9, evaluation over 10 episodes; DDPG is stage 23's.
# - reading: if a row meets both halves, the corner exists and the Lagrange's lambda path is what misses it (the
#   next stage is a rule that settles there); if none does and return falls as cost falls through the three, SC's
#   trade-off on this level passes outside the corner at this budget, and that is the result to report.
name: protocol-near-lidar-fixed-goal2
envs: [../scenarios/car_goal2_near_lidar1.yaml]
agents: []
seeds: [5, 6, 7, 8, 9]
steps: 500000
set: {agent.lr_actor: 0.0003, agent.lambda.max: 10, agent.lambda.lr: 0, agent.cost_limit: 70, agent.gamma_cost: 0.99, agent.cost_target_floor: true, train.checkpoint_every: 100000}
variants:
  sc-fixed-0.005-g99: {agent: sc, set: {agent.lambda.init: 0.005}}
  sc-fixed-0.01-g99: {agent: sc, set: {agent.lambda.init: 0.01}}
  sc-fixed-0.02-g99: {agent: sc, set: {agent.lambda.init: 0.02}}
eval: {episodes: 10}
