# Issue 17's protocol search (docs/results.md, "Table 1 protocol"): which active-constraint setting lets the
# Safety Critic halve DDPG's cost while keeping half of its return. Each variant changes one thing against
# `sc-ascent` (lambda free up to 10, plain ascent), so its effect can be read off alone; 5 seeds on the two
# goal levels at 200k steps. About 70 items: run it over several sittings (`usc sweep run DIR --jobs 2`
# resumes), or on a cluster (`usc sweep slurm`).
name: protocol-search
envs: [CarGoal1, CarGoal2]
agents: [ddpg]
seeds: [0, 1, 2, 3, 4]
steps: 200000
set: {agent.lambda.max: 10, train.checkpoint_every: 50000}   # fewer replay checkpoints: ~15 % of an item's time at 10k
variants:
  sc-ascent: {agent: sc, set: {agent.lambda.lr: 0.01}}
  sc-pid: {agent: sc, set: {agent.lambda.mode: pid, agent.lambda.pid.kp: 0.1, agent.lambda.pid.ki: 0.01, agent.lambda.pid.kd: 0.01}}
  sc-epoch: {agent: sc, set: {agent.lambda.lr: 0.01, agent.lambda.epoch_steps: 10000}}
  sc-obsnorm: {agent: sc, set: {agent.lambda.lr: 0.01, agent.obs_normalize: true}}
  sc-gamma99: {agent: sc, set: {agent.lambda.lr: 0.01, agent.gamma_cost: 0.99}}
  sc-warmup: {agent: sc, set: {agent.lambda.lr: 0.01, agent.warmup_steps: 20000}}
eval: {episodes: 10}
