# Issue 17's protocol search, third stage (docs/results.md, "Table 1 protocol"). In the second stage, with
# gamma_C 0.99 the cost critic diverged downwards (mean Q_C -170 by 200k steps on CarGoal1, though every cost
# is >= 0): the actor minimises Q_C, the bootstrap through the target actor picks up its most negative
# values, and the spiral feeds itself. agent.cost_target_floor bootstraps max(0, Qbar_C): the exact bound of
# a non-negative cost. The second stage's sc-field with that floor; ddpg rows from the first stage.
name: protocol-floor
envs: [CarGoal1, CarGoal2]
agents: []
seeds: [0, 1, 2, 3, 4]
steps: 200000
set: {agent.lambda.max: 10, train.checkpoint_every: 50000}
variants:
  sc-field-floor: {agent: sc, set: {agent.cost_target_floor: true, agent.lambda.mode: pid, agent.lambda.pid.kp: 0.1, agent.lambda.pid.ki: 0.01, agent.lambda.pid.kd: 0.01, agent.obs_normalize: true, agent.gamma_cost: 0.99, agent.warmup_steps: 20000}}
eval: {episodes: 10}
