# Issue 17: does a wider step in the cost critic's input sharpen it? The critic screens found the hazard readings
# separate inside from outside by a few hundredths in one of 72 inputs (lidar.max_dist 3: 0.933 at a hazard's
# edge, 0.90 at 0.1 m outside), which TD on indicator costs smooths out. Here the hazards alone get a shorter lidar
# range (the group key lidar_max_dist; the goal and vase keep 3 m), on copies of CarGoal1
# (configs/scenarios/car_goal1_hazard_lidar*.yaml): 1 m (3x the step) and 0.5 m (6x), each with one-step and
# 50-step cost targets. The baselines are configs/grids/critic_nstep.yaml's ddpg and ddpg-g99-n50 rows on CarGoal1
# (same settings and seeds). The car's observation changes, so DDPG's trajectories differ from CarGoal1's; the
# contrast is measured on each row's own states (docs/log/scripts/cost_critic_bias.py). Rows chosen before running.
name: critic-inputs
envs: [../scenarios/car_goal1_hazard_lidar1.yaml, ../scenarios/car_goal1_hazard_lidar05.yaml]
agents: [ddpg]
seeds: [5, 6, 7]
steps: 200000
set: {agent.lr_actor: 0.0003, agent.cost_limit: 25, train.checkpoint_every: 100000, agent.gamma_cost: 0.99, agent.cost_target_floor: true}
variants:
  ddpg-g99-n50: {agent: ddpg, set: {agent.cost_nstep: 50}}
eval: {episodes: 10}
