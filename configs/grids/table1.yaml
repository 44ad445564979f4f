# Issue 17's Table 1 runs: the five agents on five of the paper's six tasks, 3 fresh seeds, 200k steps, with the
# protocol of configs/table1.yaml (the protocol search's best row; it does not pass the issue's acceptance).
# HalfCheetahVelocity is left out for compute: its 256x256 networks make one csc run of 200k steps about 80
# minutes of a core (usc bench update: 23 ms per csc update at 256x256 against 1.3 ms at 64x64).
# 75 items, about 5 core-hours; resumable (usc sweep run DIR --jobs 2, or --index I per item).
name: table1
config: ../table1.yaml
envs: [CarGoal1, CarGoal2, CarButton1, CarButton2, FetchReachSafe]
agents: [ddpg, sc, csc, usc-nr, usc]
seeds: [10, 11, 12]
eval: {episodes: 10}
