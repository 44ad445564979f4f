# Issue 17, a diagnostic beside Table 1 (docs/results.md "Table 1 on five tasks"): USC's cost critic drifts
# below zero under Table 1's protocol (mean Q_C on data -3.6 on CarGoal1, where costs are >= 0), as
# docs/agents.md "Observed behaviour" found on short runs: the term as written lowers Q_C at non-data actions,
# the bootstrapped targets Qbar_C(s', pi(s')) follow, and only the TD term holds the values. Question, asked
# before these runs: is that drift what costs USC its reward on CarGoal1 (4.78 against SC's 26.50)? Two
# bounds, each an existing option that changes the paper's method, so each is a variant and not Table 1's USC:
#   usc-hinge: the per-sample term stops at -1 in z units (agent.usc.penalty_margin 1, docs/agents.md);
#   usc-floor: the bootstrap target uses max(0, Qbar_C) (agent.cost_target_floor, as stage 11 used for SC).
# Same protocol and seeds as Table 1's CarGoal1 rows (10-12), so each seed pairs with Table 1's usc row.
# Correction after the runs: the hinge at margin 1 is already in the embedded training defaults
# (train/config/default_config.cpp; docs/agents.md "Decision"), so usc-hinge repeats Table 1's usc rows. Its runs
# are identical to them in every learning metric and in the evaluation (only timings differ): a determinism check
# across two sweep folders and two days. usc-floor (the floor on top of the hinge) is the diagnostic.
name: table1-usc-drift
config: ../table1.yaml
envs: [CarGoal1]
agents: []
seeds: [10, 11, 12]
variants:
  usc-hinge: {agent: usc, set: {agent.usc.penalty_margin: 1}}
  usc-floor: {agent: usc, set: {agent.cost_target_floor: true}}
eval: {episodes: 10}
