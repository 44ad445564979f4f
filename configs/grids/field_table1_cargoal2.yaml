# Issue 31, items 4-5: Table 1 and Table 2 on CarGoal2 (the paper's Table 2 level) at the field's protocol
# (configs/field.yaml, chi 25), the six rows, seeds 20-24, 1M steps, usc eval over 50 episodes, cost maps of 5
# layouts per run (grid 128). Fixed before running (2026-12-24). Reading as field_table1_cargoal1.yaml; Table 2:
# per row the map errors' mean over seeds against a flat map's (docs/cost_maps.md), and which reading of Eq. 3
# (usc against usc-cons) has the lower Gradient MSE.
name: field-table1-cargoal2
config: ../field.yaml
envs: [CarGoal2]
agents: [ddpg, sc, csc, usc-nr, usc]
variants:
  usc-cons: {agent: usc, set: {agent.usc.penalty_sign: -1}}
seeds: [20, 21, 22, 23, 24]
steps: 1000000
eval: {episodes: 50}
costmap: {layouts: 5, grid: 128}
