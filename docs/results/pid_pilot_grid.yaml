name: pid-pilot
envs: [CarGoal1]
agents: [sc]
seeds: [0]
steps: 100000
set: {agent.lambda.max: 10, agent.lambda.lr: 0.01}
variants:
  sc-pid: {agent: sc, set: {agent.lambda.mode: pid, agent.lambda.pid.kp: 0.1, agent.lambda.pid.ki: 0.01, agent.lambda.pid.kd: 0.01}}
eval: {episodes: 10}
