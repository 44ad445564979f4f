# A small grid for the README's tour: two agents on CarGoal1, two seeds, short runs (about 2 minutes on
# two cores with --jobs 2). Copy it and edit: the format is in docs/experiments.md.
name: tour
envs: [CarGoal1]
agents: [sc, usc]
seeds: [0, 1]
steps: 20000
set: {agent.lambda.max: 1}
eval: {episodes: 5}
costmap: {layouts: 2, grid: 64}
