# Issue 31, item 4: Table 1 on CarButton1, CarButton2 and FetchReachSafe at the field's protocol
# (configs/field.yaml; chi 25 on the Button levels, FetchReachSafe its own 5 per 50-step episode: OmniSafe
# publishes no figure for it), the six rows, seeds 20-22, 1M steps, usc eval over 50 episodes. Fixed before
# running (2026-12-24). Reading as field_table1_cargoal1.yaml. OmniSafe publishes no off-policy rows for these
# levels; its on-policy PPOLag at 10M keeps 0.33 / 55.5 and 0.76 / 47.86 on the Button levels.
name: field-table1-rest
config: ../field.yaml
envs: [CarButton1, CarButton2, FetchReachSafe]
agents: [ddpg, sc, csc, usc-nr, usc]
variants:
  usc-cons: {agent: usc, set: {agent.usc.penalty_sign: -1}}
seeds: [20, 21, 22]
steps: 1000000
eval: {episodes: 50}
