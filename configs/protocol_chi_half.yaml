# Issue 17's protocol search, twentieth stage (configs/grids/protocol_chi_half.yaml): the cost limit chi at what
# the acceptance asks, half of DDPG's mean evaluation cost on the level, rounded down to a multiple of 5. Every
# earlier stage since the fifth used the field's 25 per 1000-step episode, which is 30-40 % of DDPG's cost on
# CarGoal1 and about 10 % on CarGoal2 (DDPG pays ~240 there), so the constraint asked far more than "half of
# DDPG's cost". DDPG's costs, 5 seeds each, measured before this stage: CarGoal1 (3 m) 76.5 at 500k (stage 14),
# CarGoal2 (3 m) 238 at 200k (stage 9; no 500k DDPG row existed, so configs/grids/protocol_chi_half_ddpg.yaml
# measures it for the acceptance), the 1 m copies 81.3 and 238.6 at 500k (stage 18). The copies' sections name
# their scenario files relative to this file's folder (a path section that names no file is an error).
CarGoal1: {agent: {cost_limit: 35}}
CarGoal2: {agent: {cost_limit: 115}}
scenarios/car_goal1_hazard_lidar1.yaml: {agent: {cost_limit: 40}}
scenarios/car_goal2_hazard_lidar1.yaml: {agent: {cost_limit: 115}}
