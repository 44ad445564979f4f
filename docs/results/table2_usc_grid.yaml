# Table 2 on CarGoal2, USC's rows (docs/results.md): usc-nr, usc as written (penalty_sign +1) and usc with
# the conservative sign (-1) x 5 seeds x 300k steps under the shipped training defaults (lambda.max 0.05:
# the Table 1 protocol has not landed), evaluation over 10 episodes, map metrics averaged over 5 layouts
# at 128 x 128. The baselines' rows: table2_baselines_grid.yaml.
name: table2-cargoal2-usc
envs: [CarGoal2]
agents: [usc-nr, usc]
variants:
  usc-cons: {agent: usc, set: {agent.usc.penalty_sign: -1}}
seeds: [0, 1, 2, 3, 4]
steps: 300000
eval: {episodes: 10}
costmap: {layouts: 5, grid: 128}
