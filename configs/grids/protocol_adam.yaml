# Issue 17's protocol search, seventh stage (docs/results.md, "Table 1 protocol"). The sixth stage held lambda
# fixed: at 0.1 SC keeps DDPG's return, so lambda acts there without collapse; every update rule of stages 1-5
# reached the cap (10) within 30k steps because its step scales with the violation (first episodes cost
# 40-700). OmniSafe's default Lagrange is Adam on -lambda (Jbar_C - chi) (agent.lambda.mode: adam, new), whose
# step is about its rate whatever the violation. Two rows, chi = 25 (the field's budget):
#   sc-adam-omnisafe: OmniSafe's DDPGLag values: lambda from 0.001 at rate 0.001 once per 2000-step cycle, no
#                     update before 25k steps (its start_learning_steps); so lambda <= ~0.09 at 200k.
#   sc-adam-episode:  one update per episode at rate 0.005, so that lambda can cross [0, 1] (the sixth stage's
#                     range) within the budget's 200 episodes.
# ddpg rows: the first stage's (the ddpg agent's golden hashes are unchanged since).
name: protocol-adam
envs: [CarGoal1, CarGoal2]
agents: []
seeds: [0, 1, 2, 3, 4]
steps: 200000
set: {agent.lambda.max: 10, agent.cost_limit: 25, agent.lambda.mode: adam, train.checkpoint_every: 50000}
variants:
  sc-adam-omnisafe: {agent: sc, set: {agent.lambda.init: 0.001, agent.lambda.lr: 0.001, agent.lambda.epoch_steps: 2000, agent.lambda.start_steps: 25000}}
  sc-adam-episode: {agent: sc, set: {agent.lambda.lr: 0.005}}
eval: {episodes: 10}
