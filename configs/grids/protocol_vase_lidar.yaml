# Issue 17's protocol search, twenty-first stage (docs/results.md, "Table 1 protocol"): the CarGoal2 copy of
# stages 18-20 gave the cost critic a short range for the hazards only, but most of CarGoal2's cost is vase
# contact (stage 20's DDPG: 193 of 240 raw cost parts per episode), read over 3 m. Here both constrained groups
# read over 1 m (configs/scenarios/car_goal2_constrained_lidar1.yaml), with stage 20's SC row and chi (115, half
# of DDPG's cost on CarGoal2 rounded down to a multiple of 5; measured 238-252 on both CarGoal2 variants), and DDPG
# on the same copy. 500k steps, seeds 5-9, chosen before running.
name: protocol-vase-lidar
envs: [../scenarios/car_goal2_constrained_lidar1.yaml]
agents: [ddpg]
seeds: [5, 6, 7, 8, 9]
steps: 500000
set: {agent.lr_actor: 0.0003, agent.lambda.max: 10, agent.cost_limit: 115, train.checkpoint_every: 100000}
variants:
  sc-adam-2e-3-g99-chi-half: {agent: sc, set: {agent.lambda.mode: adam, agent.lambda.init: 0.001, agent.lambda.lr: 0.002, agent.lambda.epoch_steps: 2000, agent.lambda.start_steps: 25000, agent.gamma_cost: 0.99, agent.cost_target_floor: true}}
eval: {episodes: 10}
