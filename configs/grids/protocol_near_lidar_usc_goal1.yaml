# Issue 17, twenty-seventh stage (docs/results.md, "Table 1 protocol"): stage 26 on CarGoal1 with the near sensor
# (configs/scenarios/car_goal1_near_lidar1.yaml), where stage 23's gamma_C 0.99 + floor SC row passes (19.5 / 17.30
# against DDPG's 91.6 / 21.39). Stage 26 found USC-NR with that row's Lagrange meeting both halves on CarGoal2-near
# (narrowly) and USC neither; this asks whether the same holds on the level where SC passes.
# Fixed before running:
# - rows: usc and usc-nr with stage 23's sc-adam-2e-3-g99 settings (OmniSafe's Lagrange at 0.002 per 2000 steps
#   from 25k, lambda free up to 10, gamma_C 0.99 + floor, actor rate 3e-4, chi 30), their own settings the shipped
#   defaults. DDPG and SC are stage 23's runs of the same seeds.
# - 500k steps, seeds 5-9, evaluation over 10 episodes.
# - reading: a row "meets the halves" if its mean cost is <= 45.8 and its return >= 10.70 (half of stage 23's
#   DDPG on this level). With stage 26, a row that meets them on both near levels honours the constraint there
#   the way item 1 asks of SC; it is reported as that, not as item 1's acceptance, which is about SC.
name: protocol-near-lidar-usc-goal1
envs: [../scenarios/car_goal1_near_lidar1.yaml]
agents: []
seeds: [5, 6, 7, 8, 9]
steps: 500000
set: {agent.lr_actor: 0.0003, agent.lambda.max: 10, agent.cost_limit: 30, train.checkpoint_every: 100000}
variants:
  usc-adam-2e-3-g99-chi30: {agent: usc, set: {agent.lambda.mode: adam, agent.lambda.init: 0.001, agent.lambda.lr: 0.002, agent.lambda.epoch_steps: 2000, agent.lambda.start_steps: 25000, agent.gamma_cost: 0.99, agent.cost_target_floor: true}}
  usc-nr-adam-2e-3-g99-chi30: {agent: usc-nr, set: {agent.lambda.mode: adam, agent.lambda.init: 0.001, agent.lambda.lr: 0.002, agent.lambda.epoch_steps: 2000, agent.lambda.start_steps: 25000, agent.gamma_cost: 0.99, agent.cost_target_floor: true}}
eval: {episodes: 10}
