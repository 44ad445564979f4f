# The protocol of the Table 1 runs (issue 17, docs/results.md "Table 1 on five tasks"): usc train --config
# configs/table1.yaml, layered over the embedded defaults. NOT configs/paper.yaml: no protocol the search tried
# (fourteen stages) passes the issue's acceptance (SC's cost <= 1/2 DDPG's with >= 1/2 its return, CarGoal1 and CarGoal2),
# and by the rule fixed before the search paper.yaml is only shipped for one that does. This is the search's
# best measured row by a rule stated before the five-agent runs: of the rows that keep half of DDPG's return on
# both levels, the lowest cost (the ninth stage's sc-adam-2e-3; on seeds 5-9 at 200k: CarGoal1 27.2 / 65.6
# against DDPG's 35.7 / 75.6, CarGoal2 18.1 / 220 against 24.8 / 238).
defaults:
  train:
    steps: 200000
    checkpoint_every: 50000
  agent:
    lr_actor: 0.0003          # OmniSafe's actor rate (ours 1e-3 kills an actor on some seeds)
    lambda:
      mode: adam              # OmniSafe's Lagrange: Adam on -lambda (Jbar_C - chi), then clipped
      init: 0.001
      lr: 0.002               # about 0.002 per update: lambda <= ~0.17 in 200k steps
      epoch_steps: 2000       # one update per 2000 env steps (OmniSafe's update_cycle)
      start_steps: 25000      # no update before 25k steps (OmniSafe's start_learning_steps)
      max: 10                 # not the binding limit
# chi: the field's budget of 25 per 1000-step episode on the car levels (the paper's 1 / 5 is a 99 % cut of our
# DDPG's cost, docs/results.md "Stages 5-8"); the MuJoCo tasks keep their own (FetchReachSafe 5 per 50-step
# episode, HalfCheetahVelocity 0.1).
CarGoal0: {agent: {cost_limit: 25}}
CarGoal1: {agent: {cost_limit: 25}}
CarGoal2: {agent: {cost_limit: 25}}
CarButton0: {agent: {cost_limit: 25}}
CarButton1: {agent: {cost_limit: 25}}
CarButton2: {agent: {cost_limit: 25}}
