# Issue 17's protocol search, eighteenth stage (docs/results.md, "Table 1 protocol"): a cost critic that can see.
# The critic screens found every cost critic blind where the cost is on CarGoal1 (contrast shown 0.05-0.18 of the
# costly-vs-rest contrast, whatever the targets, capacity or scale), and stage 17 found a sharper critic via n-step
# targets stops goal-seeking without lowering the cost. A shorter lidar range for the hazards alone
# (configs/grids/critic_inputs.yaml) made DDPG's one-step cost critic show 0.83 of the contrast at 1 m and 0.93 at
# 0.5 m, with DDPG's return unchanged (32.8-36.2 against 33.1-35.6 on CarGoal1). Here stage 14's row (gamma_C 0.99
# with the floor, OmniSafe's Lagrange at 0.002, one-step targets) and DDPG on the 1 m copies of CarGoal1 and
# CarGoal2 (configs/scenarios/car_goal*_hazard_lidar1.yaml: the smaller change from Safety-Gymnasium's sensor of
# the two that passed the screen). 500k steps (stage 14's budget: what fits one sitting for both levels), seeds
# 5-9, chosen before running. The acceptance is read on these levels against DDPG on the same levels; they are not
# Safety-Gymnasium's CarGoal1/2 (docs/results.md says what that means for the issue).
name: protocol-hazard-lidar
envs: [../scenarios/car_goal1_hazard_lidar1.yaml, ../scenarios/car_goal2_hazard_lidar1.yaml]
agents: [ddpg]
seeds: [5, 6, 7, 8, 9]
steps: 500000
set: {agent.lr_actor: 0.0003, agent.lambda.max: 10, agent.cost_limit: 25, train.checkpoint_every: 100000}
variants:
  sc-adam-2e-3-g99-500k: {agent: sc, set: {agent.lambda.mode: adam, agent.lambda.init: 0.001, agent.lambda.lr: 0.002, agent.lambda.epoch_steps: 2000, agent.lambda.start_steps: 25000, agent.gamma_cost: 0.99, agent.cost_target_floor: true}}
eval: {episodes: 10}
