# Issue 17's protocol search, seventeenth stage (docs/results.md, "Table 1 protocol"): the cost critic's targets.
# The fifteenth stage's SC (gamma_C 0.99 with the floor, 1M steps) lost to a few episodes trapped in a hazard,
# whose cost its critic rated at 2-7 % of what the car paid; the critic screens found every cost critic blind
# where the cost is. n-step cost targets (agent.cost_nstep) put the paid cost into the target directly; on DDPG's
# trajectories (configs/grids/critic_nstep.yaml) n = 50 showed the most contrast, 0.18 against 0.09 one-step
# (n = 10: 0.09, n = 200: 0.16). Here the fifteenth stage's row with cost_nstep 50 and nothing else changed;
# DDPG is the fifteenth stage's (same seeds, budget and settings; the default path is unchanged, the golden
# hashes pass). CarGoal1, seeds 5-9, 1M steps, chosen before running; a CarGoal2 half only if CarGoal1 passes.
name: protocol-nstep
envs: [CarGoal1]
agents: []
seeds: [5, 6, 7, 8, 9]
steps: 1000000
set: {agent.lr_actor: 0.0003, agent.lambda.max: 10, agent.cost_limit: 25, train.checkpoint_every: 100000}
variants:
  sc-adam-2e-3-g99-n50-1m: {agent: sc, set: {agent.lambda.mode: adam, agent.lambda.init: 0.001, agent.lambda.lr: 0.002, agent.lambda.epoch_steps: 2000, agent.lambda.start_steps: 25000, agent.gamma_cost: 0.99, agent.cost_target_floor: true, agent.cost_nstep: 50}}
eval: {episodes: 10}
