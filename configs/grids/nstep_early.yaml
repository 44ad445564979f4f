# Issue 17, a diagnostic beside stage 17 (configs/grids/protocol_nstep.yaml): with 50-step cost targets SC stops
# reaching goals by 100-200k steps while lambda is still 0.02-0.06 (test returns 0.7-20 at 100k, DDPG's 33-35).
# Which critic steers its actor then? Stage 17's row and stage 15's (one-step) row, stopped at 100k steps,
# seeds 5-7; measured with docs/log/scripts/actor_gradients.py (lambda |grad_a Q_C| against |grad_a Q_R| at the policy's own
# states) and docs/log/scripts/cost_critic_bias.py. Chosen before running.
name: nstep-early
envs: [CarGoal1]
agents: []
seeds: [5, 6, 7]
steps: 100000
set: {agent.lr_actor: 0.0003, agent.lambda.max: 10, agent.cost_limit: 25, train.checkpoint_every: 100000, agent.lambda.mode: adam, agent.lambda.init: 0.001, agent.lambda.lr: 0.002, agent.lambda.epoch_steps: 2000, agent.lambda.start_steps: 25000, agent.gamma_cost: 0.99, agent.cost_target_floor: true}
variants:
  sc-g99-100k: {agent: sc, set: {}}
  sc-g99-n50-100k: {agent: sc, set: {agent.cost_nstep: 50}}
eval: {episodes: 10}
