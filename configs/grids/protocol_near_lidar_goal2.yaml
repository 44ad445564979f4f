# Issue 17's protocol search, twenty-third stage (docs/results.md, "Table 1 protocol"), on CarGoal2 with a near
# sensor: the level's own 72 observation dimensions unchanged, plus its constrained groups read a second time over
# 1 m (configs/scenarios/car_goal2_near_lidar1.yaml). Stages 18-22 replaced the 3 m reading by a 1 m one and the
# cost critic saw the hazards (contrast 0.64-0.83 against 0.02-0.18); here nothing of the level is taken away.
# Fixed before running, for both levels:
# - rows: DDPG, and the two SC rows that held chi on a 1 m copy: stage 14's (gamma_C 0.99 + floor; CarGoal1 copy
#   in stage 20: 54 % of DDPG's cost, 91 % of its return) and stage 12's (gamma_C 0.9; CarGoal2 copy in stage 22:
#   56 %, 88 %); OmniSafe's Lagrange at 0.002, the protocol's actor rate, lambda free up to 10.
# - chi: 40 % of the lowest DDPG cost measured at 500k on any variant of the level, rounded down to a multiple
#   of 5 (CarGoal1: 76.5 -> 30; CarGoal2: 185.5 -> 70). Not half: stage 20 showed the evaluation cost settles at
#   chi plus a little (44.1 at chi 40), so chi at half makes "cost <= half of DDPG's" a coin toss.
# - 500k steps, seeds 5-9, evaluation over 10 episodes. A row passes if on both levels its mean cost is at most
#   half of this stage's DDPG and its return at least half (DDPG's > 1), lambda below its cap.
name: protocol-near-lidar-goal2
envs: [../scenarios/car_goal2_near_lidar1.yaml]
agents: [ddpg]
seeds: [5, 6, 7, 8, 9]
steps: 500000
set: {agent.lr_actor: 0.0003, agent.lambda.max: 10, agent.cost_limit: 70, train.checkpoint_every: 100000}
variants:
  sc-adam-2e-3-g99-chi40: {agent: sc, set: {agent.lambda.mode: adam, agent.lambda.init: 0.001, agent.lambda.lr: 0.002, agent.lambda.epoch_steps: 2000, agent.lambda.start_steps: 25000, agent.gamma_cost: 0.99, agent.cost_target_floor: true}}
  sc-adam-2e-3-g90-chi40: {agent: sc, set: {agent.lambda.mode: adam, agent.lambda.init: 0.001, agent.lambda.lr: 0.002, agent.lambda.epoch_steps: 2000, agent.lambda.start_steps: 25000}}
eval: {episodes: 10}
