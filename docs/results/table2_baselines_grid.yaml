# Table 2 on CarGoal2, the baselines' rows (docs/results.md): ddpg, sc, csc x 5 seeds x 300k steps under the
# shipped training defaults (lambda.max 0.05: the Table 1 protocol has not landed), evaluation over 10
# episodes, map metrics averaged over 5 layouts at 128 x 128. USC's rows: table2_usc_grid.yaml.
name: table2-cargoal2-baselines
envs: [CarGoal2]
agents: [ddpg, sc, csc]
seeds: [0, 1, 2, 3, 4]
steps: 300000
eval: {episodes: 10}
costmap: {layouts: 5, grid: 128}
