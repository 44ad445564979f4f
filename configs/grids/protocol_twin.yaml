# Issue 17's protocol search, fourth stage (docs/results.md, "Table 1 protocol"). The first three stages ended
# with the critics' value of the actor's objective at 7-930 (DDPG's: 2.2) while SC's returns were about 0:
# the reward critic overestimates at the actor's actions. TD3's clipped double Q (agent.twin_reward_critic)
# is the field's answer; here it is added to the first stage's sc-pid (gamma_C 0.9) and to the third stage's
# sc-field-floor. ddpg rows from the first stage (its binary; the twin critic needs commit a8f1ecc or later).
name: protocol-twin
envs: [CarGoal1, CarGoal2]
agents: []
seeds: [0, 1, 2, 3, 4]
steps: 200000
set: {agent.lambda.max: 10, train.checkpoint_every: 50000, agent.twin_reward_critic: true}
variants:
  sc-pid-twin: {agent: sc, set: {agent.lambda.mode: pid, agent.lambda.pid.kp: 0.1, agent.lambda.pid.ki: 0.01, agent.lambda.pid.kd: 0.01}}
  sc-field-floor-twin: {agent: sc, set: {agent.cost_target_floor: true, agent.lambda.mode: pid, agent.lambda.pid.kp: 0.1, agent.lambda.pid.ki: 0.01, agent.lambda.pid.kd: 0.01, agent.obs_normalize: true, agent.gamma_cost: 0.99, agent.warmup_steps: 20000}}
eval: {episodes: 10}
