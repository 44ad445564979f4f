# Issue 17, twenty-second stage (docs/results.md, "Table 1 protocol"): stage 21 with the cost critic on Q_R's
# scale. On CarGoal2 with hazards and vases over 1 m, stage 21's SC held its cost at chi with lambda <= 0.04 and
# lost the goals on four of five seeds; SC at lambda 0 repeats DDPG exactly, and at gamma_C 0.99 Q_C is ~10x Q_R
# there (17-24 against 2.4). Here the same row with the shipped gamma_C 0.9 and no floor (stage 12's row: on
# CarGoal1 at 500k 22.47 / 67.7 against stage 14's 17.61 / 48.5), chi 115, 500k, seeds 5-9, chosen
# before running; DDPG is stage 21's (same settings and seeds).
name: protocol-vase-lidar-g90
envs: [../scenarios/car_goal2_constrained_lidar1.yaml]
agents: []
seeds: [5, 6, 7, 8, 9]
steps: 500000
set: {agent.lr_actor: 0.0003, agent.lambda.max: 10, agent.cost_limit: 115, train.checkpoint_every: 100000}
variants:
  sc-adam-2e-3-g90-chi-half: {agent: sc, set: {agent.lambda.mode: adam, agent.lambda.init: 0.001, agent.lambda.lr: 0.002, agent.lambda.epoch_steps: 2000, agent.lambda.start_steps: 25000}}
eval: {episodes: 10}
