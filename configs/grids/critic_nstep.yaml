# Issue 17: do n-step cost targets (agent.cost_nstep) sharpen the cost critic on CarGoal1? The critic screen
# (configs/grids/critic_sharpness.yaml) found the cost critics blind where the cost is (contrast shown 0.05-0.09 on
# DDPG), and none of capacity, input scale or more updates changed that; n-step targets act on the critic's targets:
# the cost paid enters them directly instead of through bootstraps of a smoothed critic. DDPG's actor does not read
# its cost critic, so every row has DDPG's trajectories to the last digit and the contrast is measured on the same
# states. Rows chosen before running: the screen's gamma_C 0.99 + floor row (the agent row `ddpg`, again with this
# binary) and the same with n = 10, 50, 200 (200 steps carry 87 % of the weight of gamma_C 0.99). Measured by the
# contrast shown (docs/log/scripts/cost_critic_bias.py); the n with the most contrast goes into stage 17
# (configs/grids/protocol_nstep.yaml).
name: critic-nstep
envs: [CarGoal1]
agents: [ddpg]
seeds: [5, 6, 7]
steps: 200000
set: {agent.lr_actor: 0.0003, agent.cost_limit: 25, train.checkpoint_every: 100000, agent.gamma_cost: 0.99, agent.cost_target_floor: true}
variants:
  ddpg-g99-n10: {agent: ddpg, set: {agent.cost_nstep: 10}}
  ddpg-g99-n50: {agent: ddpg, set: {agent.cost_nstep: 50}}
  ddpg-g99-n200: {agent: ddpg, set: {agent.cost_nstep: 200}}
eval: {episodes: 10}
