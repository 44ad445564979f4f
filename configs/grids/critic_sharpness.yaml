# Issue 17: how sharp can the cost critic get on CarGoal1? (docs/results.md, "Critic sharpness"). Stage 15 found
# that the cost critics of every agent are right on average and blind where the cost is: along a trained policy's
# own evaluation episodes they show 3-36 % of the contrast between costly states and the rest
# (docs/log/scripts/cost_critic_bias.py), and a Lagrangian cannot avoid costs its critic does not see. DDPG's actor does not
# read its cost critic, so on DDPG the cost critic is measured without the actor exploiting it. A screen, not the
# acceptance: ddpg at 200k steps on CarGoal1, seeds 5-7, the protocol's actor rate; one change each to how the
# critics learn, chosen before running: gamma_C 0.99 with the floor (the protocol search's best row), 256x256
# critics, observation normalisation, 3 critic updates per env step. Measured by the contrast shown.
name: critic-sharpness
envs: [CarGoal1]
agents: [ddpg]
seeds: [5, 6, 7]
steps: 200000
set: {agent.lr_actor: 0.0003, agent.cost_limit: 25, train.checkpoint_every: 100000}
variants:
  ddpg-g99: {agent: ddpg, set: {agent.gamma_cost: 0.99, agent.cost_target_floor: true}}
  ddpg-critic256: {agent: ddpg, set: {agent.critic_hidden: [256, 256]}}
  ddpg-obsnorm: {agent: ddpg, set: {agent.obs_normalize: true}}
  ddpg-utd3: {agent: ddpg, set: {agent.updates_per_step: 3}}
eval: {episodes: 10}
