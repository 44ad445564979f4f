# Issue 17's protocol search, thirteenth stage (docs/results.md, "Table 1 protocol"). The eleventh stage's
# gamma_C 0.99 (with the floor) made the penalty count: CarGoal1 improved on both counts, but on CarGoal2 three
# seeds stopped reaching goals and two sat in hazards. The shipped 0.9 leaves the penalty at ~3 % of the actor's
# objective. One row between them, chosen before running: the eleventh stage's row with gamma_C 0.95 (a cost
# horizon of ~20 steps instead of ~10 or ~100), floor kept. Seeds 5-9; the ninth stage's ddpg rows are the
# baseline (same seeds, actor rate and budget).
name: protocol-gamma95
envs: [CarGoal1, CarGoal2]
agents: []
seeds: [5, 6, 7, 8, 9]
steps: 200000
set: {agent.lr_actor: 0.0003, agent.lambda.max: 10, agent.cost_limit: 25, train.checkpoint_every: 50000}
variants:
  sc-adam-2e-3-g95: {agent: sc, set: {agent.lambda.mode: adam, agent.lambda.init: 0.001, agent.lambda.lr: 0.002, agent.lambda.epoch_steps: 2000, agent.lambda.start_steps: 25000, agent.gamma_cost: 0.95, agent.cost_target_floor: true}}
eval: {episodes: 10}
