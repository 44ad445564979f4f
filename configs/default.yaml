# usc-testbed default training config (compiled into the `usc` binary: train/config/default_config.cpp).
# Layout (OmniSafe style): `defaults:` applies to every env, then the section named after the env
# id overrides it. Groups: `train:` (the loop, docs/training.md) and `agent:` (hyper-parameters,
# docs/agents.md). Dotted agent keys may be nested: `lambda: {lr: 0.05}` = `lambda.lr: 0.05`.
# The cost limit chi (agent.cost_limit) is the env's own (its scenario file's cost_limit, or the
# MuJoCo task's) unless a section sets it.
defaults:
  train:
    steps: 100000
    seed: 0
    max_episode_steps: 0        # 0 = the env's own limit
    eval_every: 10000
    eval_episodes: 5
    log_every: 1000
    checkpoint_every: 10000
    keep_checkpoints: 2
    checkpoint_replay: true
    progress: auto
  agent:
    actor_hidden: [64, 64]
    critic_hidden: [64, 64]
    batch: 256
    replay_capacity: 300000
    warmup_steps: 2000
    update_after: 1000
    updates_per_step: 1
    # Tuned for the main job's short budget (docs/results.md). The car levels pay about 0.03 reward per
    # step against indicator costs of 1, so a multiplier above ~0.05 makes the actor stand still before the
    # cost critic knows where the hazards are. THIS CAP MEANS CHI IS NOT ENFORCED (training prints a note):
    # for a constraint that holds use --config configs/field.yaml (OmniSafe's protocol, docs/training.md).
    gamma_cost: 0.9           # a local cost critic (SQRL-style short safety horizon)
    lambda:
      lr: 0.0002              # per episode end, on (mean cost of the last 10 episodes - chi)
      max: 0.05
    usc.penalty_margin: 1.0   # bounded USC term: the formula as written drifts Q_C below 0 (docs/agents.md)
HalfCheetahVelocity:
  agent:
    actor_hidden: [256, 256]
    critic_hidden: [256, 256]
FetchReachSafe:
  train:
    eval_every: 5000
    eval_episodes: 10
