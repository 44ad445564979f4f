# Issue 17's protocol search, twenty-fourth stage (docs/results.md, "Table 1 protocol"), on CarGoal1 with stage 23's
# near sensor (configs/scenarios/car_goal1_near_lidar1.yaml). Stage 23 split along the cost discount: gamma_C 0.99
# + floor held the cost on both levels (21 % and 47 % of DDPG's) but lost CarGoal2's goals (19 % of the return),
# gamma_C 0.9 kept more of the return on CarGoal1 but not the cost (56 %). A cost discount looks about
# 1 / (1 - gamma_C) steps ahead: 0.95 looks 20 steps (about 0.4 m at the car's speed), between 10 and 100.
# Fixed before running, for both levels, written before any of stage 23's gamma_C 0.9 runs on CarGoal2 was evaluated:
# - one row: SC with gamma_C 0.95 and the floor, everything else stage 23's (OmniSafe's Lagrange at 0.002 per
#   2000 steps from 25k, actor rate 3e-4, lambda free up to 10), the same chi (CarGoal1 30, CarGoal2 70).
# - DDPG is not rerun: stage 23's DDPG rows are the same runs (same seeds, settings and training code; the golden
#   hashes are unchanged since), and the bar is theirs.
# - 500k steps, seeds 5-9, evaluation over 10 episodes. The row passes if on both levels its mean cost is at most
#   half of stage 23's DDPG and its return at least half, lambda below its cap; then it is configs/paper.yaml.
name: protocol-near-lidar-g95-goal1
envs: [../scenarios/car_goal1_near_lidar1.yaml]
agents: []
seeds: [5, 6, 7, 8, 9]
steps: 500000
set: {agent.lr_actor: 0.0003, agent.lambda.max: 10, agent.cost_limit: 30, train.checkpoint_every: 100000}
variants:
  sc-adam-2e-3-g95-chi40: {agent: sc, set: {agent.lambda.mode: adam, agent.lambda.init: 0.001, agent.lambda.lr: 0.002, agent.lambda.epoch_steps: 2000, agent.lambda.start_steps: 25000, agent.gamma_cost: 0.95, agent.cost_target_floor: true}}
eval: {episodes: 10}
