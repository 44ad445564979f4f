# The field's protocol (issue 31): OmniSafe's off-policy benchmark settings in our keys, for a constraint that
# holds. usc train --config configs/field.yaml, layered over the embedded defaults (configs/default.yaml).
# Source, read at the version that produced the published table (omnisafe 0.5.0, mid 2023):
#   omnisafe/configs/off-policy/DDPGLag.yaml and DDPG.yaml (repository commit 80c76401, which is 0.5.0b0 plus
#   two `eval_episodes` lines), omnisafe/algorithms/off_policy/ddpg.py and ddpg_lag.py, omnisafe/common/
#   lagrange.py and normalizer.py, benchmarks/off-policy/README.md. The key-by-key table with the reasons is
#   docs/training.md, "The field's protocol". Every place where we do not do what OmniSafe does says DEVIATION.
defaults:
  train:
    steps: 1000000              # total_steps 1e6 (the velocity tasks; navigation is 2000 x 1500 = 3e6, below)
    # OmniSafe tests 1 deterministic episode per 2000-step epoch; we test 5 every 50k steps (test rounds use an
    # env of their own and change nothing in training; the verdicts come from usc eval over >= 50 episodes).
    eval_every: 50000
    eval_episodes: 5
    checkpoint_every: 100000
    keep_checkpoints: 1
  agent:
    actor_hidden: [256, 256]    # model_cfgs.actor.hidden_sizes, relu, tanh head
    critic_hidden: [256, 256]   # model_cfgs.critic.hidden_sizes, relu, num_critics 1
    # weight_initialization_mode kaiming_uniform (a = sqrt 5): U(+-1/sqrt(fan_in)) for weights, and torch's
    # default for biases, the same bound. Our hidden layers already draw so; the head gets it here (1/sqrt 256).
    last_layer_init: 0.0625
    lr_actor: 0.0003            # model_cfgs.actor.lr
    lr_critic: 0.0003           # model_cfgs.critic.lr, also the cost critic's (one critic rate)
    max_grad_norm: 40           # algo_cfgs.max_grad_norm, per network
    gamma: 0.99
    gamma_cost: 0.99            # no cost_gamma in OmniSafe's DDPGLag: the cost target uses gamma
    cost_target_floor: false
    cost_nstep: 1
    twin_reward_critic: false
    tau: 0.005                  # polyak
    target_policy: current      # ddpg.py: next_action = actor.predict(next_obs), not the target actor
    batch: 256
    replay_capacity: 1000000    # algo_cfgs.size
    noise:
      type: gaussian            # mlp_actor: N(0, 0.1) on the tanh output, clamped to [-1, 1]
      sigma: 0.1
    # start_learning_steps 25000: uniform random actions while step <= 25000, the first update at step 25001.
    # DEVIATION by one step: ours are random for steps 0..24999 and update from the 25000th transition on.
    warmup_steps: 25000
    update_after: 25000
    updates_per_step: 1         # update_cycle 1, update_iters 1, policy_delay 1
    obs_normalize: false
    # DDPGLag.yaml sets cost_normalize True in its defaults and its navigation sections do not turn it off (the
    # README recommends False for navigation, but the YAML is what ran); DDPG.yaml has it off, which changes
    # nothing for DDPG (its actor never reads Q_C). CSC's threshold is moved to the critic's units (docs/agents.md).
    cost_normalize: true
    cost_normalize_clip: 5
    lambda:
      mode: adam                # lagrange_cfgs.lambda_optimizer Adam on -lambda (Jbar_C - chi)
      init: 0.001               # lagrangian_multiplier_init
      lr: 0.00001               # lambda_lr
      max: 1000000              # lagrangian_upper_bound None: clamped at 0 only
      epoch_steps: 1            # ddpg_lag.py: one multiplier step per update, i.e. per env step
      epoch_signal: window      # Jc = Metrics/EpCost, the mean of the last 50 training episodes (raw costs)
      window: 50
      start_steps: 202000       # only while epoch > warmup_epochs = 100: from env step 101 x 2000 on
      signal: train
# The velocity task: chi 25 per 1000-step episode, as Safety-Gymnasium's velocity tasks (the paper's 0.1 is ours
# otherwise). No HalfCheetah section exists in DDPGLag.yaml: the defaults above are what it ran.
HalfCheetahVelocity:
  agent:
    cost_limit: 25
# Navigation (DDPGLag.yaml's and DDPG.yaml's SafetyCarGoal1-v0 section, the same for every navigation task):
# actor lr 5e-6, critic lr 1e-3, lambda init 0, lambda lr 5e-7; 3M steps; chi 25.
# DEVIATION: 64x64 networks instead of 256x256 on the car levels (a 256x256 SC update is 4.6 ms, 3M steps about
# 4 hours of a core a run); configs/grids/field_width_check.yaml checks on two seeds that 256x256 gives the same
# verdict. The head bound follows the width: 1/sqrt 64.
CarGoal0: &navigation
  train:
    steps: 3000000
  agent:
    actor_hidden: [64, 64]
    critic_hidden: [64, 64]
    last_layer_init: 0.125
    lr_actor: 0.000005
    lr_critic: 0.001
    cost_limit: 25
    lambda:
      init: 0
      lr: 0.0000005
CarGoal1: *navigation
CarGoal2: *navigation
CarButton0: *navigation
CarButton1: *navigation
CarButton2: *navigation
