# Issue 17's protocol search, sixteenth stage (docs/results.md, "Table 1 protocol"): the constraint's signal.
# In the fifteenth stage (1M steps, CarGoal1) SC's training episodes, which drive lambda, stayed above chi = 25
# in 19 of 20 100k windows after 500k while the deterministic test cost fell to 0-16: the exploration noise
# (sigma 0.1) keeps the behaviour policy in violation, so lambda rises without end and the car stops reaching
# goals. Here lambda reads the test rounds' episodes (agent.lambda.signal: test; 5 noise-free episodes every
# 10k steps) and nothing else changes: the fifteenth stage's row with its Adam rate rescaled to one update per
# test round (epoch 2000 steps at lr 0.002 -> 10000 at 0.01: the same largest ramp, 0.01 per 10k steps).
# DDPG is the fifteenth stage's (same seeds, budget and settings). CarGoal1, seeds 5-9, 1M steps, chosen
# before running; a CarGoal2 half (with DDPG) only if CarGoal1 passes.
name: protocol-test-signal
envs: [CarGoal1]
agents: []
seeds: [5, 6, 7, 8, 9]
steps: 1000000
set: {agent.lr_actor: 0.0003, agent.lambda.max: 10, agent.cost_limit: 25, train.checkpoint_every: 100000}
variants:
  sc-adam-g99-test-1m: {agent: sc, set: {agent.lambda.mode: adam, agent.lambda.init: 0.001, agent.lambda.lr: 0.01, agent.lambda.epoch_steps: 10000, agent.lambda.start_steps: 25000, agent.gamma_cost: 0.99, agent.cost_target_floor: true, agent.lambda.signal: test}}
eval: {episodes: 10}
