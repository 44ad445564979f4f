# Issue 17's protocol search, nineteenth stage (docs/results.md, "Table 1 protocol"): stage 18 at 1M steps.
# Stage 18 (configs/grids/protocol_hazard_lidar.yaml, 500k) put stage 14's SC on the 1 m hazard-lidar copies of
# CarGoal1 and CarGoal2: the cost half of the acceptance passed (29 % and 19 % of DDPG's cost), the return half
# failed (27 % on the CarGoal1 copy, no goals on the CarGoal2 copy), with the constraint acting near chi for the
# first time. On the 3 m levels a longer budget did not help SC (stage 15: 17.61 at 500k, -0.74 at 1M); whether it
# does once the cost critic can see is what this stage asks. The same grid as stage 18 with steps 1M, seeds 5-9,
# chosen before running. Its runs continue stage 18's from their 500k checkpoints (scripts/extend_sweep.py; the
# trainer's resume is exact, tests Trainer.ResumeEqualsUninterrupted and OldBuildCheckpointResumesExactly), so
# each is the 1M run of the same seed, and DDPG gets the same budget. These are not Safety-Gymnasium's levels
# (docs/results.md, stage 18, says what that means for the issue).
name: protocol-hazard-lidar-1m
envs: [../scenarios/car_goal1_hazard_lidar1.yaml, ../scenarios/car_goal2_hazard_lidar1.yaml]
agents: [ddpg]
seeds: [5, 6, 7, 8, 9]
steps: 1000000
set: {agent.lr_actor: 0.0003, agent.lambda.max: 10, agent.cost_limit: 25, train.checkpoint_every: 100000}
variants:
  sc-adam-2e-3-g99-1m: {agent: sc, set: {agent.lambda.mode: adam, agent.lambda.init: 0.001, agent.lambda.lr: 0.002, agent.lambda.epoch_steps: 2000, agent.lambda.start_steps: 25000, agent.gamma_cost: 0.99, agent.cost_target_floor: true}}
eval: {episodes: 10}
