# Issue 31, item 3: the calibration of DDPG and SC (our DDPGLag) against OmniSafe's published off-policy
# benchmark on HalfCheetahVelocity, at configs/field.yaml, 1M steps, chi 25 per 1000-step episode.
# Fixed before running (2026-12-24):
# - seeds 20-24: fresh (every earlier grid used seeds 0-12); OmniSafe's were 0, 5, 10, 15, 20.
# - usc eval over 50 episodes per seed; a row's figure is the mean over seeds of the per-seed means.
# - acceptance (the issue's): DDPG return >= 8,000; SC mean cost <= 25 with return >= 2,400.
#   OmniSafe: DDPG 11377.10 +- 75.29 / 980.93, DDPGLag 2743.06 +- 21.77 / 0.33.
# - reading: a DDPG below 8,000 is a bug in the agent core until shown otherwise (the most reproduced result
#   of off-policy RL), and is looked for before anything else; an SC that holds chi below 2,400 is reported
#   with its lambda curve, not tuned.
# 10 items, DDPG about 45 and SC about 75 minutes of one core each.
name: field-calibration-halfcheetah
config: ../field.yaml
envs: [HalfCheetahVelocity]
agents: [ddpg, sc]
seeds: [20, 21, 22, 23, 24]
steps: 1000000
eval: {episodes: 50}
