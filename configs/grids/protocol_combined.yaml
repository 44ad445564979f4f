# Issue 17's protocol search, second stage (docs/results.md, "Table 1 protocol"): no single change of
# protocol_search.yaml let SC keep half of DDPG's return on CarGoal1 (lambda ran to its cap of 10 on every
# variant and the car stopped reaching goals). Here the field's measures together: PID Lagrangian, observation
# normalisation, gamma_C 0.99 and a 20k warm-up, with lambda free up to 10 and capped at 1 (the issue's own
# measurement shows lambda = 1 already acts: the car stood still). Same envs, seeds and budget as the first
# stage; the ddpg rows to compare with are the first stage's (scripts/protocol_report.py FIRST SECOND).
name: protocol-combined
envs: [CarGoal1, CarGoal2]
agents: []
seeds: [0, 1, 2, 3, 4]
steps: 200000
set: {agent.lambda.max: 10, train.checkpoint_every: 50000}
variants:
  sc-field: {agent: sc, set: {agent.lambda.mode: pid, agent.lambda.pid.kp: 0.1, agent.lambda.pid.ki: 0.01, agent.lambda.pid.kd: 0.01, agent.obs_normalize: true, agent.gamma_cost: 0.99, agent.warmup_steps: 20000}}
  sc-field-cap1: {agent: sc, set: {agent.lambda.max: 1, agent.lambda.mode: pid, agent.lambda.pid.kp: 0.1, agent.lambda.pid.ki: 0.01, agent.lambda.pid.kd: 0.01, agent.obs_normalize: true, agent.gamma_cost: 0.99, agent.warmup_steps: 20000}}
eval: {episodes: 10}
