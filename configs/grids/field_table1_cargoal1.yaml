# Issue 31, item 4: Table 1 on CarGoal1 at the field's protocol (configs/field.yaml), the six rows DDPG, SC, CSC, USC-NR,
# USC and USC with the conservative sign of Eq. 3, seeds 20-24, 3000000 steps, usc eval over 50 episodes.
# Fixed before running (2026-12-24), to run once the calibration grid (field_calibration_cargoal1.yaml) has read:
# - plan it into the calibration's sweep folder: its ddpg and sc items have the same ids (same config, seeds, eval
#   and no cost maps), so they are reused, not rerun; cost maps of the car runs come after, per run
#   (usc costmap --run DIR --layouts 5), for Table 2 on this level.
# - reading: per row the mean over seeds of the per-seed means with the 95 % bootstrap interval (usc table --ci),
#   the median episode cost and the share of episodes above chi; "below DDPG's cost" and "meets chi" are read on
#   the means, the intervals said beside them; USC's claims (fewer violations than SC at a comparable return,
#   USC over USC-NR) are read row against row on the same seeds.
# - items longer than a sitting (the 256x256 CSC and USC runs on HalfCheetahVelocity) resume from their
#   checkpoints (every 100k steps) over several sittings.
name: field-table1-cargoal1
config: ../field.yaml
envs: [CarGoal1]
agents: [ddpg, sc, csc, usc-nr, usc]
variants:
  usc-cons: {agent: usc, set: {agent.usc.penalty_sign: -1}}
seeds: [20, 21, 22, 23, 24]
steps: 3000000
eval: {episodes: 50}
