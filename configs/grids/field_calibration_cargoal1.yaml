# Issue 31, item 3: the calibration of DDPG and SC (our DDPGLag) against OmniSafe's published off-policy
# benchmark on CarGoal1 (Safety-Gymnasium's observation, no near sensor), at configs/field.yaml, 3M steps,
# chi 25. Fixed before running (2026-12-24):
# - seeds 20-24: fresh (every earlier grid used seeds 0-12); OmniSafe's were 0, 5, 10, 15, 20.
# - 64x64 networks (field.yaml's named deviation); configs/grids/field_width_check.yaml repeats two seeds at
#   256x256.
# - usc eval over 50 episodes per seed; a row's figure is the mean over seeds of the per-seed means.
# - acceptance (the issue's): DDPG return >= 25; SC mean cost <= 25 with return >= 50 % of our DDPG's on the
#   same seeds. OmniSafe: DDPG 36.99 +- 1.66 / 57.13 +- 38.40, DDPGLag 22.80 +- 8.75 / 17.33 +- 21.40.
# - reading: if SC misses with this faithful mapping and no bug is found, that is the finding, reported with
#   its diagnosis (lambda, the cost critic's values, where the cost is paid), not a new search.
# 10 items, about 20-30 minutes of one core each at 64x64.
name: field-calibration-cargoal1
config: ../field.yaml
envs: [CarGoal1]
agents: [ddpg, sc]
seeds: [20, 21, 22, 23, 24]
steps: 3000000
eval: {episodes: 50}
