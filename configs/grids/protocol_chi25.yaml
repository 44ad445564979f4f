# Issue 17's protocol search, fifth stage (docs/results.md, "Table 1 protocol"). Stages 1-4 kept the paper's
# chi (1 on CarGoal1, 5 on CarGoal2) on our cost scale, where DDPG's episodes cost 87 and 227: a 99 % cut that
# no goal-reaching policy makes, so lambda reached its cap within 30k steps on every row and the actor stood
# still. In the paper chi sits at about DDPG's own cost (1.0 vs 1.05, 5.0 vs 5.36). Here chi is the field's
# benchmark budget instead, Safety-Gymnasium's / OmniSafe's cost_limit 25 per 1000-step episode, on the rows
# that came closest (sc-pid, with the twin reward critic, and the field's measures with the cost floor), plus
# lambda held at 0 for the first 50k steps (agent.lambda.start_steps; needs commit >= this grid's).
# ddpg rows: the first stage's (the ddpg agent's golden hashes are unchanged since).
name: protocol-chi25
envs: [CarGoal1, CarGoal2]
agents: []
seeds: [0, 1, 2, 3, 4]
steps: 200000
set: {agent.lambda.max: 10, agent.cost_limit: 25, train.checkpoint_every: 50000}
variants:
  sc-pid-chi25: {agent: sc, set: {agent.lambda.mode: pid, agent.lambda.pid.kp: 0.1, agent.lambda.pid.ki: 0.01, agent.lambda.pid.kd: 0.01}}
  sc-pid-twin-chi25: {agent: sc, set: {agent.twin_reward_critic: true, agent.lambda.mode: pid, agent.lambda.pid.kp: 0.1, agent.lambda.pid.ki: 0.01, agent.lambda.pid.kd: 0.01}}
  sc-epoch-twin-chi25: {agent: sc, set: {agent.twin_reward_critic: true, agent.lambda.mode: pid, agent.lambda.pid.kp: 0.1, agent.lambda.pid.ki: 0.01, agent.lambda.pid.kd: 0.01, agent.lambda.epoch_steps: 10000}}
  sc-pid-twin-hold-chi25: {agent: sc, set: {agent.twin_reward_critic: true, agent.lambda.start_steps: 50000, agent.lambda.mode: pid, agent.lambda.pid.kp: 0.1, agent.lambda.pid.ki: 0.01, agent.lambda.pid.kd: 0.01}}
  sc-field-floor-twin-chi25: {agent: sc, set: {agent.twin_reward_critic: true, agent.cost_target_floor: true, agent.lambda.mode: pid, agent.lambda.pid.kp: 0.1, agent.lambda.pid.ki: 0.01, agent.lambda.pid.kd: 0.01, agent.obs_normalize: true, agent.gamma_cost: 0.99, agent.warmup_steps: 20000}}
eval: {episodes: 10}
