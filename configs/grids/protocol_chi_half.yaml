# Issue 17's protocol search, twentieth stage (docs/results.md, "Table 1 protocol"): stage 14's SC row with the
# cost limit at half of DDPG's cost on each level (configs/protocol_chi_half.yaml says how chi was fixed, before
# running), on Safety-Gymnasium's CarGoal1 and CarGoal2 (3 m lidar) and on stage 18's 1 m hazard-lidar copies.
# Stages 14 and 18 ran this row at chi = 25: on CarGoal1 63 % of DDPG's cost and 51 % of its return (the critic
# cannot see the hazards), on the CarGoal1 copy 29 % and 27 % (the constraint acted, and asked for more than the
# acceptance). 500k steps (stages 14 and 18), seeds 5-9, chosen before running; DDPG at the same budget is stage
# 14's (CarGoal1), stage 18's (the copies) and configs/grids/protocol_chi_half_ddpg.yaml's (CarGoal2).
name: protocol-chi-half
envs: [CarGoal1, CarGoal2, ../scenarios/car_goal1_hazard_lidar1.yaml, ../scenarios/car_goal2_hazard_lidar1.yaml]
agents: []
seeds: [5, 6, 7, 8, 9]
steps: 500000
config: ../protocol_chi_half.yaml
set: {agent.lr_actor: 0.0003, agent.lambda.max: 10, train.checkpoint_every: 100000}
variants:
  sc-adam-2e-3-g99-chi-half: {agent: sc, set: {agent.lambda.mode: adam, agent.lambda.init: 0.001, agent.lambda.lr: 0.002, agent.lambda.epoch_steps: 2000, agent.lambda.start_steps: 25000, agent.gamma_cost: 0.99, agent.cost_target_floor: true}}
eval: {episodes: 10}
