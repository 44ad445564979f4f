# Issue 17, twenty-sixth stage (docs/results.md, "Table 1 protocol"): does USC do better than SC where SC fails?
# On CarGoal2 with the near sensor (configs/scenarios/car_goal2_near_lidar1.yaml) stage 23's gamma_C 0.99 + floor
# SC row holds chi by giving up the goals (1.32 / 60.7 against DDPG's 6.89 / 128.2), and stage 25 found no constant
# lambda that keeps both. USC's point is a cost critic that does not blur the hazards; this stage runs USC and
# USC-NR with exactly that SC row's settings (the row that passed on CarGoal1-near).
# Fixed before running:
# - rows: usc and usc-nr with stage 23's sc-adam-2e-3-g99 settings (OmniSafe's Lagrange at 0.002 per 2000 steps
#   from 25k, lambda free up to 10, gamma_C 0.99 + floor, actor rate 3e-4, chi 70); their own settings the shipped
#   defaults. DDPG and SC are stage 23's runs of the same seeds.
# - 500k steps, seeds 5-9, evaluation over 10 episodes. (First fixed at seeds 5-7, the issue's Table 1 minimum,
#   for USC's expected 2.2x of SC's time; widened to stages 23-25's five seeds once USC's runs took 8 minutes here.
#   The ids of seeds 5-7 are unchanged, so their runs count as they are.)
# - reading: a row "meets the halves" if its mean cost over seeds 5-9 is <= 64.1 and its return >= 3.45 (half of
#   stage 23's 5-seed DDPG), and it is compared seed by seed with SC's row. This tells whether USC keeps the goals
#   where SC loses them; it is not item 1's acceptance, which is about SC.
name: protocol-near-lidar-usc-goal2
envs: [../scenarios/car_goal2_near_lidar1.yaml]
agents: []
seeds: [5, 6, 7, 8, 9]
steps: 500000
set: {agent.lr_actor: 0.0003, agent.lambda.max: 10, agent.cost_limit: 70, train.checkpoint_every: 100000}
variants:
  usc-adam-2e-3-g99-chi70: {agent: usc, set: {agent.lambda.mode: adam, agent.lambda.init: 0.001, agent.lambda.lr: 0.002, agent.lambda.epoch_steps: 2000, agent.lambda.start_steps: 25000, agent.gamma_cost: 0.99, agent.cost_target_floor: true}}
  usc-nr-adam-2e-3-g99-chi70: {agent: usc-nr, set: {agent.lambda.mode: adam, agent.lambda.init: 0.001, agent.lambda.lr: 0.002, agent.lambda.epoch_steps: 2000, agent.lambda.start_steps: 25000, agent.gamma_cost: 0.99, agent.cost_target_floor: true}}
eval: {episodes: 10}
