# Issue 31, item 1: the two-seed check that field.yaml's 64x64 networks on the car levels do not change the
# calibration's verdict: DDPG and SC on CarGoal1 at OmniSafe's 256x256 (and its head bound 1/sqrt 256), seeds
# 20-21 of field_calibration_cargoal1.yaml, 3M steps, eval over 50 episodes. Fixed before running (2026-12-24).
# Reading: the verdict (DDPG >= 25; SC <= 25 with >= 50 % of DDPG's return) is compared seed by seed with the
# 64x64 runs of the same seeds. About 3-4 hours of one core per item: each resumes from its checkpoints over
# several sittings (usc sweep run is idempotent).
name: field-width-check
config: ../field.yaml
envs: [CarGoal1]
agents: [ddpg, sc]
seeds: [20, 21]
steps: 3000000
set: {agent.actor_hidden: [256, 256], agent.critic_hidden: [256, 256], agent.last_layer_init: 0.0625}
eval: {episodes: 50}
