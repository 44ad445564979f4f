# Issue 17, a check after stage 21: on CarGoal2 with hazards and vases read over 1 m, SC held its cost at chi with
# lambda at 0.01-0.02 and lost the goals on four of five seeds, while the cost term was the larger of the actor's
# two at 4 % of its states. Is it lambda at all? SC with lambda held at 0 (init 0, plain ascent at rate 0) has
# DDPG's actor objective; its cost critic is trained and unused. Against DDPG on the same copy, 200k steps, seeds
# 5-7 (what fits the rest of the sitting), chosen before running.
name: sc-lambda-zero
envs: [../scenarios/car_goal2_constrained_lidar1.yaml]
agents: [ddpg]
seeds: [5, 6, 7]
steps: 200000
set: {agent.lr_actor: 0.0003, agent.lambda.max: 10, agent.cost_limit: 115, train.checkpoint_every: 100000}
variants:
  sc-lambda-0: {agent: sc, set: {agent.lambda.mode: ascent, agent.lambda.init: 0, agent.lambda.lr: 0, agent.gamma_cost: 0.99, agent.cost_target_floor: true}}
eval: {episodes: 10}
